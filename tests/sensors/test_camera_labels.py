"""Camera labels: each pixel's semantic class, drawn with the image's own geometry."""

from __future__ import annotations

import numpy as np
import pytest

from lbc.geometry import ego_to_world, world_to_ego
from lbc.sensors.camera import CameraConfig, CameraRenderer, ego_to_pixel
from lbc.sensors.camera_demo import demo_snapshot, pose_before_stop_line
from lbc.sensors.camera_labels import (GREEN_LIGHT, LANE_MARKING, OTHER, PEDESTRIAN, RED_LIGHT, ROAD, SEG_CLASSES,
                                       SIDEWALK, VEHICLE)
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED


@pytest.fixture(scope="module")
def renderer(town01_map):
    return CameraRenderer(town01_map)


def scene(rm, pose, **kw):
    return demo_snapshot(rm, ego_pose=pose, n_vehicles=0, n_pedestrians=0, **kw)


def test_sky_road_markings_and_sidewalk_where_the_image_shows_them(town01_map, renderer):
    pose = pose_before_stop_line(town01_map, 0, 35.0)
    snap = scene(town01_map, pose)
    img, labels = renderer.render(snap), renderer.render_labels(snap)
    assert labels.shape == img.shape[:2] and labels.dtype == np.uint8 and labels.max() < len(SEG_CLASSES)
    above = labels[:renderer.horizon_row]  # sky, buildings, signals: of the classes only their lit lamps
    assert np.isin(above, (OTHER, RED_LIGHT, GREEN_LIGHT)).all() and (above == OTHER).mean() > 0.99
    assert (labels[140:160, 170:214] == ROAD).mean() > 0.9  # the lane ahead
    assert (labels == LANE_MARKING).sum() > 50 and (labels == SIDEWALK).sum() > 500
    paint, road = img[labels == LANE_MARKING].mean(), img[labels == ROAD].mean()
    assert paint > road + 25  # markings are the bright pixels of the road
    np.testing.assert_array_equal(renderer.render(snap), img)  # labels leave the image as it was


def test_a_vehicle_and_a_pedestrian_are_labelled_where_they_are_drawn(town01_map, renderer):
    pose = pose_before_stop_line(town01_map, 0, 35.0)
    car_xy = ego_to_world(np.array([[15.0, 0.0]]), pose)[0]
    car = np.array([[car_xy[0], car_xy[1], pose[2], 4.6, 1.9, 0.0]])
    base, with_car = scene(town01_map, pose), scene(town01_map, pose, vehicles=car)
    changed = np.abs(renderer.render(with_car).astype(int) - renderer.render(base).astype(int)).sum(-1) > 0
    car_px = renderer.render_labels(with_car) == VEHICLE
    assert car_px.sum() > 200 and not (renderer.render_labels(base) == VEHICLE).any()
    assert changed[car_px].mean() > 0.95 and car_px[changed].mean() > 0.9
    u, v = ego_to_pixel(np.array([[15.0 - 2.3, 0.0, 0.6]]))[0].astype(int)
    assert car_px[v, u]
    crowd = demo_snapshot(town01_map, ego_pose=pose, n_vehicles=0, n_pedestrians=400, seed=1)
    labels = renderer.render_labels(crowd)
    near = crowd.pedestrians[np.hypot(*world_to_ego(crowd.pedestrians[:, :2], pose).T) < 30]
    assert len(near) and (labels == PEDESTRIAN).sum() > 20


def test_a_lit_lamp_is_a_red_or_green_light(town01_map, renderer):
    pose = pose_before_stop_line(town01_map, 0, 20.0)
    red = renderer.render_labels(scene(town01_map, pose, signal_states=SIGNAL_RED))
    green = renderer.render_labels(scene(town01_map, pose, signal_states=SIGNAL_GREEN))
    assert (red == RED_LIGHT).sum() >= 3 and not (red == GREEN_LIGHT).any()
    assert (green == GREEN_LIGHT).sum() >= 3 and not (green == RED_LIGHT).any()


def test_labels_follow_the_camera_config(town01_map):
    small = CameraRenderer(town01_map, CameraConfig(width_px=192, height_px=96))
    labels = small.render_labels(demo_snapshot(town01_map, seed=3))
    assert labels.shape == (96, 192) and (labels == ROAD).any()
