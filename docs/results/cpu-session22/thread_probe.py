"""Privileged-stage step rate (real dataset, loader, loss, Adam) under one threading setup, for a longer window
than `lbc bench train`'s. Usage: [OMP_WAIT_POLICY=...] python thread_probe.py DATA STAGE WORKERS THREADS [BATCHES];
prints one JSON line. STAGE: privileged | distill."""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import torch

from lbc.bench.train_speed import _label_teacher
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.profiles import get_profile
from lbc.train.common import build_net, epoch_batches, make_loader, to_device, to_train_layout
from lbc.train.distill import CameraLoss
from lbc.train.privileged import privileged_loss

data, stage, workers, threads = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
batches = int(sys.argv[5]) if len(sys.argv) > 5 else 120
torch.set_num_threads(threads)
profile = get_profile("cpu")
episodes = load_episodes(data, profile)
torch.manual_seed(0)
if stage == "privileged":
    ds = DrivingFrames(episodes, profile, bev=True, rgb=False, need_future=True, augment_bev=True)
    net = to_train_layout(build_net("privileged", profile))
    loss_fn = lambda b: privileged_loss(net, b)
    bs = profile.privileged.batch_size
else:
    ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=False, augment_rgb=True,
                       side_view_share=profile.distill.side_view_share)
    teacher = to_train_layout(build_net("privileged", profile)).eval()
    bs = profile.distill.batch_size
    _label_teacher(teacher, ds, profile, bs, batches, workers)
    net = to_train_layout(build_net("camera", profile))
    loss = CameraLoss(profile, teacher, "all")
    loss_fn = lambda b: loss(net, b, image_space=False)
opt = torch.optim.Adam(net.parameters(), lr=1e-4)
loader = make_loader(ds, epoch_batches(len(ds), bs, 0, 1)[:batches + 5], workers)
n, start, cpu0 = 0, None, None
for i, batch in enumerate(loader):
    if i == 5:
        start, n, cpu0 = time.perf_counter(), 0, os.times()
    l = loss_fn(to_device(batch, torch.device("cpu"))).mean()
    opt.zero_grad(set_to_none=True)
    l.backward()
    opt.step()
    n += len(batch["speed"])
wall = time.perf_counter() - start
t = os.times()
print(json.dumps({"stage": stage, "workers": workers, "threads": threads, "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY"),
                  "batches": batches, "samples_per_s": round(n / wall, 1),
                  "main_cpu_s": round((t.user + t.system) - (cpu0.user + cpu0.system), 1), "wall_s": round(wall, 1)}))
