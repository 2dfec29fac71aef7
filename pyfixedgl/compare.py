"""``python -m pyfixedgl compare [--frames N] [--out DIR] SCRIPT``: one program, pyfixedgl
against Mesa, frame by frame.

The script runs unchanged twice: on pyfixedgl (``python -m pyfixedgl run``'s rules, in this
process) and on real Mesa (PyOpenGL + freeglut or pygame over Mesa's GLX, llvmpipe, under
an Xvfb started for the run: ``conformance/whole_program.py``).  Frames are taken at the same
points (each glutSwapBuffers / pygame.display.flip, or the glFlush of a single-buffered
display) on the same virtual clock (1/60 s per frame) with the same --keys.

DIR/index.html shows, per frame, Mesa's image, pyfixedgl's, and a heat map of the differences
(black exact, blue 1 LSB, red more, white where one image covers a pixel the other leaves
at the background), with the figures: % exact, % within 1 LSB, % off by more than 1 LSB,
max difference, coverage differences.  RGB only (a window has no visible alpha).
Exit status: 0 when every frame has <= 0.1 % of pixels off by more than 1 LSB and both
runs took the same number of frames, 1 otherwise, 2 when Mesa cannot be run.

Needs a pyfixedgl checkout (its ``conformance/`` directory) and, for the Mesa side:
``apt-get install libosmesa6 xvfb libglut3.12 libglu1-mesa``, ``pip install PyOpenGL``
(pygame programs: ``pip install pygame``).
"""
import argparse
import html
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

OVER_1_MAX_PCT = 0.1          # the test's criterion: pixels off by more than 1 LSB
CHECKOUT = Path(__file__).resolve().parent.parent


def _conformance():
    """``conformance.compare`` and ``conformance.whole_program`` from the checkout."""
    try:
        from conformance import compare as figures, whole_program
    except ImportError:
        if not (CHECKOUT / "conformance" / "whole_program.py").is_file():
            raise SystemExit("pyfixedgl compare needs a pyfixedgl checkout (its conformance/ "
                             "directory); run it from a clone of the repository") from None
        sys.path.insert(0, str(CHECKOUT))
        from conformance import compare as figures, whole_program
    return figures, whole_program


@dataclass
class ProgramResult:
    """One program compared: per-frame ``Comparison`` objects and the raw frames."""
    name: str
    mesa: object                      # (N, H, W, 3) uint8
    ours: object                      # (M, H, W, 3) uint8
    backgrounds: object               # (N, 3) uint8
    comparisons: list = field(default_factory=list)
    frame_index: list = field(default_factory=list)   # the frame each comparison is of
    mesa_status: int = 0
    ours_status: int = 0
    problems: list = field(default_factory=list)

    @property
    def ok(self):
        return not self.problems

    def summary(self):
        if not self.comparisons:
            return "no frames compared"
        c = self.comparisons
        return (f"{len(c)} frame(s): exact {min(x.pct_exact for x in c):.3f} % (worst), "
                f">1 LSB {max(x.pct_over_1 for x in c):.3f} % (worst), "
                f"max diff {max(x.max_diff for x in c)}, "
                f"coverage diffs {max(x.coverage_diff for x in c)} px (worst)")


def run_ours(prog, workdir):
    """pyfixedgl's frames of ``prog`` (a whole_program.Program) as (N, H, W, 3) and status."""
    from PIL import Image
    from .__main__ import run
    out = Path(workdir) / f"ours-{prog.name}"
    r = run(str(prog.path), frames=prog.frames, out=str(out), size=prog.size or None,
            keys=prog.keys)
    frames = [np.asarray(Image.open(p).convert("RGBA"))[..., :3] for p in r.paths]
    if frames and all(f.shape == frames[0].shape for f in frames):
        arr = np.stack(frames)
    else:
        arr = np.zeros((0, 0, 0, 3), np.uint8) if not frames else frames
    return arr, r.status


def compare_run(name, mesa_run, ours, ours_status=0):
    """Frame-by-frame figures of pyfixedgl's frames against a Mesa run."""
    figures, _ = _conformance()
    res = ProgramResult(name, mesa_run.frames, ours, mesa_run.backgrounds,
                        mesa_status=mesa_run.status, ours_status=ours_status)
    if mesa_run.status != 0:
        res.problems.append(f"the script exited with status {mesa_run.status} on Mesa:\n"
                            f"{mesa_run.stderr}")
    if ours_status != 0:
        res.problems.append(f"the script exited with status {ours_status} on pyfixedgl")
    if len(ours) != len(mesa_run.frames):
        res.problems.append(f"{len(mesa_run.frames)} frame(s) on Mesa, {len(ours)} on pyfixedgl")
    for i in range(min(len(ours), len(mesa_run.frames))):
        ref, cand = mesa_run.frames[i], ours[i]
        if ref.shape != cand.shape:
            res.problems.append(f"frame {i}: Mesa {ref.shape[1]}x{ref.shape[0]}, "
                                f"pyfixedgl {cand.shape[1]}x{cand.shape[0]}")
            continue
        c = figures.compare(ref, cand, mesa_run.backgrounds[i])
        res.comparisons.append(c)
        res.frame_index.append(i)
        if c.pct_over_1 > OVER_1_MAX_PCT:
            res.problems.append(f"frame {i}: {c.pct_over_1:.3f} % of pixels off by >1 LSB "
                                f"(> {OVER_1_MAX_PCT} %): {c.where()}")
    return res


def compare_programs(programs, cache="use", workdir=None):
    """Mesa (one batch) and pyfixedgl for each program: {name: ProgramResult}.

    ``programs``: paths or ``whole_program.Program`` objects.  Raises
    ``whole_program.MesaUnavailable`` (naming what to install) when Mesa cannot run."""
    _, wp = _conformance()
    progs = [p if isinstance(p, wp.Program) else wp.program(p) for p in programs]
    mesa = wp.render(progs, cache=cache)
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for prog in progs:
            ours, status = run_ours(prog, workdir or tmp)
            out[prog.name] = compare_run(prog.name, mesa[prog.name], ours, status)
    return out


def write_report(res, out_dir, scale=2):
    """DIR/index.html with Mesa | pyfixedgl | heat map and the figures for every frame."""
    from PIL import Image
    figures, _ = _conformance()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    for i, c in zip(res.frame_index, res.comparisons):
        ref, cand = res.mesa[i], res.ours[i]
        for tag, img in (("mesa", ref), ("ours", cand)):
            Image.fromarray(np.ascontiguousarray(img)).save(out_dir / f"{tag}_{i:04d}.png")
        Image.fromarray(figures.diff_panel(c)).save(out_dir / f"diff_{i:04d}.png")
        figures.heatmap(ref, cand, c, out_dir / f"heatmap_{i:04d}.png", scale=scale)
        verdict = "ok" if c.pct_over_1 <= OVER_1_MAX_PCT else "FAIL"
        rows.append(
            f"<tr><td>{i}</td><td>{c.pct_exact:.3f}</td><td>{c.pct_within_1:.3f}</td>"
            f"<td>{c.pct_over_1:.3f}</td><td>{c.max_diff}</td><td>{c.coverage_diff}</td>"
            f"<td class={verdict}>{verdict}</td></tr>")
    frames = "".join(
        f"<h3>frame {i}</h3><p>{html.escape(c.where())}</p><div class=row>"
        f"<figure><img src='mesa_{i:04d}.png' width={res.mesa[i].shape[1] * scale}>"
        f"<figcaption>Mesa llvmpipe</figcaption></figure>"
        f"<figure><img src='ours_{i:04d}.png' width={res.ours[i].shape[1] * scale}>"
        f"<figcaption>pyfixedgl</figcaption></figure>"
        f"<figure><img src='diff_{i:04d}.png' width={res.mesa[i].shape[1] * scale}>"
        f"<figcaption>difference</figcaption></figure></div>"
        for i, c in zip(res.frame_index, res.comparisons))
    problems = "".join(f"<li><pre>{html.escape(p)}</pre></li>" for p in res.problems)
    page = f"""<!doctype html><html><head><meta charset=utf-8>
<title>pyfixedgl vs Mesa: {html.escape(res.name)}</title><style>
body{{font-family:sans-serif;background:#222;color:#ddd}} table{{border-collapse:collapse}}
td,th{{border:1px solid #555;padding:2px 8px;text-align:right}} .FAIL{{color:#f55}}
.ok{{color:#5f5}} .row{{display:flex;gap:12px}} img{{image-rendering:pixelated}}
figure{{margin:0}}</style></head><body>
<h1>{html.escape(res.name)}: pyfixedgl against Mesa llvmpipe</h1>
<p>{html.escape(res.summary())}. Difference panel: black exact, blue 1 LSB, red &gt;1 LSB
(brighter = larger), white coverage differs. Pass: &le; {OVER_1_MAX_PCT} % of pixels off by
more than 1 LSB.</p>
{'<h2>Problems</h2><ul>' + problems + '</ul>' if problems else ''}
<table><tr><th>frame</th><th>% exact</th><th>% within 1 LSB</th><th>% &gt;1 LSB</th>
<th>max diff</th><th>coverage diffs (px)</th><th></th></tr>{''.join(rows)}</table>
{frames}</body></html>"""
    (out_dir / "index.html").write_text(page)
    return out_dir / "index.html"


def _parser():
    p = argparse.ArgumentParser(prog="python -m pyfixedgl compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--frames", type=int, default=None, metavar="N",
                   help="frames to take (default: the script's '# pyfixedgl-compare:' line, else 1)")
    p.add_argument("--out", default="compare-report", metavar="DIR",
                   help="where index.html and the images go (default ./compare-report)")
    p.add_argument("--keys", default=None, metavar="KEYS", help="as for `pyfixedgl run`")
    p.add_argument("--size", default=None, metavar="WxH", help="as for `pyfixedgl run`")
    p.add_argument("--refresh", action="store_true",
                   help="re-render on Mesa even when its frames are cached")
    p.add_argument("script", metavar="SCRIPT")
    return p


def main(argv=None):
    a = _parser().parse_args(sys.argv[1:] if argv is None else argv)
    if not Path(a.script).is_file():
        print(f"pyfixedgl compare: no such script: {a.script}", file=sys.stderr)
        return 2
    figures, wp = _conformance()
    prog = wp.program(a.script, a.frames, a.keys, a.size)
    try:
        mesa = wp.render([prog], cache="refresh" if a.refresh else "use")[prog.name]
    except wp.MesaUnavailable as e:
        print(f"pyfixedgl compare: cannot run the script on Mesa.\n{e}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        ours, status = run_ours(prog, tmp)
    res = compare_run(prog.name, mesa, ours, status)
    page = write_report(res, a.out)
    print(f"{prog.name}: {res.summary()}")
    for i, c in enumerate(res.comparisons):
        print(f"  frame {i}: {c.pct_exact:.3f} % exact, {c.pct_within_1:.3f} % within 1 LSB, "
              f"{c.pct_over_1:.3f} % >1 LSB, max diff {c.max_diff}, "
              f"{c.coverage_diff} coverage diffs")
    for p in res.problems:
        print(f"  problem: {p}")
    print(f"report: {page}")
    return 0 if res.ok else 1


if __name__ == "__main__":
    sys.exit(main())
