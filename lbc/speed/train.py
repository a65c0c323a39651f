"""Training throughput (``lbc speed train``): samples/s of each stage's optimisation step with its real data loader,
the loader's own frames/s, and the views/s at which the camera stages' teacher labels their frames before
training, on a collected dataset."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from lbc.agents.checkpoints import build_net
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.profiles import Profile
from lbc.train import common
from lbc.train.common import (epoch_batches, make_loader, optimisation_step, pick_device, to_device, to_train_layout,
                              training_autocast)
from lbc.train.distill import CameraLoss
from lbc.train.privileged import privileged_loss
from lbc.train.teacher_labels import label_frames


WARMUP_BATCHES = 2  # untimed steps before ``_time_steps`` starts its clock


def _loader_batches(n: int, batch_size: int, batches: int) -> list[list[int]]:
    """The batches ``_time_loader`` reads from a dataset of ``n``."""
    return epoch_batches(n, batch_size, 0, 0)[:batches]


def _step_batches(n: int, batch_size: int, batches: int) -> list[list[int]]:
    """The batches ``_time_steps`` trains on (the warm-up first)."""
    return epoch_batches(n, batch_size, 0, 1)[:batches + WARMUP_BATCHES]


def _drawn_indices(n: int, batch_size: int, batches: int) -> np.ndarray:
    """The samples ``_time_loader`` and ``_time_steps`` draw from a dataset of ``n``."""
    drawn = _loader_batches(n, batch_size, batches) + _step_batches(n, batch_size, batches)
    return np.unique([i for b in drawn for i in b])


def _label_teacher(teacher, ds, profile: Profile, batch_size: int, batches: int, workers: int) -> float:
    """Give ``ds`` the teacher's labels of the samples the benchmark draws, as the camera stages do before
    training; returns the labelling's views/s."""
    pairs = ds.index.pairs[_drawn_indices(len(ds), batch_size, batches)]
    start = time.perf_counter()
    ds.teacher_labels, views = label_frames(teacher, ds.episodes, pairs, profile, side_views=ds.side_view_share > 0,
                                            workers=workers, progress=False)
    return views / (time.perf_counter() - start)


def _time_loader(ds, batch_size: int, batches: int, workers: int) -> float:
    loader = make_loader(ds, _loader_batches(len(ds), batch_size, batches), workers)
    start, n = time.perf_counter(), 0
    for batch in loader:
        n += len(batch["speed"])
    return n / (time.perf_counter() - start)


def _time_steps(net, loss_fn, ds, cfg, batches: int, workers: int) -> float:
    """Samples/s of ``batches`` optimisation steps at ``cfg``'s batch size and precision, loader included."""
    opt = torch.optim.Adam(net.parameters(), lr=1e-4)
    device = next(net.parameters()).device
    autocast = training_autocast(cfg, device)
    loader = make_loader(ds, _step_batches(len(ds), cfg.batch_size, batches), workers)
    n, start = 0, None
    for i, batch in enumerate(loader):
        if i == WARMUP_BATCHES:  # warm-up done
            start, n = time.perf_counter(), 0
        optimisation_step(opt, autocast, lambda: loss_fn(to_device(batch, device)))
        n += len(batch["speed"])
    return n / (time.perf_counter() - start)


def run_train_benchmark(profile: Profile, data: Path, batches: int = 20, workers: int = 1) -> list[dict]:
    """One record per stage: optimisation samples/s (loader included) and loader-only frames/s; distill's also
    the views/s of its teacher's labelling before training (``lbc.train.teacher_labels``)."""
    episodes = load_episodes(data, profile)
    device = pick_device()
    bs = profile.privileged.batch_size
    priv_ds = DrivingFrames(episodes, profile, bev=True, rgb=False, need_future=True, augment_bev=True)
    # the camera stages' datasets (side views at the stage's share; the teacher's labels given before training)
    side = profile.distill.side_view_share
    cam_ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=False, augment_rgb=True,
                           side_view_share=side)
    direct_ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=True, augment_rgb=True,
                              side_view_share=side)
    teacher = to_train_layout(build_net("privileged", profile).to(device)).eval()  # as the stages hold them
    records = []
    priv = to_train_layout(build_net("privileged", profile).to(device))
    records.append({"stage": "privileged", "samples_per_s": round(_time_steps(
        priv, lambda b: privileged_loss(priv, b), priv_ds, profile.privileged, batches, workers), 1),
        "loader_frames_per_s": round(_time_loader(priv_ds, bs, batches, workers), 1),
        "precision": profile.privileged.precision})
    bs_cam = profile.distill.batch_size
    labels_per_s = _label_teacher(teacher, cam_ds, profile, bs_cam, batches, workers)
    for stage, ds, loss in (("distill", cam_ds, CameraLoss(profile, teacher, "all")),
                            ("direct", direct_ds, CameraLoss(profile, None, "taken"))):
        cam = to_train_layout(build_net("camera", profile).to(device))
        records.append({"stage": stage, "samples_per_s": round(_time_steps(
            cam, lambda b: loss(cam, b, image_space=False), ds, profile.distill, batches, workers), 1),
            "loader_frames_per_s": round(_time_loader(ds, bs_cam, batches, workers), 1),
            "side_view_share": side, "precision": profile.distill.precision})
        if stage == "distill":  # its (and DAgger's) labelling before training
            records[-1]["teacher_label_views_per_s"] = round(labels_per_s, 1)
    layout = str(common.TRAIN_MEMORY_FORMAT).removeprefix("torch.")
    for r in records:
        r.update(profile=profile.name, device=str(device), loader_workers=workers,
                 torch_threads=torch.get_num_threads(), memory_format=layout)
    return records
