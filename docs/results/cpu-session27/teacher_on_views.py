"""Session 27: does the teacher label views farther beside the expert than its augmentation's +-5 deg, +-1 m well?
For expert frames of a dataset (moving at >= 2 m/s, a full future), the teacher labels the frame's BEV seen from a
view (rotation about the ego, lateral shift; lbc.data.side_views' convention), on the frame's taken command; its
waypoints are mapped back to the frame's own ego frame and compared with the expert's own positions 0.5-2.5 s
ahead (the lane it drove). Printed per view: the mean lateral gap of waypoint 1 / 3 / 5 from the expert's position
(the view's shift is what there was to recover; 0 = all of it recovered).

    .venv/bin/python docs/results/cpu-session27/teacher_on_views.py --data runs/s25/data --episodes 20 \
        --out docs/results/cpu-session27/teacher_on_views.json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
import torch

from lbc.agents.projection import crop_norm_to_ego
from lbc.data.augment import apply_affine, ego_transform
from lbc.data.dataset import future_waypoints, load_episodes, view_bev_input
from lbc.train.common import load_checkpoint, net_from_checkpoint

TEACHER = "docs/results/cpu-session23/privileged/model.pt"
VIEWS = [(0.0, 0.0), (0.0, 1.0), (0.0, -1.0), (0.0, 2.0), (0.0, -2.0), (5.0, 0.0), (-5.0, 0.0), (10.0, 0.0),
         (-10.0, 0.0), (10.0, 2.0), (-10.0, -2.0), (10.0, -2.0), (-10.0, 2.0)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--teacher", default=TEACHER, help="privileged checkpoint (session 38's flag; default the one of "
                    "session 27)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    net, profile = net_from_checkpoint(load_checkpoint(Path(args.teacher), "privileged"))
    episodes = load_episodes(Path(args.data), profile)[: args.episodes]
    frames = [(ep, t) for ep in episodes for t in range(0, len(ep) - 26, args.every) if ep["speed_mps"][t] >= 2.0]
    result = {"command": " ".join(sys.argv), "frames": len(frames), "views": []}
    for rot_deg, shift_m in VIEWS:
        m = ego_transform(math.radians(rot_deg), shift_m)  # own ego frame -> view's
        inv = np.linalg.inv(np.vstack([m, [0, 0, 1]]))[:2]
        gaps = []
        for ep, t in frames:
            bev = torch.from_numpy(view_bev_input(ep.bev(t), m, profile))[None]
            with torch.no_grad():
                out = net(bev, torch.tensor([float(ep["speed_mps"][t])]))[0]
            wp_view = crop_norm_to_ego(out[int(ep["command"][t]) - 1]).numpy()
            wp_own = apply_affine(inv, wp_view)
            gaps.append(wp_own[:, 1] - future_waypoints(ep, t)[:, 1])
        g = np.abs(np.array(gaps))
        row = {"rotation_deg": rot_deg, "shift_m": shift_m,
               "mean_abs_lateral_gap_m": [round(float(v), 3) for v in g.mean(0)]}
        result["views"].append(row)
        print(row, file=sys.stderr)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
