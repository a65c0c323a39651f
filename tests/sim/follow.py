"""Scripted route following for tests: pure pursuit on the route at a constant target speed, and the waypoints an
ideal driver of the route would reach."""

import math

import numpy as np

from lbc.agents.control import N_WAYPOINTS, WAYPOINT_GAP_S
from lbc.geometry import world_to_ego, wrap_angle
from lbc.sim.ego import Control
from lbc.sim.routes import curve_speed_at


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


def ideal_waypoints(route, s_m: float, pose: tuple[float, float, float], cruise_mps: float,
                    profile: np.ndarray) -> np.ndarray:
    """Ego-frame waypoints (K, 2) that a driver at ``s_m`` on ``route`` reaches every 0.5 s at ``cruise_mps``, slower
    in curves (``profile``: the route's ``curve_speed_profile``), carrying on straight past the goal."""
    s, pts = s_m, []
    end_yaw = route.point_at(route.length_m)[2]
    for _ in range(N_WAYPOINTS):
        s += min(cruise_mps, curve_speed_at(profile, s)) * WAYPOINT_GAP_S
        beyond = max(s - route.length_m, 0.0)
        x, y, _ = route.point_at(s)
        pts.append((x + beyond * math.cos(end_yaw), y + beyond * math.sin(end_yaw)))
    return world_to_ego(np.asarray(pts), pose)
