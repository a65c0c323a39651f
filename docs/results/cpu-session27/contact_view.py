"""Session 27: what the car met in each collision of a benchmark folder of the camera agent, of one kind (vehicle or
pedestrian). Every such episode is driven again by the benchmark's own runner, spec, seed and controller overrides
(read from the folder's config.json) and, at the contact and 0.5 / 1 / 2 / 3 s before it, the car's speed, its
route command and its offset from the route toward the turn's inside (session 24's turn_offsets.py measure), and
the other actor's position in the ego frame (x ahead, y left), its heading relative to the car's and its speed.

    .venv/bin/python docs/results/cpu-session27/contact_view.py --folder runs/s27/eval_r10 --kind vehicle \
        --out docs/results/cpu-session27/contact_view_r10_vehicle.json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from lbc.agents.registry import make_agent
from lbc.bench.records import EPISODES_FILE, read_records
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.errors import LbcError
from lbc.geometry import wrap_angle
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "cpu-session24"))
from turn_offsets import signed_inside_offset_m  # noqa: E402

LAGS_S = (0.0, 0.5, 1.0, 2.0, 3.0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--folder", required=True, help="benchmark folder of the camera agent")
    ap.add_argument("--kind", required=True, choices=("vehicle", "pedestrian"))
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    folder = Path(args.folder)
    if not (folder / "config.json").is_file() or not (folder / EPISODES_FILE).is_file():
        raise LbcError(f"{folder} is not a benchmark folder (it lacks config.json or {EPISODES_FILE})")
    saved = json.loads((folder / "config.json").read_text())
    saved = saved.get("benchmark", saved)
    hits = [r for r in read_records(folder / EPISODES_FILE)
            if r.failure == "collision" and r.collisions and r.collisions[0]["kind"] == args.kind]
    if not hits:
        print(f"contact_view: no episode of {folder} ends in a {args.kind} collision", file=sys.stderr)
        return 1
    overrides = saved.get("controller_overrides") or {}
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=saved["checkpoint"],
                          tasks="regular", weathers="train", seeds=max(r.seed for r in hits) + 1,
                          weather_mode="cycle", controller_overrides=overrides,
                          pedestrians_yield=saved.get("pedestrians_yield", False))  # folders before session 36: False
    town = resolve_town(cfg.town, cfg.add_signals)
    specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin,
                                                                  load_roadmap(town.net_path)))}
    runner = EpisodeRunner(cfg, agent=make_agent("camera", Path(saved["checkpoint"]), overrides))
    env_step = runner.env.step
    rows: list[dict] = []
    target = {"id": None}

    def step(action):
        out = env_step(action)
        world = runner.env.world
        snap = world.snapshot()
        ego = snap.ego
        row = {"t": round(float(out[4]["time_s"]), 1), "v": round(float(ego.speed_mps), 2)}
        row["inside_m"] = round(signed_inside_offset_m(world.route, world.tracker.s_m, ego.pose[:2])[0], 2)
        row["command"] = world.route.command_at(world.tracker.s_m).name
        ids, actors = (snap.vehicle_ids, snap.vehicles) if args.kind == "vehicle" else (world._ped_ids, snap.pedestrians)
        if target["id"] in ids:
            a = actors[list(ids).index(target["id"])]
            dx, dy = a[0] - ego.x_m, a[1] - ego.y_m
            c, s = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
            row.update(other_x_m=round(c * dx + s * dy, 2), other_y_m=round(-s * dx + c * dy, 2),
                       other_heading_deg=round(math.degrees(wrap_angle(a[2] - ego.yaw_rad))),
                       other_v=round(float(a[5]), 2))
            if args.kind == "pedestrian":  # session 36: held by lbc.sim.pedestrian_yield, and where it stands
                import libsumo

                row.update(other_held=world.yielding is not None and target["id"] in world.yielding.held,
                           other_road=libsumo.person.getRoadID(target["id"]))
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
        episodes.append({"seed": rec.seed, "route_id": rec.route_id, "other": target["id"], "time_s": t_hit,
                         "same_collision_again": same,
                         "at": {f"{lag:.1f}s_before": by_t.get(round(t_hit - lag, 1)) for lag in LAGS_S}})
        a = episodes[-1]["at"]
        print(f"{n + 1}/{len(hits)} seed {rec.seed} route {rec.route_id}: same={same} | " + " | ".join(
            f"{k[:3]} v{a[k]['v']:.1f} in{a[k]['inside_m']:+.2f} {a[k]['command'][:2]} "
            f"({a[k].get('other_x_m', float('nan')):.1f},{a[k].get('other_y_m', float('nan')):.1f} "
            f"{a[k].get('other_heading_deg', float('nan')):.0f}deg {a[k].get('other_v', float('nan')):.1f})"
            for k in sorted(a) if a[k]), file=sys.stderr)
    result = {"command": " ".join(sys.argv), "benchmark_config": saved, "episodes": episodes,
              "reproduced": sum(e["same_collision_again"] for e in episodes)}
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except LbcError as err:
        raise SystemExit(f"contact_view: {err}") from None
