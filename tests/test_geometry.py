import math

import numpy as np

from lbc.geometry import (box_corners, boxes_overlap, ego_to_world, sumo_angle_from_yaw, world_to_ego,
                          yaw_from_sumo_angle)


def test_world_ego_round_trip():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(20, 2)) * 50
    pose = (12.0, -7.0, 2.1)
    assert np.allclose(ego_to_world(world_to_ego(pts, pose), pose), pts)


def test_ego_frame_axes():
    pose = (10.0, 5.0, math.pi / 2)  # facing north
    ahead, left = world_to_ego(np.array([[10.0, 15.0], [0.0, 5.0]]), pose)
    assert np.allclose(ahead, [10.0, 0.0]) and np.allclose(left, [0.0, 10.0])


def test_sumo_angle_round_trip():
    for yaw in np.linspace(-3, 3, 13):
        back = yaw_from_sumo_angle(sumo_angle_from_yaw(yaw))
        assert math.isclose(math.cos(back), math.cos(yaw), abs_tol=1e-9)
        assert math.isclose(math.sin(back), math.sin(yaw), abs_tol=1e-9)
    assert math.isclose(yaw_from_sumo_angle(0.0), math.pi / 2)  # SUMO north = +y


def test_box_overlap():
    a = box_corners(0, 0, 0, 4, 2)
    assert boxes_overlap(a, box_corners(3.5, 0, 0.3, 4, 2))
    assert not boxes_overlap(a, box_corners(4.5, 0, 0.0, 4, 2))
    assert not boxes_overlap(a, box_corners(0, 3.0, 0.0, 4, 2))
