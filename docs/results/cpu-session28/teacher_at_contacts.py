"""Session 28: would the teacher have slowed where the camera student hits a pedestrian? Every pedestrian collision
of a camera benchmark folder under one route command is driven again by the benchmark's runner (its spec, seed and
controller overrides), the BEV rendered beside the camera; at each step the frozen teacher predicts its waypoints
from the ground-truth BEV of the student's state (as DAgger's labels), and the target speed that the controller
reads off them (mean waypoint gap / 0.5 s) is printed for the teacher and the student, at the contact and
0.5 / 1 / 1.5 / 2 / 3 s before it, with the car's speed; since session 33 also whether the expert's pedestrian guard
(``World.pedestrian_hazard``) sees a pedestrian ahead at each of those steps, and how long before the contact it
first did within the last 5 s.

    .venv/bin/python docs/results/cpu-session28/teacher_at_contacts.py --folder docs/results/cpu-session27/eval_daggerE \
        --command RIGHT --out docs/results/cpu-session28/teacher_at_contacts_E.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.registry import make_agent
from lbc.bench.records import EPISODES_FILE, read_records
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes, route_from_entry
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

TEACHER = "docs/results/cpu-session23/privileged/model.pt"
LAGS_S = (0.0, 0.5, 1.0, 1.5, 2.0, 3.0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--folder", required=True)
    ap.add_argument("--command", default="RIGHT")
    ap.add_argument("--teacher", default=TEACHER, help="the privileged checkpoint that labels (session 33: others)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    folder = Path(args.folder)
    saved = json.loads((folder / "config.json").read_text())
    saved = saved.get("benchmark", saved)
    routes = json.loads((folder / "routes.json").read_text())
    town = resolve_town(routes["town"])
    roadmap = load_roadmap(town.net_path)

    def command_at_contact(rec) -> str:
        hit = rec.collisions[0]
        route = route_from_entry(roadmap, routes["routes"]["navigation"][rec.route_id])
        k = int(np.argmin(np.linalg.norm(route.xy - [hit["x_m"], hit["y_m"]], axis=1)))
        return route.command_at(float(route.s_m[k])).name

    hits = [r for r in read_records(folder / EPISODES_FILE) if r.failure == "collision" and r.collisions
            and r.collisions[0]["kind"] == "pedestrian" and command_at_contact(r) == args.command]
    overrides = saved.get("controller_overrides") or {}
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=saved["checkpoint"],
                          tasks="regular", weathers="train", seeds=max(r.seed for r in hits) + 1,
                          weather_mode="cycle", controller_overrides=overrides)
    specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin, roadmap))}
    student = make_agent("camera", Path(saved["checkpoint"]), overrides)
    student.sensors = ("rgb", "bev")  # the teacher reads the BEV of the same state
    teacher = make_agent("privileged", Path(args.teacher))
    runner = EpisodeRunner(cfg, agent=student)
    rows: dict[float, dict] = {}
    act = student.act

    def act_and_label(obs):
        action = act(obs)
        t = round(len(rows) * 0.1, 1)
        rows[t] = {"v": round(float(obs["speed_mps"][0]), 2),
                   "teacher_target_mps": round(target_speed_mps(teacher.waypoints(obs)), 2),
                   "student_target_mps": round(target_speed_mps(student.last_waypoints_ego), 2),
                   "guard_hazard": runner.env.world.pedestrian_hazard()}  # the expert's guard (session 33)
        return action

    control = student._control

    def keep_waypoints(waypoints_ego, obs):
        student.last_waypoints_ego = waypoints_ego
        return control(waypoints_ego, obs)

    student._control = keep_waypoints
    student.act = act_and_label
    episodes = []
    for rec in hits:
        rows.clear()
        again = runner.run(specs[(rec.seed, rec.route_id)])
        t_hit = float(rec.collisions[0]["time_s"])
        same = bool(again.collisions) and again.collisions[0]["other"] == rec.collisions[0]["other"]
        at = {f"{lag:.1f}s_before": rows.get(round(t_hit - lag - 0.1, 1)) for lag in LAGS_S}
        flagged = [t for t, row in rows.items() if row["guard_hazard"] and t_hit - 5.0 <= t <= t_hit]
        episodes.append({"seed": rec.seed, "route_id": rec.route_id, "time_s": t_hit, "same_collision_again": same,
                         "guard_first_hazard_s_before": round(t_hit - 0.1 - min(flagged), 1) if flagged else None,
                         "at": at})
        print(f"seed {rec.seed} route {rec.route_id} same={same} | " + " | ".join(
            f"{k[:3]} v{a['v']:.1f} teacher {a['teacher_target_mps']:.1f} student {a['student_target_mps']:.1f}"
            for k, a in at.items() if a), file=sys.stderr)
    Path(args.out).write_text(json.dumps({"command": " ".join(sys.argv), "teacher": args.teacher, "benchmark_config": saved,
                                          "episodes": episodes}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
