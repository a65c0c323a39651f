"""A scripted route follower for tests: pure pursuit on the route, constant target speed."""

import math

from lbc.geometry import wrap_angle
from lbc.sim.ego import Control


def follow(world, target_speed_mps: float, lookahead_m: float = 6.0, brake: bool = False) -> Control:
    """Control that keeps the agent-driven ego on its route at ``target_speed_mps``."""
    if brake:
        return Control(0.0, 0.0, 1.0)
    x, y, yaw = world.snapshot().ego.pose
    s = world.tracker.s_m
    tx, ty, _ = world.route.point_at(s + lookahead_m)
    alpha = wrap_angle(math.atan2(ty - y, tx - x) - yaw)
    model = world.cfg.vehicle
    steer = math.atan(2 * model.wheelbase_m * math.sin(alpha) / lookahead_m) / model.max_steer_rad
    err = target_speed_mps - world.speed_mps
    return Control(steer, max(min(0.5 * err, 1.0), 0.0), max(min(-0.5 * err, 1.0), 0.0))
