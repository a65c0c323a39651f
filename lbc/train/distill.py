"""Stage 2, ``lbc train distill``: the camera net imitates the frozen privileged net on the expert
frames (white-box: L1 in the BEV-crop frame on all four branches, ``branches="taken"`` for the
ablation). ``lbc train direct`` (the baseline) is the same loop with the expert's own future
positions as targets on the taken branch. The first ``warmup_iters`` steps fit in image space."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
import torch
import torch.nn.functional as F

from lbc.agents.control import CAMERA_CONTROLLER, gap_speed_mps
from lbc.agents.models import select_branch
from lbc.agents.projection import GroundProjection, crop_norm_to_ego, ego_to_crop_norm
from lbc.data.dataset import DrivingFrames, flagged_frame_weights, load_episodes, split_by_episode
from lbc.errors import LbcError, choose
from lbc.profiles import Profile
from lbc.train.common import (build_net, fit, load_checkpoint, load_init, model_payload, net_from_checkpoint,
                              pick_device, prepare_out, save_checkpoint, seed_everything, tensorboard,
                              to_train_layout)
from lbc.train.privileged import mean_loss
from lbc.train.losses import waypoint_l1
from lbc.train.teacher_labels import (FEATURE_TARGETS, FEATURES_FILE, LABELS_FILE, feature_size, features_key,
                                      label_frames, labels_key, load_labels, save_labels)

BRANCH_MODES = ("all", "taken")


def load_teacher(path: Path, profile: Profile, device: torch.device) -> torch.nn.Module:
    """The frozen privileged net of ``path``; it must come from the same profile."""
    payload = load_checkpoint(path, "privileged")
    if payload["profile"] != profile.name:
        raise LbcError(f"teacher {str(path)!r} was trained with profile {payload['profile']!r}, not {profile.name!r}")
    net, _ = net_from_checkpoint(payload)
    for p in net.parameters():
        p.requires_grad_(False)
    return to_train_layout(net.to(device)).eval()


class CameraLoss:
    """Loss of the camera net for a batch, against teacher branches or expert waypoints."""

    def __init__(self, profile: Profile, teacher: torch.nn.Module | None, branches: str, speed_dropout: float = 0.0,
                 lateral_weight: float = 1.0, feature_weight: float = 0.0, feature_scale: float = 1.0,
                 brake_weight: float = 0.0):
        if not 0.0 <= speed_dropout < 1.0:
            raise LbcError(f"speed_dropout must be within [0, 1), got {speed_dropout}")
        if not lateral_weight > 0.0:
            raise LbcError(f"lateral_weight must be positive, got {lateral_weight}")
        self.lateral_weight = lateral_weight
        self.feature_weight, self.feature_scale = feature_weight, feature_scale
        self.brake_weight = brake_weight
        self.proj = GroundProjection.for_net(profile.camera, profile.camera_net)
        self.teacher = teacher
        self.branches = branches
        self.speed_dropout = speed_dropout

    def targets_crop(self, batch) -> torch.Tensor:
        """(B, C, K, 2) teacher branches, or (B, K, 2) expert waypoints, in the crop frame."""
        if "teacher" in batch:  # labelled before training (lbc.train.teacher_labels)
            return batch["teacher"]
        if self.teacher is not None:
            with torch.no_grad():
                return self.teacher(batch["bev"], batch["speed"])
        return ego_to_crop_norm(batch["target_ego"])

    def student_speed(self, speed: torch.Tensor, train: bool) -> torch.Tensor:
        """The speed the student is given: in training, 0 for a ``speed_dropout`` share of the samples."""
        if not train or self.speed_dropout == 0.0:
            return speed
        return torch.where(torch.rand(speed.shape, device=speed.device) < self.speed_dropout, 0.0, speed)

    def __call__(self, student: torch.nn.Module, batch, image_space: bool, train: bool = False) -> torch.Tensor:
        # (B, C, K, 2) image frame, and the feature head's output
        pred, features, brake = student.forward_heads(batch["rgb"], self.student_speed(batch["speed"], train))
        target = self.targets_crop(batch)
        if self.teacher is None or self.branches == "taken":
            pred = select_branch(pred, batch["command"])
            if brake is not None:
                brake = select_branch(brake, batch["command"])
            if target.dim() == 4:
                target = select_branch(target, batch["command"])
        if image_space:  # warm-up: targets projected into the image
            loss = waypoint_l1(pred, self.proj.ego_to_image_norm(crop_norm_to_ego(target)), self.lateral_weight)
        else:
            loss = waypoint_l1(ego_to_crop_norm(self.proj.image_norm_to_ego(pred)), target, self.lateral_weight)
        if self.feature_weight and "teacher_features" in batch:  # training draws only: validation is the L1 alone
            loss = loss + self.feature_weight * feature_loss(features, batch["teacher_features"], self.feature_scale)
        if self.brake_weight and train:  # training draws only: validation is the L1 alone
            loss = loss + self.brake_weight * brake_loss(brake, target)
        return loss


def stop_labels(target_crop: torch.Tensor) -> torch.Tensor:
    """1.0 where a branch's waypoints (crop frame, (..., K, 2)) ask the camera controller to brake (their gap speed
    below its ``brake_below_mps``), else 0.0: the brake head's targets, shape (...)."""
    speed = gap_speed_mps(crop_norm_to_ego(target_crop.float()))
    return (speed < CAMERA_CONTROLLER.brake_below_mps).float()


def brake_loss(logits: torch.Tensor, target_crop: torch.Tensor) -> torch.Tensor:
    """Per sample, the brake head's binary cross-entropy against :func:`stop_labels` of the targets, averaged over
    the branches fitted (``logits`` (B, C) with targets (B, C, K, 2), or (B,) with (B, K, 2))."""
    bce = F.binary_cross_entropy_with_logits(logits.float(), stop_labels(target_crop), reduction="none")
    return bce.reshape(bce.shape[0], -1).mean(dim=1)


def feature_loss(pred: torch.Tensor, target: torch.Tensor, scale: float) -> torch.Tensor:
    """Per sample, the mean squared error of the feature head against the teacher's features over ``scale`` (their
    mean square over the training frames, so the term starts near 1 whatever the teacher's feature magnitudes)."""
    return (pred.float() - target).pow(2).mean(dim=1) / scale


def mean_square(features: Sequence[np.ndarray]) -> float:
    """Mean square of the labelled rows (those not NaN) of per-episode teacher features (``feature_loss``'s scale)."""
    total, n = 0.0, 0
    for arr in features:
        rows = arr[~np.isnan(arr[..., 0])].astype(np.float64)
        total, n = total + float((rows ** 2).sum()), n + rows.size
    if not n or total <= 0:
        raise LbcError("the teacher's features are all zero or missing: the feature loss has nothing to fit")
    return total / n


def check_heads(profile: Profile) -> None:
    """One clear error where the profile's feature or brake loss and the camera net's heads do not fit together."""
    cfg = profile.distill
    if cfg.brake_weight < 0:
        raise LbcError(f"brake_weight must not be negative, got {cfg.brake_weight}")
    if cfg.brake_weight and not profile.camera_net.brake_head:
        raise LbcError(f"brake_weight {cfg.brake_weight} needs a camera net with a brake head (brake_head = True); "
                       "this profile's has none")
    if cfg.feature_weight < 0:
        raise LbcError(f"feature_weight must not be negative, got {cfg.feature_weight}")
    choose("feature_target", cfg.feature_target, FEATURE_TARGETS)
    if cfg.feature_weight and profile.camera_net.feature_head != (size := feature_size(profile)):
        raise LbcError(f"feature_weight {cfg.feature_weight} needs the camera net's feature_head = {size} (the size "
                       f"of feature_target {cfg.feature_target!r}), this profile has {profile.camera_net.feature_head}")


def train_camera(profile: Profile, data: Path, out: Path, *, teacher_path: Path | None, branches: str = "all",
                 init: Path | None = None, seed: int = 0, workers: int = 1, progress: bool = True) -> dict:
    """Distillation (``teacher_path`` given) or the direct baseline (``teacher_path`` None)."""
    branches = choose("branch mode", branches, BRANCH_MODES)
    stage = "distill" if teacher_path is not None else "direct"
    cfg = profile.distill
    check_heads(profile)
    config = {"stage": stage, "profile": profile.to_dict(), "data": str(data), "teacher": str(teacher_path),
              "branches": branches if teacher_path else "taken", "init": str(init), "seed": seed}
    resume = prepare_out(out, config)
    seed_everything(seed)
    device = pick_device()
    teacher = load_teacher(teacher_path, profile, device) if teacher_path is not None else None
    expert = teacher is None
    episodes = load_episodes(data, profile)
    train_eps, val_eps = split_by_episode(episodes, cfg.val_fraction, seed)
    kw = dict(rgb=True, need_future=expert, thin_waits=True)  # long waits thinned as for the teacher
    train_ds = DrivingFrames(train_eps, profile, bev=False, augment_rgb=True, seed=seed,
                             side_view_share=cfg.side_view_share, **kw)
    val_ds = DrivingFrames(val_eps, profile, bev=not expert, **kw)
    student = build_net("camera", profile).to(device)
    if init is not None:
        load_init(student, init, "camera", profile.camera)
    feature_scale = 1.0
    if teacher is not None:  # the frozen teacher labels each training frame and view once (kept for a resume, DAgger)
        key, labels_path = labels_key(teacher_path, data, profile), Path(out) / LABELS_FILE
        known = load_labels(labels_path, key)
        features_id = features_key(teacher_path, data, profile)
        features = load_labels(Path(out) / FEATURES_FILE, features_id) if cfg.feature_weight else None
        train_ds.teacher_labels, computed = label_frames(teacher, train_eps, train_ds.index.pairs, profile,
                                                         side_views=cfg.side_view_share > 0, known=known,
                                                         workers=workers, progress=progress, features=features)
        if computed:
            save_labels(labels_path, known, key)
            if features is not None:
                save_labels(Path(out) / FEATURES_FILE, features, features_id)
        if features is not None:
            train_ds.teacher_features = [features[ep.path.name] for ep in train_eps]
            feature_scale = mean_square(train_ds.teacher_features)
    opt = torch.optim.Adam(student.parameters(), lr=cfg.lr)
    loss_fn = CameraLoss(profile, teacher, branches, cfg.speed_dropout, cfg.lateral_weight,
                         cfg.feature_weight if teacher is not None else 0.0, feature_scale, cfg.brake_weight)
    warmup = 0 if init is not None else cfg.warmup_iters
    log = tensorboard(out)

    def publish(val_loss: float, step: int) -> None:
        save_checkpoint(Path(out) / "model.pt", model_payload("camera", profile, student, stage,
                                                               {"val_loss": val_loss, "step": step,
                                                                "branches": config["branches"]}))

    result = fit(student, opt, train_ds, cfg, seed=seed, workers=workers, progress=progress, desc=stage,
                 weights=flagged_frame_weights(train_ds, cfg),
                 sample_loss=lambda batch, step: loss_fn(student, batch, image_space=step < warmup, train=True),
                 validate=lambda: mean_loss(student, lambda b: loss_fn(student, b, image_space=False), val_ds,
                                            cfg.batch_size),
                 publish=publish, log=log, state_path=Path(out) / "last.pt", resume=resume,
                 log_tag=lambda step: "train/loss_image" if step < warmup else "train/loss")
    log.close()
    return {"stage": stage, **result, "checkpoint": str(Path(out) / "model.pt")}
