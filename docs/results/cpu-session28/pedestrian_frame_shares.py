"""Session 28: the share of pedestrian frames (lbc.data.dataset.pedestrian_frames) among a dataset's thinned samples,
by command, and the seconds the flags take.

    .venv/bin/python docs/results/cpu-session28/pedestrian_frame_shares.py runs/s27/dataE
"""
import time, sys
from pathlib import Path
import numpy as np
from lbc.data.dataset import DrivingFrames, load_episodes, pedestrian_frames, junction_frames
from lbc.profiles import get_profile
p = get_profile("cpu")
eps = load_episodes(Path(sys.argv[1]), p, need_future=False)
ds = DrivingFrames(eps, p, bev=False, rgb=True, need_future=False, thin_waits=True)
t0 = time.time(); f = pedestrian_frames(ds); t1 = time.time()
pairs = ds.index.pairs
cmd = np.array([eps[e]["command"][t] for e, t in pairs])
print(len(pairs), "ped frames", f.mean().round(4), "s", round(t1 - t0, 1))
for c in (1, 2, 3, 4):
    m = cmd == c
    print(c, m.sum(), "ped share", f[m].mean().round(4))
