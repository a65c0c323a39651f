"""``lbc collect``: the autopilot drives random routes; every frame is recorded (expert data).

Resumable: each episode ``ep_NNNNN`` is published atomically or marked ``ep_NNNNN.dropped``
(failed validation), so a rerun of the same command skips finished indices and goes on.
"""

from __future__ import annotations

import dataclasses
import json
import multiprocessing as mp
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from lbc.data.augment import random_view
from lbc.data.episodes import (DROPPED_SUFFIX, FORMAT_VERSION, EpisodeWriter, episode_files, publish_episode_files,
                               remove_partial_episodes)
from lbc.data.side_views import view_snapshot
from lbc.errors import LbcError, choose
from lbc.executor import LOCAL, Executor, WorkerFailed, map_items
from lbc.fileio import read_json, write_json_atomic
from lbc.profiles import Profile
from lbc.sensors.bev import bev_record
from lbc.sensors.camera import CameraConfig
from lbc.sensors.weather import TRAIN_WEATHERS, WEATHERS
from lbc.sim.towns import SIGNAL_PROGRAMS
from lbc.sim.traffic import TrafficConfig

DROP_BEFORE_COLLISION = 5  # frames kept out of the data before a collision
SIDE_VIEW_STREAM = 7  # the side views' random stream of an episode: (episode seed, this)
WEATHER_SPLITS: dict[str, tuple[str, ...]] = {"train": TRAIN_WEATHERS, "all": WEATHERS}


def parse_weathers(spec: str) -> tuple[str, ...]:
    """A split name (train, all) or a comma-separated list of weather names."""
    if spec in WEATHER_SPLITS:
        return WEATHER_SPLITS[spec]
    return tuple(choose("weather", w.strip(), WEATHERS) for w in spec.split(",") if w.strip())


def episode_seed(base_seed: int, index: int) -> int:
    return (int(base_seed) * 1_000_003 + int(index)) % (2**31 - 1)


@dataclass(frozen=True)
class EpisodeJob:
    """Everything one worker needs to record one expert episode."""

    episodes_dir: str
    index: int
    seed: int
    town: str
    weather: str
    traffic: str
    camera: CameraConfig
    max_frames: int
    min_frames: int
    min_route_m: float
    max_route_m: float
    side_views: bool  # also render a side view per frame (lbc/data/side_views.py)
    side_view_range: tuple[float, float]  # the side views' max rotation (deg) and lateral shift (m)
    seg_labels: bool = False  # also record each image's semantic classes (lbc/sensors/camera_labels.py)


def record_expert_episode(job: EpisodeJob) -> dict:
    """Drive one episode with the autopilot and write it; returns a summary (kept or dropped)."""
    from lbc.agents.autopilot import AutopilotAgent
    from lbc.env.episode import env_config_for, run_episode
    from lbc.env.urban import SENSORS, UrbanDriveEnv
    from lbc.sim.routes import random_route
    from lbc.sim.world import WorldConfig

    warnings.filterwarnings("ignore", message=".*no sidewalks.*")
    name = f"ep_{job.index:05d}"
    agent = AutopilotAgent()  # SUMO drives the ego
    world = WorldConfig(town=job.town, weather=job.weather, traffic=TrafficConfig(job.traffic))
    env = UrbanDriveEnv(env_config_for(agent, world=world, sensors=SENSORS, camera=job.camera,
                                       max_steps=job.max_frames))
    start = time.perf_counter()
    writer = None
    try:
        route = random_route(env.world.roadmap, np.random.default_rng(job.seed), job.min_route_m, job.max_route_m)
        side_rng = np.random.default_rng((job.seed, SIDE_VIEW_STREAM))

        def record(step) -> str | None:
            nonlocal writer
            if writer is None:
                meta = {"kind": "expert", "index": job.index, "seed": job.seed, "town": step.episode.reset_info["town"],
                        "weather": job.weather, "traffic": job.traffic, "route_edges": list(route.edges),
                        "route_length_m": route.length_m, "camera": dataclasses.asdict(job.camera)}
                writer = EpisodeWriter(Path(job.episodes_dir), name, meta)
            extra = {"seg": env.render_seg(step.snapshot)} if job.seg_labels else {}
            if job.side_views:  # rendered from the snapshot the frame's own images came from
                view = random_view(side_rng, *job.side_view_range)
                moved = view_snapshot(step.snapshot, view)
                extra.update(side_rgb=env.render_rgb(moved), side_view=view)
                if job.seg_labels:
                    extra["side_seg"] = env.render_seg(moved)
            writer.add_step(step, **extra)
            info = step.info
            if info["collisions"]:
                writer.drop_last(DROP_BEFORE_COLLISION)
                return "collision"
            if info["ego_lost"]:
                return "ego_lost"
            if step.terminated or step.truncated:
                return "arrived" if info["arrived"] else "timeout"
            return None

        episode = run_episode(env, agent, seed=job.seed, options={"route": route}, on_step=record)
        reason, info = episode.reason, episode.info
        n = len(writer)
        summary = {"index": job.index, "frames": n, "end": reason, "weather": job.weather,
                   "route_completion": info["route_completion"], "wall_s": round(time.perf_counter() - start, 2)}
        problem = None
        if reason == "ego_lost":
            problem = "SUMO lost the ego"
        elif n < job.min_frames:
            problem = f"only {n} frames (< {job.min_frames})"
        if problem:
            writer.abort()
            write_json_atomic(Path(job.episodes_dir) / f"{name}{DROPPED_SUFFIX}", {**summary, "why": problem})
            return {**summary, "kept": False, "why": problem}
        writer.finish({"end": reason, "collisions": episode.collisions, "red_lights": episode.red_lights,
                       "route_completion": info["route_completion"]})
        return {**summary, "kept": True}
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    finally:
        env.close()


def ray_expert_recorder():
    """A Ray worker's episode function: records into a folder of its own and returns the summary and the
    episode's files (the driver publishes them)."""
    import tempfile

    def record(job: EpisodeJob) -> tuple[dict, dict[str, bytes]]:
        with tempfile.TemporaryDirectory(prefix="lbc-collect-") as tmp:
            summary = record_expert_episode(dataclasses.replace(job, episodes_dir=tmp))
            return summary, episode_files(Path(tmp), f"ep_{job.index:05d}")

    return record


def _dataset_manifest(profile: Profile, town: str, weathers: tuple[str, ...], traffic: str, seed: int) -> dict:
    """What the dataset's episodes share: a resume must collect with the same (``collect``: the profile's collect
    config with its overrides, all but the episode count, which a resume may raise)."""
    settings = {k: v for k, v in dataclasses.asdict(profile.collect).items() if k not in ("episodes", "town",
                                                                                           "weathers", "traffic")}
    return {"format_version": FORMAT_VERSION, "kind": "expert", "profile": profile.name,
            "camera": dataclasses.asdict(profile.camera), "town": town, "weathers": list(weathers),
            "traffic": traffic, "seed": seed, "collect": settings, "bev": bev_record(),
            "signals": dict(SIGNAL_PROGRAMS)}


def check_manifest(out: Path, manifest: dict) -> None:
    """Refuse to mix data collected with other settings into one folder (a setting recorded on one side only
    differs too)."""
    path = out / "dataset.json"
    old = read_json(path, "delete it (the episodes are kept) or use another --out")
    if old is not None:
        diff = sorted(k for k in set(old) | set(manifest) if old.get(k) != manifest.get(k))
        if diff:
            there = ", ".join(f"{k}: {old[k]!r} there, not recorded now" if k not in manifest else
                              f"{k}: not recorded there, {manifest[k]!r} now" if k not in old else
                              f"{k}: {old[k]!r} there, {manifest[k]!r} now" for k in diff)
            raise LbcError(f"{out} holds a dataset collected with other settings ({there}); use another --out")
    write_json_atomic(path, manifest)


def collect(out: Path, profile: Profile, *, town: str | None = None, weathers: str | None = None,
            traffic: str | None = None, episodes: int | None = None, workers: int = 1, seed: int = 0,
            progress: bool = True, executor: Executor = LOCAL) -> dict:
    """Record expert episodes into ``out/episodes`` until ``episodes`` are kept (resumable); ``town`` may be a comma
    list of towns, which the episodes take in turn. On Ray, the driver keeps the episodes in index order, so the
    dataset is the one a single local worker records."""
    from lbc.sim.towns import town_list
    from lbc.sim.traffic import TRAFFIC_LEVELS

    c = profile.collect
    town = town or c.town
    towns = town_list(town)  # fail early with a clear error; episode i drives towns[i % len(towns)]
    weather_list = parse_weathers(weathers or c.weathers)
    if not weather_list:
        raise LbcError("no weathers given; use a split name (train, all) or names like ClearNoon,WetNoon")
    traffic = choose("traffic level", traffic or c.traffic, TRAFFIC_LEVELS)
    target = c.episodes if episodes is None else episodes
    if target <= 0 or workers <= 0:
        raise LbcError("--episodes and --workers must be positive")
    out = Path(out)
    ep_dir = out / "episodes"
    out.mkdir(parents=True, exist_ok=True)
    check_manifest(out, _dataset_manifest(profile, town, weather_list, traffic, seed))  # before anything is made
    ep_dir.mkdir(exist_ok=True)
    remove_partial_episodes(ep_dir)  # left by a killed run

    def done(i: int) -> str | None:
        if (ep_dir / f"ep_{i:05d}" / "meta.json").exists():
            return "kept"
        if (ep_dir / f"ep_{i:05d}{DROPPED_SUFFIX}").exists():
            return "dropped"
        return None

    kept = sum(1 for p in ep_dir.glob("ep_*") if p.is_dir())
    max_index = 3 * target + 10  # stop trying after this many indices (too many dropped)

    def job(i: int) -> EpisodeJob:
        s = episode_seed(seed, i)
        return EpisodeJob(str(ep_dir), i, s, towns[i % len(towns)], weather_list[i % len(weather_list)], traffic,
                          profile.camera, c.max_frames, c.min_frames, c.min_route_m, c.max_route_m, c.side_views,
                          (c.side_view_rotation_deg, c.side_view_shift_m), c.seg_labels)

    jobs = (job(i) for i in range(max_index) if done(i) is None)
    frames = 0
    start = time.perf_counter()
    bar = tqdm(total=target, initial=min(kept, target), disable=not progress, unit="ep", desc="collect")
    dropped = 0

    def from_ray():
        """Each result in index order, its files published (those past the target discarded)."""
        for job, result in map_items(executor, ray_expert_recorder, (), jobs, workers, ordered=True,
                                     more=lambda in_flight: kept + in_flight < target, name="collect"):
            if isinstance(result, WorkerFailed):
                raise LbcError(f"episode {job.index} failed on Ray ({result}); rerun the same command to resume")
            if kept >= target:
                continue
            summary, files = result
            publish_episode_files(ep_dir, f"ep_{job.index:05d}", files)
            yield summary

    if executor.is_ray:
        results, pool = from_ray(), None
    elif workers == 1:
        results = (record_expert_episode(j) for j in take_while(jobs, lambda: kept < target))
        pool = None
    else:
        pool = mp.get_context("spawn").Pool(workers, maxtasksperchild=20)
        results = pool.imap_unordered(record_expert_episode, take_while(jobs, lambda: kept < target + workers))
    try:
        for r in results:
            if r["kept"]:
                kept += 1
                frames += r["frames"]
                bar.update(1)
            else:
                dropped += 1
            fps = frames / max(time.perf_counter() - start, 1e-9)
            bar.set_postfix(frames=frames, fps=f"{fps:.0f}", dropped=dropped)
            if kept >= target and (pool is not None or executor.is_ray):
                break
    finally:
        bar.close()
        if executor.is_ray:
            results.close()  # its workers stopped
        if pool is not None:
            pool.terminate()
            pool.join()
            remove_partial_episodes(ep_dir)  # the episodes the stopped workers were recording
    wall = time.perf_counter() - start
    stats = dataset_stats(out)
    stats.update(new_frames=frames, wall_s=round(wall, 1), frames_per_s=round(frames / wall, 1) if wall > 0 else None,
                 dropped_this_run=dropped)
    return stats


def take_while(it, cond):
    """Items of ``it`` while ``cond()`` holds (checked before each, so a pool stops being fed in time)."""
    for x in it:
        if not cond():
            return
        yield x


def dataset_stats(out: Path) -> dict:
    """Episodes, frames and size on disk of a dataset folder."""
    ep_dir = Path(out) / "episodes"
    episodes = [p for p in sorted(ep_dir.glob("ep_*")) if p.is_dir()]
    n_frames = 0
    size = 0
    for p in episodes:
        meta = json.loads((p / "meta.json").read_text())
        n_frames += meta["n_frames"]
        size += sum(f.stat().st_size for f in p.iterdir())
    return {"episodes": len(episodes), "frames": n_frames, "megabytes": round(size / 1e6, 2),
            "mb_per_1k_frames": round(size / 1e6 / max(n_frames, 1) * 1000, 2)}
