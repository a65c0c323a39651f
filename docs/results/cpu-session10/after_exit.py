"""For each first collision in a benchmark's episodes.jsonl: seed, route, kind, the route's command at the nearest
route point, the ego's speed and the metres past the last junction's end (0.0: at the junction's end).

    python docs/results/cpu-session10/after_exit.py EPISODES_JSONL
"""
import json, sys
import numpy as np
from lbc.bench.runner import route_from_entry
from lbc.sim.world import World, WorldConfig
from pathlib import Path
d = json.loads((Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json").read_text())
rm = World(WorldConfig(town="town01")).roadmap
routes = d["routes"]
for line in open(sys.argv[1]):
    r = json.loads(line)
    if not r["collisions"]: continue
    c = r["collisions"][0]
    entry = [e for e in routes["navigation"] if e["id"] == r["route_id"]][0]
    route = route_from_entry(rm, entry)
    p = np.array([c["x_m"], c["y_m"]])
    i = int(np.argmin(np.linalg.norm(route.xy - p, axis=1))); s = float(route.s_m[i])
    past = [s - j.s_exit_m for j in route.junctions if j.s_exit_m <= s]
    print(r["seed"], r["route_id"], c["kind"], int(route.command_at(s, hold_m=0.0)), round(c["ego_speed_mps"], 1),
          "past_exit_m", round(min(past), 1) if past else None)
