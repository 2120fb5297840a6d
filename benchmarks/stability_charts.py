"""Charts and numbers of the stability suite (:mod:`glslx.bench.stability`).

    python benchmarks/stability_charts.py          # writes docs/img/<case>.png
                                                   # and prints each case's numbers

Each chart is a row of images: the reference, the renders the case
compares, and the absolute difference (amplified 4x, magma colour map).
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from glslx.bench.charts import image_row_chart  # noqa: E402
from glslx.bench.stability import CASES  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--out", default=str(ROOT / "docs" / "img"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failed = 0
    for name, case in CASES.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            result = case.run(args.size)
        image_row_chart(result.panels, out / f"{name}.png", f"{case.title} ({case.rule or 'no rule'})")
        failed += not result.holds
        print(f"## {name}: {'holds' if result.holds else 'DOES NOT HOLD'}")
        for key, value in result.measured.items():
            shown = f"{value:.4g} ({value * 255:.2f}/255)" if isinstance(value, float) and abs(value) < 1.01 \
                else str(value)
            print(f"  {key}: {shown}")
        for note in result.notes:
            print(f"  note: {note}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
