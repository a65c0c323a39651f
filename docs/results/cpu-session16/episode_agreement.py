"""Which of the 50 benchmark episodes (seed, route) each camera student completes, and how many students complete
each one: failures shared by all students against ones that come and go between trainings.

    python docs/results/cpu-session16/episode_agreement.py NAME=FOLDER [NAME=FOLDER ...]
"""
import sys
from collections import Counter
from pathlib import Path

from lbc.bench.records import read_records

runs = dict(arg.split("=", 1) for arg in sys.argv[1:])
outcome = {}
for name, folder in runs.items():
    for r in read_records(Path(folder) / "episodes.jsonl"):
        why = "ok" if r.success else (r.collisions[0]["kind"] if r.collisions else r.failure)
        outcome.setdefault((r.seed, r.route_id), {})[name] = why
print("seed route " + " ".join(f"{n:>10}" for n in runs) + "  completed by")
for key in sorted(outcome):
    row = outcome[key]
    print(f"{key[0]:>4} {key[1]:>5} " + " ".join(f"{row.get(n, '-'):>10}" for n in runs)
          + f"  {sum(v == 'ok' for v in row.values())}")
by_count = Counter(sum(v == "ok" for v in row.values()) for row in outcome.values())
print("episodes completed by k of the", len(runs), "students:", dict(sorted(by_count.items())))
print("completed by at least one:", sum(any(v == "ok" for v in row.values()) for row in outcome.values()), "of",
      len(outcome))
