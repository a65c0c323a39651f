"""Session 24: the route command where each pedestrian collision of a benchmark folder happened (the command at
the route point nearest the collision; NoCrash routes are the navigation routes of the folder's routes.json).

    python docs/results/cpu-session24/collision_commands.py FOLDER [FOLDER ...]
"""
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from lbc.bench.suites import route_from_entry
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

for folder in sys.argv[1:]:
    routes = json.loads((Path(folder) / "routes.json").read_text())
    roadmap = load_roadmap(resolve_town(routes["town"]).net_path)
    counts, farthest_m = Counter(), 0.0
    for line in (Path(folder) / "episodes.jsonl").read_text().splitlines():
        r = json.loads(line)
        if not r["collisions"] or r["collisions"][0]["kind"] != "pedestrian":
            continue
        route = route_from_entry(roadmap, routes["routes"]["navigation"][r["route_id"]])
        gaps_m = np.linalg.norm(route.xy - [r["collisions"][0]["x_m"], r["collisions"][0]["y_m"]], axis=1)
        k = int(np.argmin(gaps_m))
        farthest_m = max(farthest_m, float(gaps_m[k]))
        counts[route.command_at(float(route.s_m[k])).name] += 1
    print(f"{folder}: {dict(counts)} (collisions at most {farthest_m:.1f} m from the nearest route point)")
