"""Run profiles: one frozen config per component, nested. ``paper`` = the paper's sizes (GPU);
``cpu`` = same geometry, lower resolution and slimmer backbones (sized for 2 CPU cores; collect -> privileged ->
distill -> DAgger took 53 min on session 22's machine and 87 min on session 21's, the issue asks 1 h: docs/RESULTS.md);
``smoke`` = seconds, for tests."""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass
from typing import Any

from lbc.data.augment import MAX_ROTATION_DEG, MAX_SHIFT_M
from lbc.errors import LbcError, choose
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
    # avoids the transposed convolution's checkerboard (heatmap mass only on every other row/column, which
    # saturated soft-argmax channels of the small cpu nets onto the wrong row; see docs/RESULTS.md)
    upsample: str = "transpose"
    # False: the net does not see the ego's speed (its speed channels hold zeros), an option against the
    # inertia of behaviour cloning; on the cpu privileged net it traded stuck episodes for off-road ones
    # (docs/RESULTS.md), so the profiles keep the paper's speed input
    speed_input: bool = True
    # output channels of the x2 up-sampling stages, 3 to 5 of them (the paper: 3; a 4th, heatmaps at half the
    # input's resolution, did not lower the cpu camera net's distillation error: docs/RESULTS.md, session 17);
    # () = the paper's ratios of the fused width (640 -> 256, 128, 64). The cpu nets widen them: with the ratios
    # their heads read 16 channels, too few to keep the commands' branches apart where a turn begins
    up_channels: tuple[int, ...] = ()
    # camera net only: images stacked along the channels, the current one and ``frames - 1`` earlier ones, each
    # ``frame_gap`` control steps (0.1 s) before the next (1 = the paper's single image; our addition: the teacher's
    # BEV shows where pedestrians walk, one image does not). Two images 0.3 s apart came closer to the cpu teacher
    # offline but drove 9 / 50 after one DAgger iteration against the single image's 18 (docs/RESULTS.md, session 18)
    frames: int = 1
    frame_gap: int = 3
    # camera net only: what the ground projection's virtual camera stands LBC's 4 m behind. "ego": the car's origin,
    # as the official code reads the offset (forward = depth from the camera - 4), so a standing car's waypoints
    # project 4 m ahead of the camera, inside the image. "mount": the camera, lbc's reading until session 26, which
    # put a standing car's waypoints below the bottom of the cpu profile's image; checkpoints written before the
    # field keep it. A cpu chain with "ego" fit its teacher better offline but drove 26 / 50 against 28-29, so the
    # profiles keep "mount" (docs/RESULTS.md, session 26)
    projection_offset_from: str = "mount"
    # camera net only: output size of a linear head on the backbone's features (pooled to ``FEATURE_GRID``) that
    # training fits to the frozen teacher's backbone features of the same frame (``TrainConfig.feature_weight``; our
    # addition, the feature loss of Roach, Zhang et al. 2021); 0 = none, the paper's net. It must equal the teacher's
    # flattened backbone output (its width * 8 * (BEV crop / 32) ** 2), or 2 * 12 * 12 for ``feature_target``
    # "bev_agents"; driving never reads it. No profile has one: on the cpu chain neither target drove better than the
    # waypoints alone (docs/RESULTS.md, session 32)
    feature_head: int = 0
    # camera net only: a brake head (our addition, after LAV's and TCP's brake predictions): from the backbone's
    # features (pooled to ``FEATURE_GRID``) and the speed, one stop logit per command, fitted to whether the teacher's
    # waypoints of that branch ask the controller to brake (``TrainConfig.brake_weight``); the camera agent brakes
    # where the commanded branch's stop probability exceeds ``ControllerConfig.brake_head_threshold``. A stop the
    # waypoint L1 barely weighs (a few centimetres of waypoint gap in a handful of frames) is a full-sized error here.
    # No profile has one: the cpu recipe with it (brake_weight 0.1) drove 23 / 50 against 35, 22 with the head ignored
    # (its waypoints, trained beside it, drove worse; docs/RESULTS.md, session 35)
    brake_head: bool = False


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
    # share of the episodes whose random route asks STRAIGHT at a junction within its first ``straight_within_m``
    # (our addition; 0 = the official collector's plain random routes). An episode ends after ``max_frames``,
    # half-way along most routes, and a STRAIGHT passage is short: plain routes gave the cpu teacher 24 STRAIGHT
    # passages against 66 LEFT and 71 RIGHT, and it turned left at T-junctions asked STRAIGHT. Share 0.3 gave 41
    # STRAIGHT against 53 LEFT and a teacher without wrong ways that stood and hit cars more: not adopted
    # (docs/RESULTS.md, session 14)
    straight_route_share: float = 0.0
    straight_within_m: float = 250.0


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
    # (1 = the paper's uniform draws); this and the next three weights act in every stage (lbc/data/dataset.py:
    # flagged_frame_weights; DAgger multiplies them with its loss weights) and multiply with each other
    junction_weight: float = 1.0
    # frames where the expert slows down (``lbc/data/dataset.py: slowing_frames``) are drawn this many times as often
    slowing_weight: float = 1.0
    # frames where the expert moves with a pedestrian on its path ahead (``lbc/data/dataset.py: pedestrian_frames``)
    # are drawn this many times as often
    pedestrian_weight: float = 1.0
    # STRAIGHT passages while moving (``lbc/data/dataset.py: straight_frames``) are drawn this many times as often
    straight_weight: float = 1.0
    # BEV stages (privileged, recover): the range of the random rotation (+- degrees) and lateral shift (+- metres)
    # applied to the map and its targets alike; the paper's 5 deg and 5 px (1 m at the BEV's 5 px / m) by default
    augment_rotation_deg: float = MAX_ROTATION_DEG
    augment_shift_m: float = MAX_SHIFT_M
    # camera stages: share of the draws that take a frame's side view (if it has one) instead of its own image
    side_view_share: float = 0.0
    # camera stages: share of the training draws whose speed input is replaced by 0 (standstill) while the teacher
    # keeps the true speed; a standing student then has to look at the image to tell a wait from a departure
    speed_dropout: float = 0.0
    # camera stages: weight of the waypoints' cross-track part in the L1 (the crop frame's columns) against the
    # along-track part's 1 (1 = the paper's plain L1). Across 11 cpu students the far waypoints' cross error tracked
    # the closed loop's success, the overall error less; a 5th DAgger iteration of the shipped student with 2 left the
    # road once in 50 episodes (32 / 50 against 31; docs/RESULTS.md, session 18), no profile uses it yet
    lateral_weight: float = 1.0
    # camera stages: weight of the feature loss (the mean squared error between the camera net's ``feature_head`` and
    # the teacher's backbone features of the frame's view, divided by their mean square) added to the waypoint L1;
    # 0 = the paper's waypoint loss alone. Validation reports the waypoint L1 alone. With 0.05 the cpu students came
    # closer to the teacher offline (validation L1 after DAgger 0.0239 and 0.0228 against 0.0251) and drove 34 and
    # 32 / 50 against 35 (docs/RESULTS.md, session 32)
    feature_weight: float = 0.0
    # what the feature head fits: "teacher" = the teacher's flattened backbone features (the feature loss above),
    # "bev_agents" = where the view's BEV has vehicles and pedestrians, max-pooled to a 12 x 12 grid (an auxiliary
    # task: the camera net says where the agents stand on the ground around it)
    feature_target: str = "teacher"
    # camera stages: weight of the brake head's binary cross-entropy (mean over the branches fitted) added to the
    # waypoint L1 in the training draws (0 = none, the paper's loss); needs ``NetConfig.brake_head``. In DAgger the
    # term enters each frame's loss, so the loss-weighted resampling draws the frames whose stop the student misses
    brake_weight: float = 0.0
    # the stage publishes the uniform average of its weights (and batch-norm statistics) after every step of its last
    # ``average_last_epochs`` epochs (0 = its last weights, as the paper's code; our addition). On two trainings of the
    # cpu teacher, 1 drove 59 / 75 against their own weights' 53 and 58 (docs/RESULTS.md, session 22): within the
    # draw any small change of the weights makes, so no profile uses it
    average_last_epochs: int = 0
    # "bf16": the training steps run the net under torch.autocast(bfloat16): convolutions and the activations between
    # them in bfloat16 (batch norm's statistics float32), the soft-argmax and the losses in float32, the weights float32
    # (our addition, for CPUs with AVX-512 BF16 and for GPUs). "fp32" = plain float32, as the paper's code and every
    # profile: in the cpu profile's camera stages bf16 ran 1.1-1.2x the samples/s, fit the teacher worse and drove
    # 27 / 50 against float32's 32-35 (docs/RESULTS.md, session 30)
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
    # Our additions (None = as the official code): a rollout episode ends after this many frames and the next one
    # starts on a new route (more places per iteration than one long route) ...
    max_episode_frames: int | None = None
    # ... this share of the training draws comes from the on-policy buffer (else uniform over expert + buffer
    # frames; each group's loss-weighted resampling kept) ...
    buffer_share: float | None = None
    # ... an iteration trains on this many draws instead of ``epochs_per_iteration`` passes over all frames ...
    samples_per_iteration: int | None = None
    # ... and rollout routes are "random" (the official way), "rare_passages": each route enters, within its
    # first ``rare_within_m``, one of the junction passages that the expert data and the buffer drove least
    # (lbc.data.coverage), so the student is labelled where the data leaves it alone, or "turns"
    rollout_routes: str = "random"
    rare_within_m: float = 250.0
    # ("turns": each route turns LEFT or RIGHT at a junction within its first ``turn_within_m``, so that rollout
    # episodes cut short by ``max_episode_frames`` spend their frames in the turns, where the students' pedestrian
    # collisions are: docs/RESULTS.md, sessions 25-34)
    turn_within_m: float = 100.0  # town01: a random route's first junction lies 66-166 m in (5-95 %), 75 % turn there
    # ... and the student's share p of the rollout's control is this constant instead of the paper's schedule
    # (None; 0.5 rising to 0.57 over the cpu profile's four iterations); 1.0 = the student drives every frame, and
    # reaches the states its own mistakes lead to, which the teacher's brakes on half the frames keep it from
    student_share: float | None = None
    # ... and the rollout's control is mixed per "frame" (the paper: each frame's applied control is the student's
    # with probability p) or per "segment": the student and the teacher take turns at the wheel for stretches of
    # random length, the student's ``student_segment_s`` long on average (the teacher's set so that the student
    # still drives a share p of the time), so the student alone reaches the places where it would stop for good
    # (per-frame mixing keeps the car rolling past them) and the teacher labels it standing there
    mixing: str = "frame"
    student_segment_s: float = 8.0
    # ... and the frames where the expert's pedestrian guard (lbc.sim.autopilot), read on the student's own state,
    # sees a pedestrian in the route's path ahead are labelled a stop on the commanded branch (every waypoint at
    # the car) instead of the teacher's waypoints there, which stop 1-1.5 s before such a contact (docs/RESULTS.md,
    # sessions 28 and 33); the other branches keep the teacher's
    pedestrian_stop_labels: bool = False


@dataclass(frozen=True)
class RecoverConfig:
    """On-policy recovery iterations for the teacher (our addition to the paper, see docs/RESULTS.md): the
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
        # side views from +-10 deg, +-2 m (twice the teacher's augmentation range; its labels still point back to the
        # lane from 2 m): the student of this profile's distillation and DAgger on them completed 35 / 50 acceptance
        # episodes, the students of the default range 26-32 / 50 on the same teacher and routes (sessions 23-26);
        # held-out seeds 2-3: docs/RESULTS.md, session 27
        collect=CollectConfig(episodes=80, max_frames=800, min_frames=100, side_view_rotation_deg=10.0,
                              side_view_shift_m=2.0),
        # the teacher's augmentation as wide as the side views (+-10 deg, +-2 m; the paper's +-5 deg, +-1 m): the
        # teacher of the paper's range put its waypoints up to 0.7-1.4 m off the lane on views 2 m beside it, so it
        # taught its student half a way back; this one 0.05-0.27 m. Its chain on session 37's data: teacher 71 / 75,
        # student 42 / 50 and 41 / 50 on held-out seeds (with the camera controller's RIGHT kp 1.0; the paper's range
        # on that data: 67 / 75 and 23 / 50; docs/RESULTS.md, session 38)
        privileged=TrainConfig(epochs=3, batch_size=32, lr=1e-3, lr_schedule="cosine", junction_weight=2.0,
                               augment_rotation_deg=10.0, augment_shift_m=2.0),
        distill=TrainConfig(epochs=2, batch_size=32, lr=5e-4, warmup_iters=300, lr_schedule="cosine",
                            side_view_share=0.5, speed_dropout=0.25),
        # four DAgger iterations (about 10 min each alone on session 21's machine, 6.4 on session 22's): on the
        # session-12 teacher's student 8 / 50 routes after distillation, then 18 / 26 / 31 of 50 after 1 / 3 / 4
        # iterations (docs/RESULTS.md, session 14; session 5's second iteration on an older student, 15 / 50 against
        # 17 / 50, had suggested one)
        dagger=DaggerConfig(iterations=4, frames_per_iteration=2000, epochs_per_iteration=1, buffer_frames=20_000),
        # no recovery stage: the teacher of sessions 4-5 (19 / 25 routes) was trained without it, and its ~23 min
        # were never measured to help that teacher (docs/RESULTS.md, session 6); the privileged net teaches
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


def config_from_dict(cls: type, values: dict[str, Any]) -> Any:
    """Rebuild the (nested) config dataclass ``cls`` from ``to_dict`` output; a field the dict lacks (it was written
    before the field existed) takes its default, which keeps the older behaviour. Unknown keys raise ``TypeError``."""
    hints = typing.get_type_hints(cls)
    kwargs = {}
    for key, value in values.items():
        kind = hints.get(key)
        kwargs[key] = config_from_dict(kind, value) if dataclasses.is_dataclass(kind) and isinstance(value, dict) \
            else value
    return cls(**kwargs)


def camera_from_record(record: Any, where: str, fix: str) -> CameraConfig:
    """The camera a checkpoint or an episode recorded (fields it predates at their defaults); one clear error, naming
    ``where`` and what to do (``fix``), for a record this lbc cannot read."""
    try:
        return config_from_dict(CameraConfig, record)
    except (TypeError, AttributeError):  # unknown fields, or no dict at all
        raise LbcError(f"{where} holds an unreadable camera record ({record!r}); {fix}") from None


def config_difference(theirs: Any, ours: Any) -> str:
    """The fields where two configs of one dataclass differ, as ``name theirs (this profile: ours)``, comma
    separated; empty when they agree."""
    return ", ".join(f"{f.name} {getattr(theirs, f.name)!r} (this profile: {getattr(ours, f.name)!r})"
                     for f in dataclasses.fields(theirs) if getattr(theirs, f.name) != getattr(ours, f.name))


def get_profile(name: str) -> Profile:
    """The named profile, or one clear error listing the valid names."""
    return PROFILES[choose("profile", name, tuple(PROFILES))]
