"""Session 28: how many of the expert's waypoints (0.5-2.5 s ahead, moving frames, every 2nd frame) fall outside the
cpu profile's camera image under its ground projection, by command (1 LEFT, 2 RIGHT, 3 STRAIGHT, 4 FOLLOW): the share
beyond the left/right edge and below the bottom edge per waypoint, and how far (metres) the nearest point in the
image lies from the waypoint (mean, p90). A camera net's soft-argmax cannot leave the image.

    .venv/bin/python docs/results/cpu-session28/waypoints_outside_image.py runs/s27/dataE 80
"""
import sys
from pathlib import Path
import numpy as np, torch
from lbc.agents.projection import GroundProjection
from lbc.data.dataset import future_waypoints, load_episodes
from lbc.profiles import get_profile
p = get_profile("cpu")
proj = GroundProjection.for_net(p.camera, p.camera_net)
eps = load_episodes(Path(sys.argv[1]), p)[: int(sys.argv[2])]
rows = {c: [] for c in (1, 2, 3, 4)}
for ep in eps:
    for t in range(0, len(ep) - 26, 2):
        if ep["speed_mps"][t] < 1.0: continue
        wp = torch.from_numpy(future_waypoints(ep, t)).double()
        n = proj.ego_to_image_norm(wp).numpy()
        clamped = torch.from_numpy(np.clip(n, -1, 1))
        back = proj.image_norm_to_ego(clamped).numpy()
        err = np.linalg.norm(back - wp.numpy(), axis=1)
        rows[int(ep["command"][t])].append((np.abs(n[:, 0]) > 1, n[:, 1] > 1, err))
for c, r in rows.items():
    if not r: continue
    u = np.array([a for a, _, _ in r]); v = np.array([b for _, b, _ in r]); e = np.array([x for _, _, x in r])
    print(c, len(r), "u out per wp", u.mean(0).round(3), "v below", v.mean(0).round(3), "clamp err m", e.mean(0).round(2), "p90", np.percentile(e, 90, axis=0).round(2))
