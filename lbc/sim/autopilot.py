"""The expert's pedestrian guard. SUMO's driver model yields at crossings by the signal's rules
only, so it drives into pedestrians who cross against the signal or step out at corners; the
guard brakes the SUMO-driven ego for any pedestrian in (or about to enter) its path along the
route, as CARLA's autopilot does."""

from __future__ import annotations

import numpy as np

from lbc.sim.routes import Route

MARGIN_M = 1.2  # lateral clearance beyond the ego's half width
REACTION_M = 6.0  # stop this far short of a pedestrian (beyond braking distance)
COMFORT_DECEL_MPS2 = 4.0
PREDICT_S = (0.0, 0.5, 1.0, 1.5, 2.0)  # pedestrian positions checked along their current velocity
RELEASE_STEPS = 10  # the path must stay clear this many steps before the guard lets go


class PedestrianGuard:
    """Decides each step whether the expert must hold the ego stopped for pedestrians."""

    def __init__(self, length_m: float, width_m: float):
        self.half_length, self.half_width = 0.5 * length_m, 0.5 * width_m
        self.clear_steps = RELEASE_STEPS
        self.active = False

    def hazard(self, route: Route, s_m: float, speed_mps: float, pedestrians: np.ndarray) -> bool:
        """A pedestrian now or soon inside the route corridor ahead (braking distance + margin)."""
        if len(pedestrians) == 0:
            return False
        front = s_m + self.half_length
        reach = speed_mps ** 2 / (2 * COMFORT_DECEL_MPS2) + REACTION_M
        vel = np.stack([np.cos(pedestrians[:, 2]), np.sin(pedestrians[:, 2])], axis=1) * pedestrians[:, 5:6]
        pts = np.concatenate([pedestrians[:, :2] + vel * t for t in PREDICT_S])
        s, dist = route.project_points(pts, s_m - self.half_length, front + reach)
        inside = (s > s_m - self.half_length) & (s < front + reach) & (dist < self.half_width + MARGIN_M)
        return bool(inside.any())

    def update(self, route: Route, s_m: float, speed_mps: float, pedestrians: np.ndarray) -> bool | None:
        """True: start holding; False: release; None: no change."""
        if self.hazard(route, s_m, speed_mps, pedestrians):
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
