"""How a camera student's brake decision agrees with the teacher's stop labels on the expert's held-out validation
episodes (the stage's own split), moving (> 1 m/s) and standing frames apart: the commanded branch's stop as the
teacher labels it (waypoint target speed below 1 m/s) against the student's controller braking (its waypoints' target
speed below 1 m/s, or its brake head's stop probability above the controller's threshold), every ``--every``-th frame.
Usage: python brake_head_confusion.py DATA TEACHER_CKPT NAME=STUDENT_CKPT... [--every N]"""
import argparse
import json
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import load_learned_agent
from lbc.data.dataset import load_episodes, split_by_episode
from lbc.profiles import get_profile

from stops_on_buffer import student_view


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data", type=Path)
    ap.add_argument("teacher", type=Path)
    ap.add_argument("students", nargs="+", metavar="NAME=CKPT")
    ap.add_argument("--every", type=int, default=5)
    args = ap.parse_args()
    profile = get_profile("cpu")
    _, val = split_by_episode(load_episodes(args.data, profile, need_future=False), profile.distill.val_fraction, 0)
    teacher = load_learned_agent("privileged", args.teacher)
    agents = {name: load_learned_agent("camera", Path(c)) for name, c in (s.split("=", 1) for s in args.students)}
    counts = {name: {} for name in agents}
    for ep in val:
        for i in range(0, len(ep), args.every):
            speed, command = float(ep["speed_mps"][i]), int(ep["command"][i])
            obs = {"bev": ep.bev(i), "speed_mps": np.array([speed], np.float32), "command": command}
            teacher_stops = target_speed_mps(teacher.waypoints(obs)) < 1.0
            group = "moving" if speed > 1.0 else "standing"
            for name, agent in agents.items():
                target, stop_prob = student_view(agent, ep.rgb(i), speed, command)
                cfg = agent.controller.cfg
                brakes = target < cfg.brake_below_mps or stop_prob > cfg.brake_head_threshold
                key = f"{group} teacher_{'stop' if teacher_stops else 'go'} student_{'brake' if brakes else 'go'}"
                counts[name][key] = counts[name].get(key, 0) + 1
    print(json.dumps({"episodes": [ep.path.name for ep in val], "every": args.every,
                      "counts": {n: dict(sorted(c.items())) for n, c in counts.items()}}, indent=1))


if __name__ == "__main__":
    main()
