"""The collision episodes of a DAgger buffer: each one's last kept frame (the rollout drops the last 5 before a
collision), its command and speed, and what the BEV shows within 6 m ahead of the car's front and 3 m to either side
(pedestrian / vehicle pixels). Usage: python buffer_collisions.py BUFFER_EPISODES_DIR"""
import json
import sys
from pathlib import Path

import numpy as np

from lbc.data.episodes import Episode
from lbc.sensors.bev import PEDESTRIAN, VEHICLE, BevConfig
from lbc.sim.routes import Command

cfg = BevConfig()
rows = slice(int(cfg.ego_row_px - (2.5 + 6.0) * cfg.px_per_m), int(cfg.ego_row_px - 2.5 * cfg.px_per_m))  # ahead
cols = slice(int(cfg.ego_col_px - 3.0 * cfg.px_per_m), int(cfg.ego_col_px + 3.0 * cfg.px_per_m))
out = []
for d in sorted(Path(sys.argv[1]).iterdir()):
    meta = json.loads((d / "meta.json").read_text())
    if meta.get("end") != "collision":
        continue
    ep = Episode(d)
    i = len(ep) - 1
    bev = ep.bev(i)
    out.append({"episode": d.name, "frames": len(ep), "command": Command(int(ep["command"][i])).name,
                "speed_mps": round(float(ep["speed_mps"][i]), 2),
                "pedestrian_px": int(bev[PEDESTRIAN, rows, cols].sum()), "vehicle_px": int(bev[VEHICLE, rows, cols].sum())})
for o in out:
    print(json.dumps(o))
