"""Probe (session 11): how many training samples of a dataset ``lbc/data/dataset.py: pedestrian_frames`` flags (the
expert moves with a pedestrian on the path it drives next), by command, and how long flagging takes, for the cpu
profile's privileged split.

    python docs/results/cpu-session11/ped_flags.py runs/cpu/data
"""
import time, sys, json
from pathlib import Path
import numpy as np
from lbc.data.dataset import DrivingFrames, load_episodes, pedestrian_frames, junction_frames, split_by_episode
from lbc.profiles import PROFILES
p = PROFILES["cpu"]
eps = load_episodes(Path(sys.argv[1]), p)
tr, va = split_by_episode(eps, p.privileged.val_fraction, 0)
ds = DrivingFrames(tr, p, bev=True, rgb=False, need_future=True)
t0 = time.perf_counter(); f = pedestrian_frames(ds); dt = time.perf_counter() - t0
cmd = np.array([int(ds.episodes[e]["command"][t]) for e, t in ds.index.pairs])
print(json.dumps({"samples": len(ds), "pedestrian": int(f.sum()), "share": round(float(f.mean()), 4), "s": round(dt, 1),
                  "by_cmd": {int(c): int((f & (cmd == c)).sum()) for c in (1, 2, 3, 4)}, "junction": int(junction_frames(ds).sum())}))
