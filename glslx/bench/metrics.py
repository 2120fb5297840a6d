"""Error metrics against the reference, the Pareto front, the tolerance answer.

Errors are in 0..1 units (1/255 is one step of an 8-bit channel), over the
R, G, B channels of the *covered* pixels: those where the reference has a
surface or the render differs from the background (so a silhouette that is
too large or too small counts, and the empty background does not dilute
the numbers):

* ``mean_abs`` -- mean absolute error (the default ``--metric``);
* ``max_abs`` -- the largest absolute error of any channel;
* ``psnr`` -- 10 log10(1 / mean squared error), in dB (peak 1);
* ``share_over`` -- the share of covered pixels with some channel off by
  more than 1/255.
"""

from __future__ import annotations

import math

import numpy as np

from ..records import record

METRICS = ("mean_abs", "max_abs", "psnr", "share_over")
STEP = 1 / 255


@record
class ErrorMetrics:
    mean_abs: float
    max_abs: float
    psnr: float
    share_over: float
    covered: int

    def as_dict(self) -> dict:
        return {"mean_abs": self.mean_abs, "max_abs": self.max_abs, "psnr": self.psnr,
                "share_over": self.share_over, "covered": self.covered}

    def value(self, metric: str) -> float:
        """The metric as an error (larger is worse): PSNR is negated."""
        return -self.psnr if metric == "psnr" else getattr(self, metric)


def image_rgb(image: np.ndarray) -> np.ndarray:
    """An RGBA8 (or float) framebuffer as float RGB in 0..1."""
    image = np.asarray(image)
    rgb = image[..., :3].astype(np.float64)
    return rgb / 255.0 if image.dtype == np.uint8 else rgb


def covered_mask(reference, render_rgb: np.ndarray, background) -> np.ndarray:
    drawn = np.any(np.abs(render_rgb - np.asarray(background[:3], float)) > 0.5 / 255, axis=2)
    return reference.mask | drawn


def error_metrics(reference, image: np.ndarray, background=(0, 0, 0, 1), mask: np.ndarray | None = None) -> ErrorMetrics:
    """Metrics of a rendered image against a :class:`~glslx.bench.reference.Reference`."""
    rgb = image_rgb(image)
    if mask is None:
        mask = covered_mask(reference, rgb, background)
    diff = np.abs(np.nan_to_num(rgb, nan=0.0) - reference.rgb)
    d = diff[mask]
    if d.size == 0:
        return ErrorMetrics(0.0, 0.0, math.inf, 0.0, 0)
    mse = float(np.mean(d ** 2))
    return ErrorMetrics(float(d.mean()), float(d.max()), 10 * math.log10(1 / mse) if mse > 0 else math.inf,
                        float(np.mean(d.max(axis=1) > STEP)), int(mask.sum()))


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the (time, error) points no other point beats in both
    (less or equal in each, less in one), sorted by time."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def cheapest_under(rows: list[dict], tolerance: float, metric: str = "mean_abs") -> dict | None:
    """The row of least frame time whose ``metric`` is under ``tolerance``
    (PSNR: over it), with ``saving``: the time of the same method on the
    same back end at the finest tessellation over its time."""
    def ok(row):
        value = row["errors"][metric]
        return value > tolerance if metric == "psnr" else value < tolerance

    good = [r for r in rows if ok(r)]
    if not good:
        return None
    best = min(good, key=lambda r: r["frame_s"])
    peers = [r for r in rows if r["method"] == best["method"] and r["backend"] == best["backend"]]
    finest = max(peers, key=lambda r: r["level"])
    return {"row": best, "finest": finest, "saving": finest["frame_s"] / best["frame_s"],
            "metric": metric, "tolerance": tolerance}
