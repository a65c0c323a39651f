"""``lbc reproduce``: the whole chain, every stage resumable — collect, privileged, recover, distill, dagger,
the direct baseline and the ablation variants, every benchmark for every agent, the report."""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from lbc.errors import LbcError
from lbc.executor import LOCAL, Executor
from lbc.fileio import read_json, write_json_atomic
from lbc.overrides import apply_overrides
from lbc.profiles import Profile, get_profile

TRAIN_TOWN, TEST_TOWN = "town01", "town02"
SUITES = ("corl2017", "nocrash")


@dataclass(frozen=True)
class BenchPlan:
    """How much of the suites a reproduction runs."""

    columns: tuple[tuple[str, str], ...]  # (town, weather split)
    seeds: int
    routes: int | None  # routes per task (None: all 25)
    weather_mode: str  # all | cycle
    max_steps: int | None = None  # smoke: cap every episode (untrained agents would drive to the limit)


def bench_plan(profile: Profile, quick: bool) -> BenchPlan:
    """paper: the full suites; cpu/smoke: 10 routes per task, one weather of the split per (route, seed)."""
    columns = ((TEST_TOWN, "test"),) if quick else ((TRAIN_TOWN, "train"), (TEST_TOWN, "test"))
    seeds = 1 if quick else 3
    if profile.name == "paper":
        return BenchPlan(columns, seeds, None, "all")
    if profile.name == "smoke":
        return BenchPlan(columns, 1, 1, "cycle", max_steps=100)
    return BenchPlan(columns, seeds, 10, "cycle")


class Stages:
    """Runs named stages in order, records their wall time and result in ``out/stages.json``."""

    def __init__(self, out: Path, progress: bool):
        self.path = out / "stages.json"
        self.progress = progress
        self.done: dict[str, dict] = read_json(self.path, "delete it and rerun (every stage resumes from its own "
                                               "files; only this log of wall times and stage summaries is lost)", {})

    def run(self, name: str, fn: Callable[[], dict]) -> dict:
        if name in self.done:
            self._say(f"[skip] {name}: done earlier ({self.done[name]['wall_s']} s)")
            return self.done[name]["result"]
        self._say(f"[run ] {name} ...")
        start = time.perf_counter()
        result = fn()
        wall = round(time.perf_counter() - start, 1)
        self.done[name] = {"wall_s": wall, "result": result}
        write_json_atomic(self.path, self.done)
        self._say(f"[done] {name} in {wall} s")
        return result

    def _say(self, line: str) -> None:
        if self.progress:
            print(f"lbc reproduce: {line}", flush=True)


def reproduce(profile_name: str, out: Path, quick: bool = False, workers: int = 2,
              overrides: Mapping[str, str] | None = None, progress: bool = True, executor: Executor = LOCAL) -> dict:
    """Run (or resume) the full reproduction into ``out``; returns the stage summary. ``overrides`` (``--set``)
    replace fields of the profile for every stage; ``executor``: where collection, DAgger rollouts and benchmarks
    run (``workers`` of them)."""
    from lbc.benchmark.report import write_report
    from lbc.benchmark.runner import BenchmarkConfig, run_benchmark
    from lbc.data.collect import collect
    from lbc.train.dagger import train_dagger
    from lbc.train.distill import train_camera
    from lbc.train.privileged import train_privileged
    from lbc.train.recover import train_recover

    overrides = dict(overrides or {})
    profile = apply_overrides(get_profile(profile_name), overrides)
    if workers < 1:
        raise LbcError(f"--workers must be >= 1, got {workers}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    # training is the same in both plans, and a benchmark folder extends to more seeds and weathers, so a full
    # run after --quick (or the reverse) reuses what is done; only the profile and its overrides have to match
    settings_path = out / "reproduce.json"
    settings = {"profile": profile.name, "overrides": overrides}
    old = read_json(settings_path, "delete it (it only records the profile and its overrides) or use another --out",
                    settings)
    if old != settings:
        raise LbcError(f"{out} holds a reproduction of another profile or other --set overrides ({old} there, "
                       f"{settings} now); use another --out")
    write_json_atomic(settings_path, settings)
    st = Stages(out, progress)
    data = out / "data"
    # the recovery stage is optional (recover.iterations = 0: the privileged net is the teacher)
    teacher = out / ("recover" if profile.recover.iterations > 0 else "privileged") / "model.pt"
    loader_workers = 0 if profile.name == "smoke" else 1
    train = dict(workers=loader_workers, progress=progress)
    town_arg = profile.collect.town
    st.run("collect", lambda: collect(data, profile, workers=workers, progress=progress, executor=executor))
    st.run("train privileged", lambda: train_privileged(profile, data, out / "privileged", **train))
    if profile.recover.iterations > 0:
        st.run("train recover", lambda: train_recover(profile, data, out / "recover",
                                                      init=out / "privileged" / "model.pt", town=town_arg,
                                                      rollout_workers=workers, **train))
    st.run("train distill (all branches)", lambda: train_camera(profile, data, out / "distill", teacher_path=teacher,
                                                                 **train))
    rollouts = dict(executor=executor, rollout_workers=workers)
    st.run("train dagger", lambda: train_dagger(profile, data, out / "dagger", teacher_path=teacher,
                                                init=out / "distill" / "model.pt", town=town_arg, **rollouts, **train))
    st.run("train direct", lambda: train_camera(profile, data, out / "direct", teacher_path=None, **train))

    plan = bench_plan(profile, quick)
    agents = [("AT", "autopilot", None), ("PV", "privileged", teacher), ("LBC", "camera", out / "dagger" / "model.pt"),
              ("direct", "direct", out / "direct" / "model.pt")]
    dirs: list[Path] = []

    def bench(label: str, agent: str, ckpt: Path | None, suite: str, town: str, split: str, tasks: str | None) -> None:
        folder = out / "bench" / f"{suite}_{town}_{split}_{label.replace('+', 'plus-')}"
        cfg = BenchmarkConfig(suite=suite, town=town, agent=agent, checkpoint=str(ckpt) if ckpt else None,
                              label=label, tasks=tasks, weathers=split, seeds=plan.seeds, routes=plan.routes,
                              weather_mode=plan.weather_mode, max_steps=plan.max_steps)
        dirs.append(folder)
        seeds = f"{plan.seeds} seed{'s' if plan.seeds > 1 else ''}"
        st.run(f"benchmark {suite} {town}/{split} {label} ({seeds})",
               lambda: run_benchmark(cfg, folder, workers=workers, progress=progress, executor=executor))

    # the main agents first: their tables are complete before the ablation's extra trainings begin
    for label, agent, ckpt in agents:
        for suite in SUITES:
            for town, split in plan.columns:
                bench(label, agent, ckpt, suite, town, split, None)
    st.run("ablation: distill (taken branch)", lambda: train_camera(
        profile, data, out / "ablation" / "distill_taken", teacher_path=teacher, branches="taken", **train))
    st.run("ablation: dagger (taken branch)", lambda: train_dagger(
        profile, data, out / "ablation" / "dagger_taken", teacher_path=teacher,
        init=out / "ablation" / "distill_taken" / "model.pt", town=town_arg, branches="taken", **rollouts, **train))
    ablation = [("two-stage", out / "ablation" / "distill_taken" / "model.pt"),
                ("+on-policy", out / "ablation" / "dagger_taken" / "model.pt"),
                ("+white-box", out / "distill" / "model.pt"), ("+both", out / "dagger" / "model.pt")]
    for label, ckpt in ablation:
        bench(label, "camera", ckpt, "corl2017", TEST_TOWN, "test", "navigation")
    st.run("report (quick)" if quick else "report", lambda: {"report": str(write_report(dirs, out / "report"))})
    total = round(sum(v["wall_s"] for v in st.done.values()), 1)
    summary = {"out": str(out), "profile": profile.name, "quick": quick, "stages": len(st.done),
               "total_wall_s": total, "report": str(out / "report" / "report.md")}
    write_json_atomic(out / "summary.json", summary)
    return summary
