"""Comparing two RGBA8 renderings of one scene.

Numbers are in 0..255 units (one step of an 8-bit channel):

* ``max_abs`` and ``mean_abs``: per channel (R, G, B, A), the largest and
  the mean absolute difference;
* ``share_over``: the share of pixels where some channel differs by more
  than the tolerance's ``threshold``.

:class:`Tolerance` — why these defaults:

* ``threshold = 3`` steps per channel: the two back ends evaluate the same
  expressions with different transcendental and division precision (GLSL
  1.30 §4.1.10 allows ``inversesqrt``/``normalize`` "2 ULP", ``pow``, ``exp``
  and ``log`` "3 ULP" and more, on llvmpipe or a GPU, against numpy's
  float32), and an RGBA8 write rounds (OpenGL 3.3 §2.1.5): a lit surface
  agrees to one or two steps, so three leaves margin without hiding a wrong
  normal or light (those are tens of steps);
* ``max_share = 0.5 %`` of the pixels: rasterization may differ at polygon
  edges — which pixel centres an edge covers depends on the sub-pixel
  precision of the rasterizer (OpenGL 3.3 §3.6.1 asks only that a pixel on
  a shared edge be produced once), so silhouette pixels may show object in
  one image and background in the other.  0.5 % of 512x512 is 1310 pixels,
  more than the silhouettes of the default scene's four objects touch
  with one-pixel disagreements, far fewer than a lighting error covers.
"""

from __future__ import annotations

import numpy as np

from ..records import record

CHANNELS = ("R", "G", "B", "A")


#: The share of pixels allowed over the threshold when ``--tolerance`` names none.
DEFAULT_SHARE = 0.005


@record(frozen=True)
class Tolerance:
    threshold: int = 3
    max_share: float = DEFAULT_SHARE

    @staticmethod
    def parse(text: str) -> "Tolerance":
        """``"3"``, ``"3,0.5%"`` or ``"3,0.005"``: threshold in 0..255 steps,
        then the share of pixels allowed over it."""
        head, _, tail = text.partition(",")
        try:
            threshold = int(head)
            share = DEFAULT_SHARE
            if tail:
                share = float(tail.rstrip("%")) / (100 if tail.endswith("%") else 1)
        except ValueError:
            raise ValueError(f"--tolerance {text!r}: write STEPS[,SHARE] (e.g. 3 or 3,0.5%)") from None
        if not 0 <= threshold <= 255 or not 0 <= share <= 1:
            raise ValueError(f"--tolerance {text!r}: steps must be 0..255 and the share 0..100%")
        return Tolerance(threshold, share)

    def __str__(self) -> str:
        return f"{self.threshold}/255 per channel on all but {self.max_share:.2%} of the pixels"


@record
class Comparison:
    max_abs: tuple
    mean_abs: tuple
    share_over: float
    pixels_over: int
    pixels: int
    diff: np.ndarray  # (h, w, 4) uint8, same orientation as the inputs
    tolerance: Tolerance

    @property
    def passed(self) -> bool:
        return self.share_over <= self.tolerance.max_share

    def summary(self) -> str:
        m = ", ".join(f"{c} {v:g}" for c, v in zip(CHANNELS, self.max_abs))
        mean = ", ".join(f"{c} {v:.3f}" for c, v in zip(CHANNELS, self.mean_abs))
        return (f"max |diff| {m}; mean |diff| {mean}; {self.pixels_over} of {self.pixels} pixels "
                f"({self.share_over:.3%}) over {self.tolerance.threshold}/255")

    def as_dict(self) -> dict:
        return {"max_abs": list(self.max_abs), "mean_abs": [round(v, 4) for v in self.mean_abs],
                "share_over": self.share_over, "pixels_over": self.pixels_over, "pixels": self.pixels,
                "threshold": self.tolerance.threshold, "max_share": self.tolerance.max_share,
                "passed": self.passed}


def as_bytes(image: np.ndarray) -> np.ndarray:
    """Floats in [0, 1] or uint8 -> uint8."""
    image = np.asarray(image)
    if image.dtype == np.uint8:
        return image
    return np.round(np.clip(np.nan_to_num(image), 0, 1) * 255).astype(np.uint8)


def compare(expected: np.ndarray, actual: np.ndarray, tolerance: Tolerance = Tolerance()) -> Comparison:
    """Metrics of ``actual`` against ``expected`` ((h, w, 4) images)."""
    a = as_bytes(expected).astype(np.int16)
    b = as_bytes(actual).astype(np.int16)
    if a.shape != b.shape:
        raise ValueError(f"images differ in size: {a.shape} and {b.shape}")
    d = np.abs(a - b)
    over = np.any(d > tolerance.threshold, axis=2)
    pixels = int(over.size)
    return Comparison(tuple(int(v) for v in d.reshape(-1, 4).max(axis=0)),
                      tuple(float(v) for v in d.reshape(-1, 4).mean(axis=0)),
                      float(over.sum()) / max(pixels, 1), int(over.sum()), pixels,
                      diff_image(d, over), tolerance)


def diff_image(d: np.ndarray, over: np.ndarray) -> np.ndarray:
    """The difference, amplified 8x, on black; pixels over the threshold in red."""
    img = np.zeros(d.shape[:2] + (4,), np.uint8)
    gray = np.clip(d[..., :3].max(axis=2) * 8, 0, 255).astype(np.uint8)
    img[..., 0] = img[..., 1] = img[..., 2] = gray
    img[over] = (255, 0, 0, 255)
    img[..., 3] = 255
    return img
