"""Stage 1b, ``lbc train recover``: on-policy recovery iterations for the privileged agent (our addition).

Each iteration: the current privileged agent drives random routes; every few seconds (``agent_s``) SUMO's
autopilot takes the wheel for ``takeover_s`` from wherever the agent brought the car (off the lane centre,
stopped at a green light, too close behind a car, ...). Two kinds of labels come out of it:

- frames whose next 2.5 s the autopilot drove: its trajectory (the way back, speed included);
- frames the agent drove, while it is near its route: the route's centre line at the distances of the agent's
  own waypoints (``route_label``: the path corrected, e.g. the turn the command asked for, the speed kept).

The teacher is then fine-tuned on the expert data plus all recovery frames so far (``recover_share`` of the
draws). Resumable per iteration.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from lbc.agents.checkpoints import build_net, load_init, model_payload, save_checkpoint
from lbc.agents.control import N_WAYPOINTS
from lbc.agents.learned import PrivilegedAgent
from lbc.data.collect import episode_seed
from lbc.data.dataset import FUTURE_FRAMES, DrivingFrames, full_expert_future, load_episodes, split_by_episode
from lbc.data.episodes import EpisodeWriter, remove_partial_episodes
from lbc.errors import LbcError
from lbc.geometry import CONTROL_DT_S, world_to_ego, wrap_angle
from lbc.profiles import Profile
from lbc.sensors.weather import TRAIN_WEATHERS
from lbc.sim.routes import OFF_ROUTE_M
from lbc.sim.traffic import TrafficConfig
from lbc.train.common import (fit, group_share_weights, pick_device, prepare_out, save_on_main, seed_everything,
                              tensorboard)
from lbc.train.dagger import bound_buffer
from lbc.train.distributed import on_main
from lbc.train.privileged import mean_loss, privileged_loss

ROUTE_LABEL_MAX_OFFSET_M = 1.5  # agent-driven frames get a route label when this close to the route ...
ROUTE_LABEL_MAX_HEADING_RAD = math.radians(30.0)  # ... and heading this close to it
LABEL_GRID_M = 0.2
NO_PROGRESS_S = 30.0  # an episode that gains no route length for this long ends
DROP_BEFORE_COLLISION = 5


def route_label(route, s_hint_m: float, pose: tuple[float, float, float], predicted_ego: np.ndarray,
                length_m: float) -> np.ndarray | None:
    """Where the expert's body centre would be along the route (the lane centre line SUMO drives) after the
    distances the agent's own waypoints cover: the agent keeps its speed, the path is corrected. ``None`` when
    the car is too far off the route (or turned away from it) for the route to say where it should go.
    ``s_hint_m``: the car's route position at the last step (the search starts there)."""
    s_arr, off = route.project_points(np.asarray(pose[:2])[None], s_hint_m - 5.0, s_hint_m + 10.0)
    s_m = float(s_arr[0])
    if not off[0] <= ROUTE_LABEL_MAX_OFFSET_M or \
            abs(wrap_angle(pose[2] - route.point_at(s_m)[2])) > ROUTE_LABEL_MAX_HEADING_RAD:
        return None
    distance = np.cumsum(np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], predicted_ego]), axis=0), axis=1))
    # the SUMO-driven expert's front bumper is on the centre line, its body centre midway to the rear on the line
    # (inside the curve in bends): walk the distances along the path of that centre
    grid = s_m + np.arange(0.0, float(distance[-1]) + 5.0, LABEL_GRID_M)
    centres = 0.5 * (route.points_at(grid + 0.5 * length_m) + route.points_at(grid - 0.5 * length_m))
    along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(centres, axis=0), axis=1))])
    at = np.stack([np.interp(distance, along, centres[:, 0]), np.interp(distance, along, centres[:, 1])], axis=1)
    return world_to_ego(at, pose).astype(np.float32)


@dataclass(frozen=True)
class RecoveryJob:
    """Everything one worker needs to drive one recovery episode."""

    episodes_dir: str
    name: str
    seed: int
    weather: str
    town: str
    checkpoint: str  # the privileged model that drives (the current iteration's)
    iteration: int


_AGENTS: dict[tuple[str, float], PrivilegedAgent] = {}


def _agent(checkpoint: str) -> PrivilegedAgent:
    """The driving agent of ``checkpoint``, loaded once per process and model version."""
    from lbc.agents.learned import load_learned_agent

    key = (checkpoint, Path(checkpoint).stat().st_mtime)
    if key not in _AGENTS:
        _AGENTS.clear()
        _AGENTS[key] = load_learned_agent("privileged", Path(checkpoint))
    return _AGENTS[key]


class TakeTurns:
    """The recovery policy of one episode: the agent drives for ``agent_s`` (drawn from ``rng``), then SUMO's
    autopilot takes the wheel for ``takeover_s``, and so on. Each ``act`` says who drove its step
    (``by_expert``) and, for an agent-driven step, the frame's route label (:func:`route_label`, or None)."""

    ego_driver = "agent"  # the env starts with the agent driving; ``act`` hands the wheel over

    def __init__(self, agent: PrivilegedAgent, env, rng: np.random.Generator):
        cfg = agent.profile.recover
        self.agent, self.env, self.rng, self.cfg = agent, env, rng, cfg
        self.sensors, self.camera_config = agent.sensors, agent.camera_config
        self.takeover_steps = int(round(cfg.takeover_s / CONTROL_DT_S))
        self.countdown, self.takeovers, self.by_expert, self.label = 0, 0, False, None

    def reset(self) -> None:
        self.agent.reset()
        self.countdown = int(self.rng.uniform(*self.cfg.agent_s) / CONTROL_DT_S)

    def act(self, obs: dict) -> np.ndarray:
        world = self.env.world
        if self.countdown <= 0:
            if world.ego_driver == "agent":
                world.set_ego_driver("autopilot")
                self.countdown, self.takeovers = self.takeover_steps, self.takeovers + 1
            else:
                world.set_ego_driver("agent")
                self.agent.reset()  # the PID windows saw the autopilot's states, not its own commands
                self.countdown = int(self.rng.uniform(*self.cfg.agent_s) / CONTROL_DT_S)
        self.countdown -= 1
        self.by_expert = world.ego_driver == "autopilot"
        action = self.agent.act(obs)
        self.label = None if self.by_expert else route_label(world.route, world.tracker.s_m, tuple(obs["pose"]),
                                                             self.agent.waypoints_ego, world.cfg.vehicle.length_m)
        return action


def record_recovery_episode(job: RecoveryJob) -> dict:
    """Drive one random route, the agent and the autopilot taking turns; write it if any frame is labelled."""
    from lbc.env.episode import env_config_for, run_episode
    from lbc.env.urban import SENSORS, UrbanDriveEnv
    from lbc.sim.routes import random_route
    from lbc.sim.world import WorldConfig

    torch.set_num_threads(1)  # one core per worker
    agent = _agent(job.checkpoint)
    profile, cfg = agent.profile, agent.profile.recover
    env = UrbanDriveEnv(env_config_for(agent, world=WorldConfig(town=job.town, traffic=TrafficConfig(cfg.traffic)),
                                       sensors=SENSORS, camera=profile.camera))
    world, rng = env.world, np.random.default_rng(job.seed)
    writer = None
    try:
        route = random_route(world.roadmap, rng, profile.collect.min_route_m, profile.collect.max_route_m)
        policy = TakeTurns(agent, env, rng)
        expert_steps: list[bool] = []
        has_label: list[bool] = []  # agent-driven frames with a route label
        best_s, best_step = 0.0, 0

        def record(step) -> str | None:
            nonlocal writer, best_s, best_step
            if writer is None:
                writer = EpisodeWriter(Path(job.episodes_dir), job.name,
                                       {"kind": "recover", "iteration": job.iteration, "seed": job.seed,
                                        "weather": job.weather, "town": step.episode.reset_info["town"],
                                        "route_edges": list(route.edges)})
            label = policy.label
            writer.add_step(step, expert=policy.by_expert, labels=label if label is not None else
                            np.full((N_WAYPOINTS, 2), np.nan, np.float32))
            has_label.append(label is not None)
            expert_steps.append(policy.by_expert)
            n_steps, info = len(expert_steps), step.info
            s_m = world.tracker.s_m
            if s_m > best_s + 1.0:
                best_s, best_step = s_m, n_steps
            if info["collisions"]:
                writer.drop_last(DROP_BEFORE_COLLISION)
                del expert_steps[-DROP_BEFORE_COLLISION:], has_label[-DROP_BEFORE_COLLISION:]
                return "collision"
            if info["ego_lost"]:
                return "ego_lost"
            if step.terminated and info["arrived"]:
                return "arrived"
            if info["off_route_m"] > OFF_ROUTE_M:
                return "off_route"
            if (n_steps - best_step) * CONTROL_DT_S > NO_PROGRESS_S:
                return "no_progress"
            if step.truncated or n_steps >= profile.collect.max_frames:
                return "max_frames"
            return None

        episode = run_episode(env, policy, seed=job.seed, options={"route": route, "weather": job.weather},
                              on_step=record)
        end = episode.reason or "max_frames"  # the env ended it otherwise (terminated without arriving)
        e = np.asarray(expert_steps, bool)
        n_expert = int(full_expert_future(e, np.arange(max(len(e) - FUTURE_FRAMES, 0))).sum())
        route_labels = int(np.sum(has_label[:max(len(e) - FUTURE_FRAMES, 0)]))  # the dataset's frame range
        n = n_expert + route_labels
        if n:
            writer.finish({"end": end, "labelled_frames": n, "expert_labelled": n_expert, "route_labelled": route_labels,
                           "route_completion": episode.info["route_completion"]})
        else:
            writer.abort()
        return {"labelled_frames": n, "end": end, "takeovers": policy.takeovers}
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    finally:
        env.close()


def rollout(checkpoint: Path, profile: Profile, buffer: Path, iteration: int, town: str, seed: int, workers: int,
            progress: bool) -> dict:
    """Recovery episodes of the model in ``checkpoint`` until ``labelled_frames_per_iteration`` frames are
    labelled (``workers`` processes, one SUMO each)."""
    import multiprocessing as mp

    from tqdm import tqdm

    from lbc.data.collect import take_while
    from lbc.sim.towns import town_list

    cfg = profile.recover
    towns = town_list(town)  # episode k drives towns[k % len(towns)]
    ep_dir = buffer / "episodes"
    ep_dir.mkdir(parents=True, exist_ok=True)
    stats = {"iteration": iteration, "labelled_frames": 0, "episodes": 0, "takeovers": 0, "ends": {}}
    jobs = (RecoveryJob(str(ep_dir), f"ep_{iteration:03d}_{k:04d}", episode_seed(seed + 104_729 * (iteration + 1), k),
                        TRAIN_WEATHERS[k % len(TRAIN_WEATHERS)], towns[k % len(towns)], str(checkpoint), iteration)
            for k in range(1_000_000))
    more = lambda: stats["labelled_frames"] < cfg.labelled_frames_per_iteration  # noqa: E731
    bar = tqdm(total=cfg.labelled_frames_per_iteration, disable=not progress,
               desc=f"recover rollout {iteration + 1}/{cfg.iterations}")
    pool = mp.get_context("spawn").Pool(workers, maxtasksperchild=50) if workers > 1 else None
    results = (pool.imap_unordered(record_recovery_episode, take_while(jobs, more)) if pool is not None
               else (record_recovery_episode(j) for j in take_while(jobs, more)))
    try:
        for r in results:
            stats["labelled_frames"] += r["labelled_frames"]
            stats["episodes"] += 1
            stats["takeovers"] += r["takeovers"]
            stats["ends"][r["end"]] = stats["ends"].get(r["end"], 0) + 1
            bar.update(r["labelled_frames"])
            if not more():
                break
    finally:
        bar.close()
        if pool is not None:
            pool.terminate()
            pool.join()
        remove_partial_episodes(ep_dir)  # episodes cut short by the pool's end
    return stats


def draw_weights(n_expert: int, n_recover: int, recover_share: float) -> np.ndarray:
    """Per-frame draw weights: the recovery frames get ``recover_share`` of the total."""
    if n_recover == 0:
        return np.ones(n_expert)
    return group_share_weights(np.ones(n_expert + n_recover), np.arange(n_expert + n_recover) >= n_expert,
                               recover_share)


def train_recover(profile: Profile, data: Path, out: Path, *, init: Path, town: str | None = None, seed: int = 0,
                  workers: int = 1, rollout_workers: int = 1, progress: bool = True) -> dict:
    """Run (or resume) the recovery iterations from the privileged model ``init``; writes ``out/model.pt``
    (a privileged checkpoint: the teacher of the camera stages) after each."""
    cfg = profile.recover
    town = town or profile.collect.town
    config = {"stage": "recover", "profile": profile.to_dict(), "data": str(data), "init": str(init), "town": town,
              "seed": seed}
    out = Path(out)
    resume = prepare_out(out, config)
    if cfg.iterations < 1:
        raise LbcError(f"profile {profile.name!r} has no recovery iterations to run (recover.iterations = 0)")
    seed_everything(seed)
    net = build_net("privileged", profile).to(pick_device())
    train_cfg = dataclasses.replace(profile.privileged, lr=cfg.lr, lr_schedule="constant", epochs=1,
                                    max_iters=cfg.train_steps_per_iteration)
    opt = torch.optim.Adam(net.parameters(), lr=train_cfg.lr)
    start_it, history = 0, []
    if resume is not None:
        net.load_state_dict(resume["model"])
        opt.load_state_dict(resume["optimizer"])
        start_it, history = resume["iteration"], resume["history"]
    else:
        load_init(net, init, "privileged")
    expert, expert_val = split_by_episode(load_episodes(data, profile), profile.privileged.val_fraction, seed)
    val_ds = DrivingFrames(expert_val, profile, bev=True, rgb=False, need_future=True)
    buffer = out / "buffer"
    driving = out / "driving.pt"  # the model the rollout workers load
    log = tensorboard(out)
    for it in range(start_it, cfg.iterations):
        def drive(it=it) -> dict:
            remove_partial_episodes(buffer / "episodes")
            for stale in (buffer / "episodes").glob(f"ep_{it:03d}_*"):
                shutil.rmtree(stale, ignore_errors=True)  # a killed rollout of this iteration is redone whole
            save_checkpoint(driving, model_payload("privileged", profile, net, "recover", {"iteration": it}))
            started = time.perf_counter()
            stats = rollout(driving, profile, buffer, it, town, seed, rollout_workers, progress)
            stats["rollout_s"] = round(time.perf_counter() - started, 1)
            stats["buffer_frames"] = bound_buffer(buffer, cfg.buffer_frames)
            return stats

        stats = on_main(drive)  # rank 0 drives; every rank then trains on the buffer it wrote
        net.train()
        recovered = load_episodes(buffer, profile)
        ds = DrivingFrames(expert + recovered, profile, bev=True, rgb=False, need_future=True, augment_bev=True,
                           seed=seed, bev_augment_range=train_cfg.bev_augment_range)
        n_recover = int((ds.index.pairs[:, 0] >= len(expert)).sum())
        result = fit(net, opt, ds, train_cfg, seed=seed, workers=workers, progress=progress,
                     desc=f"recover train {it + 1}/{cfg.iterations}", epoch_offset=1000 * (it + 1),
                     weights=draw_weights(len(ds) - n_recover, n_recover, cfg.recover_share),
                     sample_loss=lambda model, batch, step: privileged_loss(model, batch),
                     validate=lambda: mean_loss(net, lambda b: privileged_loss(net, b), val_ds, train_cfg.batch_size),
                     publish=lambda v, s: None, log=log, state_path=None,
                     log_tag=lambda step, it=it: f"recover/train_loss_{it}")
        stats.update(recover_frames=n_recover, val_loss=result["val_loss"], samples_per_s=result["samples_per_s"],
                     train_s=result["wall_s"])
        history.append(stats)
        log.add_scalar("recover/val_loss", result["val_loss"], it)
        save_on_main(out / "model.pt", model_payload("privileged", profile, net, "recover",
                                                     {"iteration": it + 1, "history": history,
                                                      "val_loss": result["val_loss"]}))
        save_on_main(out / "last.pt", {"model": net.state_dict(), "optimizer": opt.state_dict(),
                                       "iteration": it + 1, "history": history})
    log.close()
    if not history and not (out / "model.pt").exists():
        raise LbcError(f"{out} has no recovery iterations to run")
    return {"stage": "recover", "iterations": len(history), "history": history, "checkpoint": str(out / "model.pt")}
