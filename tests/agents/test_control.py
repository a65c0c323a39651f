import math

import numpy as np

from lbc.agents.control import (CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, WaypointController, controller_from_dict,
                                controller_to_dict, fit_circle_through_origin, target_speed_mps)
from lbc.sim.routes import Command


def _straight(speed_mps):
    return np.array([[speed_mps * 0.5 * k, 0.0] for k in range(1, 6)])


def _arc(radius_m, speed_mps, left=True):
    pts = []
    for k in range(1, 6):
        a = speed_mps * 0.5 * k / radius_m
        y = radius_m * (1 - math.cos(a))
        pts.append([radius_m * math.sin(a), y if left else -y])
    return np.array(pts)


def test_straight_waypoints_give_no_steer_and_speed_tracking():
    ctl = WaypointController(PRIVILEGED_CONTROLLER)
    c = ctl.step(_straight(6.0), Command.FOLLOW, speed_mps=2.0)
    assert abs(c.steer) < 1e-6 and c.throttle > 0 and c.brake == 0
    assert math.isclose(target_speed_mps(_straight(6.0)), 6.0)
    c = WaypointController(PRIVILEGED_CONTROLLER).step(_straight(6.0), Command.FOLLOW, speed_mps=9.0)
    assert c.throttle == 0.0


def test_curved_waypoints_steer_toward_the_curve():
    left = WaypointController(PRIVILEGED_CONTROLLER).step(_arc(10.0, 5.0, left=True), Command.LEFT, 5.0)
    right = WaypointController(PRIVILEGED_CONTROLLER).step(_arc(10.0, 5.0, left=False), Command.RIGHT, 5.0)
    assert left.steer > 0.05 and right.steer < -0.05


def test_circle_fit_recovers_radius():
    centre, r = fit_circle_through_origin(_arc(12.0, 4.0))
    assert abs(r - 12.0) < 1e-6 and abs(centre[1] - 12.0) < 1e-6
    assert fit_circle_through_origin(_straight(5.0)) is None


def test_brakes_when_waypoints_bunch_up():
    stop = np.zeros((5, 2)) + [[0.1, 0.0]]
    for cfg in (PRIVILEGED_CONTROLLER, CAMERA_CONTROLLER):
        c = WaypointController(cfg).step(stop, Command.FOLLOW, 3.0)
        assert c.brake == 1.0 and c.throttle == 0.0


def test_controller_config_round_trips_through_json():
    import json

    d = json.loads(json.dumps(controller_to_dict(CAMERA_CONTROLLER)))
    assert controller_from_dict(d) == CAMERA_CONTROLLER
