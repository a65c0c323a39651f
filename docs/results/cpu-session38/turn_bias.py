"""Session 38: where, through a junction turn, the camera student's waypoints lie beside its teacher's, on the
expert's own frames (held out: a dataset neither net was trained on).

For every moving frame of a LEFT or RIGHT run of commands, the student's branch of that command (its own image) and
the teacher's (the frame's BEV; the labels a camera stage saved) in the ego frame; per waypoint the student's offset
across the teacher's path (metres, + = toward the turn's outside) and along it, binned by the frame's place in its
command run (0 = the run's first frame, 1 = its last). Also the teacher's offset across the expert's own path.

    .venv/bin/python docs/results/cpu-session38/turn_bias.py --data runs/s37/data \
        --labels runs/s37/distillF/teacher_labels.npz --student docs/results/cpu-session27/daggerE/model.pt
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from lbc.agents.learned import load_learned_agent
from lbc.agents.projection import crop_norm_to_ego
from lbc.data.dataset import FUTURE_FRAMES, future_waypoints, load_episodes, rgb_input
from lbc.profiles import PROFILES

BINS = np.linspace(0.0, 1.0, 6)


def cross_along(points: np.ndarray, path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per waypoint k, the offset of ``points[k]`` from ``path[k]`` across and along the path's direction there
    (the segment from path[k-1], the origin before the first), + across = left."""
    prev = np.vstack([np.zeros((1, 2)), path[:-1]])
    d = path - prev
    d = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-6)
    e = points - path
    return e[:, 0] * -d[:, 1] + e[:, 1] * d[:, 0], (e * d).sum(axis=1)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--labels", required=True)
    ap.add_argument("--student", required=True)
    ap.add_argument("--out")
    args = ap.parse_args()
    agent = load_learned_agent("camera", Path(args.student))
    episodes = load_episodes(Path(args.data), PROFILES["cpu"])
    labels = np.load(args.labels)
    rows = {1: [], 2: []}
    for ep in episodes:
        if ep.path.name not in labels.files:  # the stage's validation episodes were not labelled
            continue
        lab = labels[ep.path.name]
        cmd = ep["command"].astype(int)
        n = len(ep) - FUTURE_FRAMES
        t = 0
        while t < n:
            if cmd[t] not in (1, 2):
                t += 1
                continue
            end = t
            while end + 1 < len(ep) and cmd[end + 1] == cmd[t]:
                end += 1
            for u in range(t, min(end + 1, n)):
                if ep["speed_mps"][u] < 0.5:
                    continue
                c = int(cmd[u])
                s = agent.projection.image_norm_to_ego(
                    agent.predict_all(rgb_input(ep.rgb(u)), float(ep["speed_mps"][u]))[c - 1]).numpy()
                tch = crop_norm_to_ego(torch.from_numpy(lab[u, 0, c - 1])).numpy()
                exp = future_waypoints(ep, u)
                outside = -1.0 if c == 1 else 1.0  # LEFT's outside is its right (-y), RIGHT's its left
                sc, sa = cross_along(s, tch)
                tc, _ = cross_along(tch, exp)
                rows[c].append(((u - t) / max(end - t, 1), *(outside * sc), *sa, *(outside * tc)))
            t = end + 1
    out = {}
    for c, name in ((1, "LEFT"), (2, "RIGHT")):
        a = np.array(rows[c])
        phase = np.digitize(a[:, 0], BINS[1:-1])
        per = []
        for b in range(len(BINS) - 1):
            sel = a[phase == b]
            per.append({"phase": f"{BINS[b]:.1f}-{BINS[b + 1]:.1f}", "frames": int(len(sel)),
                        "student_outside_of_teacher_m": np.round(sel[:, 1:6].mean(0), 2).tolist(),
                        "student_ahead_of_teacher_m": np.round(sel[:, 6:11].mean(0), 2).tolist(),
                        "teacher_outside_of_expert_m": np.round(sel[:, 11:16].mean(0), 2).tolist()})
        out[name] = per
        print(name)
        for p in per:
            print(" ", json.dumps(p))
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
