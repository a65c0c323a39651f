"""Why `lbc bench train` reported faster steps than the stages ran (session 20: distill 121 samples/s in the
benchmark, 77 in the stage): the same timing helper over a short window (the benchmark's 20 batches) and a long
one, with the loader in a worker process (the stages' default) and in the training process. Same process, same
data, alternating. Usage: python step_rate_probe.py DATA; prints JSON lines."""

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
from lbc.train.privileged import privileged_loss

data = Path(sys.argv[1])
LONG = 150
profile = get_profile("cpu")
device = pick_device()
episodes = load_episodes(data, profile)
bs = profile.distill.batch_size
cam_ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=False, augment_rgb=True, thin_waits=True,
                       side_view_share=profile.distill.side_view_share)
priv_ds = DrivingFrames(episodes, profile, bev=True, rgb=False, need_future=True, augment_bev=True)
torch.manual_seed(0)
teacher = to_train_layout(build_net("privileged", profile).to(device)).eval()
_label_teacher(teacher, cam_ds, profile, bs, LONG, workers=1)
loss = CameraLoss(profile, teacher, "all", profile.distill.speed_dropout)
for rep in range(2):
    for batches, workers in ((20, 1), (LONG, 1), (LONG, 0)):
        for stage in ("distill (labels)", "privileged"):
            torch.manual_seed(rep)
            if stage == "privileged":
                net = to_train_layout(build_net("privileged", profile).to(device))
                rate = _time_steps(net, lambda b: privileged_loss(net, b), priv_ds, bs, batches, workers)
            else:
                net = to_train_layout(build_net("camera", profile).to(device))
                rate = _time_steps(net, lambda b: loss(net, b, image_space=False, train=True), cam_ds, bs, batches,
                                   workers)
            print(json.dumps({"rep": rep, "stage": stage, "batches": batches, "loader_workers": workers,
                              "samples_per_s": round(rate, 1), "torch_threads": torch.get_num_threads()}), flush=True)
