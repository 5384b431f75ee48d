#!/usr/bin/env python3
"""Fitness per generation of one run directory (generations.csv) -> fitness.png and fitness.svg."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The same data draw the same bytes: SVG ids from a fixed salt, and no creation date.
plt.rcParams["svg.hashsalt"] = "taugait"

def main(run_dir: str) -> int:
    d = Path(run_dir)
    rows = list(csv.DictReader(open(d / "generations.csv")))
    if not rows:
        print(f"{d}/generations.csv has no generations yet", file=sys.stderr)
        return 1
    g = [int(r["generation"]) for r in rows]
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    mean, std = col("mean_fitness"), col("std_fitness")
    ax[0].plot(g, col("best_fitness"), label="best F")
    ax[0].plot(g, mean, label="mean F")
    ax[0].fill_between(g, [m - s for m, s in zip(mean, std)], [m + s for m, s in zip(mean, std)], alpha=0.2, label="mean ± std")
    ax[0].set(xlabel="generation", ylabel="fitness F = min(F_d, F_m)", ylim=(0, 10.5), title=d.name)
    ax[0].legend()
    ax[1].plot(g, col("best_fd"), label="best F_d (distance)")
    ax[1].plot(g, col("best_fm"), label="best F_m (frequency)")
    ax[1].plot(g, col("mean_fd"), "--", label="mean F_d")
    ax[1].plot(g, col("mean_fm"), "--", label="mean F_m")
    ax[1].set(xlabel="generation", ylabel="fitness part", ylim=(0, 10.5))
    ax[1].legend()
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(d / f"fitness.{ext}", dpi=110, metadata={"Date": None} if ext == "svg" else None)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
