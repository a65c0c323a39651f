"""Stage 3, ``lbc train dagger``: on-policy distillation.

Each iteration i: the student drives (its control is used with probability
p = 0.5 + 0.5 (1 - 0.95^i), the teacher's otherwise), every reached frame is kept (the last
frames before a collision dropped) in a bounded replay buffer on disk, and the student trains on
expert + buffer frames, labelled by the frozen teacher on all branches, with loss-weighted
resampling (hard frames more often). Resumable per iteration.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import torch

from lbc.agents.checkpoints import build_net, load_init, model_payload, save_checkpoint
from lbc.agents.learned import CameraAgent, PrivilegedAgent
from lbc.data.collect import episode_seed
from lbc.data.dataset import DrivingFrames, episode_dirs, flagged_frame_weights, load_episodes, split_by_episode
from lbc.data.episodes import Episode, EpisodeWriter, remove_partial_episodes
from lbc.errors import LbcError, choose
from lbc.profiles import Profile
from lbc.sensors.weather import TRAIN_WEATHERS
from lbc.sim.traffic import TrafficConfig
from lbc.train.common import fit, pick_device, prepare_out, seed_everything, tensorboard
from lbc.train.distill import BRANCH_MODES, CameraLoss, load_teacher
from lbc.train.privileged import mean_loss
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


def rollout(student: CameraAgent, teacher: PrivilegedAgent, profile: Profile, buffer: Path, iteration: int,
            town: str, seed: int, progress: bool) -> dict:
    """Drive ``frames_per_iteration`` frames with the mixed policy (each frame's applied control is the student's
    with probability ``student_share``, the teacher's otherwise); write them as buffer episodes."""
    from tqdm import tqdm

    from lbc.env.episode import env_config_for, run_episode
    from lbc.env.urban import SENSORS, UrbanDriveEnv
    from lbc.sim.routes import OFF_ROUTE_M, random_route
    from lbc.sim.towns import town_list
    from lbc.sim.world import WorldConfig

    cfg = profile.dagger
    p = student_share(iteration)
    policy = MixedPolicy(student, teacher, p)
    towns = town_list(town)  # episode k drives towns[k % len(towns)] (one SUMO at a time: an env per town in turn)
    env, env_town = None, None
    ep_root = buffer / "episodes"
    frames, collisions, off_route, k = 0, 0, 0, 0
    bar = tqdm(total=cfg.frames_per_iteration, disable=not progress, desc=f"dagger rollout {iteration + 1}")
    try:
        while frames < cfg.frames_per_iteration:
            if towns[k % len(towns)] != env_town:
                if env is not None:
                    env.close()
                env_town = towns[k % len(towns)]
                env = UrbanDriveEnv(env_config_for(
                    policy, world=WorldConfig(town=env_town, traffic=TrafficConfig(cfg.traffic)), sensors=SENSORS,
                    camera=profile.camera))
            s = episode_seed(seed + 7919 * (iteration + 1), k)
            policy.rng = rng = np.random.default_rng(s)  # the route, then each frame's draw of who drives
            weather = TRAIN_WEATHERS[k % len(TRAIN_WEATHERS)]
            route = random_route(env.world.roadmap, rng, profile.collect.min_route_m, profile.collect.max_route_m)
            writer = None

            def record(step, s=s, k=k, weather=weather, route=route) -> str | None:
                nonlocal writer
                if writer is None:
                    writer = EpisodeWriter(ep_root, f"ep_{iteration:03d}_{k:03d}",
                                           {"kind": "dagger", "iteration": iteration, "seed": s, "weather": weather,
                                            "town": step.episode.reset_info["town"], "student_share": p,
                                            "route_edges": list(route.edges)})
                writer.add_step(step)
                bar.update(1)
                info = step.info
                if info["collisions"]:
                    writer.drop_last(cfg.drop_before_collision)
                    return "collision"
                if info["off_route_m"] > OFF_ROUTE_M:  # a wrong way: the route's commands no longer apply
                    return "off_route"
                if step.terminated or step.truncated or frames + len(writer) >= cfg.frames_per_iteration:
                    return "arrived" if info["arrived"] else "timeout"
                return None

            episode = run_episode(env, policy, seed=s, options={"route": route, "weather": weather}, on_step=record)
            collisions += episode.reason == "collision"
            off_route += episode.reason == "off_route"
            n = len(writer)
            if n:
                writer.finish({"end": episode.reason, "route_completion": episode.info["route_completion"]})
            else:
                writer.abort()
            frames += n
            k += 1
    finally:
        bar.close()
        if env is not None:
            env.close()
    return {"iteration": iteration, "frames": frames, "episodes": k, "collisions": collisions, "off_route": off_route,
            "student_share": p, "student_steps": policy.student_steps}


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
                 branches: str = "all", seed: int = 0, workers: int = 1, progress: bool = True) -> dict:
    """Run (or resume) all DAgger iterations; writes ``out/model.pt`` after each. ``branches``: the teacher's labels
    supervise all command branches (white-box, the paper's LBC) or only the commanded one (the ablation's
    "+on-policy" row)."""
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
    # by the distillation of ``init``, the buffer's computed as its episodes come
    key = labels_key(teacher_path, data, profile)
    labels = load_labels(out / LABELS_FILE, key) or load_labels(Path(init).parent / LABELS_FILE, key)
    log = tensorboard(out)
    for it in range(start_it, cfg.iterations):
        remove_partial_episodes(buffer / "episodes")
        for stale in (buffer / "episodes").glob(f"ep_{it:03d}_*"):
            shutil.rmtree(stale, ignore_errors=True)  # a killed rollout of this iteration is redone whole
        student_net.eval()
        student.refresh_net()  # drive with this iteration's weights
        stats = rollout(student, teacher, profile, buffer, it, town, seed, progress)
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
                                                   workers=workers, progress=progress)
        if it == start_it and computed:  # the expert's labels, for a resume (a buffer episode redone keeps its name)
            save_labels(out / LABELS_FILE, {ep.path.name: labels[ep.path.name] for ep in expert}, key)
        loss_fn = CameraLoss(profile, teacher_net, branches, train_cfg.speed_dropout)
        weights = losses.weights(episodes, pairs)
        frame_weights = flagged_frame_weights(ds, train_cfg)  # the profile's frame weights, times the loss's
        if frame_weights is not None:
            weights = weights * frame_weights
        result = fit(student_net, opt, ds, train_cfg, seed=seed, workers=workers, progress=progress,
                     desc=f"dagger train {it + 1}/{cfg.iterations}", epochs=cfg.epochs_per_iteration,
                     epoch_offset=1000 * (it + 1), weights=weights,
                     record_losses=lambda idx, l: losses.record(episodes, pairs, idx, l),
                     sample_loss=lambda batch, step: loss_fn(student_net, batch, image_space=False, train=True),
                     validate=lambda: mean_loss(student_net, lambda b: loss_fn(student_net, b, image_space=False),
                                                val_ds, train_cfg.batch_size),
                     publish=lambda v, s: None, log=log, state_path=None)
        stats.update(train_steps=result["steps"], val_loss=result["val_loss"], samples_per_s=result["samples_per_s"])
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
