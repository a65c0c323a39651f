"""On expert frames where the car moves (> 2 m/s) with a pedestrian in the BEV within 8.5 m ahead of its centre and
3 m to either side: how often the teacher's commanded branch asks to stop (target speed < 1 m/s, the brake) and how
often each student's does, from the image, on the frames the teacher stops on. The frames are in every student's
training set. Usage: python fit_on_expert_stops.py DATA TEACHER_CKPT NAME=STUDENT_CKPT... [--episodes N]"""
import json
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import load_learned_agent
from lbc.data.dataset import episode_dirs
from lbc.data.episodes import Episode
from lbc.sensors.bev import PEDESTRIAN, BevConfig

argv = sys.argv[1:]
n_episodes = 20
if "--episodes" in argv:
    k = argv.index("--episodes")
    n_episodes = int(argv[k + 1])
    del argv[k:k + 2]
data, teacher_ckpt, students = Path(argv[0]), Path(argv[1]), [a.split("=", 1) for a in argv[2:]]
cfg = BevConfig()
rows_ahead = slice(int(cfg.ego_row_px - 8.5 * cfg.px_per_m), int(cfg.ego_row_px))
cols = slice(int(cfg.ego_col_px - 3.0 * cfg.px_per_m), int(cfg.ego_col_px + 3.0 * cfg.px_per_m))
teacher = load_learned_agent("privileged", teacher_ckpt)
agents = {name: load_learned_agent("camera", Path(ckpt)) for name, ckpt in students}
candidates, stops, hits = 0, 0, {n: 0 for n in agents}
for d in episode_dirs(data)[:n_episodes]:
    ep = Episode(d)
    for i in range(len(ep)):
        speed = float(ep["speed_mps"][i])
        if speed <= 2.0 or not ep.bev_channel(i, PEDESTRIAN)[rows_ahead, cols].any():
            continue
        candidates += 1
        obs = {"bev": ep.bev(i), "speed_mps": np.array([speed], np.float32), "command": int(ep["command"][i])}
        if target_speed_mps(teacher.waypoints(obs)) >= 1.0:
            continue
        stops += 1
        for name, agent in agents.items():
            agent.reset()
            allb = agent.predict_all(agent.stacked_input(ep.rgb(i)), speed)
            hits[name] += target_speed_mps(agent.projection.image_norm_to_ego(allb[obs["command"] - 1]).numpy()) < 1.0
print(json.dumps({"episodes": n_episodes, "moving_frames_with_a_pedestrian_ahead": candidates,
                  "teacher_stops": stops, "students_stop_there": {n: round(h / max(stops, 1), 3) for n, h in hits.items()}}))
