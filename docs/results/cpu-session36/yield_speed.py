"""Session 36: the world's step rate with and without the pedestrians' yield rule: the autopilot drives 1,500 steps of
town01 with regular traffic (seed 5), the two settings alternated three times in one process. Prints JSON.

    PYTHONPATH=. .venv/bin/python docs/results/cpu-session36/yield_speed.py
"""
import json
import time

from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig

rates: dict[str, list[float]] = {"yield": [], "sumo_own": []}
for _ in range(3):
    for name, yields in (("sumo_own", False), ("yield", True)):
        world = World(WorldConfig(town="town01", traffic=TrafficConfig("regular", pedestrians_yield=yields),
                                  ego_driver="autopilot"))
        world.reset(5)
        start = time.perf_counter()
        for _ in range(1500):
            world.step()
        rates[name].append(round(1500 / (time.perf_counter() - start), 1))
        world.close()
print(json.dumps({"steps_per_s": rates, "ratio_of_medians": round(sorted(rates["yield"])[1] / sorted(rates["sumo_own"])[1], 3)}))
