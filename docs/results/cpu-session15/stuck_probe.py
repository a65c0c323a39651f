"""Probe of a camera student's stuck episode: every 2 s from T_FROM, the ego's speed, the student's and the teacher's
(privileged net on the same frame's BEV) waypoints of the commanded branch (ego frame, metres: x ahead, y left), the
student's last waypoint on the same image given the speeds 0 / 3 / 6 m/s instead of the true one, and
the vehicles / pedestrians near it; at T_SAVE the RGB and the BEV go to /tmp/probe/.

    python docs/results/cpu-session15/stuck_probe.py STUDENT TEACHER SEED ROUTE_ID T_FROM T_SAVE
"""
import math
import sys
from pathlib import Path

import cv2
import numpy as np

from lbc.agents.learned import load_learned_agent
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan, prepare_folder
from lbc.data.dataset import rgb_input

student_ckpt, teacher_ckpt = sys.argv[1], sys.argv[2]
seed, route_id, t_from, t_save = int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=student_ckpt, tasks="regular",
                      weathers="train", seeds=seed + 1, weather_mode="cycle", max_steps=int(max(t_from, t_save) * 10) + 25)
out = Path("/tmp/probe")
out.mkdir(exist_ok=True)
routes, _, _ = prepare_folder(cfg, out / "bench")
spec = [s for s in plan(cfg, routes) if s.seed == seed and s.route_id == route_id][0]
student = load_learned_agent("camera", Path(student_ckpt))
teacher = load_learned_agent("privileged", Path(teacher_ckpt))
student.sensors = ("rgb", "bev")  # the env renders both; the student still sees only the RGB
runner = EpisodeRunner(cfg, agent=student)
student_act = student.act


def near(rows: np.ndarray, pose, waiting=None) -> list[str]:
    """Actors from 5 m behind to 25 m ahead, within 8 m sideways (ego frame); "w": waiting on a kerb corner."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    found = []
    for i, r in enumerate(rows):
        dx, dy = r[0] - x, r[1] - y
        fx, fy = c * dx + s * dy, -s * dx + c * dy
        if -5 < fx < 25 and abs(fy) < 8:
            found.append(f"({fx:.1f},{fy:.1f} v={r[5]:.1f}{' w' if waiting is not None and waiting[i] else ''})")
    return found


def act(obs):
    world = runner.env.world
    t = world.time_s
    control = student_act(obs)
    tick = int(round(t * 10))
    if t >= t_from and tick % 20 == 0:
        teacher_wp = teacher.waypoints(obs)
        fmt = lambda wp: "[" + " ".join(f"{p[0]:.1f},{p[1]:.1f}" for p in wp[[0, 2, 4]]) + "]"
        cmd = int(obs["command"])
        at_speed = {v: student.projection.image_norm_to_ego(
            student.predict_all(rgb_input(obs["rgb"]), v)[cmd - 1]).numpy() for v in (0.0, 3.0, 6.0)}
        print(f"t={t:.1f} v={world.speed_mps:.2f} cmd={cmd} student={fmt(student.waypoints_ego)} "
              f"student_at_0/3/6_mps={[round(float(w[-1, 0]), 1) for w in at_speed.values()]} "
              f"teacher={fmt(teacher_wp)} control={np.round(control, 2).tolist()} "
              f"vehicles={near(world._vehicles, world._pose)} "
              f"pedestrians={near(world._pedestrians, world._pose, world._ped_waiting)}")
    if abs(t - t_save) < 0.05:
        cv2.imwrite(str(out / f"rgb_{seed}_{route_id}.png"),
                    cv2.resize(obs["rgb"][..., ::-1], None, fx=4, fy=4, interpolation=cv2.INTER_NEAREST))
        bev = obs["bev"]
        palette = np.array([[80, 80, 80], [255, 255, 255], [0, 200, 0], [0, 0, 255], [255, 0, 0], [0, 255, 255],
                            [255, 0, 255]], np.uint8)
        img = np.zeros((*bev.shape[1:], 3), np.uint8)
        for ch in range(bev.shape[0]):
            img[bev[ch] > 0] = palette[ch % len(palette)]
        cv2.imwrite(str(out / f"bev_{seed}_{route_id}.png"), cv2.resize(img, None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST))
    return control


student.act = act
record = runner.run(spec)
print(record.failure, record.time_s)
