"""Session 24: where an agent drives in the route's turns — its signed offset from the route centre line
(+ toward the inside of the turn), per command, over the acceptance episodes (the benchmark's own runner,
specs and seeds; one process).

    .venv/bin/python docs/results/cpu-session24/turn_offsets.py --agent camera \
        --checkpoint docs/results/cpu-session14/dagger4/model.pt --seeds 1 --out runs/s24/offsets_camera.json

Counted: every step whose route point (at the tracker's s) bends more than 1/30 m^-1 (heading change over
+-2 m of route) and whose distance from the route is under 4 m (off-route steps are not a turn's line).

With ``--teacher CKPT`` (camera agent only), the teacher also labels every such state the student drives (from the
ground-truth BEV, as DAgger's labels): where the teacher's path goes on (its last waypoint at least
``MOVING_PATH_M`` ahead), for each command and each waypoint k the mean signed distance of the student's waypoint
from the teacher's path (the polyline from the car through the teacher's waypoints, its last segment extended),
toward the turn's inside, is recorded as ``waypoints_inside_of_teacher_m``: a cross-track measure, so a waypoint
that is only nearer or farther along the path (slower or faster) counts nothing.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import parse_controller_overrides
from lbc.agents.learned import load_learned_agent
from lbc.agents.registry import make_agent
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.geometry import wrap_angle
from lbc.sim.roadmap import load_roadmap
from lbc.sim.routes import Command
from lbc.sim.towns import resolve_town

CURVE_PER_M = 1.0 / 30.0
HALF_SPAN_M = 2.0
MAX_OFFSET_M = 4.0
MOVING_PATH_M = 2.0


def cross_track_m(points: np.ndarray, path: np.ndarray) -> np.ndarray:
    """Signed distance (+ left) of each ego-frame point (N, 2) from the polyline through the ego's origin and
    ``path`` (K, 2), its last segment extended beyond its end."""
    poly = np.vstack([np.zeros((1, 2)), path])
    a, d = poly[:-1], np.diff(poly, axis=0)
    length2 = np.maximum((d * d).sum(1), 1e-9)
    out = np.empty(len(points))
    for n, p in enumerate(points):
        t = np.clip(((p - a) * d).sum(1) / length2, 0.0, None)
        t[:-1] = np.minimum(t[:-1], 1.0)
        gap = p - (a + t[:, None] * d)
        k = int(np.argmin((gap * gap).sum(1)))
        out[n] = math.copysign(math.hypot(*gap[k]), d[k, 0] * gap[k, 1] - d[k, 1] * gap[k, 0])
    return out


def signed_inside_offset_m(route, s_m: float, xy) -> tuple[float, float]:
    """(offset toward the turn's inside in metres, curvature 1/m, + left) at route position ``s_m``."""
    x, y, yaw = route.point_at(s_m)
    _, _, yaw_a = route.point_at(max(s_m - HALF_SPAN_M, 0.0))
    _, _, yaw_b = route.point_at(min(s_m + HALF_SPAN_M, route.length_m))
    curvature = wrap_angle(yaw_b - yaw_a) / (2.0 * HALF_SPAN_M)
    left_m = -math.sin(yaw) * (xy[0] - x) + math.cos(yaw) * (xy[1] - y)
    return left_m * math.copysign(1.0, curvature), curvature


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--agent", required=True, choices=("autopilot", "privileged", "camera"))
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--controller", action="append", default=None, metavar="KEY=VALUE")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--routes", type=int, default=None, help="first N routes (default: all 25)")
    ap.add_argument("--teacher", default=None, help="privileged checkpoint that labels the camera agent's states")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if args.teacher and args.agent != "camera":
        ap.error("--teacher compares a camera agent's waypoints with its teacher's")
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent=args.agent, checkpoint=args.checkpoint,
                          tasks="regular", weathers="train", seeds=args.seeds, weather_mode="cycle",
                          routes=args.routes, controller_overrides=parse_controller_overrides(args.controller or ()))
    town = resolve_town(cfg.town, cfg.add_signals)
    specs = plan(cfg, load_routes(town.name, town.builtin, load_roadmap(town.net_path)))
    agent = make_agent(cfg.agent, Path(cfg.checkpoint) if cfg.checkpoint else None, cfg.controller_overrides)
    teacher = load_learned_agent("privileged", Path(args.teacher)) if args.teacher else None
    if teacher is not None:
        agent.sensors = (*agent.sensors, "bev")  # the teacher's input; the student reads only its camera
    runner = EpisodeRunner(cfg, agent=agent)
    env_step = runner.env.step
    offsets: dict[str, list[float]] = {}
    waypoint_gaps: dict[str, list[np.ndarray]] = {}

    def in_turn() -> tuple[str, float, float] | None:
        """(the route's command, curvature, inside offset) where the ego is in a turn of its route and on it."""
        world = runner.env.world  # the env makes its world anew on reset
        route, s_m = world.route, world.tracker.s_m
        off_m, curvature = signed_inside_offset_m(route, s_m, world.snapshot().ego.pose[:2])
        if abs(curvature) > CURVE_PER_M and abs(off_m) < MAX_OFFSET_M:
            return route.command_at(s_m).name, curvature, off_m
        return None

    if teacher is not None:
        agent_act = agent.act

        def act(obs):
            action = agent_act(obs)
            turn = in_turn()
            if turn is not None:
                path = teacher.waypoints(obs)
                if path[-1, 0] >= MOVING_PATH_M:
                    gap = cross_track_m(agent.waypoints_ego, path) * math.copysign(1.0, turn[1])
                    waypoint_gaps.setdefault(Command(int(obs["command"])).name, []).append(gap)  # both nets' branch
            return action

        agent.act = act

    def step(action):
        out = env_step(action)
        turn = in_turn()
        if turn is not None:
            offsets.setdefault(turn[0], []).append(turn[2])
        return out

    runner.env.step = step
    episodes = []
    for i, spec in enumerate(specs):
        rec = runner.run(spec)
        episodes.append({"seed": spec.seed, "route_id": spec.route_id, "success": rec.success, "failure": rec.failure})
        print(f"{i + 1}/{len(specs)} route {spec.route_id} seed {spec.seed}: {rec.failure or 'ok'}", file=sys.stderr)
    summary = {cmd: {"steps": len(v), "mean_inside_m": round(float(np.mean(v)), 3),
                     "p10_inside_m": round(float(np.percentile(v, 10)), 3),
                     "p90_inside_m": round(float(np.percentile(v, 90)), 3)} for cmd, v in sorted(offsets.items())}
    result = {"command": " ".join(sys.argv), "config": {k: v for k, v in vars(args).items()}, "turns": summary,
              "episodes": episodes}
    if teacher is not None:
        result["waypoints_inside_of_teacher_m"] = {
            cmd: {"steps": len(v), "mean_by_waypoint": [round(float(m), 3) for m in np.mean(v, axis=0)]}
            for cmd, v in sorted(waypoint_gaps.items())}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k in ("turns", "waypoints_inside_of_teacher_m")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
