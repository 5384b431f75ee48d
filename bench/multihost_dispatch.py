#!/usr/bin/env python3
"""Reads the studies bench/multihost_dispatch.sh ran and prints what they show.

  multihost_dispatch.py WORK NAME:SEEN:WORKERS...

For each study NAME in WORK (WORK/reference is the 1-worker study the others must equal), with
WORKERS workers at a time, whose runs must each have seen exactly SEEN workers (more means a
stray worker served it):
  - dispatch efficiency: the workers' reported busy seconds over all runs / (WORKERS x the span
    from the first generation's start to the last one's end, over all runs); and the useful
    efficiency, the same without the seconds spent on late copies (work done twice);
  - evaluations/s over that span;
  - the time to match every worker: per run, the largest joined_after_seconds (the last worker's),
    over the workers started with the study (not those restarted later, named *-again);
  - whether every run equals the reference's: generations.csv (timing columns aside) and the
    champion's genome file byte for byte;
  - whether every evaluation counted exactly once: each run's workers counted generations x
    population results, and the redispatches, late copies and lost workers besides.
Writes WORK/summary.yaml and exits 1 if a study differs from the reference or lost an evaluation.
"""
import statistics
import sys
from pathlib import Path

import yaml


def runs_of(study: Path):
    return sorted(d for d in study.iterdir() if (d / "generations.csv").is_file())


def without_timing(csv: Path) -> str:
    # The last two columns are the generation's seconds and evaluations/s.
    return "\n".join(line.rsplit(",", 2)[0] for line in csv.read_text().splitlines())


def main() -> int:
    work, names = Path(sys.argv[1]), sys.argv[2:]
    reference = {d.name: d for d in runs_of(work / "reference")}
    summary, ok = {}, True
    for entry in names:
        name, seen, workers = entry.split(":")
        workers = int(workers)
        study = work / name
        runs = runs_of(study)
        spans, busy, wasted, matched, counted, problems = [], 0.0, 0.0, {}, 0, []
        redispatched = late = lost = 0
        for run in runs:
            d = yaml.safe_load((run / "dispatch.yaml").read_text())
            spans.append((d["evaluating_from_unix"], d["evaluating_until_unix"]))
            busy += sum(w["busy_seconds"] for w in d["workers"])
            wasted += sum(w["wasted_seconds"] for w in d["workers"])
            matched[run.name] = max(w["joined_after_seconds"] for w in d["workers"] if not w["id"].endswith("-again"))
            results = sum(w["results"] for w in d["workers"])
            if len(d["workers"]) != int(seen):
                problems.append(f"{run.name}: {len(d['workers'])} workers seen, {seen} expected")
            counted += results
            redispatched += d["redispatched"]
            late += sum(w["late_copies"] for w in d["workers"])
            lost += d["workers_lost"]
            rows = len((run / "generations.csv").read_text().splitlines()) - 1
            population = int((run / "generations.csv").read_text().splitlines()[1].split(",")[18])
            if results != rows * population:
                problems.append(f"{run.name}: {results} results counted for {rows} x {population} evaluations")
            ref = reference.get(run.name)
            if ref is None:
                problems.append(f"{run.name}: not in the reference study")
            elif without_timing(run / "generations.csv") != without_timing(ref / "generations.csv"):
                problems.append(f"{run.name}: generations.csv differs from the 1-worker study's")
            elif (run / "champion.genome.yaml").read_bytes() != (ref / "champion.genome.yaml").read_bytes():
                problems.append(f"{run.name}: the champion differs from the 1-worker study's")
        span = max(u for _, u in spans) - min(f for f, _ in spans)
        first_run = min(runs, key=lambda r: yaml.safe_load((r / "dispatch.yaml").read_text())["evaluating_from_unix"])
        s = {
            "runs": len(runs),
            "workers": workers,
            "evaluations": counted,
            "span_seconds": round(span, 3),
            "evaluations_per_second": round(counted / span, 1),
            "dispatch_efficiency": round(busy / (workers * span), 4),
            "useful_efficiency": round((busy - wasted) / (workers * span), 4),
            "all_workers_matched_after_seconds_first_run": round(matched[first_run.name], 3),
            "all_workers_matched_after_seconds_median": round(statistics.median(matched.values()), 3),
            "redispatched": redispatched,
            "late_copies": late,
            "workers_lost": lost,
            "equal_to_one_worker_study": not problems,
            "problems": problems,
        }
        summary[name] = s
        ok = ok and not problems
        print(f"{name}: {s['runs']} runs, {counted} evaluations in {span:.1f} s ({s['evaluations_per_second']}/s); "
              f"dispatch efficiency {100 * s['dispatch_efficiency']:.1f} % ({100 * s['useful_efficiency']:.1f} % "
              f"without late copies); every worker matched after "
              f"{s['all_workers_matched_after_seconds_first_run']:.2f} s (first run), median "
              f"{s['all_workers_matched_after_seconds_median']:.2f} s; {redispatched} redispatched, {late} late "
              f"copies, {lost} workers lost; " + ("equal to the 1-worker study" if not problems else "; ".join(problems)))
    (work / "summary.yaml").write_text(yaml.safe_dump(summary, sort_keys=False))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
