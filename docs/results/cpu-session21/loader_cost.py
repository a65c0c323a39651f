"""CPU time of one camera-stage sample in the data loader, by part (one process, one thread): the stage's full
sample (BEV for the teacher + image, side views at the profile's share), the same without the BEV, and own views
only / side views only. Every configuration is timed twice, the first pass (which also opens the episodes' files) not
printed. Usage: python loader_cost.py DATA [N]; prints JSON lines."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import cv2
import torch

from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.profiles import get_profile

torch.set_num_threads(1)
cv2.setNumThreads(1)
data, n = Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 400
profile = get_profile("cpu")
episodes = load_episodes(data, profile, need_future=False)
for rep, (name, bev, share) in enumerate(2 * (("stage sample (bev + rgb, side share 0.5)", True, 0.5), ("rgb only, side share 0.5", False, 0.5),
                         ("bev + rgb, own views", True, 0.0), ("bev + rgb, side views", True, 1.0),
                         ("rgb only, own views", False, 0.0))):
    ds = DrivingFrames(episodes, profile, bev=bev, rgb=True, need_future=False, augment_rgb=True,
                       thin_waits=True, side_view_share=share)
    step = max(1, len(ds) // n)
    idx = list(range(0, len(ds), step))[:n]
    for i in idx[:20]:
        ds[i]  # page cache, warm-up
    start = time.process_time()
    for i in idx:
        ds[i]
    ms = (time.process_time() - start) / len(idx) * 1e3
    if rep >= 5:
        print(json.dumps({"sample": name, "cpu_ms_per_sample": round(ms, 2), "samples": len(idx)}))
