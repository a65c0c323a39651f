"""Stage 3, ``lbc train dagger``: on-policy distillation.

Each iteration i: the student drives (its control is used with probability
p = 0.5 + 0.5 (1 - 0.95^i), the teacher's otherwise), every reached frame is kept (the last
frames before a collision dropped) in a bounded replay buffer on disk, and the student trains on
expert + buffer frames, labelled by the frozen teacher on all branches, with loss-weighted
resampling (hard frames more often). Resumable per iteration. Our additions (``DaggerConfig``):
rollout episodes cut to ``max_episode_frames`` (more routes per iteration), a fixed ``buffer_share``
of the draws from the on-policy frames, ``samples_per_iteration`` draws per iteration, and
``rollout_routes="rare_passages"``: rollout routes aimed at the junction passages the data drove least (or
``"turns"``: at a turn soon after the start), a constant ``student_share`` instead of the schedule, and
``mixing="segment"``: the student and the teacher drive in turns rather than frame by frame, and
``pedestrian_stop_labels``: a stop on the commanded branch wherever the expert's pedestrian guard would hold the car.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import shutil
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import torch

from lbc.agents.learned import CameraAgent, PrivilegedAgent
from lbc.agents.projection import ego_to_crop_norm
from lbc.data.collect import episode_seed
from lbc.data.dataset import DrivingFrames, episode_dirs, flagged_frame_weights, load_episodes, split_by_episode
from lbc.data.episodes import Episode, EpisodeWriter, remove_partial_episodes
from lbc.errors import LbcError
from lbc.geometry import CONTROL_DT_S
from lbc.profiles import DaggerConfig, Profile, TrainConfig
from lbc.sensors.weather import TRAIN_WEATHERS
from lbc.sim.traffic import TrafficConfig
from lbc.train.common import (build_net, fit, group_share_weights, load_init, model_payload, pick_device,
                              prepare_out, save_checkpoint, seed_everything, tensorboard)
from lbc.train.distill import CameraLoss, check_heads, load_teacher, mean_square
from lbc.train.privileged import mean_loss
from lbc.train.teacher_labels import (FEATURES_FILE, LABELS_FILE, OWN_VIEW, features_key, label_frames, labels_key,
                                      load_labels, save_labels)


def student_share(iteration: int, fixed: float | None = None) -> float:
    """Probability that the student's control is applied in iteration ``iteration`` (0-based): the paper's
    schedule, or ``fixed`` (``DaggerConfig.student_share``) when given."""
    return fixed if fixed is not None else 0.5 + 0.5 * (1.0 - 0.95 ** iteration)


ROLLOUT_ROUTES = ("random", "rare_passages", "turns")
WITHIN_FIELDS = {"rare_passages": "rare_within_m", "turns": "turn_within_m"}  # the DaggerConfig field each route kind reads
MIXING = ("frame", "segment")
HAZARD_FRAMES = "pedestrian_hazard_frames"  # meta.json: the frames where the expert's guard saw a pedestrian ahead


def stop_label_crop(n_waypoints: int) -> np.ndarray:
    """(K, 2) waypoints of a car that stays where it is, in the teacher's crop frame."""
    return ego_to_crop_norm(torch.zeros(n_waypoints, 2)).numpy()


def stop_on_hazards(labels: np.ndarray, commands: np.ndarray, frames: Iterable[int]) -> int:
    """Overwrite the commanded branch of ``labels`` (n_frames, views, C, K, 2; the own view) with a stop at the
    ``frames`` the teacher has labelled (others stay unlabelled: their other branches would never be computed);
    returns how many were overwritten."""
    frames = np.asarray(list(frames), np.int64)
    frames = frames[np.isfinite(labels[frames, OWN_VIEW, 0, 0, 0])] if len(frames) else frames
    branches = commands[frames].astype(np.int64) - 1  # commands 1..C, as select_branch reads them
    labels[frames, OWN_VIEW, branches] = stop_label_crop(labels.shape[3])
    return len(frames)


class ControlMixer:
    """Whose control one rollout episode applies, step by step: the student's with probability ``p`` each frame
    (``"frame"``, the paper), or in turns of random length (``"segment"``): geometric, ``student_segment_s``
    long on average for the student and ``student_segment_s * (1 - p) / p`` for the teacher, so the student's
    share of the time is still ``p``; the episode's first turn is the student's with probability ``p``.
    Draws from the episode's ``rng``."""

    def __init__(self, mode: str, p: float, student_segment_s: float, rng: np.random.Generator):
        self.mode, self.p, self.rng = mode, p, rng
        student_steps = student_segment_s / CONTROL_DT_S
        self.mean_steps = {True: student_steps, False: student_steps * (1.0 - p) / max(p, 1e-9)}
        self.student, self.left = True, None  # no turn yet

    def student_drives(self) -> bool:
        if self.mode == "frame" or not 0.0 < self.p < 1.0:
            return bool(self.rng.random() < self.p)
        if not self.left:
            self.student = bool(self.rng.random() < self.p) if self.left is None else not self.student
            self.left = int(self.rng.geometric(min(1.0, 1.0 / self.mean_steps[self.student])))
        self.left -= 1
        return self.student


def rollout(student: CameraAgent, teacher: PrivilegedAgent, profile: Profile, buffer: Path, iteration: int,
            town: str, seed: int, progress: bool, driven_metas: Iterable[dict[str, Any]] = ()) -> dict:
    """Drive ``frames_per_iteration`` frames with the mixed policy; write them as buffer episodes.
    ``driven_metas``: the ``meta.json`` of the episodes driven so far (expert and buffer), which
    ``rollout_routes="rare_passages"`` counts junction passages from."""
    from tqdm import tqdm

    from lbc.data.coverage import PassageCounts
    from lbc.env.urban import EnvConfig, UrbanDriveEnv
    from lbc.sim.routes import OFF_ROUTE_M, random_route, turns_within
    from lbc.sim.world import WorldConfig

    cfg = profile.dagger
    p = student_share(iteration, cfg.student_share)
    env = UrbanDriveEnv(EnvConfig(world=WorldConfig(town=town, traffic=TrafficConfig(cfg.traffic)),
                                  sensors=("bev", "rgb"), camera=profile.camera))
    ep_root = buffer / "episodes"
    counts = PassageCounts(env.world.roadmap, driven_metas) if cfg.rollout_routes == "rare_passages" else None
    accept = None  # "random": any route
    if counts is not None:
        accept = functools.partial(counts.passes_rare_within, within_m=cfg.rare_within_m)
    elif cfg.rollout_routes == "turns":
        accept = functools.partial(turns_within, within_m=cfg.turn_within_m)
    frames, collisions, off_route, k, student_steps = 0, 0, 0, 0, 0
    bar = tqdm(total=cfg.frames_per_iteration, disable=not progress, desc=f"dagger rollout {iteration + 1}")
    try:
        while frames < cfg.frames_per_iteration:
            s = episode_seed(seed + 7919 * (iteration + 1), k)
            rng = np.random.default_rng(s)
            weather = TRAIN_WEATHERS[k % len(TRAIN_WEATHERS)]
            route = random_route(env.world.roadmap, rng, profile.collect.min_route_m, profile.collect.max_route_m,
                                 accept=accept)
            obs, info = env.reset(seed=s, options={"route": route, "weather": weather})
            student.reset()
            teacher.reset()
            mixer = ControlMixer(cfg.mixing, p, cfg.student_segment_s, rng)
            writer = EpisodeWriter(ep_root, f"ep_{iteration:03d}_{k:03d}",
                                   {"kind": "dagger", "iteration": iteration, "seed": s, "weather": weather,
                                    "town": info["town"], "student_share": p, "route_edges": list(route.edges)})
            end, hazards = "timeout", []
            while True:
                if cfg.pedestrian_stop_labels and env.world.pedestrian_hazard():
                    hazards.append(len(writer))  # the frame about to be written
                a_student, a_teacher = student.act(obs), teacher.act(obs)
                by_student = mixer.student_drives()
                student_steps += by_student
                action = a_student if by_student else a_teacher
                pending = obs
                obs, _, terminated, truncated, info = env.step(action)
                writer.add(pose=pending["pose"], speed_mps=float(pending["speed_mps"][0]),
                           command=pending["command"], control=action, time_s=info["time_s"] - 0.1,
                           bev=pending["bev"], rgb=pending["rgb"])
                bar.update(1)
                if info["collisions"]:
                    writer.drop_last(cfg.drop_before_collision)
                    collisions += 1
                    end = "collision"
                    break
                if info["off_route_m"] > OFF_ROUTE_M:  # a wrong way: the route's commands no longer apply
                    off_route += 1
                    end = "off_route"
                    break
                if (terminated or truncated or frames + len(writer) >= cfg.frames_per_iteration
                        or (cfg.max_episode_frames is not None and len(writer) >= cfg.max_episode_frames)):
                    end = "arrived" if info["arrived"] else "timeout"
                    break
            n = len(writer)
            if counts is not None:
                counts.add(route, info["route_completion"] * route.length_m)
            if n:
                extra = {HAZARD_FRAMES: [t for t in hazards if t < n]} if cfg.pedestrian_stop_labels else {}
                writer.finish({"end": end, "route_completion": info["route_completion"], **extra})
            else:
                writer.abort()
            frames += n
            k += 1
    finally:
        bar.close()
        env.close()
    return {"iteration": iteration, "frames": frames, "episodes": k, "collisions": collisions, "off_route": off_route,
            "student_share": p, "student_steps": student_steps}


def bound_buffer(buffer: Path, max_frames: int) -> int:
    """Delete the oldest buffer episodes until at most ``max_frames`` frames remain; returns frames kept."""
    dirs = episode_dirs(buffer)
    sizes = [json.loads((d / "meta.json").read_text())["n_frames"] for d in dirs]
    total = sum(sizes)
    for d, n in zip(dirs, sizes):  # names sort by iteration, oldest first
        if total <= max_frames:
            break
        shutil.rmtree(d)
        total -= n
    return total


class LossTable:
    """Last training loss of every frame, keyed by episode folder name (new frames get the maximum)."""

    def __init__(self, table: dict[str, np.ndarray] | None = None):
        self.table = dict(table or {})

    def weights(self, episodes: list[Episode], pairs: np.ndarray) -> np.ndarray:
        known = [v[np.isfinite(v)] for v in self.table.values()]
        known = np.concatenate(known) if known else np.zeros(0)
        default = float(known.max()) if len(known) else 1.0
        w = np.empty(len(pairs))
        for i, (e, t) in enumerate(pairs):
            v = self.table.get(episodes[e].path.name)
            w[i] = v[t] if v is not None and t < len(v) and np.isfinite(v[t]) else default
        return np.maximum(w, 1e-3)

    def record(self, episodes: list[Episode], pairs: np.ndarray, idx: np.ndarray, losses: np.ndarray) -> None:
        for i, loss in zip(idx, losses):
            e, t = pairs[i]
            name = episodes[e].path.name
            if name not in self.table:
                self.table[name] = np.full(len(episodes[e]), np.nan, np.float32)
            self.table[name][t] = loss


def iteration_train_config(train_cfg: TrainConfig, cfg: DaggerConfig) -> TrainConfig:
    """The training config of one iteration: ``samples_per_iteration`` (when set) caps its steps."""
    if not cfg.samples_per_iteration:
        return train_cfg
    steps = max(1, -(-cfg.samples_per_iteration // train_cfg.batch_size))
    return dataclasses.replace(train_cfg, max_iters=min(steps, train_cfg.max_iters or steps))


def train_dagger(profile: Profile, data: Path, out: Path, *, teacher_path: Path, init: Path, town: str = "town01",
                 seed: int = 0, workers: int = 1, progress: bool = True) -> dict:
    """Run (or resume) all DAgger iterations; writes ``out/model.pt`` after each."""
    cfg = profile.dagger
    train_cfg = profile.distill
    if cfg.rollout_routes not in ROLLOUT_ROUTES:
        raise LbcError(f"dagger rollout_routes must be one of {', '.join(ROLLOUT_ROUTES)}; got {cfg.rollout_routes!r}")
    within_field = WITHIN_FIELDS.get(cfg.rollout_routes)
    if within_field is not None and getattr(cfg, within_field) <= 0:
        raise LbcError(f"dagger rollout_routes={cfg.rollout_routes!r} looks for its junction within the route's first "
                       f"{within_field} metres, which must be > 0; got {getattr(cfg, within_field)}")
    if cfg.mixing not in MIXING or cfg.student_segment_s <= 0:
        raise LbcError(f"dagger mixing must be one of {', '.join(MIXING)} with student_segment_s > 0; got "
                       f"{cfg.mixing!r}, {cfg.student_segment_s}")
    if cfg.student_share is not None and not 0.0 <= cfg.student_share <= 1.0:
        raise LbcError(f"dagger student_share must be in [0, 1] (or None: the paper's schedule); got "
                       f"{cfg.student_share}")
    check_heads(profile)
    config = {"stage": "dagger", "profile": profile.to_dict(), "data": str(data), "teacher": str(teacher_path),
              "init": str(init), "town": town, "seed": seed,
              "pedestrians_yield": TrafficConfig().pedestrians_yield}  # the rollouts' world (lbc.sim.pedestrian_yield)
    out = Path(out)
    resume = prepare_out(out, config)
    seed_everything(seed)
    device = pick_device()
    teacher_net = load_teacher(teacher_path, profile, device)
    student_net = build_net("camera", profile).to(device)
    opt = torch.optim.Adam(student_net.parameters(), lr=train_cfg.lr)
    start_it, losses, history = 0, LossTable(), []
    if resume is not None:
        student_net.load_state_dict(resume["model"])
        opt.load_state_dict(resume["optimizer"])
        start_it, losses, history = resume["iteration"], LossTable(resume["losses"]), resume["history"]
    else:
        load_init(student_net, init, "camera", profile.camera)
    expert, expert_val = split_by_episode(load_episodes(data, profile, need_future=False), train_cfg.val_fraction, seed)
    val_ds = DrivingFrames(expert_val, profile, bev=True, rgb=True, need_future=False, thin_waits=True)
    buffer = out / "buffer"
    teacher = PrivilegedAgent(teacher_net, profile)
    student = CameraAgent(student_net, profile)
    # the teacher's labels by episode folder name (lbc.train.teacher_labels): the expert's as saved by this run or
    # by the distillation of ``init``, the buffer's computed as its episodes come; its features alike (feature loss)
    key = labels_key(teacher_path, data, profile)
    labels = load_labels(out / LABELS_FILE, key) or load_labels(Path(init).parent / LABELS_FILE, key)
    features_id = features_key(teacher_path, data, profile)
    features = None if not train_cfg.feature_weight else (
        load_labels(out / FEATURES_FILE, features_id) or load_labels(Path(init).parent / FEATURES_FILE, features_id))
    feature_scale = None  # the expert's mean square (``mean_square``), once their features are at hand
    log = tensorboard(out)
    for it in range(start_it, cfg.iterations):
        remove_partial_episodes(buffer / "episodes")
        for stale in (buffer / "episodes").glob(f"ep_{it:03d}_*"):
            shutil.rmtree(stale, ignore_errors=True)  # a killed rollout of this iteration is redone whole
        student_net.eval()
        driven = []  # rare_passages routes only: the metas of what the expert and the buffer drove so far
        if cfg.rollout_routes == "rare_passages":
            driven = [ep.meta for ep in expert + expert_val]
            if buffer.is_dir():
                driven += [json.loads((d / "meta.json").read_text()) for d in episode_dirs(buffer)]
        stats = rollout(student, teacher, profile, buffer, it, town, seed, progress, driven)
        stats["buffer_frames"] = bound_buffer(buffer, cfg.buffer_frames)
        student_net.train()
        episodes = expert + load_episodes(buffer, profile, need_future=False)
        ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=False, augment_rgb=True, seed=seed,
                           thin_waits=True,  # long standstills (the expert's and the student's) thinned
                           side_view_share=train_cfg.side_view_share)
        pairs = ds.index.pairs
        # the frozen teacher labels each frame and view once (the expert's at the first iteration this run)
        ds.teacher_labels, computed = label_frames(teacher_net, episodes, pairs, profile,
                                                   side_views=train_cfg.side_view_share > 0, known=labels,
                                                   workers=workers, progress=progress, features=features)
        stops = None if not cfg.pedestrian_stop_labels else sum(  # the buffer's labels, not saved below
            stop_on_hazards(ds.teacher_labels[e], ep["command"], ep.meta[HAZARD_FRAMES])
            for e, ep in enumerate(episodes) if e >= len(expert))
        if it == start_it and computed:  # the expert's labels, for a resume (a buffer episode redone keeps its name)
            save_labels(out / LABELS_FILE, {ep.path.name: labels[ep.path.name] for ep in expert}, key)
            if features is not None:
                save_labels(out / FEATURES_FILE, {ep.path.name: features[ep.path.name] for ep in expert}, features_id)
        if features is not None:
            ds.teacher_features = [features[ep.path.name] for ep in episodes]
            if feature_scale is None:  # the expert's, as in distillation: the same at every iteration
                feature_scale = mean_square(ds.teacher_features[:len(expert)])
        loss_fn = CameraLoss(profile, teacher_net, "all", train_cfg.speed_dropout, train_cfg.lateral_weight,
                             train_cfg.feature_weight, feature_scale or 1.0, train_cfg.brake_weight)
        weights = losses.weights(episodes, pairs)
        frame_weights = flagged_frame_weights(ds, train_cfg)  # the profile's frame weights, times the loss's
        if frame_weights is not None:
            weights = weights * frame_weights
        if cfg.buffer_share is not None:
            weights = group_share_weights(weights, pairs[:, 0] >= len(expert), cfg.buffer_share)
        result = fit(student_net, opt, ds, iteration_train_config(train_cfg, cfg), seed=seed, workers=workers,
                     progress=progress, desc=f"dagger train {it + 1}/{cfg.iterations}",
                     epochs=1 if cfg.samples_per_iteration else cfg.epochs_per_iteration,
                     epoch_offset=1000 * (it + 1), weights=weights,
                     record_losses=lambda idx, l: losses.record(episodes, pairs, idx, l),
                     sample_loss=lambda batch, step: loss_fn(student_net, batch, image_space=False, train=True),
                     validate=lambda: mean_loss(student_net, lambda b: loss_fn(student_net, b, image_space=False),
                                                val_ds, train_cfg.batch_size),
                     publish=lambda v, s: None, log=log, state_path=None)
        stats.update(train_steps=result["steps"], val_loss=result["val_loss"], samples_per_s=result["samples_per_s"],
                     **({} if stops is None else {"stop_labels": stops}))
        history.append(stats)
        log.add_scalar("dagger/collisions", stats["collisions"], it)
        log.add_scalar("dagger/off_route", stats["off_route"], it)
        save_checkpoint(out / "model.pt", model_payload("camera", profile, student_net, "dagger",
                                                        {"iteration": it + 1, "history": history}))
        save_checkpoint(out / "last.pt", {"model": student_net.state_dict(), "optimizer": opt.state_dict(),
                                          "iteration": it + 1, "losses": losses.table, "history": history})
    log.close()
    if not history:
        raise LbcError(f"{out} has no DAgger iterations to run (iterations = {cfg.iterations})")
    return {"stage": "dagger", "iterations": len(history), "history": history, "checkpoint": str(out / "model.pt")}
