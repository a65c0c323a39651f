"""Route labels of the recovery stage against the autopilot's real trajectory (real SUMO)."""

import numpy as np

from lbc.geometry import world_to_ego
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig
from lbc.train.recover import route_label


def test_route_label_matches_the_autopilots_own_future():
    """Given the distances the autopilot really drove, the route label is where it really was: the label is
    the expert's path (body centre, lane centre line) in the same convention as the expert data."""
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty"), ego_driver="autopilot"))
    world.reset(seed=5)
    poses, s_m = [], []
    for _ in range(400):
        poses.append(world.snapshot().ego.pose)
        s_m.append(world.tracker.s_m)
        world.step()
    world.close()
    poses = np.array(poses)
    errors = []
    for t in range(0, len(poses) - 26, 7):
        future = world_to_ego(poses[t + 5 * np.arange(1, 6), :2], tuple(poses[t]))
        label = route_label(world.route, s_m[t], tuple(poses[t]), future, world.cfg.vehicle.length_m)
        assert label is not None
        errors.append(np.abs(label - future).max())
    assert np.median(errors) < 0.05 and max(errors) < 0.25


def test_route_label_refuses_a_car_off_its_route():
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty"), ego_driver="autopilot"))
    world.reset(seed=5)
    x, y, yaw = world.snapshot().ego.pose
    wp = np.array([[1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0], [5.0, 0.0]])
    s = world.tracker.s_m
    shifted = (x - 3.0 * np.sin(yaw), y + 3.0 * np.cos(yaw), yaw)  # 3 m to the left of the lane
    turned = (x, y, yaw + np.radians(60))
    assert route_label(world.route, s, (x, y, yaw), wp, 4.6) is not None
    assert route_label(world.route, s, shifted, wp, 4.6) is None
    assert route_label(world.route, s, turned, wp, 4.6) is None
    world.close()
