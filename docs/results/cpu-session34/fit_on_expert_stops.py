"""On expert frames where the car moves (> 2 m/s) with a pedestrian in the BEV within 8.5 m ahead of its centre and
3 m to either side: how often the teacher's commanded branch asks to stop (target speed < 1 m/s, the brake) and how
often each student's does, from the image, on the frames the teacher stops on. The frames are in every student's
training set. Usage (PYTHONPATH=.): python fit_on_expert_stops.py DATA TEACHER_CKPT
NAME=STUDENT_CKPT... [--episodes N]"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import load_learned_agent
from lbc.data.dataset import episode_dirs
from lbc.data.episodes import Episode
from lbc.sensors.bev import PEDESTRIAN, BevConfig

sys.path.insert(0, str(Path(__file__).parent))
from fit_on_buffer import load_students, student_target_mps  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("data", type=Path)
ap.add_argument("teacher", type=Path)
ap.add_argument("students", nargs="+", metavar="NAME=CKPT")
ap.add_argument("--episodes", type=int, default=20)
args = ap.parse_args()
cfg = BevConfig()
rows_ahead = slice(int(cfg.ego_row_px - 8.5 * cfg.px_per_m), int(cfg.ego_row_px))
cols = slice(int(cfg.ego_col_px - 3.0 * cfg.px_per_m), int(cfg.ego_col_px + 3.0 * cfg.px_per_m))
teacher = load_learned_agent("privileged", args.teacher)
agents = load_students(args.students)
candidates, stops, hits = 0, 0, {n: 0 for n in agents}
for d in episode_dirs(args.data)[:args.episodes]:
    ep = Episode(d)
    for i in range(len(ep)):
        speed = float(ep["speed_mps"][i])
        if speed <= 2.0 or not ep.bev_channel(i, PEDESTRIAN)[rows_ahead, cols].any():
            continue
        candidates += 1
        command = int(ep["command"][i])
        obs = {"bev": ep.bev(i), "speed_mps": np.array([speed], np.float32), "command": command}
        if target_speed_mps(teacher.waypoints(obs)) >= 1.0:
            continue
        stops += 1
        for name, agent in agents.items():
            hits[name] += student_target_mps(agent, ep.rgb(i), speed, command) < 1.0
print(json.dumps({"episodes": args.episodes, "moving_frames_with_a_pedestrian_ahead": candidates,
                  "teacher_stops": stops, "students_stop_there": {n: round(h / max(stops, 1), 3) for n, h in hits.items()}}))
