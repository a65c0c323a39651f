"""Session 27: one acceptance episode's right turn seen from above. The episode (the benchmark's runner, spec and
seed) is driven by each named variant; the figure shows, around the point where the first variant's episode ended
or collided, the road, crossings and kerb corners (walking areas), the route's line, each variant's path and, every
``--every`` steps of the first variant in that window, its predicted waypoints (the student's) and the teacher's
waypoints for the same state (from the ground-truth BEV, as DAgger labels it).

    .venv/bin/python docs/results/cpu-session27/turn_paths.py --seed 0 --route 14 \
        --variant shipped: --variant kp1.0:lateral.2.kp=1.0 --out docs/results/cpu-session27/turn_s0_r14.png
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from lbc.agents.control import parse_controller_overrides  # noqa: E402
from lbc.agents.learned import load_learned_agent  # noqa: E402
from lbc.agents.registry import make_agent  # noqa: E402
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan  # noqa: E402
from lbc.bench.suites import load_routes, route_from_entry  # noqa: E402
from lbc.geometry import ego_to_world  # noqa: E402
from lbc.sim.roadmap import load_roadmap  # noqa: E402
from lbc.sim.towns import resolve_town  # noqa: E402

STUDENT = "docs/results/cpu-session14/dagger4/model.pt"
TEACHER = "docs/results/cpu-session23/privileged/model.pt"
HALF_WINDOW_M = 22.0


def drive(spec, overrides: dict, checkpoint: str, teacher) -> dict:
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=checkpoint, tasks="regular",
                          weathers="train", seeds=spec.seed + 1, weather_mode="cycle", controller_overrides=overrides)
    agent = make_agent("camera", Path(checkpoint), overrides)
    agent.sensors = (*agent.sensors, "bev")
    runner = EpisodeRunner(cfg, agent=agent)
    rows: list[dict] = []
    agent_act = agent.act

    def act(obs):
        action = agent_act(obs)
        pose = runner.env.world.snapshot().ego.pose
        rows.append({"xy": np.asarray(pose[:2]), "student": ego_to_world(agent.waypoints_ego, pose),
                     "teacher": ego_to_world(teacher.waypoints(obs), pose)})
        return action

    agent.act = act
    rec = runner.run(spec)
    end = rec.collisions[0] if rec.collisions else None
    return {"rows": rows, "record": rec, "end_xy": (end["x_m"], end["y_m"]) if end else tuple(rows[-1]["xy"])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--route", type=int, required=True)
    ap.add_argument("--variant", action="append", required=True,
                    help="NAME:KEY=VALUE,KEY=VALUE (controller overrides; empty after the colon = as shipped)")
    ap.add_argument("--checkpoint", default=STUDENT)
    ap.add_argument("--every", type=int, default=5)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    town = resolve_town("town01", True)
    roadmap = load_roadmap(town.net_path)
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=args.checkpoint,
                          tasks="regular", weathers="train", seeds=args.seed + 1, weather_mode="cycle")
    spec = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin, roadmap))}[
        (args.seed, args.route)]
    teacher = load_learned_agent("privileged", Path(TEACHER))
    runs = {}
    for v in args.variant:
        name, _, items = v.partition(":")
        runs[name] = drive(spec, parse_controller_overrides([i for i in items.split(",") if i]), args.checkpoint,
                           teacher)
        r = runs[name]["record"]
        print(f"{name}: {r.failure or 'ok'} {r.collisions[:1]}", file=sys.stderr)
    first = next(iter(runs.values()))
    cx, cy = first["end_xy"]
    fig, ax = plt.subplots(figsize=(9, 9))
    for quad in roadmap.road_quads:
        ax.fill(quad[:, 0], quad[:, 1], color="0.85", lw=0)
    for quad in roadmap.crossings:
        ax.fill(quad[:, 0], quad[:, 1], color="#f2e6a0", lw=0)
    for shape in roadmap.walking_areas:
        ax.fill(shape[:, 0], shape[:, 1], color="#9fc59f", lw=0)
    for line in roadmap.lane_lines:
        ax.plot(line[:, 0], line[:, 1], color="0.6", lw=0.5)
    route = route_from_entry(roadmap, spec.route_entry).xy
    ax.plot(route[:, 0], route[:, 1], "k--", lw=1, label="route")
    colours = ["tab:red", "tab:blue", "tab:green", "tab:purple"]
    for (name, run), colour in zip(runs.items(), colours):
        xy = np.array([r["xy"] for r in run["rows"]])
        ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=2, label=f"{name} ({run['record'].failure or 'ok'})")
        ax.plot(*run["end_xy"], "x", color=colour, ms=12, mew=3)
    for k, row in enumerate(first["rows"]):
        if k % args.every or np.hypot(*(row["xy"] - [cx, cy])) > HALF_WINDOW_M:
            continue
        ax.plot(row["student"][:, 0], row["student"][:, 1], ".-", color="tab:orange", lw=0.7, ms=3)
        ax.plot(row["teacher"][:, 0], row["teacher"][:, 1], ".-", color="black", lw=0.7, ms=3)
    ax.plot([], [], ".-", color="tab:orange", label=f"{next(iter(runs))}: student's waypoints")
    ax.plot([], [], ".-", color="black", label="teacher's waypoints, same states")
    ax.set_xlim(cx - HALF_WINDOW_M, cx + HALF_WINDOW_M)
    ax.set_ylim(cy - HALF_WINDOW_M, cy + HALF_WINDOW_M)
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"seed {args.seed} route {args.route}")
    fig.savefig(args.out, dpi=90, bbox_inches="tight")
    Path(args.out).with_suffix(".json").write_text(json.dumps(
        {"command": " ".join(sys.argv), "variants": {n: {"failure": r["record"].failure,
                                                         "collisions": r["record"].collisions[:1]}
                                                     for n, r in runs.items()}}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
