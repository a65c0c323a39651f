"""Departures from the road (first collision 'static') of benchmark folders, and how many lie at town01's four
outer corners (the bends without a junction): x < 20 or x > 385 m, and y < 20 or y > 310 m.

    python docs/results/cpu-session12/corner_departures.py FOLDER [FOLDER ...]
"""
import json
import sys

for folder in sys.argv[1:]:
    static = corner = 0
    for line in open(f"{folder}/episodes.jsonl"):
        for c in json.loads(line)["collisions"][:1]:
            if c["kind"] == "static":
                static += 1
                corner += (c["x_m"] < 20 or c["x_m"] > 385) and (c["y_m"] < 20 or c["y_m"] > 310)
    print(f"{folder}: {static} off the road, {corner} of them at the outer corners")
