"""Whole lecture programs (conformance/programs/) run unchanged on pyfixedgl and on real Mesa
(PyOpenGL + freeglut / pygame over Mesa's GLX, llvmpipe, under Xvfb), frame by frame.

Each captured frame may have at most 0.1 % of its pixels off by more than 1 LSB (RGB), and
both runs must take the same frames and exit with status 0.  The Mesa frames are rendered
once for the whole corpus (one Xvfb, parallel subprocesses) and cached in
conformance/.mesa-cache/programs/ (``python -m conformance.whole_program --refresh``
re-renders them).  Without Xvfb / freeglut / PyOpenGL / pygame these tests fail, naming
what to install.
"""
import pytest

from conformance import whole_program as wp
from pyfixedgl.compare import OVER_1_MAX_PCT, compare_run, run_ours, write_report

PROGRAMS = wp.corpus()

# Known pyfixedgl defects, each found by one of these programs and checked with a minimal
# script on both sides (see conformance/programs/README.md).
# Programs that do not match Mesa yet, each with the precise reason (the four found while
# writing the corpus -- display-list colours, colour material after Begin/End,
# glEnable(GL_COLOR_MATERIAL), clip-generated edges in GL_LINE mode -- are fixed, and so is
# nurbs_trim_hole's libGLU nurbtess triangulation of trimmed regions).
KNOWN = {}


def test_corpus_size():
    assert len(PROGRAMS) >= 20
    assert any(p.uses_pygame for p in PROGRAMS) and any(not p.uses_pygame for p in PROGRAMS)


@pytest.fixture(scope="module")
def mesa_frames():
    try:
        return wp.render(PROGRAMS)
    except wp.MesaUnavailable as e:
        pytest.fail(str(e), pytrace=False)


def _param(prog):
    marks = [pytest.mark.xfail(strict=True, reason=KNOWN[prog.name])] if prog.name in KNOWN else []
    return pytest.param(prog, id=prog.name, marks=marks)


@pytest.mark.parametrize("prog", [_param(p) for p in PROGRAMS])
def test_program_matches_mesa(prog, mesa_frames, tmp_path):
    mesa = mesa_frames[prog.name]
    assert len(mesa.frames) == prog.frames, (
        f"Mesa took {len(mesa.frames)} of {prog.frames} frames (status {mesa.status}):\n"
        f"{mesa.stderr}")
    ours, status = run_ours(prog, tmp_path)
    res = compare_run(prog.name, mesa, ours, status)
    if not res.ok:
        page = write_report(res, wp.HERE / "out" / "programs" / prog.name)
        pytest.fail(f"{prog.name}: {res.summary()}\n" + "\n".join(res.problems)
                    + f"\nreport: {page}", pytrace=False)
    assert all(c.pct_over_1 <= OVER_1_MAX_PCT for c in res.comparisons)


def test_missing_xvfb_names_the_packages(monkeypatch):
    monkeypatch.setattr(wp.shutil, "which", lambda name: None)
    with pytest.raises(wp.MesaUnavailable, match="apt-get install .*xvfb libglut3.12"):
        wp.render(PROGRAMS[:1], cache="off")


def test_compare_command_writes_report(tmp_path, mesa_frames):
    from pyfixedgl.compare import main
    script = wp.PROGRAMS / "smooth_triangle.py"
    assert main(["--out", str(tmp_path / "report"), str(script)]) == 0
    page = (tmp_path / "report" / "index.html").read_text()
    assert "% exact" in page and "mesa_0000.png" in page
    assert (tmp_path / "report" / "heatmap_0000.png").is_file()


def test_reference_replaces_a_dead_x_server():
    """CI once saw every program after the first dozen fail with "failed to open display":
    the batch's one X server had gone.  A server that has exited is replaced."""
    prog = wp.program(wp.PROGRAMS / "hello_square.py")
    with wp.Xvfb() as x:
        x.proc.kill()
        x.proc.wait()
        run = wp._run_one(prog, x, 120)
        assert x.proc.poll() is None, x.report()
    assert run.status == 0 and len(run.frames) == prog.frames, run.stderr


def test_client_that_cannot_reach_the_server_is_run_again(tmp_path):
    """The first two runs print freeglut's "failed to open display" and exit 1; the third
    reaches the server.  A client that fails otherwise is not run again."""
    count = tmp_path / "count"
    script = ("import pathlib, sys; p = pathlib.Path(sys.argv[1]); n = len(p.read_text()) "
              "if p.exists() else 0; p.write_text('x' * (n + 1)); "
              "sys.exit(0) if n >= 2 else sys.exit(sys.argv[2] + ' (run %d)' % n)")
    import sys
    with wp.Xvfb() as x:
        proc = wp.run_on_xvfb(x, [sys.executable, "-c", script, str(count),
                                  "freeglut (x): failed to open display ':9'"])
        assert proc.returncode == 0 and count.read_text() == "xxx", proc.stderr
        count.unlink()
        proc = wp.run_on_xvfb(x, [sys.executable, "-c", script, str(count), "some other error"])
        assert proc.returncode == 1 and count.read_text() == "x", proc.stderr
        assert "running" in proc.xvfb_report
