"""Stage 2, ``lbc train distill``: the camera net imitates the frozen privileged net on the expert
frames (white-box: L1 in the BEV-crop frame on all four branches, ``branches="taken"`` for the
ablation). ``lbc train direct`` (the baseline) is the same loop with the expert's own future
positions as targets on the taken branch. The first ``warmup_iters`` steps fit in image space."""

from __future__ import annotations

from pathlib import Path

import torch

from lbc.agents.checkpoints import build_net, load_checkpoint, load_init, model_payload, net_from_checkpoint
from lbc.agents.models import select_branch
from lbc.agents.projection import GroundProjection, crop_norm_to_ego, ego_to_crop_norm
from lbc.data.dataset import DrivingFrames, flagged_frame_weights, load_episodes, split_by_episode
from lbc.errors import LbcError, choose
from lbc.profiles import Profile
from lbc.train.common import fit, pick_device, prepare_out, save_on_main, seed_everything, tensorboard, to_train_layout
from lbc.train.distributed import is_main
from lbc.train.losses import waypoint_l1
from lbc.train.privileged import mean_loss
from lbc.train.segmentation import seg_head_state, segmentation_loss, with_segmentation
from lbc.train.teacher_labels import LABELS_FILE, label_frames, labels_key, load_labels, save_labels

BRANCH_MODES = ("all", "taken")


def load_teacher(path: Path, profile: Profile, device: torch.device) -> torch.nn.Module:
    """The frozen privileged net of ``path``; it must come from the same profile."""
    payload = load_checkpoint(path, "privileged")
    if payload["profile"] != profile.name:
        raise LbcError(f"teacher {str(path)!r} was trained with profile {payload['profile']!r}, not {profile.name!r}")
    return teacher_from_payload(payload, device)


def teacher_from_payload(payload: dict, device: torch.device) -> torch.nn.Module:
    """The frozen privileged net of a loaded checkpoint."""
    net, _ = net_from_checkpoint(payload)
    for p in net.parameters():
        p.requires_grad_(False)
    return to_train_layout(net.to(device)).eval()


class CameraLoss:
    """Loss of the camera net for a batch, against teacher branches or expert waypoints."""

    def __init__(self, profile: Profile, teacher: torch.nn.Module | None, branches: str, speed_dropout: float = 0.0,
                 seg_weight: float = 0.0):
        if not 0.0 <= speed_dropout < 1.0:
            raise LbcError(f"speed_dropout must be within [0, 1), got {speed_dropout}")
        self.proj = GroundProjection(profile.camera)
        self.teacher = teacher
        self.branches = branches
        self.speed_dropout = speed_dropout
        self.seg_weight = seg_weight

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
        out = student(batch["rgb"], self.student_speed(batch["speed"], train))  # (B, C, K, 2) image frame
        pred, seg_logits = out if isinstance(out, tuple) else (out, None)  # a net with its segmentation head
        loss = self._waypoint_loss(pred, batch, image_space)
        if seg_logits is not None and self.seg_weight > 0:
            loss = loss + self.seg_weight * segmentation_loss(seg_logits, batch["seg"])
        return loss

    def _waypoint_loss(self, pred: torch.Tensor, batch, image_space: bool) -> torch.Tensor:
        target = self.targets_crop(batch)
        if self.teacher is None or self.branches == "taken":
            pred = select_branch(pred, batch["command"])
            if target.dim() == 4:
                target = select_branch(target, batch["command"])
        if image_space:  # warm-up: targets projected into the image
            return waypoint_l1(pred, self.proj.ego_to_image_norm(crop_norm_to_ego(target)))
        return waypoint_l1(ego_to_crop_norm(self.proj.image_norm_to_ego(pred)), target)


def train_camera(profile: Profile, data: Path, out: Path, *, teacher_path: Path | None, branches: str = "all",
                 init: Path | None = None, seed: int = 0, workers: int = 1, progress: bool = True) -> dict:
    """Distillation (``teacher_path`` given) or the direct baseline (``teacher_path`` None)."""
    branches = choose("branch mode", branches, BRANCH_MODES)
    stage = "distill" if teacher_path is not None else "direct"
    cfg = profile.distill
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
                             side_view_share=cfg.side_view_share, seg=cfg.seg_weight > 0, **kw)
    val_ds = DrivingFrames(val_eps, profile, bev=not expert, **kw)
    student = build_net("camera", profile).to(device)
    started = load_init(student, init, "camera", profile.camera) if init is not None else None
    trained = with_segmentation(student, cfg.seg_weight, started)  # the student, or it with its segmentation head
    if teacher is not None:  # the frozen teacher labels each training frame and view once (kept for a resume, DAgger)
        key, labels_path = labels_key(teacher_path, data, profile), Path(out) / LABELS_FILE
        known = load_labels(labels_path, key)
        train_ds.teacher_labels, computed = label_frames(teacher, train_eps, train_ds.index.pairs, profile,
                                                         side_views=cfg.side_view_share > 0, known=known,
                                                         workers=workers, progress=progress)
        if computed and is_main():
            save_labels(labels_path, known, key)
    opt = torch.optim.Adam(trained.parameters(), lr=cfg.lr)
    loss_fn = CameraLoss(profile, teacher, branches, cfg.speed_dropout, cfg.seg_weight)
    warmup = 0 if init is not None else cfg.warmup_iters
    log = tensorboard(out)

    def publish(val_loss: float, step: int) -> None:
        save_on_main(Path(out) / "model.pt", model_payload("camera", profile, student, stage,
                                                           {"val_loss": val_loss, "step": step,
                                                            "branches": config["branches"],
                                                            **seg_head_state(trained)}))

    result = fit(trained, opt, train_ds, cfg, seed=seed, workers=workers, progress=progress, desc=stage,
                 weights=flagged_frame_weights(train_ds, cfg),
                 sample_loss=lambda model, batch, step: loss_fn(model, batch, image_space=step < warmup, train=True),
                 validate=lambda: mean_loss(student, lambda b: loss_fn(student, b, image_space=False), val_ds,
                                            cfg.batch_size),
                 publish=publish, log=log, state_path=Path(out) / "last.pt", resume=resume,
                 log_tag=lambda step: "train/loss_image" if step < warmup else "train/loss")
    log.close()
    return {"stage": stage, **result, "checkpoint": str(Path(out) / "model.pt")}
