"""Privileged controller variants on the 25 town01 NoCrash-regular routes (training weathers cycled), as
``lbc benchmark --agent privileged ... --weather-mode cycle --seeds N`` drives them, with the controller replaced.

    python docs/results/cpu-session9/privileged_controller_sweep.py CHECKPOINT VARIANT SEEDS [WORKERS [AGENT]] > summary.json

VARIANT: lateral gains (kp of the turn / lane commands): ``kp2.0`` (the privileged controller until session 9,
2.0 / 1.8), ``kp1.5`` (1.5 / 1.3), ``kp1.0`` (the official 1.0 / 0.8), or ``tA-lB`` for turn kp A, lane kp B
(e.g. ``t1.0-l1.8``); a suffix ``-rear`` pursues from the rear axle (``pursuit_origin_m`` = -wheelbase / 2).
AGENT ``camera`` drives a camera checkpoint instead, with the camera controller (VARIANT ``official``, or
``official-rear``; ``officialxF`` scales its proportional lateral gains by F, e.g. ``officialx2-rear``). Episode records go to
``sweep_VARIANT_<checkpoint folder>.jsonl`` in the working directory.
"""

import dataclasses
import json
import multiprocessing as mp
import sys
from collections import Counter
from pathlib import Path

from lbc.agents.control import CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, PIDGains, WaypointController
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan

ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


def lateral(turn_kp: float, lane_kp: float) -> dict[int, PIDGains]:
    return {1: PIDGains(turn_kp, 0.1, 0.0), 2: PIDGains(turn_kp, 0.1, 0.0), 3: PIDGains(lane_kp, 0.1, 0.0),
            4: PIDGains(lane_kp, 0.1, 0.0)}


NAMED = {"kp2.0": (2.0, 1.8), "kp1.5": (1.5, 1.3), "kp1.0": (1.0, 0.8)}


def variant(name: str):
    base, rear = name.removesuffix("-rear"), name.endswith("-rear")
    origin = -0.5 * PRIVILEGED_CONTROLLER.wheelbase_m if rear else 0.0
    if base.startswith("official"):
        scale = float(base.removeprefix("officialx")) if base != "official" else 1.0
        lat = {c: dataclasses.replace(g, kp=g.kp * scale) for c, g in CAMERA_CONTROLLER.lateral.items()}
        return dataclasses.replace(CAMERA_CONTROLLER, lateral=lat, pursuit_origin_m=origin)
    turn, lane = NAMED[base] if base in NAMED else (float(v[1:]) for v in base.split("-"))
    return dataclasses.replace(PRIVILEGED_CONTROLLER, lateral=lateral(turn, lane), pursuit_origin_m=origin)


def bench_config(checkpoint: str, seeds: int) -> BenchmarkConfig:
    agent = sys.argv[5] if len(sys.argv) > 5 else "privileged"
    return BenchmarkConfig(suite="nocrash", town="town01", agent=agent, checkpoint=checkpoint, tasks="regular",
                           weathers="train", seeds=seeds, weather_mode="cycle")


def drive(args: tuple[str, str, int, list[int]]) -> list[dict]:
    checkpoint, name, seeds, indices = args
    cfg = bench_config(checkpoint, seeds)
    runner = EpisodeRunner(cfg)
    runner.agent.controller = WaypointController(variant(name))
    specs = plan(cfg, json.loads(ROUTES.read_text()))
    return [dataclasses.asdict(runner.run(specs[i])) for i in indices]


def main() -> None:
    checkpoint, name, seeds = sys.argv[1], sys.argv[2], int(sys.argv[3])
    workers = int(sys.argv[4]) if len(sys.argv) > 4 else 2
    n = len(plan(bench_config(checkpoint, seeds), json.loads(ROUTES.read_text())))
    with mp.get_context("spawn").Pool(workers) as pool:
        parts = pool.map(drive, [(checkpoint, name, seeds, list(range(k, n, workers))) for k in range(workers)])
    records = sorted((r for part in parts for r in part), key=lambda r: (r["seed"], r["route_id"]))
    ends = Counter((r["failure"] or "success") + (":" + r["collisions"][0]["kind"] if r["collisions"] else "")
                   for r in records)
    km = sum(r["distance_m"] for r in records) / 1000
    print(json.dumps({"variant": name, "checkpoint": checkpoint, "seeds": seeds,
                      "controller": dataclasses.asdict(variant(name)),
                      "success": sum(r["success"] for r in records), "episodes": n, "ends": dict(ends),
                      "mean_completion": round(sum(r["route_completion"] for r in records) / n, 3),
                      "red_lights_per_10km": round(sum(len(r["red_lights"]) for r in records) / km * 10, 2)}))
    Path(f"sweep_{name}_{Path(checkpoint).parent.name}.jsonl").write_text(
        "".join(json.dumps(r) + "\n" for r in records))


if __name__ == "__main__":
    main()
