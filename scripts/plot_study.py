#!/usr/bin/env python3
"""Figures of a study directory (taugait experiment), drawn from its analysis/*.csv:
fig5a_fitness, fig5b_delays, fig6_weights, fig7_joint_signals, fig8_leg_signals, coordination,
runs_species_cppn, and robust_top10 once `experiment robustness` has written
robustness/robust_top10.csv (each .png and .svg, in <study>/figures)."""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The same data draw the same bytes: SVG ids from a fixed salt, and no creation date.
plt.rcParams["svg.hashsalt"] = "taugait"

CAPPED = True  # F <= 10 (the paper's fitness); main() reads the study's trial config
METHODS = ["hyperneat", "tau-hyperneat"]  # replaced by the study's own (study.yaml) in main()
LABEL = {"hyperneat": "HyperNEAT", "tau-hyperneat": "τ-HyperNEAT", "tau-zero": "τ-zero", "tau-fixed": "τ-fixed",
         "hyperneat-leaky": "HyperNEAT-leaky"}
COLOR = {"hyperneat": "tab:blue", "tau-hyperneat": "tab:orange", "tau-zero": "tab:green", "tau-fixed": "tab:purple",
         "hyperneat-leaky": "tab:brown"}
LIGHT = {"hyperneat": "#9ecae1", "tau-hyperneat": "#fdd0a2", "tau-zero": "#a1d99b", "tau-fixed": "#cbc9e2",
         "hyperneat-leaky": "#d9b38c"}
LEGS = [("upper left", "upper_left"), ("lower left", "lower_left"), ("lower right", "lower_right"),
        ("upper right", "upper_right")]
TICK_MS = 1000.0 / 160


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def save(fig, out, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(out / f"{name}.{ext}", dpi=110, metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)


def run_generations(d, runs):
    """Each finished run's generations.csv rows, by method."""
    out = defaultdict(list)
    for r in runs:
        f = d / f"{r['method']}-{r['run']}" / "generations.csv"
        if f.exists():
            out[r["method"]].append(rows(f))
    return out


def fitness(a, out, per_run):
    by = defaultdict(list)
    for r in rows(a / "fitness_by_generation.csv"):
        by[r["method"]].append(r)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    # An uncapped fitness has no ceiling to clip the bands at.
    capped = CAPPED
    top = 10.0 if capped else float("inf")
    for m in METHODS:
        if m not in by:
            continue
        # Every run's population mean, thin: the band alone hides how the runs spread.
        for run in per_run.get(m, []):
            ax.plot([int(r["generation"]) for r in run], [float(r["mean_fitness"]) for r in run], "-",
                    color=COLOR[m], lw=0.6, alpha=0.45)
        g = [int(r["generation"]) for r in by[m]]
        n = by[m][0]["runs"]
        for key, style, what in (("mean_fitness", "-", "population mean F"), ("best_fitness", "--", "best F")):
            mu = [float(r["mean_" + key]) for r in by[m]]
            sd = [float(r["std_" + key]) for r in by[m]]
            ax.plot(g, mu, style, color=COLOR[m], label=f"{LABEL[m]}: {what} (mean of {n} runs)")
            # F lies in [0, 10]: the band is clipped there rather than drawn across the ceiling.
            ax.fill_between(g, [max(0.0, x - s) for x, s in zip(mu, sd)], [min(top, x + s) for x, s in zip(mu, sd)],
                            color=COLOR[m], alpha=0.15 if key == "mean_fitness" else 0.07)
    if capped:
        ax.axhline(10, color="0.5", lw=0.6, ls=":")
        ax.set(xlabel="generation", ylabel="fitness F = min(F_d, F_m)", ylim=(0, 10.5),
               title="Fig. 5a: fitness per generation: runs (thin), mean ± std clipped to [0, 10]")
    else:
        ax.set(xlabel="generation", ylabel="fitness F (uncapped)", ylim=(0, None),
               title="Fig. 5a: fitness per generation: runs (thin), mean ± std (no ceiling)")
    ax.legend(fontsize=8, loc="center right")
    save(fig, out, "fig5a_fitness")


def species_and_cppn(per_run, out):
    """Speciation and CPPN size over generations, per run: the plots that show a degenerate search."""
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for m in METHODS:
        for k, run in enumerate(per_run.get(m, [])):
            g = [int(r["generation"]) for r in run]
            label = LABEL[m] if k == 0 else None
            axes[0].plot(g, [float(r["species"]) for r in run], color=COLOR[m], lw=0.8, alpha=0.7, label=label)
            axes[1].plot(g, [float(r["mean_connections"]) for r in run], color=COLOR[m], lw=0.8, alpha=0.7,
                         label=label)
            axes[2].plot(g, [float(r["mean_hidden"]) for r in run], color=COLOR[m], lw=0.8, alpha=0.7, label=label)
    axes[0].set(xlabel="generation", ylabel="species", title="species per run")
    axes[1].set(xlabel="generation", ylabel="mean CPPN connections", title="CPPN connections per run")
    axes[2].set(xlabel="generation", ylabel="mean CPPN hidden nodes", title="CPPN hidden nodes per run")
    for ax in axes:
        ax.legend(fontsize=8)
    save(fig, out, "runs_species_cppn")


def delays(links, runs, out):
    tau = [r for r in links if r["method"] == "tau-hyperneat"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ticks = [int(r["delay_ticks"]) for r in tau]
    if ticks:
        counts = [ticks.count(k) for k in range(11)]
        total = sum(counts)
        ax.bar(range(11), [100 * c / total for c in counts], color=COLOR["tau-hyperneat"], edgecolor="black")
        small = sum(counts[:2]) / total
        rest = [k for k in ticks if k > 1]
        mean_rest = TICK_MS * sum(rest) / len(rest) if rest else 0
        ax.set_title(f"Fig. 5b: delays of the τ-HyperNEAT champions ({len(runs)} runs), pooled over {total} connections\n"
                     f"≤ 1 tick: {100 * small:.1f} % (paper 25 %); mean of the rest {mean_rest:.1f} ms (paper 37.5 ms)",
                     fontsize=9)
    else:
        ax.set_title("Fig. 5b: no τ-HyperNEAT champion expressed a connection", fontsize=9)
    # τ-fixed's delays are not evolved: its champions' expressed links show what the fixed pattern
    # gives by itself, the baseline for τ-HyperNEAT's bars.
    fixed = [int(r["delay_ticks"]) for r in links if r["method"] == "tau-fixed"]
    if fixed:
        ax.step(range(11), [100 * fixed.count(k) / len(fixed) for k in range(11)], where="mid",
                color=COLOR["tau-fixed"], linewidth=2, label=f"τ-fixed champions (not evolved; {len(fixed)} links)")
        ax.legend(fontsize=8)
    ax.set(xlabel="delay (ticks of 1/160 s)", ylabel="% of expressed connections", xticks=range(11))
    top = ax.secondary_xaxis("top", functions=(lambda t: t * TICK_MS, lambda ms: ms / TICK_MS))
    top.set_xlabel("delay (ms)")
    save(fig, out, "fig5b_delays")


def weights(links, out):
    fig, axes = plt.subplots(1, len(METHODS), figsize=(5 * len(METHODS), 4), sharey=True, squeeze=False)
    axes = axes[0]
    for ax, m in zip(axes, METHODS):
        w = [float(r["weight"]) for r in links if r["method"] == m]
        if w:
            ax.hist(w, bins=24, range=(-0.111, 0.111), color=COLOR[m], edgecolor="black")
            neg = 100 * sum(x < 0 for x in w) / len(w)
            ax.set_title(f"Fig. 6: {LABEL[m]} champions: {len(w)} weights,\n{neg:.1f} % inhibitory, "
                         f"mean {sum(w) / len(w):+.4f}", fontsize=9)
        else:
            ax.set_title(f"{LABEL[m]}: no expressed connection", fontsize=9)
        ax.axvline(0, color="black", lw=0.8)
        ax.set(xlabel="connection weight")
    axes[0].set(ylabel="connections")
    save(fig, out, "fig6_weights")


def best_signals(a, runs):
    """The signals of each method's best champion as the report names it: the highest F, and among
    ties the one found in the earliest generation, then the lowest-numbered run."""
    best = {}
    rank = lambda r: (-float(r["champion_fitness"]), int(r["champion_generation"]), int(r["run"]))
    for r in runs:
        m = r["method"]
        if m not in best or rank(r) < rank(best[m]):
            best[m] = r
    return {m: (r, rows(a / "signals" / f"{m}-{r['run']}.csv")) for m, r in best.items()}


def tied(runs, signals):
    """Per method, how many runs' champions share the plotted champion's F, for the captions."""
    return {m: sum(1 for r in runs if r["method"] == m and r["champion_fitness"] == run["champion_fitness"])
            for m, (run, _) in signals.items()}


def which_champion(runs, signals):
    ties = tied(runs, signals)
    if all(n == 1 for n in ties.values()):
        return "each method's highest-F champion"
    said = ", ".join(f"{LABEL[m]}: {n} runs tie" for m, n in ties.items() if n > 1)
    return f"each method's highest-F champion, of a tie the one found earliest ({said})"


def joint_signals(signals, out, runs):
    fig, axes = plt.subplots(len(METHODS), 2, figsize=(11, 3 * len(METHODS)), sharex=True, sharey=True, squeeze=False)
    for i, m in enumerate(METHODS):
        if m not in signals:
            continue
        run, s = signals[m]
        t = [float(x["time"]) for x in s]
        for j, (part, title) in enumerate((("hip", "proximal (hips)"), ("knee", "distal (knees)"))):
            ax = axes[i][j]
            for name, key in LEGS:
                ax.plot(t, [float(x[f"command_{key}_{part}"]) for x in s], label=name)
            ax.set_title(f"{LABEL[m]} run {run['run']} (F = {float(run['champion_fitness']):.2f}): {title}", fontsize=9)
            ax.set(ylabel="commanded angle (rad)")
    for ax in axes[-1]:
        ax.set(xlabel="time (s)")
    axes[0][0].legend(fontsize=7, ncol=2)
    fig.suptitle(f"Fig. 7: signals delivered to the leg joints by {which_champion(runs, signals)}", fontsize=10)
    save(fig, out, "fig7_joint_signals")


def leg_signals(signals, out, runs):
    fig, axes = plt.subplots(2, 2, figsize=(11, 6), sharex=True, sharey=True)
    for ax, (name, key) in zip([axes[0][0], axes[1][0], axes[1][1], axes[0][1]], LEGS):  # as seen from above
        for m in METHODS:
            if m not in signals:
                continue
            _, s = signals[m]
            t = [float(x["time"]) for x in s]
            ax.plot(t, [float(x[f"command_{key}_hip"]) for x in s], color=COLOR[m], label=f"{LABEL[m]} hip")
            ax.plot(t, [float(x[f"command_{key}_knee"]) for x in s], color=LIGHT[m], label=f"{LABEL[m]} knee")
        ax.set_title(f"{name} leg", fontsize=9)
        ax.set(ylabel="commanded angle (rad)")
    for ax in axes[1]:
        ax.set(xlabel="time (s)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"Fig. 8: signals by leg of {which_champion(runs, signals)} (dark: hip, light: knee)",
                 fontsize=10)
    save(fig, out, "fig8_leg_signals")


def coordination(a, out):
    c = [r for r in rows(a / "coordination.csv") if r["signal"] == "proximal"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    pairs = [k for k in c[0].keys() if k.startswith("lag_")] if c else []
    short = ["UL", "LL", "LR", "UR"]
    for i, m in enumerate(METHODS):
        mine = [r for r in c if r["method"] == m and r["valid"] == "1"]
        ys = [float(r["phase_shift"]) for r in mine]
        axes[0].scatter([i] * len(ys), ys, color=COLOR[m], zorder=3)
        if ys:
            axes[0].hlines(sum(ys) / len(ys), i - 0.2, i + 0.2, color="black")
        for j, p in enumerate(pairs):
            v = [float(r[p]) for r in mine if r[p] != ""]
            if v:
                mu = sum(v) / len(v)
                sd = (sum((x - mu) ** 2 for x in v) / (len(v) - 1)) ** 0.5 if len(v) > 1 else 0
                axes[1].errorbar(j + (i - (len(METHODS) - 1) / 2) * 0.5 / len(METHODS), mu, yerr=sd, fmt="o", color=COLOR[m],
                                 label=LABEL[m] if j == 0 else None, capsize=3)
    axes[0].set(xticks=list(range(len(METHODS))), xticklabels=[LABEL[m] for m in METHODS], ylim=(-0.05, 1.05),
                ylabel="phase shift 1 − R (hips)", title="per champion (line: mean)")
    axes[1].set(xticks=range(len(pairs)),
                xticklabels=[f"{short[int(p[4])]}–{short[int(p[6])]}" for p in pairs], ylim=(-0.02, 0.52),
                ylabel="lag (cycles; 0.5 = anti-phase)", title="lag between legs (mean ± std over champions)")
    if pairs:
        axes[1].legend(fontsize=8)
    fig.suptitle("Gait coordination of the champions (commanded hip angles at the dominant frequency)", fontsize=10)
    save(fig, out, "coordination")


def fitness_capped(d):
    """False when the study's own trial config lets F_d grow past 10 (distance_cap: false)."""
    trial = d / "configs" / "sim" / "trial.yaml"
    return not (trial.exists() and any(line.split("#")[0].replace(" ", "") == "distance_cap:false"
                                       for line in trial.read_text().splitlines()))


def study_methods(d):
    """The methods in study.yaml's flow list (methods: [a, b]), in its order."""
    for line in (d / "study.yaml").read_text().splitlines():
        if line.startswith("methods:"):
            return [m.strip() for m in line.split("[", 1)[1].split("]", 1)[0].split(",") if m.strip()]
    return METHODS


def robust_top10(d, out):
    """Each run's robust_top10 (the share of its final best 10 that keep F >= 5 in >= 90 % of the
    perturbations), one dot per run and arm, equal values side by side, the median as a bar."""
    path = d / "robustness" / "robust_top10.csv"
    if not path.exists():
        return
    by_method = defaultdict(list)
    for r in rows(path):
        by_method[r["method"]].append(float(r["robust_share"]))
    methods = [m for m in METHODS if m in by_method]
    fig, ax = plt.subplots(figsize=(1.4 * len(methods) + 1.5, 3.6))
    for i, m in enumerate(methods):
        values = sorted(by_method[m])
        counts = defaultdict(int)
        for v in values:
            counts[v] += 1
        seen = defaultdict(int)
        for v in values:
            k, n = seen[v], counts[v]
            seen[v] += 1
            ax.plot(i + (k - (n - 1) / 2) * 0.07, v, "o", color=COLOR.get(m, "k"), ms=5)
        median = values[len(values) // 2] if len(values) % 2 else (values[len(values) // 2 - 1] + values[len(values) // 2]) / 2
        ax.plot([i - 0.35, i + 0.35], [median, median], color="k", lw=1.5)
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels([f"{LABEL.get(m, m)}\n(n = {len(by_method[m])})" for m in methods], fontsize=8)
    ax.set_ylim(-0.05, 1.05)
    ax.set_ylabel("robust share of the final best 10")
    ax.set_title("robust_top10 per run (bar: median)", fontsize=9)
    save(fig, out, "robust_top10")


def main(study_dir):
    global METHODS, CAPPED
    d = Path(study_dir)
    CAPPED = fitness_capped(d)
    if (d / "study.yaml").exists():
        METHODS = study_methods(d)
    a, out = d / "analysis", d / "figures"
    out.mkdir(exist_ok=True)
    runs = rows(a / "runs.csv")
    if not runs:
        print(f"{a}/runs.csv lists no finished run", file=sys.stderr)
        return 1
    links = rows(a / "champion_links.csv")
    per_run = run_generations(d, runs)
    fitness(a, out, per_run)
    species_and_cppn(per_run, out)
    delays(links, [r for r in runs if r["method"] == "tau-hyperneat"], out)
    weights(links, out)
    signals = best_signals(a, runs)
    joint_signals(signals, out, runs)
    leg_signals(signals, out, runs)
    coordination(a, out)
    robust_top10(d, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
