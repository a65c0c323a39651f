"""Camera controller variants on the 25 town01 NoCrash-regular routes (one seed, training weathers cycled), as
``lbc benchmark --agent camera ... --weather-mode cycle --seeds 1`` drives them, with the controller replaced.

    python docs/results/cpu-session5/camera_controller_sweep.py CHECKPOINT VARIANT [WORKERS [SEED]] > summary.json

VARIANT: brake2 (the official 2 m/s brake threshold), brake1 (1 m/s: the camera controller since session 5),
pv_lateral (brake1 with the privileged controller's lateral gains), brake056 (0.56 m/s = 2 km/h, the paper's
text; session 13). Episode records go to
``sweep_VARIANT_<checkpoint folder>.jsonl`` beside this script's working directory. SEED (default 0; session 13)
drives that benchmark seed's 25 episodes instead of seed 0's (records ``..._seedSEED.jsonl``).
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
    "brake056": dataclasses.replace(CAMERA_CONTROLLER, brake_below_mps=0.56),  # 2 km/h, the paper's text (session 13)
}
ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


SEED = int(sys.argv[4]) if len(sys.argv) > 4 else 0


def bench_config(checkpoint: str) -> BenchmarkConfig:
    return BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=checkpoint, tasks="regular",
                           weathers="train", seeds=SEED + 1, weather_mode="cycle")


def specs_of(cfg: BenchmarkConfig) -> list:
    return [s for s in plan(cfg, json.loads(ROUTES.read_text())) if s.seed == SEED]


def drive(args: tuple[str, str, list[int]]) -> list[dict]:
    checkpoint, variant, indices = args
    cfg = bench_config(checkpoint)
    runner = EpisodeRunner(cfg)
    runner.agent.controller = WaypointController(VARIANTS[variant])
    specs = specs_of(cfg)
    return [dataclasses.asdict(runner.run(specs[i])) for i in indices]


def main() -> None:
    checkpoint, variant = sys.argv[1], sys.argv[2]
    workers = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    n = len(specs_of(bench_config(checkpoint)))
    with mp.get_context("spawn").Pool(workers) as pool:
        parts = pool.map(drive, [(checkpoint, variant, list(range(k, n, workers))) for k in range(workers)])
    records = sorted((r for part in parts for r in part), key=lambda r: r["route_id"])
    ends = Counter((r["failure"] or "success") + (":" + r["collisions"][0]["kind"] if r["collisions"] else "")
                   for r in records)
    print(json.dumps({"variant": variant, "checkpoint": checkpoint, "controller": dataclasses.asdict(VARIANTS[variant]),
                      "success": sum(r["success"] for r in records), "episodes": n, "ends": dict(ends),
                      "mean_completion": round(sum(r["route_completion"] for r in records) / n, 3),
                      "red_lights": sum(len(r["red_lights"]) for r in records)}))
    suffix = f"_seed{SEED}" if SEED else ""
    Path(f"sweep_{variant}_{Path(checkpoint).parent.name}{suffix}.jsonl").write_text(
        "".join(json.dumps(r) + "\n" for r in records))


if __name__ == "__main__":
    main()
