"""Tune the waypoint controller on training routes: the car follows ideal waypoints (the route's
centre line, spaced as an expert at 25 km/h that slows for curves would drive) and every gain
set is scored by its lateral error and off-road contacts. ``lbc bench controller`` prints JSON."""

from __future__ import annotations

import dataclasses
import math
from typing import Iterable

import numpy as np

from lbc.agents.control import (N_WAYPOINTS, PRIVILEGED_CONTROLLER, WAYPOINT_GAP_S, ControllerConfig, PIDGains,
                                WaypointController)
from lbc.geometry import world_to_ego
from lbc.sim.routes import Command, Route, curve_speed_at, curve_speed_profile, random_route


def ideal_speed_mps(route: Route, s_m: float, cruise_mps: float, profile: np.ndarray | None = None) -> float:
    """Cruise speed, lowered to the curve speed ahead (``profile``: the route's ``curve_speed_profile``, made
    here when not given)."""
    return min(cruise_mps, curve_speed_at(curve_speed_profile(route) if profile is None else profile, s_m))


def ideal_waypoints(route: Route, s_m: float, pose: tuple[float, float, float], cruise_mps: float,
                    profile: np.ndarray | None = None) -> np.ndarray:
    """Ego-frame waypoints (K, 2) an ideal driver at ``s_m`` would reach every 0.5 s (``profile`` as for
    :func:`ideal_speed_mps`)."""
    if profile is None:
        profile = curve_speed_profile(route)
    s, pts = s_m, []
    end_yaw = route.point_at(route.length_m)[2]
    for _ in range(N_WAYPOINTS):
        s += ideal_speed_mps(route, s, cruise_mps, profile) * WAYPOINT_GAP_S
        beyond = max(s - route.length_m, 0.0)  # drive on past the goal, straight ahead
        x, y, _ = route.point_at(s)
        pts.append((x + beyond * math.cos(end_yaw), y + beyond * math.sin(end_yaw)))
    return world_to_ego(np.asarray(pts), pose)


def scaled(cfg: ControllerConfig, turn_kp: float, follow_kp: float) -> ControllerConfig:
    """``cfg`` with the proportional lateral gains of turns (LEFT/RIGHT) and lanes (STRAIGHT/FOLLOW) set."""
    lat = {c: PIDGains(turn_kp if c in (Command.LEFT, Command.RIGHT) else follow_kp, g.ki, g.kd)
           for c, g in cfg.lateral.items()}
    return dataclasses.replace(cfg, lateral=lat)


def score(cfg: ControllerConfig, routes: Iterable[Route], world, cruise_mps: float, max_steps: int = 3000) -> dict:
    """Drive each route with ideal waypoints; lateral error statistics and off-road/arrival counts."""
    lateral, off_road, arrived = [], 0, 0
    for i, route in enumerate(routes):
        world.reset(seed=i, route=route)
        ctl = WaypointController(cfg)
        profile = curve_speed_profile(route)  # once per route, not per step
        for _ in range(max_steps):
            snap = world.snapshot()
            wp = ideal_waypoints(route, world.tracker.s_m, snap.ego.pose, cruise_mps, profile)
            ev = world.step(ctl.step(wp, snap.command, snap.ego.speed_mps))
            lateral.append(ev.off_route_m)  # the step's distance from the route, as the world measured it
            if any(c.other == "off_road" for c in ev.collisions):
                off_road += 1
                break
            if ev.arrived:
                arrived += 1
                break
    lat = np.asarray(lateral)
    return {"mean_lateral_m": round(float(lat.mean()), 3), "p99_lateral_m": round(float(np.percentile(lat, 99)), 3),
            "max_lateral_m": round(float(lat.max()), 3), "off_road": off_road, "arrived": arrived}


def tune(town: str = "town01", n_routes: int = 6, seed: int = 0, cfg: ControllerConfig | None = None,
         turn_kps: tuple[float, ...] = (1.0, 1.5, 2.0), follow_kps: tuple[float, ...] = (0.8, 1.2, 1.6)) -> list[dict]:
    """Score every (turn kp, follow kp) pair on ``n_routes`` random routes of an empty ``town``."""
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import World, WorldConfig

    base = cfg or PRIVILEGED_CONTROLLER
    world = World(WorldConfig(town=town, traffic=TrafficConfig("empty")))
    cruise = world.cfg.autopilot_max_speed_mps
    rng = np.random.default_rng(seed)
    routes = [random_route(world.roadmap, rng, 300.0, 800.0) for _ in range(n_routes)]
    rows = []
    for tk in turn_kps:
        for fk in follow_kps:
            rows.append({"turn_kp": tk, "follow_kp": fk, **score(scaled(base, tk, fk), routes, world, cruise)})
    world.close()
    return rows
