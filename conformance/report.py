"""Conformance report: a Markdown table of every scene, candidate against Mesa.

    python -m conformance.report [--driver llvmpipe|softpipe|both]
                                 [--candidate pyfixedgl|llvmpipe|softpipe] [SCENE|FAMILY ...]

The candidate is pyfixedgl by default; ``--candidate softpipe`` (or llvmpipe) renders the
scenes afresh on that Mesa driver instead, bypassing the cache, to check the harness.
``--driver`` picks the reference(s) whose figures are shown; coverage is always judged
against llvmpipe, and the llvmpipe-vs-softpipe coverage disagreement is always listed,
since the test allows coverage differences exactly there.  Heat maps of the scenes that
fail the test criteria go to ``conformance/out/<candidate>/<scene>.png``.
"""
import argparse
import sys
import time
import traceback

from conformance import compare, mesa, ours
from conformance.scenes import all_scenes


def select(args_scenes):
    registry = all_scenes()
    if not args_scenes:
        return list(registry)
    names = [n for n, s in registry.items() if n in args_scenes or s.family in args_scenes]
    missing = set(args_scenes) - set(names) - {s.family for s in registry.values()}
    if missing:
        raise SystemExit(f"unknown scenes or families: {sorted(missing)}")
    return names


def candidate_images(names, candidate):
    """{name: (image, background, seconds) or Exception}."""
    if candidate != "pyfixedgl":
        t = time.perf_counter()
        images = mesa.render(names, candidate, cache="off")
        dt = (time.perf_counter() - t) / max(1, len(names))
        return {n: v if isinstance(v, Exception) else v + (dt,) for n, v in images.items()}
    registry = all_scenes()
    out = {}
    for name in names:
        t = time.perf_counter()
        try:
            out[name] = ours.render(registry[name]) + (time.perf_counter() - t,)
        except Exception as exc:                                # noqa: BLE001
            out[name] = exc
            exc.trace = traceback.format_exc()
    return out


def table(names, refs, cands, drivers, candidate):
    head = ["scene"]
    for d in drivers:
        head += [f"% exact ({d})", f"% >1 LSB ({d})", f"max ({d})"]
    head += ["cov diff vs llvmpipe", "llvmpipe/softpipe cov diff", "unexplained cov", "ms",
             "verdict"]
    rows, notes, passed = [], [], 0
    for name in names:
        ref = {d: refs[d][name] for d in mesa.DRIVERS}
        bad = [v for v in list(ref.values()) + [cands[name]] if isinstance(v, Exception)]
        if bad:
            msg = str(bad[0]).strip().splitlines()[-1] if str(bad[0]).strip() else repr(bad[0])
            rows.append([name] + ["-"] * (len(head) - 2) + [f"error: {msg[:80]}"])
            notes.append(f"- {name}: {getattr(bad[0], 'trace', bad[0])}")
            continue
        background = ref["llvmpipe"][1]
        image, _bg, seconds = cands[name]
        ev = compare.evaluate({d: r[0] for d, r in ref.items()}, image, background)
        row = [name]
        for d in drivers:
            c = ev.vs[d]
            row += [f"{c.pct_exact:.2f}", f"{c.pct_over_1:.2f}", str(c.max_diff)]
        row += [str(ev.vs["llvmpipe"].coverage_diff), str(ev.drivers_coverage),
                str(ev.unexplained_coverage), f"{1000 * seconds:.0f}",
                "ok" if ev.ok else "FAIL"]
        rows.append(row)
        if ev.ok:
            passed += 1
        else:
            path = compare.heatmap(ref["llvmpipe"][0], image, ev.vs["llvmpipe"],
                                   compare.OUT / candidate / f"{name}.png")
            notes.append(f"- {name}: {'; '.join(ev.failures)}; {ev.vs['llvmpipe'].where()} "
                         f"[{path.relative_to(compare.OUT.parent.parent)}]")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    lines += ["", f"{passed}/{len(names)} scenes meet the test criteria "
                  f"(>= {compare.EXACT_MIN_PCT} % exact, <= {compare.OVER_1_MAX_PCT} % "
                  f">1 LSB, no unexplained coverage diff) for candidate {candidate}."]
    if notes:
        lines += ["", "Failures:"] + notes
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m conformance.report", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--driver", choices=mesa.DRIVERS + ("both",), default="both")
    p.add_argument("--candidate", choices=("pyfixedgl",) + mesa.DRIVERS, default="pyfixedgl")
    p.add_argument("scenes", nargs="*", help="scene names or families (default: all)")
    args = p.parse_args(argv)
    names = select(args.scenes)
    drivers = mesa.DRIVERS if args.driver == "both" else (args.driver,)
    refs = mesa.render_drivers(names)
    cands = candidate_images(names, args.candidate)
    print(table(names, refs, cands, drivers, args.candidate))
    return 0


if __name__ == "__main__":
    sys.exit(main())
