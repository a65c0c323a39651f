"""Probe: do the privileged net's command branches part where a turn begins?

Frames of the held-out episodes (and the first 6 training episodes) with a junction command (LEFT, RIGHT,
STRAIGHT), moving above 1.5 m/s, whose expert future does not yet show the turn (|lateral| of the 2.5 s
waypoint < 1 m): the mean lateral of each branch's 2.5 s waypoint, and how often LEFT lies > 1 m left of
RIGHT. Usage: python docs/results/cpu-session4/branch_separation.py CHECKPOINT DATA_DIR
"""

import sys
from pathlib import Path

import numpy as np
import torch

from lbc.agents.projection import crop_norm_to_ego
from lbc.data.dataset import downsample, future_waypoints, load_episodes, split_by_episode
from lbc.sensors.bev import crop
from lbc.train.common import load_checkpoint, net_from_checkpoint

net, profile = net_from_checkpoint(load_checkpoint(Path(sys.argv[1]), "privileged"))
net.eval()
train, val = split_by_episode(load_episodes(Path(sys.argv[2]), profile), profile.privileged.val_fraction, 0)
rows = []
for ep in val + train[:6]:
    command, speed = ep["command"], ep["speed_mps"]
    frames = [t for t in range(0, len(command) - 26, 2)
              if command[t] in (1, 2, 3) and speed[t] > 1.5 and abs(future_waypoints(ep, t)[-1, 1]) < 1.0]
    if not frames:
        continue
    bev = torch.stack([torch.from_numpy(downsample(crop(ep.bev(t)), profile.bev_crop_px)) for t in frames])
    with torch.no_grad():
        last = crop_norm_to_ego(net(bev, torch.tensor([float(speed[t]) for t in frames])))[:, :, -1].numpy()
    rows += [lat for lat in last[:, :, 1]]
lateral = np.array(rows)  # (frames, 4 branches) metres, + = left
print({"frames": len(lateral), "mean_lateral_m": dict(zip(("left", "right", "straight", "follow"),
                                                          [round(float(v), 2) for v in lateral.mean(0)])),
       "left_minus_right_m": round(float((lateral[:, 0] - lateral[:, 1]).mean()), 2),
       "share_left_1m_left_of_right": round(float((lateral[:, 0] - lateral[:, 1] > 1).mean()), 2)})
