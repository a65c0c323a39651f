"""Departures from the road (first collision 'static') of town01 benchmark folders: how many lie at town01's four
outer corners (the bends without a junction turn: x < 20 or x > 385 m, and y < 20 or y > 310 m), and how many
inside a node's area of the net (``RoadMap.junctions``).

    python docs/results/cpu-session12/corner_departures.py FOLDER [FOLDER ...]
"""
import json
import sys

import cv2
import numpy as np

from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

nodes = [np.asarray(p, np.float32).reshape(-1, 1, 2) for p in load_roadmap(resolve_town("town01").net_path).junctions]
for folder in sys.argv[1:]:
    static = corner = in_node = 0
    for line in open(f"{folder}/episodes.jsonl"):
        for c in json.loads(line)["collisions"][:1]:
            if c["kind"] == "static":
                x, y = c["x_m"], c["y_m"]
                static += 1
                corner += (x < 20 or x > 385) and (y < 20 or y > 310)
                in_node += any(cv2.pointPolygonTest(p, (float(x), float(y)), False) >= 0 for p in nodes)
    print(f"{folder}: {static} off the road, {corner} of them at the outer corners, {in_node} inside a node's area")
