"""Session 25: could the camera see the pedestrian it hit? For every pedestrian collision of a benchmark folder, the
episode is driven again (the benchmark's own runner, spec and seed; the agent of the folder) and, at the contact and
0.5 / 1 / 2 / 3 s before it, the pedestrian's position in the ego frame, whether it stood on a walking area (kerb
corner), whether any point of its body (a column from the ground to 1.7 m at its centre) falls inside the camera's
image, the route's command and the car's offset from its route toward the turn's inside (turn_offsets.py's measure).

    .venv/bin/python docs/results/cpu-session25/ped_view.py --folder runs/s25/eval_daggerA \
        --checkpoint runs/s25/daggerA/model.pt --out docs/results/cpu-session25/ped_view_daggerA.json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from lbc.agents.registry import make_agent
from lbc.bench.records import EPISODES_FILE, read_records
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.errors import LbcError
from lbc.sensors.camera import ego_to_pixel
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "cpu-session24"))
from turn_offsets import signed_inside_offset_m  # noqa: E402

LAGS_S = (0.0, 0.5, 1.0, 2.0, 3.0)
BODY_HEIGHTS_M = np.linspace(0.0, 1.7, 8)


def in_image(x_m: float, y_m: float, camera) -> bool:
    """Any point of a body column at ego-frame (x, y) inside the image."""
    pts = np.stack([np.full_like(BODY_HEIGHTS_M, x_m), np.full_like(BODY_HEIGHTS_M, y_m), BODY_HEIGHTS_M], axis=1)
    uv = ego_to_pixel(pts, camera)
    ok = np.isfinite(uv).all(1) & (uv[:, 0] >= 0) & (uv[:, 0] < camera.width_px) & (uv[:, 1] >= 0) \
        & (uv[:, 1] < camera.height_px)
    return bool(ok.any())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--folder", required=True, help="benchmark folder whose pedestrian collisions are driven again")
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if not (Path(args.folder) / "config.json").is_file() or not (Path(args.folder) / EPISODES_FILE).is_file():
        raise LbcError(f"{args.folder} is not a benchmark folder (it lacks config.json or {EPISODES_FILE})")
    saved = json.loads((Path(args.folder) / "config.json").read_text())
    hits = [r for r in read_records(Path(args.folder) / EPISODES_FILE)
            if r.failure == "collision" and r.collisions and r.collisions[0]["kind"] == "pedestrian"]
    if not hits:
        print(f"ped_view: {args.folder} holds no episode ending in a pedestrian collision; nothing to drive again",
              file=sys.stderr)
        return 1
    seeds = max(r.seed for r in hits) + 1
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=args.checkpoint, tasks="regular",
                          weathers="train", seeds=seeds, weather_mode="cycle")
    town = resolve_town(cfg.town, cfg.add_signals)
    specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin,
                                                                  load_roadmap(town.net_path)))}
    agent = make_agent("camera", Path(args.checkpoint), {})
    camera = agent.profile.camera
    runner = EpisodeRunner(cfg, agent=agent)
    env_step = runner.env.step
    rows: list[dict] = []
    target = {"id": None}

    def step(action):
        out = env_step(action)
        world = runner.env.world
        snap = world.snapshot()
        ego = snap.ego
        row = {"t": round(float(out[4]["time_s"]), 1), "v": round(float(ego.speed_mps), 2)}
        route, s_m = world.route, world.tracker.s_m
        row["inside_m"] = round(signed_inside_offset_m(route, s_m, ego.pose[:2])[0], 2)
        row["command"] = route.command_at(s_m).name
        if target["id"] in world._ped_ids:
            i = world._ped_ids.index(target["id"])
            p = snap.pedestrians[i]
            dx, dy = p[0] - ego.x_m, p[1] - ego.y_m
            c, s = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
            x, y = c * dx + s * dy, -s * dx + c * dy
            row.update(ped_x_m=round(x, 2), ped_y_m=round(y, 2), ped_waiting=bool(world._ped_waiting[i]),
                       ped_in_image=in_image(x, y, camera))
        rows.append(row)
        return out

    runner.env.step = step
    episodes = []
    for n, rec in enumerate(hits):
        target["id"] = rec.collisions[0]["other"]
        rows.clear()
        again = runner.run(specs[(rec.seed, rec.route_id)])
        t_hit = float(rec.collisions[0]["time_s"])
        same = bool(again.collisions) and again.collisions[0]["other"] == target["id"] \
            and abs(float(again.collisions[0]["time_s"]) - t_hit) < 0.05
        by_t = {r["t"]: r for r in rows}
        at = {f"{lag:.1f}s_before": by_t.get(round(t_hit - lag, 1)) for lag in LAGS_S}
        episodes.append({"seed": rec.seed, "route_id": rec.route_id, "pedestrian": target["id"], "time_s": t_hit,
                         "same_collision_again": same, "at": at})
        print(f"{n + 1}/{len(hits)} seed {rec.seed} route {rec.route_id}: same={same}", file=sys.stderr)
    seen = {k: sum(1 for e in episodes if e["same_collision_again"] and (e["at"][k] or {}).get("ped_in_image"))
            for k in (f"{lag:.1f}s_before" for lag in LAGS_S)}
    result = {"command": " ".join(sys.argv), "benchmark_config": saved.get("benchmark", saved), "episodes": episodes,
              "reproduced": sum(e["same_collision_again"] for e in episodes), "pedestrian_in_image": seen}
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({k: result[k] for k in ("reproduced", "pedestrian_in_image")}))
    return 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except LbcError as err:  # a missing or wrong checkpoint, a folder of another plan: one line
        raise SystemExit(f"ped_view: {err}") from None
