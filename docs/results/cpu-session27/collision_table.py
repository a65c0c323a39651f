"""Session 27: every first collision of benchmark folders, by kind and by the route's command where it happened (the
command at the route point nearest the contact), with the car's speed at the contact; one line per folder.

    .venv/bin/python docs/results/cpu-session27/collision_table.py FOLDER [FOLDER ...]
"""
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from lbc.bench.records import EPISODES_FILE, read_records
from lbc.bench.suites import route_from_entry
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

for folder in sys.argv[1:]:
    routes = json.loads((Path(folder) / "routes.json").read_text())
    roadmap = load_roadmap(resolve_town(routes["town"]).net_path)
    table: Counter = Counter()
    speeds: dict[str, list[float]] = {}
    for r in read_records(Path(folder) / EPISODES_FILE):
        if r.failure != "collision" or not r.collisions:
            continue
        hit = r.collisions[0]
        route = route_from_entry(roadmap, routes["routes"]["navigation"][r.route_id])
        k = int(np.argmin(np.linalg.norm(route.xy - [hit["x_m"], hit["y_m"]], axis=1)))
        key = f"{hit['kind']}@{route.command_at(float(route.s_m[k])).name}"
        table[key] += 1
        speeds.setdefault(key, []).append(hit["ego_speed_mps"])
    print(Path(folder).name, ", ".join(f"{k} {n} (ego {min(speeds[k]):.1f}-{max(speeds[k]):.1f} m/s)"
                                        for k, n in sorted(table.items(), key=lambda kv: -kv[1])))
