"""Session 26: where the expert's waypoints fall in the camera image. For the frames of a dataset (every 2nd frame
with a full future), the expert's future positions 0.5 ... 2.5 s ahead (the targets of training) are projected into
the camera image by the net's own projection (``GroundProjection.for_net``) for several camera pitches, with the
virtual camera 4 m behind the camera mount (lbc until session 26) and 4 m behind the ego origin (the official code's
reading of LBC's offset); per command, the share of waypoints outside the image, below its bottom edge or beyond its
sides. A net whose heatmaps live in the image cannot put a waypoint there: soft-argmax stops at the edge.

    .venv/bin/python docs/results/cpu-session26/waypoints_in_image.py --data runs/s25/data --episodes 40 \
        --out docs/results/cpu-session26/waypoints_in_image.json
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import sys
from pathlib import Path

import numpy as np
import torch

from lbc.agents.projection import GroundProjection
from lbc.data.dataset import FUTURE_FRAMES, episode_dirs, future_waypoints
from lbc.data.episodes import Episode
from lbc.errors import LbcError
from lbc.profiles import NetConfig, get_profile
from lbc.sim.routes import Command

MOVING_MPS = 1.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True, help="an expert dataset folder (lbc collect --profile cpu)")
    ap.add_argument("--episodes", type=int, default=40, help="its first N episodes")
    ap.add_argument("--pitches", type=float, nargs="+", default=[0.0, -5.0, -10.0, -15.0], help="camera pitches, deg")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    dirs = episode_dirs(Path(args.data))[:args.episodes]
    if not dirs:
        raise LbcError(f"{args.data} holds no episodes")
    camera = get_profile("cpu").camera
    by_command: dict[str, list[np.ndarray]] = {c.name: [] for c in Command}
    moving: dict[str, list[bool]] = {c.name: [] for c in Command}
    for d in dirs:
        ep = Episode(d)
        for t in range(0, len(ep) - FUTURE_FRAMES, 2):
            name = Command(int(ep["command"][t])).name
            by_command[name].append(future_waypoints(ep, t))
            moving[name].append(float(ep["speed_mps"][t]) >= MOVING_MPS)
    result = {"command": " ".join(sys.argv), "episodes": len(dirs), "camera": dataclasses.asdict(camera),
              "moving_mps": MOVING_MPS, "pitches": {}}
    for offset_from, pitch in itertools.product(("mount", "ego"), args.pitches):
        proj = GroundProjection.for_net(dataclasses.replace(camera, pitch_deg=pitch),
                                        NetConfig(projection_offset_from=offset_from))
        per = {}
        for name, ws in by_command.items():
            if not ws:
                continue
            n = proj.ego_to_image_norm(torch.from_numpy(np.stack(ws)).double())  # (N, K, 2), [-1, 1] inside
            move = torch.tensor(moving[name])
            outside, below, side = (n.abs() > 1).any(-1), n[..., 1] > 1, n[..., 0].abs() > 1

            def share(m: torch.Tensor, rows: torch.Tensor) -> list[float]:
                return [round(float(x), 3) for x in m[rows].double().mean(0)] if bool(rows.any()) else []

            every = torch.ones_like(move)
            per[name] = {"frames": len(ws), "moving_frames": int(move.sum()),
                         "outside_by_waypoint": share(outside, every), "below_by_waypoint": share(below, every),
                         "beyond_sides_by_waypoint": share(side, every),
                         "outside_by_waypoint_moving": share(outside, move)}
        where = "4 m behind the mount" if offset_from == "mount" else "4 m behind the ego origin"
        result["pitches"][f"pitch {pitch:g}, virtual camera {where}"] = per
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    for pitch, per in result["pitches"].items():
        print(pitch, {k: (v["outside_by_waypoint"][0], v["outside_by_waypoint_moving"][:1]) for k, v in per.items()})
    return 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except LbcError as err:
        raise SystemExit(f"waypoints_in_image: {err}") from None
