"""Closed-loop speed (``lbc speed loop``): steps/s of whole benchmark runs (worker start-up, net compilation and
every episode included), the autopilot and a learned agent on the same episodes, in one run."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from lbc.benchmark.records import EPISODES_FILE, resume_records
from lbc.benchmark.runner import BenchmarkConfig, run_benchmark


def run_loop_benchmark(agent: str, checkpoint: Path, *, suite: str = "nocrash", town: str = "town02",
                       tasks: str = "regular", routes: int = 8, workers: tuple[int, ...] = (1, 2),
                       progress: bool = True) -> list[dict]:
    """One record per (agent, workers): the autopilot's and ``agent``'s runs of the first ``routes`` routes of
    ``tasks`` (one seed, test weathers cycled), their steps, wall seconds, steps/s, and the learned agent's steps/s as
    a share of the autopilot's with as many workers."""
    records = []
    for n in workers:
        autopilot_rate = None
        for name, ckpt in (("autopilot", None), (agent, str(checkpoint))):
            cfg = BenchmarkConfig(suite=suite, town=town, agent=name, checkpoint=ckpt, tasks=tasks, seeds=1,
                                  routes=routes, weather_mode="cycle")
            with tempfile.TemporaryDirectory(prefix="lbc-speed-loop-") as tmp:
                start = time.perf_counter()
                run_benchmark(cfg, Path(tmp), workers=n, progress=progress)
                wall_s = time.perf_counter() - start
                episodes = resume_records(Path(tmp) / EPISODES_FILE)
            steps = sum(r.steps for r in episodes)
            record = {"agent": name, "suite": suite, "town": town, "tasks": tasks, "workers": n,
                      "episodes": len(episodes), "success": sum(r.success for r in episodes), "steps": steps,
                      "wall_s": round(wall_s, 2), "steps_per_s": round(steps / wall_s, 1)}
            if name == "autopilot":
                autopilot_rate = steps / wall_s
            else:
                record["share_of_autopilot"] = round(steps / wall_s / autopilot_rate, 3)
            records.append(record)
    return records
