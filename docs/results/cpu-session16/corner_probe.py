"""Drive single benchmark episodes of a camera checkpoint with camera-controller variants (as `lbc benchmark` drives
them: 25 town01 NoCrash-regular routes, training weathers cycled), to see whether a departure is the controller's.

    python docs/results/cpu-session16/corner_probe.py CHECKPOINT SEED:ROUTE[,SEED:ROUTE...] VARIANT [VARIANT ...]

VARIANT: ``base`` (the shipped camera controller) or comma-joined edits ``lane=KP`` (STRAIGHT/FOLLOW lateral kp),
``fwp=N`` (FOLLOW's 1-based waypoint).
"""
import dataclasses
import json
import sys
from pathlib import Path

from lbc.agents.control import CAMERA_CONTROLLER, WaypointController
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan

ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


def variant(name: str):
    cfg = CAMERA_CONTROLLER
    if name == "base":
        return cfg
    for edit in name.split(","):
        key, value = edit.split("=")
        if key == "lane":
            lat = dict(cfg.lateral)
            lat[3] = dataclasses.replace(lat[3], kp=float(value))
            lat[4] = dataclasses.replace(lat[4], kp=float(value))
            cfg = dataclasses.replace(cfg, lateral=lat)
        elif key == "fwp":
            cfg = dataclasses.replace(cfg, waypoint_index={**cfg.waypoint_index, 4: int(value)})
        else:
            raise SystemExit(f"unknown variant edit {edit!r}")
    return cfg


def main() -> None:
    checkpoint, episodes, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=checkpoint, tasks="regular",
                          weathers="train", seeds=2, weather_mode="cycle")
    specs = plan(cfg, json.loads(ROUTES.read_text()))
    runner = EpisodeRunner(cfg)
    for name in names:
        runner.agent.controller = WaypointController(variant(name))
        for item in episodes.split(","):
            seed, route = map(int, item.split(":"))
            spec = next(s for s in specs if s.seed == seed and s.route_id == route)
            r = runner.run(spec)
            c = r.collisions[0] if r.collisions else {}
            print(f"{name:>22} seed {seed} route {route:>2}: {'ok' if r.success else r.failure:>9} "
                  f"{c.get('kind', ''):>10} t {c.get('time_s', r.time_s):6.1f} s at ({c.get('x_m', 0):.0f}, "
                  f"{c.get('y_m', 0):.0f}) completion {r.route_completion:.2f}", flush=True)


if __name__ == "__main__":
    main()
