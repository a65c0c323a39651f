"""Training samples from episode folders: BEV crops / camera images, speed, command, and the
expert's future waypoints (ego frame, metres) for the frames that have a full future."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
import torch
from torch.utils.data import Dataset

from lbc.agents.control import N_WAYPOINTS, WAYPOINT_GAP_S
from lbc.agents.net_inputs import rgb_input, view_bev_input
from lbc.data.augment import jitter_rgb, random_bev_transform
from lbc.data.episodes import Episode
from lbc.errors import LbcError
from lbc.fileio import read_json
from lbc.geometry import CONTROL_DT_S, world_to_ego
from lbc.profiles import Profile, TrainConfig, config_difference, config_from_dict
from lbc.sensors.bev import check_bev_record
from lbc.sensors.bev_affine import MAX_ROTATION_DEG, MAX_SHIFT_M, apply_affine, ego_transform
from lbc.sensors.camera import CameraConfig
from lbc.sim.routes import Command

GAP_FRAMES = int(round(WAYPOINT_GAP_S / CONTROL_DT_S))  # 5
FUTURE_FRAMES = GAP_FRAMES * N_WAYPOINTS  # a frame needs this many frames after it


def episode_dirs(data_dir: Path) -> list[Path]:
    """Finished episode folders of a dataset (or replay buffer) folder."""
    root = Path(data_dir)
    if not root.is_dir():
        raise LbcError(f"dataset folder {str(root)!r} does not exist; run `lbc collect --out {root}` first")
    eps = sorted(p for p in (root / "episodes").glob("ep_*") if p.is_dir()) if (root / "episodes").is_dir() else []
    return eps


def load_episodes(data_dir: Path, profile: Profile, need_future: bool = True) -> list[Episode]:
    """All episodes of ``data_dir``, checked against ``profile`` (one clear error when unusable)."""
    root = Path(data_dir)
    dirs = episode_dirs(root)
    if not dirs:
        raise LbcError(f"dataset folder {str(root)!r} holds no episodes; run `lbc collect --out {root}` first")
    manifest_path = root / "dataset.json"
    manifest = read_json(manifest_path, "recollect the dataset")
    if manifest is not None and manifest.get("profile") != profile.name:
        raise LbcError(f"{str(root)!r} was collected with profile {manifest.get('profile')!r}, not "
                       f"{profile.name!r}; collect with --profile {profile.name} or train with "
                       f"--profile {manifest.get('profile')}")
    if manifest is not None:
        check_bev_record(manifest.get("bev"), f"dataset {str(root)!r}", "collect it again (`lbc collect --out DIR`)")
    episodes = [Episode(d) for d in dirs]
    cam = (profile.camera.height_px, profile.camera.width_px, 3)
    for ep in episodes:
        if tuple(ep.meta["rgb_shape"]) != cam:
            raise LbcError(f"episode {ep.path} has camera images of shape {tuple(ep.meta['rgb_shape'])}, profile "
                           f"{profile.name!r} expects {cam}; it belongs to another profile")
        # expert episodes record their camera; DAgger's and recovery's buffer episodes are the profile's own
        recorded = config_from_dict(CameraConfig, ep.meta["camera"], f"episode {ep.path}", "collect it again") \
            if "camera" in ep.meta else profile.camera
        if recorded != profile.camera:
            raise LbcError(f"episode {ep.path} was recorded by another camera than profile {profile.name!r}'s: "
                           f"{config_difference(recorded, profile.camera)}; collect it again with this profile")
    if need_future and not any(len(e) > FUTURE_FRAMES for e in episodes):
        raise LbcError(f"{str(root)!r}: no episode is longer than {FUTURE_FRAMES} frames")
    return episodes


def check_seg(episodes: list[Episode]) -> None:
    """One clear error unless every episode records its images' semantic classes (the segmentation loss's targets)."""
    if missing := [ep.path for ep in episodes if not ep.has_seg]:
        raise LbcError(f"{len(missing)} episodes (e.g. {str(missing[0])!r}) record no semantic classes, which the "
                       "segmentation loss (seg_weight > 0) needs; collect again with --set collect.seg_labels=true")


def side_view_transform(ep: Episode, t: int) -> np.ndarray:
    """The ego-frame affine from frame t's own pose to its side view's (``lbc.data.side_views``)."""
    return ego_transform(*ep["side_view"][t].astype(np.float64))


def future_waypoints(ep: Episode, t: int) -> np.ndarray:
    """The expert's positions 0.5, 1.0, ... 2.5 s after frame t, in the ego frame of frame t (K, 2)."""
    pose = ep["pose"]
    idx = t + GAP_FRAMES * np.arange(1, N_WAYPOINTS + 1)
    return world_to_ego(pose[idx, :2], tuple(pose[t])).astype(np.float32)


STANDSTILL_KEEP_EVERY = 5  # of the frames where the expert stands and still stands 2.5 s later, keep every 5th
STANDSTILL_M = 0.1


def standing_still(ep: Episode, frames: np.ndarray) -> np.ndarray:
    """Frames (with a full future) at which the expert stands still and has not moved 2.5 s later."""
    pose = ep["pose"]
    moved = np.linalg.norm(pose[frames + FUTURE_FRAMES, :2] - pose[frames, :2], axis=1)
    return (ep["speed_mps"][frames] < STANDSTILL_M) & (moved < STANDSTILL_M)


def full_expert_future(expert_steps: np.ndarray, frames: np.ndarray) -> np.ndarray:
    """Which ``frames`` (each with a full future) had their next ``FUTURE_FRAMES`` steps driven by the expert,
    given ``expert_steps[k]``: the expert drove the step from frame k to k + 1."""
    driven = np.concatenate([[0], np.cumsum(~np.asarray(expert_steps, bool))])  # agent steps before each frame
    return driven[frames + FUTURE_FRAMES] == driven[frames]


def expert_future(ep: Episode, frames: np.ndarray) -> np.ndarray:
    """Frames whose whole future the expert drove: all of them in expert episodes; in recovery episodes
    (an ``expert`` flag per step) those where the autopilot drove the next ``FUTURE_FRAMES`` steps."""
    if "expert" not in ep.arrays:
        return np.ones(len(frames), bool)
    return full_expert_future(ep["expert"], frames)


def has_label(ep: Episode, frames: np.ndarray) -> np.ndarray:
    """Frames that carry their own target waypoints (``labels``: recovery episodes' route labels)."""
    if "labels" not in ep.arrays:
        return np.zeros(len(frames), bool)
    return np.isfinite(ep["labels"][frames]).all(axis=(1, 2))


def target_waypoints(ep: Episode, t: int) -> np.ndarray:
    """Frame t's training target (K, 2): its own label if it has one, else the expert's future positions."""
    if "labels" in ep.arrays and np.isfinite(ep["labels"][t]).all():
        return ep["labels"][t].astype(np.float32)
    return future_waypoints(ep, t)


class FrameIndex:
    """(episode, frame) pairs; with ``need_future`` only frames followed by a full future of the expert's,
    and long waits (at red lights, in queues: about a third of the expert's frames) thinned to every
    ``STANDSTILL_KEEP_EVERY``-th frame, so training time goes to driving; the moments the expert sets off are
    all kept. ``thin_waits`` (default: ``need_future``) thins without needing targets (distillation: the
    teacher labels every frame, the expert's poses still tell its waits)."""

    def __init__(self, episodes: list[Episode], need_future: bool, thin_waits: bool | None = None):
        thin_waits = need_future if thin_waits is None else thin_waits
        pairs = []
        for e, ep in enumerate(episodes):
            frames = np.arange(max(len(ep) - (FUTURE_FRAMES if need_future or thin_waits else 0), 0))
            if need_future and len(frames):
                frames = frames[expert_future(ep, frames) | has_label(ep, frames)]
            if thin_waits and len(frames):
                still = standing_still(ep, frames)
                frames = frames[~still | (frames % STANDSTILL_KEEP_EVERY == 0)]
            pairs += [(e, int(t)) for t in frames]
        self.pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)

    def __len__(self) -> int:
        return len(self.pairs)


class DrivingFrames(Dataset):
    """Samples with the inputs a stage needs: ``bev``, ``rgb``, ``speed``, ``command`` and, with
    ``need_future``, ``target_ego`` (K, 2) metres. Randomness is a function of (seed, epoch, index).
    ``side_view_share``: that share of the draws of frames with a side view (``lbc.data.side_views``) take
    the side view's image, with the BEV and the targets moved to the view's ego frame alike.
    ``teacher_labels`` (None, or set by the camera stages from this index: ``lbc.train.teacher_labels``): per episode
    the frozen teacher's waypoints of each frame's own view and side view, given as the samples' ``teacher``.
    ``seg``: also the image's semantic classes (H, W) uint8 as ``seg`` (every episode must record them)."""

    def __init__(self, episodes: list[Episode], profile: Profile, *, bev: bool, rgb: bool, need_future: bool,
                 augment_bev: bool = False, augment_rgb: bool = False, seed: int = 0, thin_waits: bool | None = None,
                 side_view_share: float = 0.0, seg: bool = False,
                 bev_augment_range: tuple[float, float] = (MAX_ROTATION_DEG, MAX_SHIFT_M)):
        if not 0.0 <= side_view_share <= 1.0:
            raise LbcError(f"side_view_share must be within [0, 1], got {side_view_share}")
        if side_view_share and (augment_bev or not rgb):
            raise LbcError("side views are for the camera stages (images, no BEV augmentation)")
        if min(bev_augment_range) < 0.0:
            raise LbcError(f"the BEV augmentation's range (augment_rotation_deg, augment_shift_m) must be >= 0, got "
                           f"{bev_augment_range}")
        self.episodes, self.profile = episodes, profile
        self.use_bev, self.use_rgb, self.need_future = bev, rgb, need_future
        self.augment_bev, self.augment_rgb = augment_bev, augment_rgb
        self.bev_augment_range = bev_augment_range  # (max rotation deg, max lateral shift m) of ``augment_bev``
        self.side_view_share = side_view_share
        self.use_seg = seg
        if seg:
            check_seg(episodes)
        self.index = FrameIndex(episodes, need_future, thin_waits)
        self.teacher_labels: Sequence[np.ndarray] | None = None
        self.seed = seed
        self.epoch = 0

    def __len__(self) -> int:
        return len(self.index)

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        e, t = self.index.pairs[i]
        ep = self.episodes[e]
        rng = np.random.default_rng((self.seed, self.epoch, int(i)))
        out: dict[str, torch.Tensor] = {
            "speed": torch.tensor(float(ep["speed_mps"][t])),
            "command": torch.tensor(int(ep["command"][t])),
            "index": torch.tensor(int(i)),
        }
        target = target_waypoints(ep, t) if self.need_future else None
        side = self.side_view_share > 0 and ep.has_side_views and rng.random() < self.side_view_share
        # the ego-frame affine of this sample: a random one (BEV augmentation), the side view's, or none
        m = (random_bev_transform(rng, *self.bev_augment_range) if self.augment_bev else
             side_view_transform(ep, t) if side else None)
        if m is not None and target is not None:  # the map (or view) and its targets alike
            target = apply_affine(m, target).astype(np.float32)
        if self.use_bev:
            out["bev"] = torch.from_numpy(view_bev_input(ep.bev(t), m, self.profile))
        if self.teacher_labels is not None:
            out["teacher"] = torch.from_numpy(self.teacher_labels[e][t, int(side)])
        if self.use_rgb:
            image = ep.side_rgb(t) if side else ep.rgb(t)
            if self.augment_rgb:
                image = jitter_rgb(image, rng)
            out["rgb"] = torch.from_numpy(rgb_input(image))
        if self.use_seg:
            out["seg"] = torch.from_numpy(ep.seg(t, side=side).copy())
        if target is not None:
            out["target_ego"] = torch.from_numpy(target)
        return out


MOVING_MPS = 0.5


def junction_frames(ds: "DrivingFrames") -> np.ndarray:
    """Which samples of ``ds`` are junction passages: a junction's command (left, right, straight) while the
    car moves (a quarter of the cpu data's training frames); where a turn begins they are all the net has
    to tell its commands apart."""
    return _flag_samples(ds, lambda ep, t: (ep["command"][t] != int(Command.FOLLOW))
                         & (ep["speed_mps"][t] > MOVING_MPS))


def _flag_samples(ds: "DrivingFrames", flag) -> np.ndarray:
    """``flag(episode, frames) -> bool array`` evaluated for every sample of ``ds``, in sample order."""
    pairs = ds.index.pairs
    out = np.zeros(len(pairs), bool)
    for e, ep in enumerate(ds.episodes):
        rows = np.flatnonzero(pairs[:, 0] == e)
        out[rows] = flag(ep, pairs[rows, 1])
    return out


def flagged_frame_weights(ds: "DrivingFrames", cfg: TrainConfig) -> np.ndarray | None:
    """Each sample's relative draw probability from ``cfg.junction_weight`` (junction passages drawn that many times
    as often), or None when it is 1 (uniform draws). Every stage draws with them; DAgger multiplies them with its
    loss weights."""
    if cfg.junction_weight == 1.0:
        return None
    if not cfg.junction_weight > 0.0:
        raise LbcError(f"junction_weight must be positive (1 = uniform), got {cfg.junction_weight}")
    return np.where(junction_frames(ds), float(cfg.junction_weight), 1.0)


def split_by_episode(episodes: list[Episode], val_fraction: float, seed: int = 0) -> tuple[list, list]:
    """Train/validation split by whole episodes (at least one of each when possible)."""
    order = np.random.default_rng(seed).permutation(len(episodes))
    n_val = max(1, int(round(len(episodes) * val_fraction))) if len(episodes) > 1 else 0
    val = [episodes[i] for i in sorted(order[:n_val])]
    train = [episodes[i] for i in sorted(order[n_val:])]
    return train, val
