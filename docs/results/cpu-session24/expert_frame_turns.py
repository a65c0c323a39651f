"""Session 24: the student's waypoints against its teacher's on the expert's own frames in the route's turns
(off-policy: the frames distillation trains on), per command and waypoint: the signed distance of the student's
waypoint from the teacher's path toward the turn's inside (metres; ``turn_offsets.cross_track_m``, frames where the
teacher's path goes on). Compare with ``turn_offsets.py --teacher`` (the same on the states the student drives).

    .venv/bin/python docs/results/cpu-session24/expert_frame_turns.py --data runs/s24/heldout \
        --student docs/results/cpu-session14/dagger4/model.pt \
        --teacher docs/results/cpu-session23/privileged/model.pt --out runs/s24/expert_frame_turns.json

Turn frames as in turn_offsets.py: the route bends more than 1/30 m^-1 at the expert's route position.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from turn_offsets import CURVE_PER_M, MAX_OFFSET_M, MOVING_PATH_M, cross_track_m, signed_inside_offset_m  # noqa: E402

from lbc.agents.learned import load_learned_agent  # noqa: E402
from lbc.data.dataset import load_episodes  # noqa: E402
from lbc.sim.roadmap import load_roadmap  # noqa: E402
from lbc.sim.routes import Command, RouteTracker, build_route  # noqa: E402
from lbc.sim.towns import resolve_town  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True, help="an `lbc collect` folder")
    ap.add_argument("--student", required=True)
    ap.add_argument("--teacher", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    student = load_learned_agent("camera", Path(args.student))
    teacher = load_learned_agent("privileged", Path(args.teacher))
    episodes = load_episodes(Path(args.data), student.profile, need_future=False)
    roadmaps: dict[str, object] = {}
    gaps: dict[str, list[np.ndarray]] = {}
    expert_inside: dict[str, list[float]] = {}
    for ep in episodes:
        town = ep.meta["town"]
        if town not in roadmaps:
            roadmaps[town] = load_roadmap(resolve_town(town).net_path)
        route = build_route(roadmaps[town], ep.meta["route_edges"])
        tracker = RouteTracker(route)
        student.reset()
        poses, speeds, commands = ep["pose"], ep["speed_mps"], ep["command"]
        for i in range(len(ep)):
            image = student.stacked_input(ep.rgb(i))
            tracker.project(tuple(poses[i][:2]), yaw_rad=float(poses[i][2]))
            off_m, curvature = signed_inside_offset_m(route, tracker.s_m, poses[i][:2])
            if abs(curvature) <= CURVE_PER_M or abs(off_m) >= MAX_OFFSET_M:
                continue
            command, speed = int(commands[i]), float(speeds[i])
            branch = student.predict_all(image, speed)[command - 1]
            student_ego = student.projection.image_norm_to_ego(branch).numpy()
            teacher_ego = teacher.waypoints({"bev": ep.bev(i), "speed_mps": np.array([speed]), "command": command})
            if teacher_ego[-1, 0] < MOVING_PATH_M:
                continue
            name = Command(command).name
            gaps.setdefault(name, []).append(cross_track_m(student_ego, teacher_ego) * math.copysign(1.0, curvature))
            expert_inside.setdefault(name, []).append(off_m)
        print(f"{ep.meta['index']}: {sum(len(v) for v in gaps.values())} turn frames so far", file=sys.stderr)
    result = {"command": " ".join(sys.argv), "config": vars(args), "episodes": len(episodes),
              "waypoints_inside_of_teacher_m": {
                  cmd: {"frames": len(v), "mean_by_waypoint": [round(float(m), 3) for m in np.mean(v, axis=0)],
                        "expert_mean_inside_m": round(float(np.mean(expert_inside[cmd])), 3)}
                  for cmd, v in sorted(gaps.items())}}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result["waypoints_inside_of_teacher_m"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
