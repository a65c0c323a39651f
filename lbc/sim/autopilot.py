"""The expert's guard. SUMO's driver model yields at crossings by the signal's rules only, so it drives into
pedestrians who cross against the signal or step out at corners, and it sees other cars only as leaders on its
lane or foes of its junction link, so it drives into one that stands across its way from another lane (held there
for the ego, lbc.sim.yielding, or waiting to turn). The guard brakes the SUMO-driven ego for any pedestrian in (or
about to enter) its path along the route and for any car standing in it or crossing it, as CARLA's autopilot
does; a car driving on along the route is SUMO's to follow."""

from __future__ import annotations

import math

import numpy as np

from lbc.geometry import wrap_angle

from lbc.sim.roadmap import RoadMap
from lbc.sim.routes import Route
from lbc.sim.yielding import TIMES_S, first_contact_s

MARGIN_M = 0.5  # lateral clearance beyond the ego's half width (a kerbside pedestrian is ~2 m off the lane centre)
WAITING_MARGIN_M = 0.5  # pedestrians standing at a kerb corner count only when the ego would touch them (a
# 0.5 m box's corner reaches 0.35 m from its centre)
REACTION_M = 6.0  # stop this far short of a pedestrian (beyond braking distance)
COMFORT_DECEL_MPS2 = 4.0
PREDICT_S = (0.0, 0.7, 1.4, 2.0)  # pedestrian positions checked along their current velocity
RELEASE_STEPS = 5  # the path must stay clear this many guard decisions (5 Hz: 1 s) before it lets go
VEHICLE_MARGIN_M = 0.3  # the ego's box grown this much, swept along the route, must stay clear of other cars
VEHICLE_REACTION_M = 3.0  # ... over braking distance + this (from the ego's centre)
FOLLOWED_HEADING_RAD = math.radians(30.0)  # a car heading within this of the route's way, and moving, ...
FOLLOWED_MPS = 0.5  # ... faster than this, is followed by SUMO, not guarded against


def way_on_poses(route: Route, s_m: float, reach_m: float) -> np.ndarray:
    """Poses (len(TIMES_S), 3) of the route's centre line from ``s_m`` over ``reach_m``: where the ego's centre
    goes next."""
    return np.array([route.point_at(s_m + d) for d in np.linspace(0.0, reach_m, len(TIMES_S))])


def standing_in_way(way_on: np.ndarray, ego_size_m: tuple[float, float], cars: np.ndarray,
                    margin_m: float) -> np.ndarray:
    """Which ``cars`` (rows of ACTOR_COLUMNS), standing where they are, reach the ego's box grown by ``margin_m``
    anywhere along ``way_on`` (:func:`way_on_poses`)."""
    standing = np.repeat(cars[:, None, :3], len(way_on), axis=1)
    return np.isfinite(first_contact_s(way_on, ego_size_m, standing, cars[:, 3:5], margin_m))


class Guard:
    """Decides each step whether the expert must hold the ego stopped for pedestrians or cars in its way."""

    def __init__(self, length_m: float, width_m: float):
        self.half_length, self.half_width = 0.5 * length_m, 0.5 * width_m
        self.clear_steps = RELEASE_STEPS
        self.active = False

    def hazard(self, route: Route, s_m: float, speed_mps: float, pedestrians: np.ndarray, roadmap: RoadMap,
               waiting: np.ndarray | None = None) -> bool:
        """A pedestrian now or soon on the carriageway inside the route corridor ahead (braking distance +
        margin). ``waiting`` marks pedestrians standing on a kerb corner: they count only if the ego's
        path passes close enough to touch them (tight turns in SUMO sweep over the corner)."""
        if len(pedestrians) == 0:
            return False
        front = s_m + self.half_length
        reach = speed_mps ** 2 / (2 * COMFORT_DECEL_MPS2) + REACTION_M
        ego_xy = route.points_at(np.array([s_m]))[0]
        radius = self.half_length + reach + 2.0 * max(PREDICT_S) + 2.0  # pedestrians walk ~1.4 m/s
        near = np.hypot(pedestrians[:, 0] - ego_xy[0], pedestrians[:, 1] - ego_xy[1]) < radius
        if not near.any():
            return False
        pedestrians = pedestrians[near]
        waiting = waiting[near] if waiting is not None else None
        if waiting is not None and waiting.any() and self._body_sweeps(route, front, reach, pedestrians[waiting, :2]):
            return True
        if waiting is not None and waiting.any():
            pedestrians = pedestrians[~waiting]
            if len(pedestrians) == 0:
                return False
        vel = np.stack([np.cos(pedestrians[:, 2]), np.sin(pedestrians[:, 2])], axis=1) * pedestrians[:, 5:6]
        pts = np.concatenate([pedestrians[:, :2] + vel * t for t in PREDICT_S])
        s, dist = route.project_points(pts, s_m - self.half_length, front + reach)
        inside = (s > s_m - self.half_length) & (s < front + reach) & (dist < self.half_width + MARGIN_M)
        return bool((inside & roadmap.on_carriageway(pts)).any())

    def _body_sweeps(self, route: Route, front_s_m: float, reach_m: float, points: np.ndarray) -> bool:
        """Whether the ego's body, following the route bumper-first over the next ``reach_m``, passes
        within touching distance of ``points`` (the body is the chord rear -> front: it cuts corners)."""
        length = 2 * self.half_length
        ss = np.arange(front_s_m, front_s_m + reach_m, 1.5)
        fronts, rears = route.points_at(ss), route.points_at(ss - length)
        d = fronts - rears  # (S, 2)
        rel = points[None, :, :] - rears[:, None, :]  # (S, P, 2)
        t = np.clip((rel * d[:, None, :]).sum(2) / np.maximum((d * d).sum(1), 1e-9)[:, None], 0.0, 1.0)
        gap = np.linalg.norm(rel - t[..., None] * d[:, None, :], axis=2)
        return bool((gap < self.half_width + WAITING_MARGIN_M).any())

    def vehicle_hazard(self, route: Route, s_m: float, speed_mps: float, vehicles: np.ndarray) -> bool:
        """A car (rows of ACTOR_COLUMNS) standing in, or crossing, the ego's box swept along the route over braking
        distance + VEHICLE_REACTION_M; cars driving on the route's way are left to SUMO's car following."""
        if len(vehicles) == 0:
            return False
        reach = speed_mps ** 2 / (2 * COMFORT_DECEL_MPS2) + VEHICLE_REACTION_M
        way_on = way_on_poses(route, s_m, reach)
        near = np.hypot(vehicles[:, 0] - way_on[0, 0], vehicles[:, 1] - way_on[0, 1]) < reach + 4 * self.half_length
        rows = vehicles[near]
        if len(rows) == 0:
            return False
        nearest = np.argmin(np.hypot(rows[:, None, 0] - way_on[None, :, 0], rows[:, None, 1] - way_on[None, :, 1]),
                            axis=1)
        followed = ((np.abs(wrap_angle(rows[:, 2] - way_on[nearest, 2])) < FOLLOWED_HEADING_RAD)
                    & (rows[:, 5] > FOLLOWED_MPS))
        rows = rows[~followed]
        if len(rows) == 0:
            return False
        return bool(standing_in_way(way_on, (2 * self.half_length, 2 * self.half_width), rows, VEHICLE_MARGIN_M).any())

    def update(self, route: Route, s_m: float, speed_mps: float, pedestrians: np.ndarray, roadmap: RoadMap,
               waiting: np.ndarray | None = None, vehicles: np.ndarray | None = None) -> bool | None:
        """True: start holding; False: release; None: no change."""
        if (self.hazard(route, s_m, speed_mps, pedestrians, roadmap, waiting)
                or (vehicles is not None and self.vehicle_hazard(route, s_m, speed_mps, vehicles))):
            self.clear_steps = 0
            if not self.active:
                self.active = True
                return True
            return None
        self.clear_steps += 1
        if self.active and self.clear_steps >= RELEASE_STEPS:
            self.active = False
            return False
        return None
