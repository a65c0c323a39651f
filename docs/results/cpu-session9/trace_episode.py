"""Trace one benchmark episode, every second step of its last LAST_S seconds: time, speed, target speed (from the
predicted waypoints), command, the ego's distance from its route, the predicted waypoints' distances from it, the
ego's position, the applied control, the two nearest pedestrians and the nearest vehicle within 20 m (ego frame:
forward, left, speed).

    [LAT=TURN_KP,LANE_KP] python docs/results/cpu-session9/trace_episode.py CHECKPOINT TOWN WEATHERS TASK SEED ROUTE_ID \
        OUT_DIR [AGENT [LAST_S]]

Session 9 ran it on the session-4 teacher (runs/s4/privileged_ped/model.pt town01 train regular): seed 0 route 4
at 5987b16 (before the crossing setback) and at dd5b276 (after), seed 0 route 15 at dd5b276 (both with the then
privileged controller: 2.0 / 1.8 from the centre), and with LAT=1.5,1.3 seed 1 routes 0 and 12; with AGENT
autopilot the route-4 drive of the expert. LAT scales the lateral gains of the privileged controller of the checkout.
"""
import math
import os
import sys

import numpy as np
from pathlib import Path
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan, prepare_folder
from lbc.agents.control import target_speed_mps
ckpt, town, weathers, task, seed, route_id, out = sys.argv[1:8]
agent = sys.argv[8] if len(sys.argv) > 8 else "privileged"
last = float(sys.argv[9]) if len(sys.argv) > 9 else 8.0
cfg = BenchmarkConfig(suite="nocrash", town=town, agent=agent, checkpoint=ckpt if agent != "autopilot" else None,
                      tasks=task, weathers=weathers, seeds=int(seed) + 1, weather_mode="cycle")
out = Path(out); out.mkdir(parents=True, exist_ok=True)
routes, _, _ = prepare_folder(cfg, out / "bench")
spec = [s for s in plan(cfg, routes) if s.seed == int(seed) and s.route_id == int(route_id)][0]
r = EpisodeRunner(cfg)
if os.environ.get("LAT"):
    import dataclasses
    from lbc.agents.control import PRIVILEGED_CONTROLLER, WaypointController
    from lbc.bench.controller_tuning import scaled
    t, l = map(float, os.environ["LAT"].split(","))
    r.agent.controller = WaypointController(scaled(PRIVILEGED_CONTROLLER, t, l))
rows = []
orig_act = r.agent.act
def act(obs):
    a = orig_act(obs)
    snap = r.env.world.snapshot()
    ex, ey, yaw = snap.ego.pose
    c, s = math.cos(yaw), math.sin(yaw)
    def near(arr, n=2):
        if len(arr) == 0: return []
        dx, dy = arr[:, 0] - ex, arr[:, 1] - ey
        fx, ly = c * dx + s * dy, -s * dx + c * dy
        d = np.hypot(fx, ly); idx = np.argsort(d)[:n]
        return [(round(fx[i], 1), round(ly[i], 1), round(arr[i, 5], 1)) for i in idx if d[i] < 20]
    _, off = r.env.world.route.project_points(np.asarray([[ex, ey]]), r.env.world.tracker.s_m - 10, r.env.world.tracker.s_m + 30)
    wp = getattr(r.agent, "waypoints_ego", None)
    ts = target_speed_mps(wp) if wp is not None else float("nan")
    if wp is not None:
        from lbc.geometry import ego_to_world
        wpw = ego_to_world(np.asarray(wp), (ex, ey, yaw))
        _, woff = r.env.world.route.project_points(wpw, r.env.world.tracker.s_m - 10, r.env.world.tracker.s_m + 40)
        woff = [round(float(o), 1) for o in woff]
    else:
        woff = []
    rows.append((round(snap.time_s if hasattr(snap, "time_s") else len(rows) * 0.1, 1), round(float(obs["speed_mps"][0]), 2), round(ts, 2),
                 int(obs["command"]), round(float(off[0]),2), woff, (round(ex,1), round(ey,1)), [round(float(x), 2) for x in a], near(snap.pedestrians), near(snap.vehicles, 1)))
    return a
r.agent.act = act
rec = r.run(spec)
print(rec.failure, rec.collisions[:1], rec.route_completion, rec.time_s)
n = int(last * 10)
for row in rows[-n::2]:
    print(*row)
