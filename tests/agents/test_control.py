import dataclasses
import math

import numpy as np
import pytest

from lbc.agents.control import (CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, WAYPOINT_GAP_S, ControllerConfig, PIDGains,
                                WaypointController, controller_to_dict, fit_circle_through_origin,
                                target_speed_mps)
from lbc.errors import LbcError
from lbc.geometry import world_to_ego
from lbc.overrides import apply_overrides, parse_set_items
from lbc.sim.ego import Control, VehicleModel, step_bicycle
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


def test_creep_sets_off_after_standing_and_only_for_its_time():
    """Off by default (the paper's controller; the camera agent's creeps); on, a car told to stand for creep_after_s
    drives creep_for_s, then brakes again."""
    assert ControllerConfig().creep_after_s == PRIVILEGED_CONTROLLER.creep_after_s == 0.0
    assert CAMERA_CONTROLLER.creep_after_s > 38.0  # the built-in towns' longest red
    stand = _straight(0.1)  # target 0.2 m/s: under the brake threshold
    plain = WaypointController(dataclasses.replace(CAMERA_CONTROLLER, creep_after_s=0.0))
    assert all(plain.step(stand, Command.FOLLOW, 0.0).brake == 1.0 for _ in range(2000))
    assert plain.creep_start_steps == []
    cfg = dataclasses.replace(CAMERA_CONTROLLER, creep_after_s=3.0, creep_for_s=1.0, creep_mps=2.0)
    ctl = WaypointController(cfg)
    throttle = [ctl.step(stand, Command.FOLLOW, 0.0).throttle > 0.0 for _ in range(80)]
    # 30 steps (3 s at 10 Hz) standing, the 30th starts a 10-step creep; standing on, another 30 steps later
    assert throttle[:29] == [False] * 29 and throttle[29:39] == [True] * 10 and not any(throttle[39:59])
    assert throttle[59] and ctl.creep_start_steps == [29, 59]
    moving = WaypointController(cfg)  # rolling resets the count: no creep
    assert not any(moving.step(stand, Command.FOLLOW, 0.1 * (k % 2)).throttle for k in range(100))
    moving.reset()
    assert moving.creep_start_steps == [] and moving.standing_steps == moving.steps == 0


def test_turn_speed_limit_holds_only_turn_commands_and_is_off_by_default():
    """turn_max_mps: under LEFT / RIGHT a target above it is lowered to it (less throttle, or braking for a car
    going faster); FOLLOW / STRAIGHT and the default controllers (0 = off) are untouched."""
    assert ControllerConfig().turn_max_mps == PRIVILEGED_CONTROLLER.turn_max_mps == 0.0
    fast = _straight(8.0)  # waypoints asking for 8 m/s
    limited = dataclasses.replace(CAMERA_CONTROLLER, turn_max_mps=4.0)
    for command in (Command.LEFT, Command.RIGHT):
        free = WaypointController(CAMERA_CONTROLLER).step(fast, command, speed_mps=3.7)
        held = WaypointController(limited).step(fast, command, speed_mps=3.7)
        assert 0.0 < held.throttle < free.throttle and held.brake == 0.0
        over = WaypointController(limited).step(fast, command, speed_mps=6.0)  # above the limit: brakes
        assert over.throttle == 0.0 and 0.0 < over.brake < 1.0
    for command in (Command.STRAIGHT, Command.FOLLOW):
        assert WaypointController(limited).step(fast, command, 6.0) == WaypointController(CAMERA_CONTROLLER).step(
            fast, command, 6.0)
    with pytest.raises(LbcError, match="turn_max_mps must be >= 0"):
        dataclasses.replace(CAMERA_CONTROLLER, turn_max_mps=-1.0)


def test_a_creep_slower_than_the_brake_threshold_is_refused():
    with pytest.raises(LbcError, match=r"creep_mps \(0.5\) must exceed brake_below_mps \(1.0\)"):
        overridden(*["creep_after_s=30", "creep_mps=0.5"])
    with pytest.raises(LbcError, match="controller creep times must be >= 0 s"):
        dataclasses.replace(CAMERA_CONTROLLER, creep_for_s=-1.0)


def overridden(*items: str) -> ControllerConfig:
    """The camera controller with ``--set controller.KEY=VALUE`` items (given without the prefix)."""
    return apply_overrides(CAMERA_CONTROLLER, parse_set_items(items), "controller.")


def test_controller_config_records_as_json():
    import json

    d = json.loads(json.dumps(controller_to_dict(CAMERA_CONTROLLER)))
    assert d["lateral"]["2"] == {"kp": 1.0, "ki": 0.1, "kd": 0.0} and d["waypoint_index"]["1"] == 4


def test_controller_overrides_replace_single_fields():
    cfg = overridden("brake_below_mps=0.5", " speed_window = 12", "steer_input=angle")
    assert (cfg.brake_below_mps, cfg.speed_window, cfg.steer_input) == (0.5, 12, "angle")
    assert dataclasses.replace(cfg, brake_below_mps=CAMERA_CONTROLLER.brake_below_mps, speed_window=30,
                               steer_input="pure_pursuit") == CAMERA_CONTROLLER
    assert apply_overrides(CAMERA_CONTROLLER, {}) is CAMERA_CONTROLLER
    # a standing car asking 0.8 m/s brakes below the camera default (1 m/s) and sets off below 0.5 m/s
    slow = _straight(0.8)
    assert WaypointController(CAMERA_CONTROLLER).step(slow, Command.FOLLOW, 0.0).brake == 1.0
    c = WaypointController(cfg).step(slow, Command.FOLLOW, 0.0)
    assert c.brake == 0.0 and c.throttle > 0.0


def test_controller_overrides_replace_per_command_entries():
    cfg = overridden("lateral.2.kp=0.8", "waypoint_index.2=2", "speed.ki=0.2")
    assert cfg.lateral[2] == dataclasses.replace(CAMERA_CONTROLLER.lateral[2], kp=0.8)
    assert cfg.waypoint_index == {**CAMERA_CONTROLLER.waypoint_index, 2: 2}
    assert cfg.speed == dataclasses.replace(CAMERA_CONTROLLER.speed, ki=0.2)
    assert {c: cfg.lateral[c] for c in (1, 3, 4)} == {c: CAMERA_CONTROLLER.lateral[c] for c in (1, 3, 4)}
    assert CAMERA_CONTROLLER.lateral[2].kp == 1.0 and CAMERA_CONTROLLER.waypoint_index[2] == 3  # not changed
    # the RIGHT turn steers toward waypoint 2 with the new table, toward 3 with the default
    bend = np.array([[1.0, -0.05], [2.0, -0.3], [3.0, -0.8], [3.8, -1.6], [4.3, -2.6]])
    assert np.allclose(WaypointController(cfg).steer_target(bend, Command.RIGHT),
                       WaypointController(dataclasses.replace(CAMERA_CONTROLLER, waypoint_index={
                           **CAMERA_CONTROLLER.waypoint_index, 2: 2})).steer_target(bend, Command.RIGHT))
    assert not np.allclose(WaypointController(cfg).steer_target(bend, Command.RIGHT),
                           WaypointController(CAMERA_CONTROLLER).steer_target(bend, Command.RIGHT))


@pytest.mark.parametrize("items, message", [
    (["brake_below_mps"], "--set wants KEY=VALUE (e.g. distill.lr=5e-4), got 'brake_below_mps'"),
    (["brake=1"], "unknown --set key 'controller.brake'; valid keys: controller.waypoint_index.1, "),
    (["brake_below_mps=fast"], "--set controller.brake_below_mps wants a number, got 'fast'"),
    (["speed_window=2.5"], "--set controller.speed_window wants an integer, got '2.5'"),
    (["lateral.5.kp=1"], "--set key 'controller.lateral.5.kp' needs one of the entries [1, 2, 3, 4] after "
                         "'controller.lateral'"),
    (["lateral.2.kq=1"], "unknown --set key 'controller.lateral.2.kq'; valid keys: controller.lateral.2.kp, "),
    (["waypoint_index.2=2.5"], "--set controller.waypoint_index.2 wants an integer, got '2.5'"),
    (["lateral.2.kp=big"], "--set controller.lateral.2.kp wants a number, got 'big'"),
])
def test_bad_controller_overrides_are_one_clear_line(items, message):
    with pytest.raises(LbcError) as err:
        overridden(*items)
    assert str(err.value).startswith(message)


def test_an_override_that_breaks_the_controller_is_refused():
    with pytest.raises(LbcError, match="controller windows must be >= 1 step"):
        overridden(*["lateral_window=0"])
    with pytest.raises(LbcError, match="unknown controller steer input 'wheel'"):
        overridden(*["steer_input=wheel"])
    with pytest.raises(LbcError, match="controller waypoint_index entries must be waypoints 1 to 5"):
        overridden(*["waypoint_index.2=6"])


def _circle_offset_m(pursuit_origin_m: float, radius_m: float, speed_mps: float = 4.0) -> float:
    """Steady-state distance of our car's centre from a circle (+ outside) whose waypoints it follows exactly,
    steered by proportional pursuit alone (kp 1)."""
    lateral = {c: PIDGains(1.0, 0.0, 0.0) for c in Command}
    ctl = WaypointController(dataclasses.replace(PRIVILEGED_CONTROLLER, lateral=lateral,
                                                 pursuit_origin_m=pursuit_origin_m))
    pose, offsets = (radius_m, 0.0, math.pi / 2), []  # counter-clockwise about the origin: a left turn
    for _ in range(200):
        ahead = math.atan2(pose[1], pose[0]) + np.arange(1, 6) * speed_mps * WAYPOINT_GAP_S / radius_m
        wp = world_to_ego(np.stack([radius_m * np.cos(ahead), radius_m * np.sin(ahead)], 1), pose)
        c = ctl.step(wp, Command.LEFT, speed_mps)
        pose, _ = step_bicycle(pose, speed_mps, Control(c.steer, 0.0, 0.0), VehicleModel(), 0.1)
        offsets.append(math.hypot(pose[0], pose[1]) - radius_m)
    return float(np.mean(offsets[100:]))


@pytest.mark.parametrize("radius_m", [6.0, 12.0])
def test_pursuit_from_the_rear_axle_holds_a_circle_that_pursuit_from_the_centre_cuts(radius_m):
    """Our car's centre moves at the slip angle to its heading: pursuing from the centre steers too much and runs
    inside the turn (0.89 m at 6 m, 0.54 m at 12 m when measured); from the rear axle it stays within 0.15 m."""
    assert _circle_offset_m(0.0, radius_m) < -0.4
    assert abs(_circle_offset_m(-0.5 * VehicleModel().wheelbase_m, radius_m)) < 0.15
