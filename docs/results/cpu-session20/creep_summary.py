"""Creeps of a benchmark folder (records with ``creep_times_s``): how many episodes creep, how they end, and the
collisions within 10 s after a creep began.  Usage: python creep_summary.py FOLDER"""
import json
import sys
from collections import Counter
from pathlib import Path

AFTER_S = 10.0
records = [json.loads(line) for line in (Path(sys.argv[1]) / "episodes.jsonl").read_text().splitlines() if line]
creeping = [r for r in records if r.get("creep_times_s")]
print(f"{len(records)} episodes, {sum(r['success'] for r in records)} successes; {len(creeping)} creep "
      f"({sum(len(r['creep_times_s']) for r in creeping)} creeps)")
print("ends of creeping episodes:", dict(Counter("success" if r["success"] else r["failure"] for r in creeping)))
for r in sorted(creeping, key=lambda r: (r["seed"], r["route_id"])):
    hits = [c for c in r["collisions"] if any(0.0 <= c["time_s"] - t <= AFTER_S for t in r["creep_times_s"])]
    kinds = ",".join(c["kind"] for c in hits)
    end = "success" if r["success"] else r["failure"]
    print(f"seed {r['seed']} route {r['route_id']:2d}: {end:9s} creeps at {r['creep_times_s']} s; "
          f"collisions within {AFTER_S:.0f} s of a creep: {kinds or 'none'}; red lights {len(r['red_lights'])}")
