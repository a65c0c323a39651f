"""Trace (session 11): per control step of one town01 NoCrash-regular episode (weathers cycled, as ``lbc benchmark
--agent ... --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle`` drives it): the
command, the speed, the target speed of the predicted waypoints, the control, the ego's distance from its route, and
every pedestrian within 15 m ahead and 8 m to the side (id, ego-frame x / y in metres, speed, and whether the BEV
shows it: 1 / 0, -1 for the autopilot, which has no BEV).

    python docs/results/cpu-session11/ped_trace.py CHECKPOINT|autopilot SEED ROUTE FIRST_STEP LAST_STEP [EVERY]

Run with the session-10 teacher, the pedestrian-weighted teacher and the autopilot on seed 0 route 20.
"""
import json, sys
from pathlib import Path
import numpy as np
from lbc.agents.control import target_speed_mps
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.sensors.bev import BEV_CHANNELS, ego_to_bev_pixel

ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"
PED = BEV_CHANNELS.index("pedestrian")


class Trace:
    def __init__(self, agent, runner):
        self.agent, self.runner, self.rows = agent, runner, []

    def reset(self):
        self.agent.reset(); self.rows = []

    def act(self, obs):
        control = self.agent.act(obs)
        world = self.runner.env.world
        snap = world.snapshot(); ego = snap.ego
        c, s = np.cos(ego.yaw_rad), np.sin(ego.yaw_rad)
        bev = obs.get("bev")
        peds = []
        for pid, p in zip(world._ped_ids, snap.pedestrians):
            dx, dy = p[0] - ego.x_m, p[1] - ego.y_m
            x, y = c * dx + s * dy, -s * dx + c * dy
            if -2 < x < 15 and abs(y) < 8:
                seen = -1
                if bev is not None:
                    col, row = ego_to_bev_pixel(np.array([[x, y]]))[0].round().astype(int)
                    seen = int(np.asarray(bev)[PED, max(row - 1, 0):row + 2, max(col - 1, 0):col + 2].any())
                peds.append((pid, round(float(x), 1), round(float(y), 1), round(float(p[5]), 1), seen))
        wp = getattr(self.agent, "waypoints_ego", None)
        self.rows.append(dict(cmd=int(obs["command"]), v=round(float(obs["speed_mps"][0]), 2),
                              target=None if wp is None else round(float(target_speed_mps(wp)), 2),
                              control=[round(float(u), 2) for u in control],
                              off_route_m=self.runner._off_route_m(), peds=peds))
        return control


if __name__ == "__main__":
    ckpt, seed, route, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
    every = int(sys.argv[6]) if len(sys.argv) > 6 else 1
    agent = "autopilot" if ckpt == "autopilot" else "privileged"
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent=agent, checkpoint=None if agent == "autopilot" else ckpt,
                          tasks="regular", weathers="train", seeds=seed + 1, weather_mode="cycle")
    runner = EpisodeRunner(cfg)
    runner.agent = Trace(runner.agent, runner)
    spec = next(s for s in plan(cfg, json.loads(ROUTES.read_text())) if s.seed == seed and s.route_id == route)
    record = runner.run(spec)
    print(json.dumps({"failure": record.failure, "collisions": record.collisions}))
    for step in range(first, min(last, len(runner.agent.rows)), every):
        print(step, json.dumps(runner.agent.rows[step]))
