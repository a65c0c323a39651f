"""Pedestrians yield to the ego: the rule on known geometry, and on real SUMO a walker that stops short of a
car standing on its crossing and walks on once the car has gone."""

import math

import libsumo
import numpy as np

from lbc.sim.ego import Control
from lbc.sim.pedestrian_yield import YIELD_MARGIN_M, first_meeting_s, should_hold
from lbc.sim.routes import shortest_route
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig
from tests.sim.follow import follow

CAR = (4.5, 1.8)  # length, width (m)


def _ego(speed_mps: float) -> np.ndarray:
    return np.array([0.0, 0.0, 0.0, *CAR, speed_mps])  # at the origin, heading +x


def _pedestrian(x_m: float, y_m: float, heading_rad: float) -> np.ndarray:
    return np.array([[x_m, y_m, heading_rad, 0.5, 0.5, 0.0]])


def test_first_meeting_is_when_the_point_enters_the_grown_box():
    # 5 m to the left of a standing car, walking at 1 m/s towards its side: the side is 0.9 m out, the grown box
    # 0.9 + 1 + 0.25 (the pedestrian's half width) = 2.15 m, reached after 2.85 s, past the 2 s horizon
    t = first_meeting_s(_ego(0.0), np.array([[0.0, 5.0]]), np.array([[0.0, -1.0]]), YIELD_MARGIN_M)
    assert t[0] == np.inf
    t = first_meeting_s(_ego(0.0), np.array([[0.0, 3.5]]), np.array([[0.0, -1.0]]), YIELD_MARGIN_M)
    assert t[0] == 1.5  # 3.5 - 2.15 = 1.35 m: the first sample at or past 1.35 s
    # standing 8 m ahead of a car at 4 m/s: its grown front (2.25 + 1.25 m) gets there at 1.125 s
    t = first_meeting_s(_ego(4.0), np.array([[8.0, 0.0]]), np.zeros((1, 2)), YIELD_MARGIN_M)
    assert t[0] == 1.25


def test_a_pedestrian_stops_before_walking_into_the_car_and_passes_one_that_stopped():
    toward_side = _pedestrian(0.0, 2.0, -math.pi / 2)  # beside a standing car, walking into its side
    assert should_hold(_ego(0.0), toward_side, np.array([1.3]))[0]
    away = _pedestrian(0.0, 2.0, math.pi / 2)
    assert not should_hold(_ego(0.0), away, np.array([1.3]))[0]
    # about to cross 5.75 m ahead of the bumper: past a standing car it walks on, in front of one at 4 m/s it waits
    crossing = _pedestrian(8.0, 3.0, -math.pi / 2)
    assert not should_hold(_ego(0.0), crossing, np.array([1.3]))[0]
    assert should_hold(_ego(4.0), crossing, np.array([1.3]))[0]
    # on the car's path with the car coming: walking on across it clears the car's body, standing does not
    on_path = _pedestrian(6.0, 0.0, -math.pi / 2)
    assert not should_hold(_ego(4.0), on_path, np.array([1.3]))[0]
    # inside the grown box already; walking on towards the car would meet its body, standing would not: it stops
    at_the_corner = _pedestrian(3.0, -1.6, math.pi * 0.75)
    assert should_hold(_ego(4.0), at_the_corner, np.array([1.3]))[0]
    assert not should_hold(_ego(4.0), _pedestrian(3.0, -1.6, -math.pi / 2), np.array([1.3]))[0]  # walking away
    assert should_hold(_ego(4.0), np.zeros((0, 6)), np.zeros(0)).shape == (0,)


def _walker_against_a_standing_ego(stand_steps: int, once_held: bool = False):
    """The ego stands on town01's crossing :a1_c2; a walker sets off along the crossing towards it. The ego stands
    ``stand_steps`` more steps (counted from when the walker is first held, with ``once_held``). Returns the world,
    the number of the walker's contacts with the ego, and whether the walker is held at the end."""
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
    hits, counted = 0, 0
    for _ in range(stand_steps + (600 if once_held else 0)):
        ev = world.step(Control(brake=1.0))
        hits += sum(c.other == "walker" for c in ev.collisions)
        if counted or not once_held or "walker" in world.yielding.held_s:
            counted += 1
        if counted == stand_steps:
            break
    return world, hits, "walker" in world.yielding.held


def test_pedestrians_wait_for_a_standing_ego_and_walk_on_once_it_has_gone():
    world, hits, held = _walker_against_a_standing_ego(stand_steps=50, once_held=True)
    assert hits == 0 and held  # still waiting beside the car 5 s after it stopped
    for _ in range(150):
        world.step(follow(world, 6.0))
    assert "walker" not in world.yielding.held
    assert "walker" not in libsumo.person.getIDList()  # walked on to the end of its crossing and left
    world.close()


def test_a_pedestrian_held_by_a_car_that_does_not_move_walks_on_after_its_patience():
    world, hits, held = _walker_against_a_standing_ego(stand_steps=300, once_held=True)
    assert not held and hits == 1  # after 10 s it walked on, into the car that stood on its crossing: a contact
    world.close()
