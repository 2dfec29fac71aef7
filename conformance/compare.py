"""Compare a candidate image with a reference image (both (H, W, 4) uint8, top row first).

Figures (``Comparison``):
- ``pct_exact``: pixels whose four channels are all equal;
- ``pct_within_1``: pixels whose largest channel difference is at most 1 (exact included);
- ``pct_over_1``: pixels off by more than 1 LSB in some channel;
- ``max_diff``, ``mean_abs`` (over all channels of all pixels);
- ``coverage_diff``: pixels *covered* in one image and not in the other, where a pixel is
  covered when it differs from the scene's background (its last glClearColor, as u8).

``heatmap`` writes a PNG: reference | candidate | amplified difference, where the
difference panel is black where exact, blue at 1 LSB, red (brighter = larger) above
1 LSB, and white where coverage differs.
"""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "out"


def covered(image, background):
    """Pixels that differ from the background colour in any channel."""
    return np.any(image != np.asarray(background, np.uint8), axis=-1)


@dataclass
class Comparison:
    pixels: int
    pct_exact: float
    pct_within_1: float
    pct_over_1: float
    max_diff: int
    mean_abs: float
    coverage_diff: int
    diff: np.ndarray            # (H, W) largest channel difference per pixel
    coverage_mask: np.ndarray   # (H, W) bool: coverage differs

    def where(self):
        """A short description of where the differences are."""
        ys, xs = np.nonzero(self.diff)
        if not len(xs):
            return "identical"
        y, x = np.unravel_index(np.argmax(self.diff), self.diff.shape)
        over = int(np.count_nonzero(self.diff > 1))
        return (f"{len(xs)} px differ ({over} by >1 LSB, {self.coverage_diff} in coverage), "
                f"x {xs.min()}..{xs.max()}, y {ys.min()}..{ys.max()} (top row 0), "
                f"max {self.max_diff} at (x={x}, y={y})")


def compare(reference, candidate, background):
    ref = np.asarray(reference, np.int16)
    cand = np.asarray(candidate, np.int16)
    if ref.shape != cand.shape:
        raise ValueError(f"image shapes differ: {ref.shape} vs {cand.shape}")
    absdiff = np.abs(ref - cand)
    diff = absdiff.max(axis=-1)
    n = diff.size
    mask = covered(reference, background) != covered(candidate, background)
    return Comparison(
        pixels=n,
        pct_exact=100.0 * np.count_nonzero(diff == 0) / n,
        pct_within_1=100.0 * np.count_nonzero(diff <= 1) / n,
        pct_over_1=100.0 * np.count_nonzero(diff > 1) / n,
        max_diff=int(diff.max()),
        mean_abs=float(absdiff.mean()),
        coverage_diff=int(np.count_nonzero(mask)),
        diff=diff,
        coverage_mask=mask,
    )


def diff_panel(cmp):
    d = cmp.diff
    panel = np.zeros(d.shape + (3,), np.uint8)
    panel[d == 1] = (0, 0, 160)
    over = d > 1
    panel[over, 0] = np.clip(96 + 8 * d[over].astype(np.int32), 0, 255)
    panel[cmp.coverage_mask] = (255, 255, 255)
    return panel


def heatmap(reference, candidate, cmp, path, scale=3):
    """Write reference | candidate | difference side by side (opaque RGB) to ``path``."""
    from PIL import Image

    gap = np.full((reference.shape[0], 2, 3), 128, np.uint8)
    row = np.concatenate([reference[..., :3], gap, candidate[..., :3], gap, diff_panel(cmp)],
                         axis=1)
    row = row.repeat(scale, axis=0).repeat(scale, axis=1)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(row).save(path)
    return path


# --------------------------------------------------------------------------- verdict
EXACT_MIN_PCT = 99.9      # pixels exactly equal to llvmpipe's
OVER_1_MAX_PCT = 0.05     # pixels off by more than 1 LSB


@dataclass
class Evaluation:
    """A candidate image judged against llvmpipe (the target) and softpipe (an opinion)."""
    vs: dict                    # driver -> Comparison
    drivers_coverage: int       # pixels where llvmpipe and softpipe disagree on coverage
    unexplained_coverage: int   # coverage diffs vs llvmpipe where the drivers agree
    failures: list

    @property
    def ok(self):
        return not self.failures


def evaluate(references, candidate, background):
    """``references``: {driver: image} with "llvmpipe" and, ideally, "softpipe".

    The test criteria: >= EXACT_MIN_PCT % of pixels exact against llvmpipe, <= OVER_1_MAX_PCT %
    off by more than 1 LSB, and coverage equal to llvmpipe's except at pixels where
    llvmpipe and softpipe themselves disagree.
    """
    vs = {d: compare(ref, candidate, background) for d, ref in references.items()}
    llvm = vs["llvmpipe"]
    if "softpipe" in references:
        drivers = covered(references["llvmpipe"], background) != covered(
            references["softpipe"], background)
    else:
        drivers = np.zeros_like(llvm.coverage_mask)
    unexplained = int(np.count_nonzero(llvm.coverage_mask & ~drivers))
    failures = []
    if llvm.pct_exact < EXACT_MIN_PCT:
        failures.append(f"{llvm.pct_exact:.3f} % exact < {EXACT_MIN_PCT} %")
    if llvm.pct_over_1 > OVER_1_MAX_PCT:
        failures.append(f"{llvm.pct_over_1:.3f} % off by >1 LSB > {OVER_1_MAX_PCT} %")
    if unexplained:
        failures.append(f"{unexplained} coverage diffs where llvmpipe and softpipe agree")
    return Evaluation(vs, int(np.count_nonzero(drivers)), unexplained, failures)
