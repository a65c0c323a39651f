"""Run profiles: one frozen config per component, nested. ``paper`` = the paper's sizes (GPU);
``cpu`` = same geometry, lower resolution and slimmer backbones (sized for 2 CPU cores);
``smoke`` = seconds, for tests."""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass
from typing import Any

from lbc.errors import LbcError, choose
from lbc.sensors.bev_affine import MAX_ROTATION_DEG, MAX_SHIFT_M
from lbc.sensors.camera import CameraConfig


@dataclass(frozen=True)
class NetConfig:
    """A ResNet backbone + speed fusion + 3 up-convolutions + per-command heatmap heads."""

    backbone: str = "resnet18"  # resnet18 | resnet34
    width: int = 64  # base channels of the backbone (64 = torchvision's, ImageNet weights possible)
    in_channels: int = 7
    speed_channels: int = 128  # speed repeated over this many feature channels
    n_waypoints: int = 5
    n_commands: int = 4
    # "transpose": the paper's ConvTranspose(k3, s2) up-sampling; "resize": bilinear x2 + 3x3 conv, which
    # avoids the transposed convolution's checkerboard (heatmap mass only on every other row/column)
    upsample: str = "transpose"
    # output channels of the x2 up-sampling stages, 3 to 5 of them (the paper: 3); () = the paper's ratios of the
    # fused width (640 -> 256, 128, 64). The cpu nets widen them: with the ratios their heads read 16 channels, too
    # few to keep the commands' branches apart where a turn begins
    up_channels: tuple[int, ...] = ()


@dataclass(frozen=True)
class CollectConfig:
    episodes: int = 100
    max_frames: int = 2000  # an episode ends at arrival or after this many frames
    min_frames: int = 100  # shorter episodes are dropped (validation)
    traffic: str = "dense"
    town: str = "town01"
    weathers: str = "train"  # a weather split name or a comma-separated list
    min_route_m: float = 300.0
    max_route_m: float = 1000.0
    # also render each frame's camera from beside the expert (lbc/data/side_views.py): our autopilot drives
    # the lane centre exactly, so without them the camera stages never see a car off centre
    side_views: bool = True
    # the range the side views are drawn from, uniform: rotation about the ego (degrees) and lateral shift (metres);
    # by default the teacher's own BEV augmentation (+-5 deg, +-1 m), whose labels the teacher was trained on
    side_view_rotation_deg: float = MAX_ROTATION_DEG
    side_view_shift_m: float = MAX_SHIFT_M
    # also record the semantic classes of every camera image and side view (lbc/sensors/camera_labels.py), for the
    # camera stages' auxiliary segmentation loss (TrainConfig.seg_weight)
    seg_labels: bool = False


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 5
    batch_size: int = 32
    lr: float = 1e-4
    val_fraction: float = 0.05
    warmup_iters: int = 0  # distillation: iterations in image space first
    lr_schedule: str = "constant"  # or "cosine": decay to final_lr_fraction * lr over the stage
    final_lr_fraction: float = 0.02
    max_iters: int | None = None  # cap on optimisation steps (smoke)
    # junction passages (a junction's command while moving) are drawn this many times as often as other frames
    # (1 = the paper's uniform draws), in every stage (lbc/data/dataset.py: flagged_frame_weights; DAgger multiplies
    # them with its loss weights)
    junction_weight: float = 1.0
    # BEV stages (privileged, recover): the range of the random rotation (+- degrees) and lateral shift (+- metres)
    # applied to the map and its targets alike; the paper's 5 deg and 5 px (1 m at the BEV's 5 px / m) by default
    augment_rotation_deg: float = MAX_ROTATION_DEG
    augment_shift_m: float = MAX_SHIFT_M
    # camera stages: share of the draws that take a frame's side view (if it has one) instead of its own image
    side_view_share: float = 0.0
    # camera stages: share of the training draws whose speed input is replaced by 0 (standstill) while the teacher
    # keeps the true speed; a standing student then has to look at the image to tell a wait from a departure
    speed_dropout: float = 0.0
    # camera stages: weight of the auxiliary segmentation loss (cross-entropy of a training-only head on the decoder's
    # features against the images' semantic classes, which the data must record: CollectConfig.seg_labels); 0: none
    seg_weight: float = 0.0
    # "bf16": the training steps run the net under torch.autocast(bfloat16) (convolutions and the activations between
    # them in bfloat16, batch norm's statistics, the soft-argmax, the losses and the weights in float32), for CPUs with
    # AVX-512 BF16 and for GPUs; "fp32": plain float32, as the paper's code and every profile
    precision: str = "fp32"
    log_every: int = 50

    @property
    def bev_augment_range(self) -> tuple[float, float]:
        """(max rotation deg, max lateral shift m) of the BEV stages' augmentation."""
        return self.augment_rotation_deg, self.augment_shift_m


@dataclass(frozen=True)
class DaggerConfig:
    iterations: int = 20
    frames_per_iteration: int = 1000  # per training weather in the official code; total here
    epochs_per_iteration: int = 5
    buffer_frames: int = 200_000  # on-disk replay buffer bound
    drop_before_collision: int = 5
    traffic: str = "dense"


@dataclass(frozen=True)
class RecoverConfig:
    """On-policy recovery iterations for the teacher (our addition to the paper): the
    privileged agent drives, SUMO's autopilot takes over at random moments for ``takeover_s``; the frames
    whose next 2.5 s the autopilot drove are labelled with its trajectory, those the agent drove near its route
    with the route's centre line (lbc/train/recover.py); the teacher is fine-tuned on the expert data plus
    these frames. (CARLA's expert was a PID-driven car that wandered and corrected itself;
    SUMO's drives the lane centre exactly, so the expert data alone never shows a way back.)"""

    iterations: int = 3
    labelled_frames_per_iteration: int = 5000
    agent_s: tuple[float, float] = (2.0, 6.0)  # the agent drives a uniform random time in this range ...
    takeover_s: float = 4.0  # ... then the autopilot this long (frames of its first 1.5 s are labelled)
    train_steps_per_iteration: int = 1500
    recover_share: float = 0.5  # share of the training draws that come from the recovery frames
    lr: float = 2e-4
    traffic: str = "dense"
    buffer_frames: int = 200_000  # on-disk bound on the recovery episodes kept (all frames, labelled or not)


@dataclass(frozen=True)
class Profile:
    name: str
    bev_crop_px: int  # the 192x192 crop (38.4 m) resampled to this many pixels
    camera: CameraConfig
    privileged_net: NetConfig
    camera_net: NetConfig
    collect: CollectConfig
    privileged: TrainConfig
    distill: TrainConfig
    dagger: DaggerConfig
    recover: RecoverConfig = RecoverConfig()

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


PROFILES: dict[str, Profile] = {
    "paper": Profile(
        name="paper", bev_crop_px=192, camera=CameraConfig(width_px=384, height_px=160),
        privileged_net=NetConfig("resnet18", 64, 7, 128), camera_net=NetConfig("resnet34", 64, 3, 128),
        collect=CollectConfig(episodes=100, max_frames=2000),
        privileged=TrainConfig(epochs=5, batch_size=128, lr=1e-4),
        distill=TrainConfig(epochs=5, batch_size=96, lr=1e-4, warmup_iters=1000, side_view_share=0.5),
        dagger=DaggerConfig(),
    ),
    "cpu": Profile(
        name="cpu", bev_crop_px=96, camera=CameraConfig(width_px=192, height_px=96),
        privileged_net=NetConfig("resnet18", 16, 7, 32, upsample="resize", up_channels=(64, 64, 32)),
        camera_net=NetConfig("resnet18", 16, 3, 32, upsample="resize", up_channels=(64, 64, 32)),
        # town01 and 4 generated training towns, the episodes taking them in turn (docs/RESULTS.md, "Training towns");
        # side views from +-10 deg, +-2 m (twice the paper's augmentation range), as wide as the teacher's
        # augmentation; the images' classes for the camera stages' segmentation loss
        collect=CollectConfig(episodes=80, max_frames=800, min_frames=100,
                              town="town01,gen:train:0,gen:train:1,gen:train:2,gen:train:3",
                              side_view_rotation_deg=10.0, side_view_shift_m=2.0, seg_labels=True),
        # the teacher's augmentation as wide as the side views (+-10 deg, +-2 m; the paper's +-5 deg, +-1 m), so that
        # its labels on a side view point back to the lane
        privileged=TrainConfig(epochs=3, batch_size=32, lr=1e-3, lr_schedule="cosine", junction_weight=2.0,
                               augment_rotation_deg=10.0, augment_shift_m=2.0),
        distill=TrainConfig(epochs=2, batch_size=32, lr=5e-4, warmup_iters=300, lr_schedule="cosine",
                            side_view_share=0.5, speed_dropout=0.25, seg_weight=0.05),
        # four DAgger iterations of one epoch each
        dagger=DaggerConfig(iterations=4, frames_per_iteration=2000, epochs_per_iteration=1, buffer_frames=20_000),
        # no recovery stage: the privileged net teaches
        recover=RecoverConfig(iterations=0),
    ),
    "smoke": Profile(
        name="smoke", bev_crop_px=48, camera=CameraConfig(width_px=96, height_px=64),
        privileged_net=NetConfig("resnet18", 8, 7, 8), camera_net=NetConfig("resnet18", 8, 3, 8),
        collect=CollectConfig(episodes=2, max_frames=60, min_frames=40, traffic="regular", town="town02",
                              min_route_m=80.0, max_route_m=400.0),
        privileged=TrainConfig(epochs=1, batch_size=8, lr=1e-3, max_iters=4, log_every=1),
        distill=TrainConfig(epochs=1, batch_size=8, lr=1e-3, warmup_iters=2, max_iters=4, log_every=1,
                            side_view_share=0.5, speed_dropout=0.25),
        dagger=DaggerConfig(iterations=1, frames_per_iteration=30, epochs_per_iteration=1, buffer_frames=200,
                            traffic="regular"),
        recover=RecoverConfig(iterations=1, labelled_frames_per_iteration=10, agent_s=(1.0, 2.0), takeover_s=3.0,
                              train_steps_per_iteration=3, traffic="regular", buffer_frames=2000),
    ),
}


def config_from_dict(cls: type, values: Any, where: str, fix: str) -> Any:
    """Rebuild the (nested) config dataclass ``cls`` from ``to_dict`` output. A record that is no dict, lacks a field
    of ``cls`` or has one ``cls`` does not know is one clear error naming ``where`` and what to do (``fix``)."""
    if not isinstance(values, dict):
        raise LbcError(f"{where} holds an unreadable {cls.__name__} record ({values!r}); {fix}")
    names = [f.name for f in dataclasses.fields(cls)]
    missing = [name for name in names if name not in values]
    unknown = [str(key) for key in values if key not in names]
    if missing or unknown:
        problems = ([f"lacks {', '.join(missing)}"] if missing else []) + \
            ([f"has unknown fields {', '.join(unknown)}"] if unknown else [])
        raise LbcError(f"{where} holds a {cls.__name__} record that {' and '.join(problems)}; {fix}")
    hints = typing.get_type_hints(cls)
    return cls(**{key: config_from_dict(hints[key], value, where, fix) if dataclasses.is_dataclass(hints[key])
                  else value for key, value in values.items()})


def config_difference(theirs: Any, ours: Any) -> str:
    """The fields where two configs of one dataclass differ, as ``name theirs (this profile: ours)``, comma
    separated; empty when they agree."""
    return ", ".join(f"{f.name} {getattr(theirs, f.name)!r} (this profile: {getattr(ours, f.name)!r})"
                     for f in dataclasses.fields(theirs) if getattr(theirs, f.name) != getattr(ours, f.name))


def get_profile(name: str) -> Profile:
    """The named profile, or one clear error listing the valid names."""
    return PROFILES[choose("profile", name, tuple(PROFILES))]
