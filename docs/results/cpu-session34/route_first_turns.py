"""Where 200 random town01 routes (300-1000 m, seeds 0-199, as the rollouts draw them) reach their first junction
(5/25/50/75/95th percentile, m) and the share that turns within 60-250 m (the default of DaggerConfig.turn_within_m).
Usage: PYTHONPATH=. python route_first_turns.py"""
import json

import numpy as np

from lbc.sim.roadmap import load_roadmap
from lbc.sim.routes import Command, random_route
from lbc.sim.towns import resolve_town

roadmap = load_roadmap(resolve_town("town01").net_path)
first, first_turn = [], []
for seed in range(200):
    route = random_route(roadmap, np.random.default_rng(seed), 300.0, 1000.0)
    first.append(route.junctions[0].s_entry_m)
    first_turn.append(min([j.s_entry_m for j in route.junctions if j.command in (Command.LEFT, Command.RIGHT)],
                          default=np.inf))
print(json.dumps({"first_junction_m_percentiles_5_25_50_75_95": np.percentile(first, [5, 25, 50, 75, 95]).round(1).tolist(),
                  "share_turning_within_m": {w: float(np.mean(np.array(first_turn) <= w)) for w in (60, 100, 150, 200, 250)}}))
