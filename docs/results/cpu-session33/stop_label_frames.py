"""Session 33: what DAgger's stop labels change. For the buffer of a DAgger run with ``pedestrian_stop_labels``, the
frames its rollouts flagged (the expert's pedestrian guard seeing a pedestrian ahead of the student's state): how
many, the car's speed there, and the target speed (mean waypoint gap / 0.5 s) the frozen teacher's own label of the
commanded branch asks there, which the stop label replaces. Prints JSON.

    PYTHONPATH=. .venv/bin/python docs/results/cpu-session33/stop_label_frames.py runs/s33/daggerH \
        runs/s33/privilegedP/model.pt > docs/results/cpu-session33/stop_label_frames.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch

from lbc.agents.control import target_speed_mps
from lbc.agents.projection import crop_norm_to_ego
from lbc.data.dataset import load_episodes
from lbc.profiles import get_profile
from lbc.train.dagger import HAZARD_FRAMES
from lbc.train.distill import load_teacher
from lbc.train.teacher_labels import OWN_VIEW, label_frames

STOP_MPS = 1.0  # a teacher label asking less than this is a stop already


def main() -> int:
    run, teacher_path = Path(sys.argv[1]), Path(sys.argv[2])
    profile = get_profile(json.loads((run / "config.json").read_text())["profile"]["name"])
    episodes = load_episodes(run / "buffer", profile, need_future=False)
    pairs = np.array([(e, t) for e, ep in enumerate(episodes) for t in ep.meta.get(HAZARD_FRAMES, ())], np.int64)
    teacher = load_teacher(teacher_path, profile, torch.device("cpu"))
    labels, _ = label_frames(teacher, episodes, pairs, profile, side_views=False, workers=0, progress=False)
    speeds, asked = [], []
    for e, t in pairs:
        ep = episodes[e]
        branch = labels[e][t, OWN_VIEW, int(ep["command"][t]) - 1]
        asked.append(target_speed_mps(crop_norm_to_ego(torch.from_numpy(branch)).numpy()))
        speeds.append(float(ep["speed_mps"][t]))
    speeds, asked = np.array(speeds), np.array(asked)
    moving = speeds > 1.0
    n_frames = sum(len(ep) for ep in episodes)
    print(json.dumps({
        "command": " ".join(sys.argv), "buffer_frames": n_frames, "flagged": len(pairs),
        "flagged_moving": int(moving.sum()),
        "teacher_stops_already": int((asked < STOP_MPS).sum()),
        "teacher_stops_already_moving": int((asked[moving] < STOP_MPS).sum()),
        "teacher_target_mps_quartiles_moving": [round(float(q), 2) for q in np.percentile(asked[moving], (25, 50, 75))]
        if moving.any() else None,
        "episodes": [{"name": ep.path.name, "n_frames": len(ep), "flagged": len(ep.meta.get(HAZARD_FRAMES, ()))}
                     for ep in episodes]}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
