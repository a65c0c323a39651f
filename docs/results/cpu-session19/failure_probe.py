"""Replay chosen episodes of the acceptance benchmark with a camera student and log, every step, what the student
and its teacher ask for and what is in front of the car, to see why an episode ends "stuck" or in a collision.

    python docs/results/cpu-session19/failure_probe.py STUDENT TEACHER OUT.jsonl SEED:ROUTE [SEED:ROUTE ...]

The episode is run by the benchmark's own ``EpisodeRunner`` (same plan, seeds and time limit as
``lbc benchmark --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2``);
the teacher only watches (its waypoints are logged, never driven). One JSON line per episode: the record, and the
per-step log (time, speed, both target speeds, command, nearest car / pedestrian / signal ahead).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import load_learned_agent
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

CORRIDOR_HALF_M = 2.0  # a car or pedestrian this close to the ego's axis counts as "ahead"
AHEAD_M = 25.0


def ahead(snap, rows: np.ndarray, half_width_m: float) -> float | None:
    """Distance (m, along the ego axis) of the nearest row within the corridor ahead, None if none."""
    if not len(rows):
        return None
    e = snap.ego
    dx, dy = rows[:, 0] - e.x_m, rows[:, 1] - e.y_m
    c, s = math.cos(e.yaw_rad), math.sin(e.yaw_rad)
    x, y = c * dx + s * dy, -s * dx + c * dy
    m = (x > 0) & (x < AHEAD_M) & (np.abs(y) < half_width_m)
    return round(float(x[m].min()), 2) if m.any() else None


def signal_ahead(snap) -> tuple[float, int] | None:
    """(distance, state) of the nearest signal whose approach points the ego's way, within 30 m ahead."""
    e = snap.ego
    best = None
    for x_m, y_m, yaw, state in snap.signals:
        dx, dy = x_m - e.x_m, y_m - e.y_m
        c, s = math.cos(e.yaw_rad), math.sin(e.yaw_rad)
        x, y = c * dx + s * dy, -s * dx + c * dy
        if 0 < x < 30 and abs(y) < 6 and math.cos(yaw - e.yaw_rad) > 0.7 and (best is None or x < best[0]):
            best = (round(float(x), 2), int(state))
    return best


class Watched:
    """The student, driving; the teacher, watching; one log line per step."""

    def __init__(self, student, teacher):
        self.student, self.teacher = student, teacher
        self.ego_driver = student.ego_driver
        self.sensors = ("rgb", "bev")
        self.camera_config = student.camera_config
        self.env = None
        self.log: list[dict] = []

    def reset(self) -> None:
        self.student.reset()
        self.teacher.reset()
        self.log = []

    def act(self, obs):
        action = self.student.act(obs)
        snap = self.env.snapshot
        self.log.append({
            "t": round(snap.time_s, 1), "v": round(float(obs["speed_mps"][0]), 2), "cmd": int(obs["command"]),
            "v_student": round(target_speed_mps(self.student.waypoints_ego), 2),
            "v_teacher": round(target_speed_mps(self.teacher.waypoints(obs)), 2),
            "brake": round(float(action[2]), 2), "car": ahead(snap, snap.vehicles, CORRIDOR_HALF_M),
            "ped": ahead(snap, snap.pedestrians, CORRIDOR_HALF_M + 1.0), "sig": signal_ahead(snap)})
        return action


def main(student_path: str, teacher_path: str, out_path: str, *wanted: str) -> None:
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=student_path, tasks="regular",
                          weathers="train", seeds=2, weather_mode="cycle")
    town = resolve_town(cfg.town, cfg.add_signals)
    specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin,
                                                                      load_roadmap(town.net_path)))}
    agent = Watched(load_learned_agent("camera", Path(student_path)), load_learned_agent("privileged",
                                                                                         Path(teacher_path)))
    runner = EpisodeRunner(cfg, agent=agent)
    agent.env = runner.env
    with open(out_path, "a") as f:
        for key in wanted:
            seed, route = (int(v) for v in key.split(":"))
            record = runner.run(specs[(seed, route)])
            f.write(json.dumps({"record": record.__dict__, "log": agent.log}) + "\n")
            f.flush()
            print(seed, route, record.success, record.failure, record.route_completion, record.steps, flush=True)


if __name__ == "__main__":
    main(*sys.argv[1:])
