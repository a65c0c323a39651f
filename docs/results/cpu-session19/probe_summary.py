"""Summarise failure_probe.py output: per episode, the log every 10 s over its last 90 s (stuck) or 4 s
(collision); then, over every standstill step (speed < 0.1 m/s), what the student asks (target speed, m/s) where
the teacher would stay (< 0.5 m/s) and where it would go (> 2 m/s).

    python docs/results/cpu-session19/probe_summary.py PROBE.jsonl [...]
"""
import json
import sys

import numpy as np

stay, go = [], []
for path in sys.argv[1:]:
    for line in open(path):
        d = json.loads(line)
        r, log = d["record"], d["log"]
        print(f"== seed {r['seed']} route {r['route_id']}: {r['failure']}, completion {r['route_completion']}, "
              f"{len(log)} steps")
        tail, every = (log[-900:], 100) if r["failure"] == "stuck" else (log[-40:], 5)
        for e in tail[::every] + [tail[-1]]:
            print("  ", e)
        for e in log:
            if e["v"] < 0.1:
                if e["v_teacher"] < 0.5:
                    stay.append(e["v_student"])
                elif e["v_teacher"] > 2.0:
                    go.append(e["v_student"])
for name, values in (("teacher would stay", stay), ("teacher would go", go)):
    a = np.asarray(values)
    print(f"standstill steps where the {name}: {len(a)}; student's target speed 10/50/90 % quantiles "
          f"{np.percentile(a, [10, 50, 90]).round(2).tolist()}, share >= 0.5 m/s {np.mean(a >= 0.5):.2f}, "
          f">= 1.0 m/s {np.mean(a >= 1.0):.2f}")
