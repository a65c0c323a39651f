"""Session 33: how much of the expert's pedestrian stopping is the guard's (lbc/sim/autopilot.py) and how much
SUMO's own yielding, at the guard's reaction distance as shipped (6 m) and at trial P's (10 m). The autopilot
drives the collect's first N expert routes of the cpu profile (town01, dense traffic, the collect's seeds and route
lengths, no sensors); per step: the guard holding or not, the ego's speed, the nearest pedestrian on the
carriageway; for every hold that starts while the ego drives (> 1 m/s), its speed and the nearest pedestrian. Prints JSON.

    PYTHONPATH=. .venv/bin/python docs/results/cpu-session33/guard_activity.py 20 > guard_activity.json
"""

from __future__ import annotations

import json
import sys

import numpy as np

import lbc.sim.autopilot as autopilot
from lbc.data.collect import episode_seed
from lbc.profiles import PROFILES
from lbc.sim.routes import random_route
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig

STOPPED_MPS = 0.3
MOVING_MPS = 1.0
NEAR_M = 15.0  # a pedestrian on the carriageway within this distance of the ego counts as near


def drive(reaction_m: float, episodes: int, max_frames: int) -> dict:
    autopilot.REACTION_M = reaction_m  # the guard reads the module's constant at every decision
    collect = PROFILES["cpu"].collect
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("dense"), ego_driver="autopilot"))
    counts = {"steps": 0, "guard_steps": 0, "stopped": 0, "stopped_guard": 0, "stopped_ped_near_no_guard": 0,
              "onsets": 0, "collisions": 0}
    moving_onset_dist, moving_onset_speed = [], []  # holds that start while the ego drives
    try:
        for k in range(episodes):
            seed = episode_seed(0, k)
            route = random_route(world.roadmap, np.random.default_rng(seed), collect.min_route_m, collect.max_route_m)
            world.reset(seed, route)
            was = False
            for _ in range(max_frames):
                ev = world.step()
                peds = world._pedestrians
                ego = world._pose[:2]
                on_road = peds[world.roadmap.on_carriageway(peds[:, :2])] if len(peds) else peds
                near = float(np.min(np.hypot(*(on_road[:, :2] - ego).T))) if len(on_road) else np.inf
                nearest = float(np.min(np.hypot(*(peds[:, :2] - ego).T))) if len(peds) else np.inf
                active, stopped = world.guard.active, world.speed_mps < STOPPED_MPS
                counts["steps"] += 1
                counts["guard_steps"] += active
                counts["stopped"] += stopped
                counts["stopped_guard"] += stopped and active
                counts["stopped_ped_near_no_guard"] += stopped and not active and near < NEAR_M
                if active and not was:
                    counts["onsets"] += 1
                    if world.speed_mps > MOVING_MPS:
                        moving_onset_dist.append(nearest)
                        moving_onset_speed.append(world.speed_mps)
                was = active
                if ev.collisions:
                    counts["collisions"] += 1
                    break
                if ev.arrived:
                    break
    finally:
        world.close()
    return {"reaction_m": reaction_m, **counts, "moving_onsets": len(moving_onset_dist),
            "moving_onset_nearest_pedestrian_m": [round(d, 1) for d in moving_onset_dist],
            "moving_onset_speed_mps": [round(v, 2) for v in moving_onset_speed]}


def main() -> int:
    episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    max_frames = PROFILES["cpu"].collect.max_frames
    rows = [drive(r, episodes, max_frames) for r in (6.0, 10.0)]
    print(json.dumps({"command": " ".join(sys.argv), "episodes": episodes, "max_frames": max_frames, "rows": rows},
                     indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
