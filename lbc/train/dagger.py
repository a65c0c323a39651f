"""Stage 3, ``lbc train dagger``: on-policy distillation.

Each iteration i: the student drives (its control is used with probability
p = 0.5 + 0.5 (1 - 0.95^i), the teacher's otherwise), every reached frame is kept (the last
frames before a collision dropped) in a bounded replay buffer on disk, and the student trains on
expert + buffer frames, labelled by the frozen teacher on all branches, with loss-weighted
resampling (hard frames more often). Resumable per iteration.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from lbc.agents.checkpoints import build_net, load_checkpoint, load_init, model_payload
from lbc.agents.learned import CameraAgent, PrivilegedAgent
from lbc.data.collect import episode_seed
from lbc.data.dataset import (DrivingFrames, check_seg, episode_dirs, flagged_frame_weights, load_episodes,
                              split_by_episode)
from lbc.data.episodes import (Episode, EpisodeWriter, cut_episode_files, episode_files, publish_episode_files,
                               remove_partial_episodes)
from lbc.errors import LbcError, choose
from lbc.executor import LOCAL, Executor, WorkerFailed, fetch, map_items, share
from lbc.profiles import Profile
from lbc.sensors.weather import TRAIN_WEATHERS
from lbc.sim.traffic import TrafficConfig
from lbc.train.common import fit, pick_device, prepare_out, save_on_main, seed_everything, tensorboard
from lbc.train.distill import BRANCH_MODES, CameraLoss, load_teacher, teacher_from_payload
from lbc.train.distributed import is_main, on_main
from lbc.train.privileged import mean_loss
from lbc.train.segmentation import seg_head_state, with_segmentation
from lbc.train.teacher_labels import LABELS_FILE, label_frames, labels_key, load_labels, save_labels


def student_share(iteration: int) -> float:
    """Probability that the student's control is applied in iteration ``iteration`` (0-based): the paper's
    schedule."""
    return 0.5 + 0.5 * (1.0 - 0.95 ** iteration)


class MixedPolicy:
    """The DAgger policy of one episode: the student and the teacher both act on every frame; the student's control
    is applied with probability ``p`` (drawn from ``rng``), the teacher's otherwise."""

    ego_driver = "agent"

    def __init__(self, student: CameraAgent, teacher: PrivilegedAgent, p: float,
                 rng: np.random.Generator | None = None):
        self.student, self.teacher, self.p, self.rng = student, teacher, p, rng
        self.sensors = tuple(dict.fromkeys((*getattr(teacher, "sensors", ()), *getattr(student, "sensors", ()))))
        self.camera_config = getattr(student, "camera_config", None)
        self.student_steps = 0

    def reset(self) -> None:
        self.student.reset()
        self.teacher.reset()

    def act(self, obs: dict) -> np.ndarray:
        a_student, a_teacher = self.student.act(obs), self.teacher.act(obs)
        by_student = bool(self.rng.random() < self.p)
        self.student_steps += by_student
        return a_student if by_student else a_teacher


@dataclass(frozen=True)
class RolloutEpisode:
    """Episode ``k`` of DAgger iteration ``iteration``: its seed, town and weather, and at most ``cap`` frames."""

    iteration: int
    k: int
    seed: int
    town: str
    weather: str
    cap: int

    @property
    def name(self) -> str:
        return f"ep_{self.iteration:03d}_{self.k:03d}"


def rollout_episodes(profile: Profile, iteration: int, towns: list[str], seed: int) -> Iterator[RolloutEpisode]:
    """The iteration's episodes in order (each with the whole iteration's frames as its cap)."""
    for k in itertools.count():
        yield RolloutEpisode(iteration, k, episode_seed(seed + 7919 * (iteration + 1), k), towns[k % len(towns)],
                             TRAIN_WEATHERS[k % len(TRAIN_WEATHERS)], profile.dagger.frames_per_iteration)


def record_rollout_episode(env, policy: MixedPolicy, profile: Profile, root: Path, ep: RolloutEpisode,
                           drop_before_collision: int) -> dict:
    """Drive ``ep`` with the mixed policy and write its frames (at most ``ep.cap``; the last
    ``drop_before_collision`` before a collision dropped) into ``root``. Returns its end, frames, the student's
    steps, and each step's (arrived, route completion, student steps so far) for :func:`cut_rollout_episode`."""
    from lbc.env.episode import run_episode
    from lbc.sim.routes import OFF_ROUTE_M, random_route

    p = student_share(ep.iteration)
    policy.p = p
    policy.rng = rng = np.random.default_rng(ep.seed)  # the route, then each frame's draw of who drives
    route = random_route(env.world.roadmap, rng, profile.collect.min_route_m, profile.collect.max_route_m)
    writer, steps, student_before = None, [], policy.student_steps

    def record(step) -> str | None:
        nonlocal writer
        if writer is None:
            writer = EpisodeWriter(root, ep.name, {"kind": "dagger", "iteration": ep.iteration, "seed": ep.seed,
                                                   "weather": ep.weather, "town": step.episode.reset_info["town"],
                                                   "student_share": p, "route_edges": list(route.edges)})
        writer.add_step(step, **({"seg": env.render_seg(step.snapshot)} if profile.distill.seg_weight > 0 else {}))
        info = step.info
        steps.append((bool(info["arrived"]), float(info["route_completion"]), policy.student_steps - student_before))
        if info["collisions"]:
            return "collision"
        if info["off_route_m"] > OFF_ROUTE_M:  # a wrong way: the route's commands no longer apply
            return "off_route"
        if step.terminated or step.truncated or len(writer) >= ep.cap:
            return "arrived" if info["arrived"] else "timeout"
        return None

    episode = run_episode(env, policy, seed=ep.seed, options={"route": route, "weather": ep.weather}, on_step=record)
    if episode.reason == "collision":
        writer.drop_last(drop_before_collision)
    n = len(writer)
    if n:
        writer.finish({"end": episode.reason, "route_completion": episode.info["route_completion"]})
    else:
        writer.abort()
    return {"end": episode.reason, "frames": n, "student_steps": steps[-1][2], "steps": steps}


def cut_rollout_episode(result: dict, files: dict[str, bytes], name: str, cap: int,
                        drop_before_collision: int) -> tuple[dict, dict[str, bytes]]:
    """An episode recorded with a larger cap and nothing dropped (:func:`record_rollout_episode`), made the one a
    cap of ``cap`` frames would have recorded: cut at ``cap`` (its end then arrived or timeout), or with the frames
    before its collision dropped."""
    steps = result["steps"]
    if len(steps) > cap:
        arrived, completion, student_steps = steps[cap - 1]
        end, n = ("arrived" if arrived else "timeout"), cap
    else:
        end, completion, student_steps = result["end"], steps[-1][1], steps[-1][2]
        n = len(steps) - (min(drop_before_collision, len(steps)) if end == "collision" else 0)
    out = {**result, "end": end, "frames": n, "student_steps": student_steps, "steps": steps[:n]}
    if n == len(steps) or not files:
        return out, files
    return out, cut_episode_files(files, name, n, {"end": end, "route_completion": completion})


def pooled_rollout_driver(profile: Profile, teacher_payload, student_state):
    """A rollout worker's episode function (a Ray actor or a pool process): the teacher's checkpoint and the
    student's weights as :func:`lbc.executor.share` gave them, one env per town; each episode recorded with nothing
    dropped into a folder of its own, returned as its result and files."""
    import tempfile

    from lbc.env.episode import env_config_for
    from lbc.env.urban import SENSORS, UrbanDriveEnv
    from lbc.sim.world import WorldConfig

    torch.set_num_threads(1)  # one core per worker: parallelism is processes
    teacher_payload, student_state = fetch(teacher_payload), fetch(student_state)
    student_net = build_net("camera", profile)
    student_net.load_state_dict(student_state)
    policy = MixedPolicy(CameraAgent(student_net.eval(), profile),
                         PrivilegedAgent(teacher_from_payload(teacher_payload, torch.device("cpu")), profile),
                         0.0)
    envs: dict[str, Any] = {}

    def drive(ep: RolloutEpisode) -> tuple[dict, dict[str, bytes]]:
        if ep.town not in envs:
            envs[ep.town] = UrbanDriveEnv(env_config_for(
                policy, world=WorldConfig(town=ep.town, traffic=TrafficConfig(profile.dagger.traffic)),
                sensors=SENSORS, camera=profile.camera))
        with tempfile.TemporaryDirectory(prefix="lbc-dagger-") as tmp:
            result = record_rollout_episode(envs[ep.town], policy, profile, Path(tmp), ep, 0)
            return result, episode_files(Path(tmp), ep.name)

    return drive


def rollout(student: CameraAgent, teacher: PrivilegedAgent, profile: Profile, buffer: Path, iteration: int,
            town: str, seed: int, progress: bool, executor: Executor = LOCAL, workers: int = 1,
            shared_teacher: Any = None) -> dict:
    """Drive ``frames_per_iteration`` frames with the mixed policy (each frame's applied control is the student's
    with probability ``student_share``, the teacher's otherwise); write them as buffer episodes.

    On Ray or with ``workers`` > 1, ``workers`` workers drive the episodes: the teacher's checkpoint as
    ``shared_teacher`` (:func:`lbc.executor.share`) and the student's weights shared once for the iteration. The
    driver keeps their episodes in order and cuts them to the frames one process records."""
    from tqdm import tqdm

    from lbc.env.episode import env_config_for
    from lbc.env.urban import SENSORS, UrbanDriveEnv
    from lbc.sim.towns import town_list
    from lbc.sim.world import WorldConfig

    cfg = profile.dagger
    towns = town_list(town)  # episode k drives towns[k % len(towns)]
    ep_root = buffer / "episodes"
    stats = {"iteration": iteration, "frames": 0, "episodes": 0, "collisions": 0, "off_route": 0,
             "student_share": student_share(iteration), "student_steps": 0}
    bar = tqdm(total=cfg.frames_per_iteration, disable=not progress, desc=f"dagger rollout {iteration + 1}")

    def count(result: dict) -> None:
        stats["frames"] += result["frames"]
        stats["episodes"] += 1
        stats["collisions"] += result["end"] == "collision"
        stats["off_route"] += result["end"] == "off_route"
        stats["student_steps"] += result["student_steps"]
        bar.update(result["frames"])

    try:
        if executor.is_ray or workers > 1:
            state = share(executor, {k: v.detach().cpu() for k, v in student.net.state_dict().items()})
            episodes = rollout_episodes(profile, iteration, towns, seed)
            for ep, result in map_items(executor, pooled_rollout_driver, (profile, shared_teacher, state), episodes,
                                        workers, ordered=True,
                                        more=lambda in_flight: stats["frames"] < cfg.frames_per_iteration,
                                        name="dagger"):
                if isinstance(result, WorkerFailed):
                    raise LbcError(f"DAgger episode {ep.name} failed ({result}); rerun the same command to resume")
                if stats["frames"] >= cfg.frames_per_iteration:
                    break
                result, files = cut_rollout_episode(*result, ep.name, cfg.frames_per_iteration - stats["frames"],
                                                    cfg.drop_before_collision)
                if result["frames"]:
                    publish_episode_files(ep_root, ep.name, files)
                count(result)
        else:
            policy = MixedPolicy(student, teacher, 0.0)
            env, env_town = None, None
            try:
                for ep in rollout_episodes(profile, iteration, towns, seed):
                    if stats["frames"] >= cfg.frames_per_iteration:
                        break
                    if ep.town != env_town:  # one SUMO at a time: an env per town in turn
                        if env is not None:
                            env.close()
                        env_town = ep.town
                        env = UrbanDriveEnv(env_config_for(
                            policy, world=WorldConfig(town=env_town, traffic=TrafficConfig(cfg.traffic)),
                            sensors=SENSORS, camera=profile.camera))
                    ep = dataclasses.replace(ep, cap=cfg.frames_per_iteration - stats["frames"])
                    count(record_rollout_episode(env, policy, profile, ep_root, ep, cfg.drop_before_collision))
            finally:
                if env is not None:
                    env.close()
    finally:
        bar.close()
    return stats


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


def train_dagger(profile: Profile, data: Path, out: Path, *, teacher_path: Path, init: Path, town: str = "town01",
                 branches: str = "all", seed: int = 0, workers: int = 1, progress: bool = True,
                 executor: Executor = LOCAL, rollout_workers: int = 1) -> dict:
    """Run (or resume) all DAgger iterations; writes ``out/model.pt`` after each. ``branches``: the teacher's labels
    supervise all command branches (white-box, the paper's LBC) or only the commanded one (the ablation's
    "+on-policy" row). ``rollout_workers`` processes (or Ray workers) drive the rollouts; the buffer is the same
    for any number."""
    cfg = profile.dagger
    train_cfg = profile.distill
    branches = choose("branch mode", branches, BRANCH_MODES)
    config = {"stage": "dagger", "profile": profile.to_dict(), "data": str(data), "teacher": str(teacher_path),
              "init": str(init), "town": town, "branches": branches, "seed": seed}
    out = Path(out)
    resume = prepare_out(out, config)
    seed_everything(seed)
    device = pick_device()
    teacher_net = load_teacher(teacher_path, profile, device)
    student_net = build_net("camera", profile).to(device)
    started = load_init(student_net, init, "camera", profile.camera) if resume is None else None
    trained = with_segmentation(student_net, train_cfg.seg_weight, started)
    opt = torch.optim.Adam(trained.parameters(), lr=train_cfg.lr)
    start_it, losses, history = 0, LossTable(), []
    if resume is not None:
        trained.load_state_dict(resume["model"])
        opt.load_state_dict(resume["optimizer"])
        start_it, losses, history = resume["iteration"], LossTable(resume["losses"]), resume["history"]
    expert, expert_val = split_by_episode(load_episodes(data, profile, need_future=False), train_cfg.val_fraction, seed)
    if train_cfg.seg_weight > 0:
        check_seg(expert)  # before the first rollout, not after it
    val_ds = DrivingFrames(expert_val, profile, bev=True, rgb=True, need_future=False, thin_waits=True)
    buffer = out / "buffer"
    teacher = PrivilegedAgent(teacher_net, profile)
    student = CameraAgent(student_net, profile)
    # the teacher's labels by episode folder name (lbc.train.teacher_labels): the expert's as saved by this run or
    # by the distillation of ``init``, the buffer's computed as its episodes come
    key = labels_key(teacher_path, data, profile)
    labels = load_labels(out / LABELS_FILE, key) or load_labels(Path(init).parent / LABELS_FILE, key)
    if rollout_workers < 1:
        raise LbcError(f"--rollout-workers must be >= 1, got {rollout_workers}")
    pooled = executor.is_ray or rollout_workers > 1
    shared_teacher = share(executor, load_checkpoint(teacher_path, "privileged")) if pooled else None
    log = tensorboard(out)
    for it in range(start_it, cfg.iterations):
        def drive(it=it) -> dict:
            remove_partial_episodes(buffer / "episodes")
            for stale in (buffer / "episodes").glob(f"ep_{it:03d}_*"):
                shutil.rmtree(stale, ignore_errors=True)  # a killed rollout of this iteration is redone whole
            student_net.eval()
            student.refresh_net()  # drive with this iteration's weights
            stats = rollout(student, teacher, profile, buffer, it, town, seed, progress, executor, rollout_workers,
                            shared_teacher)
            stats["buffer_frames"] = bound_buffer(buffer, cfg.buffer_frames)
            return stats

        stats = on_main(drive)  # rank 0 drives; every rank then trains on the buffer it wrote
        student_net.train()
        episodes = expert + load_episodes(buffer, profile, need_future=False)
        ds = DrivingFrames(episodes, profile, bev=False, rgb=True, need_future=False, augment_rgb=True, seed=seed,
                           thin_waits=True,  # long standstills (the expert's and the student's) thinned
                           side_view_share=train_cfg.side_view_share, seg=train_cfg.seg_weight > 0)
        pairs = ds.index.pairs
        # the frozen teacher labels each frame and view once (the expert's at the first iteration this run)
        ds.teacher_labels, computed = label_frames(teacher_net, episodes, pairs, profile,
                                                   side_views=train_cfg.side_view_share > 0, known=labels,
                                                   workers=workers, progress=progress)
        # the expert's labels, for a resume (a buffer episode redone keeps its name)
        if it == start_it and computed and is_main():
            save_labels(out / LABELS_FILE, {ep.path.name: labels[ep.path.name] for ep in expert}, key)
        loss_fn = CameraLoss(profile, teacher_net, branches, train_cfg.speed_dropout, train_cfg.seg_weight)
        weights = losses.weights(episodes, pairs)
        frame_weights = flagged_frame_weights(ds, train_cfg)  # the profile's frame weights, times the loss's
        if frame_weights is not None:
            weights = weights * frame_weights
        result = fit(trained, opt, ds, train_cfg, seed=seed, workers=workers, progress=progress,
                     desc=f"dagger train {it + 1}/{cfg.iterations}", epochs=cfg.epochs_per_iteration,
                     epoch_offset=1000 * (it + 1), weights=weights,
                     record_losses=lambda idx, l: losses.record(episodes, pairs, idx, l),
                     sample_loss=lambda model, batch, step: loss_fn(model, batch, image_space=False, train=True),
                     validate=lambda: mean_loss(student_net, lambda b: loss_fn(student_net, b, image_space=False),
                                                val_ds, train_cfg.batch_size),
                     publish=lambda v, s: None, log=log, state_path=None)
        stats.update(train_steps=result["steps"], val_loss=result["val_loss"], samples_per_s=result["samples_per_s"])
        history.append(stats)
        log.add_scalar("dagger/collisions", stats["collisions"], it)
        log.add_scalar("dagger/off_route", stats["off_route"], it)
        save_on_main(out / "model.pt", model_payload("camera", profile, student_net, "dagger",
                                                     {"iteration": it + 1, "history": history,
                                                      **seg_head_state(trained)}))
        save_on_main(out / "last.pt", {"model": trained.state_dict(), "optimizer": opt.state_dict(),
                                       "iteration": it + 1, "losses": losses.table, "history": history})
    log.close()
    if not history:
        raise LbcError(f"{out} has no DAgger iterations to run (iterations = {cfg.iterations})")
    return {"stage": "dagger", "iterations": len(history), "history": history, "checkpoint": str(out / "model.pt")}
