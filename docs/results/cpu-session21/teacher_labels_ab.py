"""A/B of the camera stages' training step: the teacher labelling each draw on its BEV (before 0a4f502) against
labels computed once before training (lbc.train.teacher_labels), same process, alternating, ``lbc bench train``'s
timing helpers (loader worker 1, the stage's side views and thinning). Usage: python teacher_labels_ab.py DATA
[BATCHES] [REPS]; prints JSON lines."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import torch

from lbc.bench.train_speed import _label_teacher, _time_steps
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.profiles import get_profile
from lbc.train.common import build_net, pick_device, to_train_layout
from lbc.train.distill import CameraLoss

data = Path(sys.argv[1])
batches = int(sys.argv[2]) if len(sys.argv) > 2 else 60
reps = int(sys.argv[3]) if len(sys.argv) > 3 else 2
profile = get_profile("cpu")
device = pick_device()
episodes = load_episodes(data, profile, need_future=False)
bs = profile.distill.batch_size
kw = dict(rgb=True, need_future=False, augment_rgb=True, thin_waits=True,
          side_view_share=profile.distill.side_view_share)
on_the_fly = DrivingFrames(episodes, profile, bev=True, **kw)
labelled = DrivingFrames(episodes, profile, bev=False, **kw)
torch.manual_seed(0)
teacher = to_train_layout(build_net("privileged", profile).to(device)).eval()
views_per_s = _label_teacher(teacher, labelled, profile, bs, batches, workers=1)
print(json.dumps({"labelling_views_per_s": round(views_per_s, 1)}))
loss = CameraLoss(profile, teacher, "all", profile.distill.speed_dropout)
for rep in range(reps):
    for name, ds in (("teacher per draw", on_the_fly), ("labels before training", labelled)):
        torch.manual_seed(rep)
        student = to_train_layout(build_net("camera", profile).to(device))
        rate = _time_steps(student, lambda b: loss(student, b, image_space=False, train=True), ds, bs, batches, 1)
        print(json.dumps({"rep": rep, "distill step": name, "samples_per_s": round(rate, 1), "batches": batches,
                          "torch_threads": torch.get_num_threads()}), flush=True)
