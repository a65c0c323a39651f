"""Episode-by-episode outcomes of two benchmark folders of the same plan (same seeds and routes):
the episodes whose outcome differs, and the count of each outcome in both.

    python docs/results/cpu-session19/paired_outcomes.py BASE_FOLDER OTHER_FOLDER
"""
import json
import sys
from collections import Counter
from pathlib import Path


def outcomes(folder: str) -> dict:
    rows = (json.loads(line) for line in (Path(folder) / "episodes.jsonl").read_text().splitlines())
    return {(r["seed"], r["route_id"]): "success" if r["success"] else
            r["failure"] + (":" + r["collisions"][0]["kind"] if r["collisions"] else "") for r in rows}


base, other = outcomes(sys.argv[1]), outcomes(sys.argv[2])
for key in sorted(set(base) & set(other)):
    if base[key] != other[key]:
        print(f"seed {key[0]} route {key[1]:2d}: {base[key]:20s} -> {other[key]}")
print("base ", dict(Counter(base.values())))
print("other", dict(Counter(other.values())))
