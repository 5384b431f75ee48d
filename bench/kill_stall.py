#!/usr/bin/env python3
"""How long a SIGKILL of one writer can stall another writer's samples at a reader on this host.

A simulator (`taugait sim`, 160 Hz joint_state) is the steady writer; `taugait topic echo` is the
reader. Each cycle starts a second writer on the same topic that publishes as fast as it can
(`taugait topic pub -r 50000`; strength 0, so it never owns the topic, but its samples still
travel to the reader), SIGKILLs it after 0.6 s, and records the largest gap between the
simulator's samples seen by the reader from 0.3 s before to 1.5 s after the kill.

Usage (inside scripts/isolated, with `taugait sim` running): kill_stall.py TAUGAIT_BIN CYCLES
Prints one line per cycle and a summary: median, 95th percentile, largest gap, and how many
cycles stalled for longer than 0.5 s.
"""
import math
import signal
import statistics
import subprocess
import sys
import threading
import time

FLOOD_RATE = "50000"
FLOOD_SECONDS = 0.6
BEFORE, AFTER = 0.3, 1.5


def main(taugait, cycles):
    echo = subprocess.Popen([taugait, "topic", "echo", "rt/taugait/joint_state"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True, bufsize=1)
    arrivals = []  # when each of the simulator's samples reached the reader

    def read():
        for line in echo.stdout:
            if "source" in line and "sim" in line:
                arrivals.append(time.monotonic())

    threading.Thread(target=read, daemon=True).start()
    time.sleep(3)
    if not arrivals:
        print("kill_stall: no joint_state from the simulator in 3 s (is `taugait sim` running?)", file=sys.stderr)
        return 2
    gaps = []
    for c in range(cycles):
        flood = subprocess.Popen([taugait, "topic", "pub", "rt/taugait/joint_state", "{source: flood}", "-r",
                                  FLOOD_RATE], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(FLOOD_SECONDS)
        flood.send_signal(signal.SIGKILL)
        killed = time.monotonic()
        flood.wait()
        time.sleep(AFTER + 0.1)
        window = [t for t in arrivals if killed - BEFORE <= t <= killed + AFTER]
        gap = max((b - a for a, b in zip(window, window[1:])), default=float("inf"))
        gaps.append(gap)
        print(f"cycle {c + 1}: largest gap of the simulator's samples around the kill {1000 * gap:.1f} ms", flush=True)
    echo.kill()
    s = sorted(gaps)
    p95 = s[max(0, math.ceil(0.95 * len(s)) - 1)]  # nearest-rank
    print(f"{len(s)} kills: median {1000 * statistics.median(s):.1f} ms, 95th percentile (nearest rank) "
          f"{1000 * p95:.1f} ms, largest {1000 * s[-1]:.1f} ms; "
          f"stalled > 0.5 s: {sum(g > 0.5 for g in s)} of {len(s)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2])))
