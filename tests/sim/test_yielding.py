"""Road users yield to the ego: the rule on known geometry, a walker on real SUMO that waits for a car standing on
its crossing and is taken out of the town once out of patience, and a soak in dense traffic: the ego stands two
minutes at each of three places and nobody moves into it."""

import math

import libsumo
import numpy as np
import pytest

from lbc.sim.ego import Control
from lbc.sim.routes import shortest_route
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig
from lbc.sim.events import EGO_STANDING_MPS
from lbc.sim.yielding import (PEDESTRIAN_PATIENCE_S, STANDING_CLEARANCE_M, VEHICLE_CLEARANCE_M,
                              YIELD_MARGIN_M, first_contact_s, predict_poses, should_hold)
from tests.sim.follow import follow

CAR = (4.5, 1.8)  # length, width (m)
WALKER = (0.5, 0.5)


def _ego(speed_mps: float) -> np.ndarray:
    return np.array([0.0, 0.0, 0.0, *CAR, speed_mps])  # at the origin, heading +x


def _row(x_m: float, y_m: float, heading_rad: float, size=WALKER, speed_mps: float = 1.3) -> np.ndarray:
    return np.array([[x_m, y_m, heading_rad, *size, speed_mps]])


def _holds(ego, row, yaw_rate_rps=0.0, clearance_m=None, ego_yaw_rate_rps=0.0) -> bool:
    """Whether ``row`` is held; a pedestrian's clearance as the world picks it by the ego's speed."""
    if clearance_m is None:
        clearance_m = YIELD_MARGIN_M if ego[5] >= EGO_STANDING_MPS else STANDING_CLEARANCE_M
    moving = predict_poses(row, np.array([yaw_rate_rps]))
    return bool(should_hold(ego, ego_yaw_rate_rps, row, moving, clearance_m)[0])


def test_prediction_follows_speed_and_yaw_rate():
    poses = predict_poses(_row(0.0, 0.0, 0.0, CAR, 2.0), np.array([math.pi / 4]), np.array([0.0, 2.0]))
    # a quarter circle of radius 2 / (pi / 4) in 2 s: from (0, 0) heading +x to (r, r) heading +y
    r = 2.0 / (math.pi / 4)
    assert np.allclose(poses[0, 1], [r, r, math.pi / 2])


def test_first_contact_is_when_the_boxes_meet():
    # a walker 3.5 m left of a standing car's centre, walking at 1 m/s towards its side: the side is 0.9 m out, the
    # walker's edge 0.25 m from its centre, the grown box 1 m more: met after 1.35 s, the first sample at 1.5 s
    standing_ego = np.zeros((9, 3))
    walker = predict_poses(_row(0.0, 3.5, -math.pi / 2, speed_mps=1.0), np.zeros(1))
    t = first_contact_s(standing_ego, CAR, walker, np.array([WALKER]), YIELD_MARGIN_M)
    assert t[0] == 1.5
    assert first_contact_s(standing_ego, CAR, walker, np.array([WALKER]), 0.0)[0] == np.inf  # its body: 2.35 s away
    far = predict_poses(_row(0.0, 8.0, -math.pi / 2, speed_mps=1.0), np.zeros(1))
    assert first_contact_s(standing_ego, CAR, far, np.array([WALKER]), YIELD_MARGIN_M)[0] == np.inf


def test_a_pedestrian_stops_before_walking_into_the_car_and_passes_one_that_stopped():
    assert _holds(_ego(0.0), _row(0.0, 2.0, -math.pi / 2))  # beside a standing car, walking into its side
    assert not _holds(_ego(0.0), _row(0.0, 2.0, math.pi / 2))  # walking away
    # about to cross 5.75 m ahead of the bumper: past a standing car it walks on, in front of one at 4 m/s it waits
    crossing = _row(8.0, 3.0, -math.pi / 2)
    assert not _holds(_ego(0.0), crossing)
    assert _holds(_ego(4.0), crossing)
    # on the car's path with the car coming: walking on across it clears the car's body, standing does not
    assert not _holds(_ego(4.0), _row(6.0, 0.0, -math.pi / 2))
    # beside a passing car, within its grown box: walking towards it, it stays put while the car passes; walking
    # away, it walks on
    assert _holds(_ego(4.0), _row(0.0, -1.6, math.pi / 2))
    assert not _holds(_ego(4.0), _row(0.0, -1.6, -math.pi / 2))


def test_vehicles_stop_short_of_a_standing_ego_and_pass_it_beside():
    behind = _row(-12.0, 0.0, 0.0, CAR, 8.0)  # coming up behind it in its lane at 8 m/s: would hit it in ~1 s
    assert _holds(_ego(0.0), behind, clearance_m=VEHICLE_CLEARANCE_M)
    beside = _row(-12.0, 3.2, 0.0, CAR, 8.0)  # in the next lane, passing at 1.4 m between the boxes
    assert not _holds(_ego(0.0), beside, clearance_m=VEHICLE_CLEARANCE_M)
    # turning left on a radius of 8 m towards the ego's nose: straight on it would miss, its turn meets the car
    turning = _row(10.0, -8.0, math.pi / 2, CAR, 7.0)
    assert not _holds(_ego(0.0), turning, yaw_rate_rps=0.0, clearance_m=VEHICLE_CLEARANCE_M)
    assert _holds(_ego(0.0), turning, yaw_rate_rps=7.0 / 8.0, clearance_m=VEHICLE_CLEARANCE_M)
    # a car the ego drives into from behind gains nothing by standing: it drives on
    ahead = _row(8.0, 0.0, 0.0, CAR, 2.0)
    assert not _holds(_ego(8.0), ahead, clearance_m=VEHICLE_CLEARANCE_M)


def _walker_against_a_standing_ego(seconds_held: float):
    """The ego stands on town01's crossing :a1_c2; a walker sets off along the crossing towards it and is held. The
    ego stands ``seconds_held`` more. Returns the world and the walker's contacts with the ego."""
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    world.reset(seed=0, route=shortest_route(world.roadmap, "a0a1", "a1a2"))
    length = libsumo.lane.getLength(":a1_c2_0")
    target = libsumo.simulation.convert2D(":a1_c2", 5.2)  # in the ego's lane
    for _ in range(300):
        world.step(follow(world, 4.0))
        if math.dist(world.snapshot().ego.pose[:2], target) < 1.5:
            break
    for _ in range(20):
        world.step(Control(brake=1.0))
    libsumo.person.add("walker", ":a1_c2", 0.0)
    libsumo.person.appendWalkingStage("walker", [":a1_c2"], length)
    hits, held_steps = 0, 0
    for _ in range(600 + round(seconds_held * 10)):
        ev = world.step(Control(brake=1.0))
        hits += sum(c.other == "walker" for c in ev.collisions)
        held_steps += held_steps > 0 or "walker" in world.yielding.held
        if held_steps >= seconds_held * 10:
            break
    return world, hits


def test_pedestrians_wait_for_a_standing_ego_and_walk_on_once_it_has_gone():
    world, hits = _walker_against_a_standing_ego(seconds_held=5.0)
    assert hits == 0 and "walker" in world.yielding.held  # still waiting beside the car 5 s after it stopped
    for _ in range(150):
        world.step(follow(world, 6.0))
    assert "walker" not in world.yielding.held
    assert "walker" not in libsumo.person.getIDList()  # walked on to the end of its crossing and left
    world.close()


def test_a_pedestrian_out_of_patience_leaves_the_town_without_touching_the_car():
    world, hits = _walker_against_a_standing_ego(seconds_held=PEDESTRIAN_PATIENCE_S + 1.0)
    assert hits == 0 and "walker" not in libsumo.person.getIDList() and world.yielding.removed >= 1
    world.close()


# ----------------------------------------------------------------------------- soak
SOAK_S = 120.0


def _crossing_s_m(world) -> float:
    """Arc length of the first place the route runs over a pedestrian crossing."""
    crossings = [np.asarray(lane.getShape()) for e in world.roadmap.net.getEdges() if e.getFunction() == "crossing"
                 for lane in e.getLanes()]
    s_grid = np.arange(10.0, world.route.length_m - 10.0, 0.5)
    pts = world.route.points_at(s_grid)
    for s, p in zip(s_grid, pts):
        for shape in crossings:
            a, b = shape[0], shape[-1]
            t = np.clip(np.dot(p - a, b - a) / max(np.dot(b - a, b - a), 1e-9), 0.0, 1.0)
            if np.linalg.norm(p - (a + t * (b - a))) < 0.5:
                return float(s)
    raise AssertionError("the route crosses no crossing")


@pytest.mark.parametrize("place", ["mid_road", "crossing", "junction"])
def test_nobody_moves_into_an_ego_standing_in_dense_traffic(place):
    world = World(WorldConfig(town="town02", traffic=TrafficConfig("dense")))
    route = (shortest_route(world.roadmap, "e1e2", "e2f3", start_pos_m=60.0) if place == "mid_road"
             else shortest_route(world.roadmap, "e1f1", "f1f2"))
    world.reset(seed=7, route=route)
    stop_s = {"mid_road": None, "crossing": _crossing_s_m(world),
              "junction": world.route.junctions[0].s_entry_m + 6.0}[place]
    half = 0.5 * world.cfg.vehicle.length_m
    for _ in range(600):  # drive there, through whatever the signals say
        if stop_s is None or world.tracker.s_m + half >= stop_s:
            break
        world.step(follow(world, 4.0))
    for _ in range(20):
        world.step(Control(brake=1.0))
    assert world.speed_mps < 0.05
    contacts, arrived = [], 0
    for _ in range(round(SOAK_S * 10)):
        ev = world.step(Control(brake=1.0))
        contacts += [c for c in ev.collisions if c.kind != "static"]
        arrived += libsumo.simulation.getArrivedNumber()
    assert not contacts, contacts
    assert world.speed_mps < 0.05
    assert arrived >= 10  # cars still finish their trips around the standing one (no gridlock)
    world.close()
