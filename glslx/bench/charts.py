"""The benchmark's charts, drawn with matplotlib's Agg back end (no display).

* :func:`error_time_chart` -- error against frame time, log-log: one
  colour per method, one marker per back end, each point labelled with its
  tessellation level, the Pareto front drawn as a step line;
* :func:`error_map_chart` -- per method at one level: the reference, the
  method's image and the absolute difference (amplified).
"""

from __future__ import annotations

import numpy as np

COLOURS = {"flat": "tab:red", "gouraud": "tab:orange", "phong": "tab:green", "blinn-phong": "tab:blue"}
MARKERS = {"interp32": "o", "interp64": "s", "gl-llvmpipe": "^", "gl-gpu": "D"}


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def error_time_chart(result, path, title: str | None = None) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 5.5), dpi=90)
    metric = result.metric
    floor = 0.25 / 255
    for method in dict.fromkeys(r["method"] for r in result.rows):
        for backend in dict.fromkeys(r["backend"] for r in result.rows):
            rows = sorted((r for r in result.rows if r["method"] == method and r["backend"] == backend),
                          key=lambda r: r["level"])
            if not rows:
                continue
            xs = [r["frame_s"] * 1000 for r in rows]
            ys = [max(abs(r["errors"][metric]), floor) for r in rows]
            ax.plot(xs, ys, marker=MARKERS.get(backend, "x"), color=COLOURS.get(method, "gray"), lw=1, ms=5,
                    label=f"{method} / {backend}")
            for x, y, r in zip(xs, ys, rows):
                ax.annotate(str(r["level"]), (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6)
    front = [result.rows[i] for i in result.front]
    if front:
        fx = [r["frame_s"] * 1000 for r in front]
        fy = [max(abs(r["errors"][metric]), floor) for r in front]
        ax.step(fx, fy, where="post", color="black", lw=1.5, ls="--", label="Pareto front", zorder=0)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per frame (ms)")
    ax.set_ylabel(f"{metric.replace('_', ' ')} error (0..1 units)")
    ax.set_title(title or f"error against time: scene {result.scene}, {result.size[0]}x{result.size[1]}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # outside: the points stay visible
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def error_map_chart(result, path, amplify: float = 4.0) -> None:
    from .methods import METHODS

    plt = pyplot()
    keys = sorted(result.images, key=lambda k: (list(METHODS).index(k[0]) if k[0] in METHODS else 99, k[2]))
    seen, chosen = set(), []
    for key in keys:  # one back end per method: the first
        if key[0] not in seen:
            seen.add(key[0])
            chosen.append(key)
    if not chosen:
        return
    fig, axes = plt.subplots(len(chosen), 3, figsize=(7.5, 2.5 * len(chosen)), dpi=80, squeeze=False)
    for row, key in enumerate(chosen):
        method, level, backend = key
        ref = result.references[METHODS[method].model].rgb
        img = result.images[key][..., :3] / 255.0
        diff = np.clip(np.abs(img - ref).max(axis=2) * amplify, 0, 1)
        for col, (pic, label) in enumerate(((ref, "reference"), (img, f"{method} level {level} ({backend})"),
                                            (diff, f"|difference| x{amplify:g}"))):
            ax = axes[row][col]
            ax.imshow(pic[::-1], cmap="magma" if pic.ndim == 2 else None, vmin=0, vmax=1)
            ax.set_title(label, fontsize=7)
            ax.axis("off")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def image_row_chart(panels, path, title: str = "", amplify: float = 4.0) -> None:
    """A row of labelled images (float RGB, or 2-D maps shown amplified)."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(2.4 * len(panels), 2.7), dpi=80, squeeze=False)
    for ax, (label, pic) in zip(axes[0], panels):
        pic = np.asarray(pic, float)
        if pic.ndim == 2:
            ax.imshow(np.clip(pic[::-1] * amplify, 0, 1), cmap="magma", vmin=0, vmax=1)
        else:
            ax.imshow(np.clip(pic[::-1], 0, 1))
        ax.set_title(label, fontsize=7)
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
