"""Rescores free-rhythm's 20 champions under the sustained frequency rule.

For each champion: F under the study's own trial settings (the paper's rule), then under
`frequency_rule: sustained` with `still_leg_fails: true`, each at the study's physics (480 Hz) and
at 960 Hz (6 substeps, the error-reduction parameters scaled to keep erp/dt). Also the hips'
commanded amplitude (half the peak-to-peak) in the window's early and late halves, which tells a
sustained rhythm from a ring-down. Writes rescore.csv beside this file.

    PYTHONPATH=build/python /usr/bin/python3 docs/results/free-rhythm/sustained/rescore.py
"""
import csv
import os
import sys

import numpy as np

import taugait

HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.dirname(HERE)


def physics_at(study, substeps):
    base = study.trial().config["physics"]
    k = base["substeps"] / substeps
    return {"substeps": substeps, "erp": min(1.0, base["erp"] * k),
            "contact_erp": min(1.0, base["contact_erp"] * k),
            "friction_erp": min(1.0, base["friction_erp"] * k)}


def hip_amplitudes(result, window_start):
    t = np.asarray(result.time)
    cmd = np.asarray(result.command)
    hips = [j for j, n in enumerate(JOINTS) if n.endswith("_hip")]
    mid = window_start + (t[-1] - window_start) / 2
    early = (t >= window_start) & (t < mid)
    late = t >= mid
    amp = lambda m: float(np.max([np.ptp(cmd[m, j]) / 2 for j in hips]))
    return amp(early), amp(late)


study = taugait.Study(STUDY)
JOINTS = study.trial().joint_names
window_start = study.trial().config["trial"]["frequency_window_start"]
sustained = {"frequency_rule": "sustained", "still_leg_fails": True}
settings = [("480", {}), ("960", physics_at(study, 6))]

rows = []
for run in sorted(study.runs, key=lambda r: (r.method, r.index)):
    genome = study.champion(run.id)
    row = {"method": run.method, "run": run.index}
    for hz, physics in settings:
        paper = study.trial(overrides={"physics": physics, "trial": {"record_signals": True}}).run(genome)
        sus = study.trial(overrides={"physics": physics, "trial": sustained}).run(genome)
        row[f"F_paper_{hz}"] = round(paper.fitness, 4)
        row[f"F_sustained_{hz}"] = round(sus.fitness, 4)
        if hz == "480":
            early, late = hip_amplitudes(paper, window_start)
            row["hip_amp_early_mrad"] = round(1000 * early, 2)
            row["hip_amp_late_mrad"] = round(1000 * late, 2)
            row["phi_paper_hz"] = " ".join(f"{f:.2f}" for f in paper.leg_frequency)
            row["phi_sustained_hz"] = " ".join(f"{f:.2f}" for f in sus.leg_frequency)
    rows.append(row)
    print(row, file=sys.stderr)

with open(os.path.join(HERE, "rescore.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
