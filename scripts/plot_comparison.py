#!/usr/bin/env python3
"""The figure of `taugait experiment compare DIR OTHER`: from DIR/comparison/<OTHER>_runs.csv, one
panel per endpoint, one dot per run, the two studies side by side for each method, the median as a
bar. Writes <OTHER>.png and .svg beside the CSV.

    scripts/plot_comparison.py DIR/comparison/OTHER_runs.csv
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "taugait"  # the same data draw the same bytes

TITLE = {
    "robust_share": "robust_top10 (share of the final best 10)",
    "champion_fitness": "champion's F",
    "champion_fine_fitness": "champion's F at 960 Hz",
    "champion_perturbed_mean": "champion: mean F under the perturbations",
    "kept_fraction": "champion: fraction of F kept",
    "final_best": "best F, last generation",
    "last20_mean": "population mean F, last 20 generations",
    "sustained_share": "final best 10: share with a late hip swing",
}
LABEL = {"hyperneat": "H", "tau-hyperneat": "τ", "tau-zero": "τ-zero", "tau-fixed": "τ-fixed",
         "hyperneat-leaky": "H-leaky"}
COLOR = ["tab:gray", "tab:orange"]  # the first study (the baseline), the second


def main(csv_path):
    path = Path(csv_path)
    values = defaultdict(list)  # (endpoint, method, study) -> per-run values
    endpoints, methods, studies = [], [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            for x, seen in ((r["endpoint"], endpoints), (r["method"], methods), (r["study"], studies)):
                if x not in seen:
                    seen.append(x)
            values[(r["endpoint"], r["method"], r["study"])].append(float(r["value"]))
    if len(studies) != 2:
        print(f"{path}: expected two studies, found {studies}", file=sys.stderr)
        return 1
    cols = 4
    rows_n = (len(endpoints) + cols - 1) // cols
    fig, axes = plt.subplots(rows_n, cols, figsize=(3.1 * cols, 2.9 * rows_n), squeeze=False)
    for k, e in enumerate(endpoints):
        ax = axes[k // cols][k % cols]
        ticks, labels = [], []
        for i, m in enumerate(methods):
            for j, s in enumerate(studies):
                x = 2.6 * i + j
                v = sorted(values[(e, m, s)])
                if not v:
                    continue
                spread = [x + (n - (len(v) - 1) / 2) * 0.05 for n in range(len(v))]
                ax.plot(spread, v, "o", ms=3.5, color=COLOR[j], alpha=0.8)
                median = v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2
                ax.plot([x - 0.35, x + 0.35], [median, median], color="k", lw=1.2)
                ticks.append(x)
                labels.append(f"{LABEL.get(m, m)}\nn={len(v)}")
        ax.set_xticks(ticks)
        ax.set_xticklabels(labels, fontsize=7)
        ax.set_title(TITLE.get(e, e), fontsize=8)
        ax.tick_params(axis="y", labelsize=7)
    for k in range(len(endpoints), rows_n * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle(f"{studies[0]} (grey) against {studies[1]} (orange): one dot per run, bar = median", fontsize=9)
    fig.tight_layout()
    name = path.name.removesuffix("_runs.csv")
    for ext in ("png", "svg"):
        fig.savefig(path.parent / f"{name}.{ext}", dpi=110, metadata={"Date": None} if ext == "svg" else None)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
