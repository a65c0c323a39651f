"""``lbc benchmark``: run an agent on a suite's episodes; one JSON line per episode, resumable,
parallel (one SUMO per worker process, here or on Ray), an episode whose SUMO dies retried once then recorded."""

from __future__ import annotations

import hashlib
import json
import time
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from pathlib import Path

from tqdm import tqdm

from lbc.benchmark.records import (CONFIG_FILE, EPISODES_FILE, EpisodeRecord, append_record, episode_key,
                                   no_progress_failure, resume_records)
from lbc.benchmark.suites import STUCK_S, Task, get_tasks, get_weathers, load_routes, route_from_entry
from lbc.errors import LbcError
from lbc.executor import LOCAL, Executor, WorkerFailed, map_items, stop_pool
from lbc.fileio import write_json_atomic
from lbc.geometry import CONTROL_DT_S
from lbc.runtime import runtime_environment

STUCK_PROGRESS_M = 1.0


@dataclass(frozen=True)
class BenchmarkConfig:
    suite: str
    town: str
    agent: str
    checkpoint: str | None = None
    label: str | None = None
    tasks: str | None = None  # comma list; None = all of the suite
    weathers: str = "test"
    seeds: int = 3
    add_signals: bool = True
    routes: int | None = None  # first N routes of each task (None: all 25)
    weather_mode: str = "all"  # all: every weather x seed x route; cycle: one weather per (route, seed)
    max_steps: int | None = None  # cap on every episode's time limit (smoke runs only)
    # single controller fields replaced for this run: ``--set controller.KEY=VALUE`` as {KEY: VALUE}
    controller_overrides: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class EpisodeSpec:
    task: Task
    weather: str
    split: str
    seed: int
    route_id: int
    route_entry: dict

    @property
    def key(self) -> tuple:
        return episode_key(self.task.name, self.weather, self.seed, self.route_id)


DEFAULT_LABELS = {"autopilot": "AT", "privileged": "PV", "camera": "LBC", "direct": "direct"}


def episode_seed(suite: str, spec: EpisodeSpec, town: str) -> int:
    text = f"{suite}|{town}|{spec.task.name}|{spec.weather}|{spec.seed}|{spec.route_id}"
    return int(hashlib.sha256(text.encode()).hexdigest()[:8], 16)


def plan(cfg: BenchmarkConfig, routes: dict) -> list[EpisodeSpec]:
    """Every episode of the selection, in a fixed order (task, weather, seed, route)."""
    out = []
    weathers = get_weathers(cfg.suite, cfg.weathers)
    for task in get_tasks(cfg.suite, cfg.tasks):
        entries = routes["routes"][task.route_kind][:cfg.routes]
        if cfg.weather_mode == "cycle":  # per split, each (route, seed) gets one of its weathers in turn
            for split in dict.fromkeys(s for _, s in weathers):
                names = [w for w, s in weathers if s == split]
                for seed in range(cfg.seeds):
                    for entry in entries:
                        w = names[(entry["id"] + seed) % len(names)]
                        out.append(EpisodeSpec(task, w, split, seed, entry["id"], entry))
            continue
        for weather, split in weathers:
            for seed in range(cfg.seeds):
                for entry in entries:
                    out.append(EpisodeSpec(task, weather, split, seed, entry["id"], entry))
    return out


class EpisodeRunner:
    """Holds one agent and one env (per process) and drives episodes with them."""

    def __init__(self, cfg: BenchmarkConfig, agent=None):
        from lbc.env.episode import env_config_for
        from lbc.env.urban import UrbanDriveEnv
        from lbc.sim.traffic import TrafficConfig
        from lbc.sim.world import WorldConfig

        warnings.filterwarnings("ignore", message=".*no sidewalks.*")
        import torch

        torch.set_num_threads(1)  # one core per worker: parallelism is processes
        self.cfg = cfg
        self.agent = agent or load_agent(cfg)
        world = WorldConfig(town=cfg.town, traffic=TrafficConfig("empty"), add_signals=cfg.add_signals)
        self.env = UrbanDriveEnv(env_config_for(self.agent, world=world))

    def run(self, spec: EpisodeSpec) -> EpisodeRecord:
        from lbc.env.episode import run_episode

        env, agent, task = self.env, self.agent, spec.task
        start = time.perf_counter()
        route = route_from_entry(env.world.roadmap, spec.route_entry)
        limit = task.time_limit_steps(route.length_m)
        if self.cfg.max_steps is not None:
            limit = min(limit, self.cfg.max_steps)
        best_s, best_step, best_distance_m = 0.0, 0, 0.0

        def judge(step) -> str | None:
            """The episode's end: "success" or its failure; None while it goes on."""
            nonlocal best_s, best_step, best_distance_m
            info, steps = step.info, step.episode.steps
            progress_m = info["route_completion"] * route.length_m
            if progress_m > best_s + STUCK_PROGRESS_M:
                best_s, best_step, best_distance_m = progress_m, steps, info["distance_m"]
            if step.terminated and info["arrived"]:
                return "success"
            if task.collision_fails and info["collisions"]:
                return "collision"
            if info["ego_lost"]:
                return "ego_lost"
            # only the time limit ends an ego that stands or crawls, as in CARLA's suites (it may be waiting for a
            # gap); one that drives off its route without progress for STUCK_S ends there (it never comes back)
            stalled = (steps - best_step) * CONTROL_DT_S >= STUCK_S
            failure = (no_progress_failure(info["off_route_m"], info["distance_m"] - best_distance_m) if stalled
                       else None)
            if failure == "off_route":
                return failure
            if step.truncated:
                return failure or "timeout"
            return None

        episode = run_episode(env, agent, seed=episode_seed(self.cfg.suite, spec, self.cfg.town),
                              options={"route": route, "weather": spec.weather, "traffic": task.traffic,
                                       "max_steps": limit}, on_step=judge)
        info, steps = episode.info, episode.steps
        success = episode.reason == "success"
        failure = None if success else episode.reason or "timeout"  # the env ended it otherwise
        return EpisodeRecord(
            suite=self.cfg.suite, task=task.name, town=env.world.town.name, weather=spec.weather,
            weather_split=spec.split, seed=spec.seed, route_id=spec.route_id, agent=self.cfg.agent,
            label=self.cfg.label or DEFAULT_LABELS.get(self.cfg.agent, self.cfg.agent), success=success,
            failure=failure, time_s=round(steps * CONTROL_DT_S, 1), time_limit_s=round(limit * CONTROL_DT_S, 1),
            distance_m=round(info["distance_m"], 2), route_length_m=round(route.length_m, 2),
            route_completion=round(info["route_completion"], 4), steps=steps,
            wall_s=round(time.perf_counter() - start, 2), collisions=episode.collisions,
            red_lights=episode.red_lights, error=None,
            end_off_route_m=round(info["off_route_m"], 2),
            no_progress_driven_m=round(info["distance_m"] - best_distance_m, 2), creep_times_s=_creep_times_s(agent))


def load_agent(cfg: BenchmarkConfig):
    """The agent of ``cfg`` (a learned one loads its checkpoint: once per process, by the caller)."""
    from lbc.agents.registry import make_agent

    return make_agent(cfg.agent, Path(cfg.checkpoint) if cfg.checkpoint else None, cfg.controller_overrides)


def _creep_times_s(agent) -> list[float] | None:
    """When the agent's controller began a creep this episode; None for agents without one or with creeping off."""
    controller = getattr(agent, "controller", None)
    if controller is None or not controller.cfg.creep_after_s:
        return None
    return [round(step * CONTROL_DT_S, 1) for step in controller.creep_start_steps]


_RUNNER: EpisodeRunner | None = None


def _init_worker(cfg: BenchmarkConfig) -> None:
    global _RUNNER
    _RUNNER = EpisodeRunner(cfg)


def _run_in_worker(spec: EpisodeSpec) -> EpisodeRecord:
    assert _RUNNER is not None
    return _RUNNER.run(spec)


class RetryingRunner:
    """An :class:`EpisodeRunner` that drives an episode whose SUMO died once more in a fresh world; after a second
    death it raises (the next episode gets a fresh world too)."""

    def __init__(self, cfg: BenchmarkConfig, agent=None):
        self.cfg, self.agent = cfg, agent
        self.runner = EpisodeRunner(cfg, agent)

    def run(self, spec: EpisodeSpec) -> EpisodeRecord:
        for attempt in (1, 2):
            try:
                return self.runner.run(spec)
            except Exception:
                self.runner = EpisodeRunner(self.cfg, self.agent)
                if attempt == 2:
                    raise


def ray_episode_runner(cfg: BenchmarkConfig):
    """A Ray worker's episode function (a :class:`RetryingRunner` of its own)."""
    return RetryingRunner(cfg).run


def _error_record(cfg: BenchmarkConfig, spec: EpisodeSpec, town: str, exc: BaseException) -> EpisodeRecord:
    return EpisodeRecord(
        suite=cfg.suite, task=spec.task.name, town=town, weather=spec.weather, weather_split=spec.split,
        seed=spec.seed, route_id=spec.route_id, agent=cfg.agent,
        label=cfg.label or DEFAULT_LABELS.get(cfg.agent, cfg.agent), success=False, failure="error", time_s=0.0,
        time_limit_s=0.0, distance_m=0.0, route_length_m=float(spec.route_entry.get("length_m", 0.0)),
        route_completion=0.0, steps=0, wall_s=0.0, error=f"{type(exc).__name__}: {exc}"[:300])


def prepare_folder(cfg: BenchmarkConfig, out: Path, agent) -> tuple[dict, list[EpisodeRecord], str]:
    """Check/write config.json and routes.json (a learned ``agent``'s profile and controller recorded); return
    routes, finished records and the town name."""
    from lbc.sim.roadmap import load_roadmap
    from lbc.sim.towns import resolve_town

    town = resolve_town(cfg.town, cfg.add_signals)
    roadmap = load_roadmap(town.net_path)
    routes = load_routes(town.name, town.builtin, roadmap)
    out.mkdir(parents=True, exist_ok=True)
    config = {**asdict(cfg), "town": town.name, "town_arg": cfg.town, "town_builtin": town.builtin,
              "net_path": str(town.net_path), "label": cfg.label or DEFAULT_LABELS.get(cfg.agent, cfg.agent),
              "weathers": [w for w, _ in get_weathers(cfg.suite, cfg.weathers)]}
    if cfg.checkpoint:
        from lbc.agents.control import controller_to_dict

        config["profile"] = agent.profile.name  # the checkpoint's
        config["controller"] = controller_to_dict(agent.controller.cfg)
        config["inference"] = agent.inference_backend  # its float rounding drives the closed loop too
    # what this run drives on (not compared on resume; a resume records its own machine)
    config["environment"] = runtime_environment(with_torch_cpu=bool(cfg.checkpoint))
    path = out / CONFIG_FILE
    if path.exists():
        old = json.loads(path.read_text())
        for k in ("suite", "town", "agent", "checkpoint", "label", "controller_overrides",
                  *(("inference",) if cfg.checkpoint else ())):
            if k not in old:
                raise LbcError(f"{out} holds results of another lbc ({k} not recorded there); use another --out")
            if old[k] != config.get(k):
                raise LbcError(f"{out} holds results of another run ({k}: {old[k]!r} there, {config.get(k)!r} "
                               "now); use another --out")
        unknown = sorted(set(old) - set(config))
        if unknown:
            raise LbcError(f"{out} holds results of another lbc ({', '.join(unknown)} recorded there, not now); use "
                           "another --out")
        config["tasks"], config["weathers"] = old.get("tasks"), sorted(set(old["weathers"]) | set(config["weathers"]))
        config["seeds"] = max(old.get("seeds", 0), cfg.seeds)
    write_json_atomic(path, config)
    write_json_atomic(out / "routes.json", routes)
    return routes, resume_records(out / EPISODES_FILE), town.name


def run_benchmark(cfg: BenchmarkConfig, out: Path, workers: int = 1, episodes: int | None = None,
                  progress: bool = True, executor: Executor = LOCAL) -> dict:
    """Run every not-yet-finished episode of the selection (``workers`` processes here, or ``workers`` Ray workers);
    returns a summary."""
    if workers < 1:
        raise LbcError(f"--workers must be >= 1, got {workers}")
    if cfg.seeds < 1:
        raise LbcError(f"--seeds must be >= 1, got {cfg.seeds}")
    if cfg.weather_mode not in ("all", "cycle"):
        raise LbcError(f"unknown weather mode {cfg.weather_mode!r}; valid choices: all, cycle")
    if cfg.routes is not None and not 1 <= cfg.routes <= 25:
        raise LbcError(f"--routes must be in 1..25, got {cfg.routes}")
    agent = load_agent(cfg)  # fails early, one clear line; the workers load their own
    out = Path(out)
    routes, done, town_name = prepare_folder(cfg, out, agent)
    specs = plan(cfg, routes)
    if episodes is not None:
        specs = specs[:episodes]
    finished = {r.key for r in done}
    todo = [s for s in specs if s.key not in finished]
    selected = {s.key for s in specs}
    records = [r for r in done if r.key in selected]
    bar = tqdm(total=len(specs), initial=len(specs) - len(todo), disable=not progress, unit="ep",
               desc=f"{cfg.suite} {town_name} {cfg.agent}")

    def finish(record: EpisodeRecord) -> None:
        append_record(out / EPISODES_FILE, record)
        records.append(record)
        bar.update(1)
        ok = sum(r.success for r in records)
        bar.set_postfix(success=f"{ok}/{len(records)} ({100 * ok / len(records):.0f}%)")

    start = time.perf_counter()
    try:
        if executor.is_ray:
            for spec, result in map_items(executor, ray_episode_runner, (cfg,), todo, workers, name="benchmark"):
                finish(_error_record(cfg, spec, town_name, result) if isinstance(result, WorkerFailed) else result)
        elif workers == 1:
            runner = RetryingRunner(cfg, agent) if todo else None
            for spec in todo:
                try:
                    record = runner.run(spec)
                except Exception as exc:  # SUMO died twice: give up on this episode
                    record = _error_record(cfg, spec, town_name, exc)
                finish(record)
        else:
            _run_parallel(cfg, todo, workers, finish, town_name)
    finally:
        bar.close()
    ok = sum(r.success for r in records)
    return {"out": str(out), "episodes": len(records), "success": ok,
            "success_rate": round(ok / max(len(records), 1), 4), "new_episodes": len(todo),
            "wall_s": round(time.perf_counter() - start, 1)}


def _run_parallel(cfg: BenchmarkConfig, todo: list[EpisodeSpec], workers: int, finish, town_name: str) -> None:
    attempts: dict[tuple, int] = {}
    pending = list(todo)
    while pending:
        retry: list[EpisodeSpec] = []
        pool = ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=_init_worker, initargs=(cfg,))
        try:
            futures = {pool.submit(_run_in_worker, s): s for s in pending}
            for fut in as_completed(futures):
                spec = futures[fut]
                try:
                    finish(fut.result())
                except (Exception, BrokenProcessPool) as exc:
                    attempts[spec.key] = attempts.get(spec.key, 0) + 1
                    if attempts[spec.key] >= 2:
                        finish(_error_record(cfg, spec, town_name, exc))
                    else:
                        retry.append(spec)
        except BaseException:  # interrupted (Ctrl-C, `kill`): stop the workers' episodes too, keep what is written
            stop_pool(pool)
            raise
        pool.shutdown()
        pending = retry
