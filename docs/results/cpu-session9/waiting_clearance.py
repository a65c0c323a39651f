"""Clearance between pedestrians standing on a walking area (waiting for their signal) and a car on the centre of
the nearest car lane (junction lanes included), over 60 s of dense traffic.

    python docs/results/cpu-session9/waiting_clearance.py TOWN SETBACK_M

SETBACK_M replaces ``CROSSING_SETBACK_M`` for this run (0 = crossings from the kerb line, as before session 9);
the net is built into its own cache entry. Prints one JSON line.
"""

import json
import sys

import libsumo
import numpy as np
import sumolib

import lbc.sim.roadmap as roadmap
import lbc.sim.towns as towns

towns.CROSSING_SETBACK_M = roadmap.CROSSING_SETBACK_M = float(sys.argv[2])

from lbc.sim.roadmap import CAR_CLASS  # noqa: E402
from lbc.sim.traffic import PEDESTRIAN_WIDTH_M, TrafficConfig  # noqa: E402
from lbc.sim.world import World, WorldConfig  # noqa: E402


def main() -> None:
    world = World(WorldConfig(town=sys.argv[1], traffic=TrafficConfig("dense")))
    world.reset(seed=3)
    lanes = [lane.getShape() for e in world.roadmap.net.getEdges() for lane in e.getLanes() if lane.allows(CAR_CLASS)]
    clearance_m: dict[str, float] = {}
    for step in range(600):
        world.step()
        for pid in libsumo.person.getIDList() if step % 10 == 0 else ():
            if libsumo.person.getSpeed(pid) < 0.05 and "_w" in libsumo.person.getRoadID(pid) and pid not in clearance_m:
                xy = libsumo.person.getPosition(pid)
                clearance_m[pid] = (min(sumolib.geomhelper.distancePointToPolygon(xy, s) for s in lanes)
                                    - world.cfg.vehicle.width_m / 2 - PEDESTRIAN_WIDTH_M / 2)
    gaps = np.array(list(clearance_m.values()))
    print(json.dumps({"town": sys.argv[1], "setback_m": float(sys.argv[2]), "waiting": len(gaps),
                      "median_m": round(float(np.median(gaps)), 2), "p10_m": round(float(np.percentile(gaps, 10)), 2),
                      "min_m": round(float(gaps.min()), 2), "below_0.5_m": int((gaps < 0.5).sum())}))


if __name__ == "__main__":
    main()
