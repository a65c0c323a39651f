"""Camera controller variants on the 25 town01 NoCrash-regular routes (one seed, training weathers cycled), as
``lbc benchmark --agent camera ... --weather-mode cycle --seeds 1`` drives them, with the controller replaced.

    python docs/results/cpu-session5/camera_controller_sweep.py CHECKPOINT VARIANT [WORKERS] > summary.json

VARIANT: brake2 (the official 2 m/s brake threshold), brake1 (1 m/s: the camera controller since session 5),
pv_lateral (brake1 with the privileged controller's lateral gains). Episode records go to
``sweep_VARIANT_<checkpoint folder>.jsonl`` beside this script's working directory.
"""

import dataclasses
import json
import multiprocessing as mp
import sys
from collections import Counter
from pathlib import Path

from lbc.agents.control import CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, WaypointController
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan

VARIANTS = {
    "brake2": dataclasses.replace(CAMERA_CONTROLLER, brake_below_mps=2.0),
    "brake1": dataclasses.replace(CAMERA_CONTROLLER, brake_below_mps=1.0),
    "pv_lateral": dataclasses.replace(CAMERA_CONTROLLER, brake_below_mps=1.0, lateral=PRIVILEGED_CONTROLLER.lateral),
}
ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


def bench_config(checkpoint: str) -> BenchmarkConfig:
    return BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=checkpoint, tasks="regular",
                           weathers="train", seeds=1, weather_mode="cycle")


def drive(args: tuple[str, str, list[int]]) -> list[dict]:
    checkpoint, variant, indices = args
    cfg = bench_config(checkpoint)
    runner = EpisodeRunner(cfg)
    runner.agent.controller = WaypointController(VARIANTS[variant])
    specs = plan(cfg, json.loads(ROUTES.read_text()))
    return [dataclasses.asdict(runner.run(specs[i])) for i in indices]


def main() -> None:
    checkpoint, variant = sys.argv[1], sys.argv[2]
    workers = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    n = len(plan(bench_config(checkpoint), json.loads(ROUTES.read_text())))
    with mp.get_context("spawn").Pool(workers) as pool:
        parts = pool.map(drive, [(checkpoint, variant, list(range(k, n, workers))) for k in range(workers)])
    records = sorted((r for part in parts for r in part), key=lambda r: r["route_id"])
    ends = Counter((r["failure"] or "success") + (":" + r["collisions"][0]["kind"] if r["collisions"] else "")
                   for r in records)
    print(json.dumps({"variant": variant, "checkpoint": checkpoint, "controller": dataclasses.asdict(VARIANTS[variant]),
                      "success": sum(r["success"] for r in records), "episodes": n, "ends": dict(ends),
                      "mean_completion": round(sum(r["route_completion"] for r in records) / n, 3),
                      "red_lights": sum(len(r["red_lights"]) for r in records)}))
    Path(f"sweep_{variant}_{Path(checkpoint).parent.name}.jsonl").write_text(
        "".join(json.dumps(r) + "\n" for r in records))


if __name__ == "__main__":
    main()
