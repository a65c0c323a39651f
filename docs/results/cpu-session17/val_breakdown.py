"""Where the camera students' distillation error lies: the L1 to the teacher (metres in the ego frame) on the
held-out expert episodes of a dataset, per branch (taken / other), waypoint, command and speed band.

    python docs/results/cpu-session17/val_breakdown.py DATA TEACHER STUDENT [STUDENT ...]

Each student is built from its checkpoint's own net config (so a width-32 one loads with main's code); students
that stack earlier images (``frames`` > 1, session 18) get the stack their config asks for (one ``frame_gap`` for all)."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import torch

from lbc.agents.control import CAMERA_CONTROLLER, target_speed_mps
from lbc.agents.projection import GroundProjection, crop_norm_to_ego
from lbc.data.dataset import (MOVING_MPS, DrivingFrames, load_episodes, pedestrian_frames, slowing_frames,
                              split_by_episode)
from lbc.profiles import get_profile
from lbc.train.common import load_checkpoint, net_from_checkpoint
from lbc.train.distill import load_teacher


def student_from(path: str):
    """The camera net of a checkpoint (its own NetConfig, e.g. width 32) and its profile."""
    return net_from_checkpoint(load_checkpoint(Path(path), "camera"))


def main(data: str, teacher_path: str, students: list[str]) -> None:
    torch.set_num_threads(1)
    base = get_profile("cpu")
    nets = [student_from(p) for p in students]
    gaps = {net.cfg.frame_gap for net, _ in nets if net.cfg.frames > 1}
    if len(gaps) > 1:
        sys.exit(f"students stack images at different gaps {sorted(gaps)}; give them one at a time")
    stacked = max(nets, key=lambda n: n[0].cfg.frames)[0].cfg  # the deepest stack; the others read its first images
    base = dataclasses.replace(base, camera_net=dataclasses.replace(base.camera_net, frames=stacked.frames,
                                                                    frame_gap=stacked.frame_gap))
    _, val_eps = split_by_episode(load_episodes(Path(data), base), base.distill.val_fraction, 0)
    ds = DrivingFrames(val_eps, base, bev=True, rgb=True, need_future=False, thin_waits=True)
    teacher = load_teacher(Path(teacher_path), base, torch.device("cpu"))
    loader = torch.utils.data.DataLoader(ds, batch_size=64, num_workers=0)
    errs = {p: [] for p in students}
    target_mps = {p: [] for p in students}  # the camera controller's target speed from the taken branch
    cmds, speeds, teacher_mps = [], [], []
    with torch.no_grad():
        for batch in loader:
            target_ego = crop_norm_to_ego(teacher(batch["bev"], batch["speed"]))  # (B, C, K, 2) metres
            cmds.append(batch["command"].numpy())
            idx = torch.arange(len(batch["command"])), batch["command"] - 1
            teacher_mps.append([target_speed_mps(w) for w in target_ego[idx].numpy()])
            speeds.append(batch["speed"].numpy())
            for p, (net, profile) in zip(students, nets):
                rgb = batch["rgb"][:, :3 * net.cfg.frames]
                pred = GroundProjection(profile.camera).image_norm_to_ego(net(rgb, batch["speed"]))
                errs[p].append((pred - target_ego).abs().numpy())  # (B, C, K, 2) |dx|, |dy| metres
                target_mps[p].append([target_speed_mps(w) for w in pred[idx].numpy()])
    cmd = np.concatenate(cmds)
    slowing, pedestrian = slowing_frames(ds), pedestrian_frames(ds)  # the expert's: in sample order, as loaded
    speed = np.concatenate(speeds)
    print(f"{len(cmd)} held-out frames of {len(val_eps)} episodes (long waits thinned); L1 |dx|+|dy| in metres to "
          "the teacher's waypoints")
    for p in students:
        print(f"\n{p}")
        exy = np.concatenate(errs[p])  # (N, C, K, 2)
        e = exy.sum(-1)  # (N, C, K) L1
        taken_xy = exy[np.arange(len(cmd)), cmd - 1]  # (N, K, 2)
        taken = e[np.arange(len(cmd)), cmd - 1]  # (N, K)
        other = (e.sum(1) - taken) / (e.shape[1] - 1)
        moving = speed > 0.5
        brake = CAMERA_CONTROLLER.brake_below_mps
        t_stop, s_stop = np.concatenate(teacher_mps) < brake, np.concatenate(target_mps[p]) < brake
        dv = np.abs(np.concatenate(target_mps[p]) - np.concatenate(teacher_mps))
        split = {"both go": ~t_stop & ~s_stop, "both stop": t_stop & s_stop,
                 "teacher stops, student goes": t_stop & ~s_stop, "teacher goes, student stops": ~t_stop & s_stop}
        print(f"  stop / go (target speed below {brake} m/s), frames, share of the taken branch's L1, mean |target "
              "speed difference|:")
        for name, sel in split.items():
            print(f"    {name:28s} {sel.sum():5d}  {taken[sel].sum() / taken.sum():.2f}  {dv[sel].mean():.2f} m/s"
                  f"   of them: ego standing {(sel & (speed <= MOVING_MPS)).sum()}, expert slowing "
                  f"{(sel & slowing).sum()}, pedestrian on the expert's path {(sel & pedestrian).sum()}")
        print(f"  all branches, mean: {e.mean():.3f}  taken: {taken.mean():.3f}  other branches: {other.mean():.3f}")
        print("  taken branch by waypoint 1..5: " + " ".join(f"{v:.3f}" for v in taken.mean(0)))
        print("    of it along the car (|dx|): " + " ".join(f"{v:.3f}" for v in taken_xy[..., 0].mean(0))
              + "   across (|dy|): " + " ".join(f"{v:.3f}" for v in taken_xy[..., 1].mean(0)))
        for name, c in (("LEFT", 1), ("RIGHT", 2), ("STRAIGHT", 3), ("FOLLOW", 4)):
            for band, m in (("standing", ~moving), ("moving", moving)):
                sel = (cmd == c) & m
                if sel.any():
                    print(f"  {name:8s} {band:8s} n={sel.sum():5d}  taken {taken[sel].mean():.3f}  "
                          f"last waypoint {taken[sel, -1].mean():.3f}  other branches {other[sel].mean():.3f}")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
