"""Camera: intrinsics and projections (round trips), and what the rendered image shows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lbc.errors import LbcError
from lbc.geometry import ego_to_world, world_to_ego
from lbc.sensors.camera_scene import FAR_SIDE_DEFAULT_M, FAR_SIDE_MAX_M, far_side_m
from lbc.sensors.camera import (PIXEL_CENTRE_OFFSET, CameraConfig, CameraRenderer, camera_intrinsics, ego_to_pixel,
                                pixel_to_ground, render_camera)
from lbc.sensors.camera_demo import demo_snapshot, pose_before_stop_line
from lbc.sensors.camera_texture import ground_texture
from lbc.sensors.weather import WEATHERS
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED, WorldSnapshot

CFG = CameraConfig()


@pytest.fixture(scope="module")
def renderer(town01_map):
    return CameraRenderer(town01_map)


def empty_scene(rm, pose, **kw):
    return demo_snapshot(rm, ego_pose=pose, n_vehicles=0, n_pedestrians=0, **kw)


def straight_pose(rm):
    """An ego 35 m before the first stop line: a straight lane ahead."""
    return pose_before_stop_line(rm, 0, 35.0)


# ---- geometry ---------------------------------------------------------------------------------

def test_intrinsics_follow_the_lbc_convention():
    f, cx, cy = camera_intrinsics(CFG)
    assert f == pytest.approx(384 / (2 * math.tan(math.radians(45))))
    assert (cx, cy) == (192.0, 80.0)
    assert PIXEL_CENTRE_OFFSET == 0.5
    f2, cx2, cy2 = camera_intrinsics(CameraConfig(width_px=192, height_px=80, fov_deg=60))
    assert (f2, cx2, cy2) == pytest.approx((192 / (2 * math.tan(math.radians(30))), 96, 40))


@pytest.mark.parametrize("pitch_deg", [0.0, -6.0, 4.0])
def test_ground_pixel_ground_round_trip(pitch_deg):
    cfg = CameraConfig(pitch_deg=pitch_deg)
    ground = np.array([[6.0, 0.0], [10.0, 2.5], [25.0, -3.0], [60.0, 8.0], [8.0, -4.0]])
    uv = ego_to_pixel(np.column_stack([ground, np.zeros(len(ground))]), cfg)
    assert np.isfinite(uv).all()
    np.testing.assert_allclose(pixel_to_ground(uv, cfg), ground, atol=1e-9)


def test_pixel_to_ground_closed_form_at_pitch_zero():
    f, cx, cy = camera_intrinsics(CFG)
    uv = np.array([[100.0, 120.0], [300.5, 90.25], [192.0, 159.5]])
    h = CFG.mount_z_m
    expect = np.column_stack([CFG.mount_x_m + f * h / (uv[:, 1] - cy), CFG.mount_y_m - (uv[:, 0] - cx) * h / (uv[:, 1] - cy)])
    np.testing.assert_allclose(pixel_to_ground(uv, CFG), expect)
    assert np.isnan(pixel_to_ground(np.array([[192.0, 80.0], [50.0, 10.0]]), CFG)).all()  # horizon and sky


def test_straight_ahead_is_the_centre_column_and_left_is_left():
    f, cx, cy = camera_intrinsics(CFG)
    ahead = ego_to_pixel(np.array([[20.0, 0.0, 0.0], [50.0, 0.0, CFG.mount_z_m]]))
    np.testing.assert_allclose(ahead[:, 0], cx)
    assert ahead[1, 1] == pytest.approx(cy)  # at camera height: the horizon row
    left = ego_to_pixel(np.array([[20.0, 3.0, 0.0], [8.0, 0.5, 1.0]]))
    right = ego_to_pixel(np.array([[20.0, -3.0, 0.0]]))
    assert (left[:, 0] < cx).all() and (right[:, 0] > cx).all()
    assert np.isnan(ego_to_pixel(np.array([[1.0, 0.0, 1.0], [-5.0, 2.0, 0.0]]))).all()  # behind the camera


def test_config_is_validated():
    for bad in (dict(width_px=0), dict(fov_deg=0.0), dict(fov_deg=179.0), dict(mount_z_m=0.0), dict(pitch_deg=80.0)):
        with pytest.raises(LbcError):
            CameraConfig(**bad)


def test_texture_shows_road_on_lanes_and_grass_elsewhere(town01_map):
    tex = ground_texture(town01_map)
    lane = town01_map.car_edges[0].getLanes()[-1].getShape()
    mid = (np.asarray(lane[0]) + np.asarray(lane[-1])) / 2
    m = tex.ego_to_texel(0, (mid[0], mid[1], 0.0))
    col, row = np.rint(m[:, 2]).astype(int)  # the ego origin itself
    r, g, b, _ = tex.levels[0][row, col].astype(int)
    assert abs(r - g) < 12 and abs(g - b) < 12 and r < 140  # grey asphalt
    m = tex.ego_to_texel(0, (town01_map.bounds_m[0] - 30.0, town01_map.bounds_m[1] - 30.0, 0.0))
    col, row = np.rint(m[:, 2]).astype(int)
    r, g, b, _ = tex.levels[0][row, col].astype(int)
    assert g > r + 15 and g > b + 15  # grass


# ---- rendering ----------------------------------------------------------------------------------

def test_render_shape_dtype_and_resized_config(town01_map, renderer):
    snap = demo_snapshot(town01_map, seed=3)
    img = renderer.render(snap)
    assert img.shape == (160, 384, 3) and img.dtype == np.uint8
    small = CameraRenderer(town01_map, CameraConfig(width_px=192, height_px=96, fov_deg=100.0)).render(snap)
    assert small.shape == (96, 192, 3) and small.dtype == np.uint8
    np.testing.assert_array_equal(render_camera(snap, town01_map), img)
    np.testing.assert_array_equal(renderer.render(snap), img)  # deterministic


def test_scene_layout_sky_above_road_below(town01_map, renderer):
    img = renderer.render(empty_scene(town01_map, straight_pose(town01_map))).astype(int)
    sky, road = img[5:20, 150:234], img[140:160, 170:214]
    assert sky[..., 2].mean() > sky[..., 0].mean() + 30  # blue sky
    assert np.abs(road[..., 0] - road[..., 2]).mean() < 12 and road.mean() < 150  # grey asphalt ahead
    grass = img[105:115, 360:384]  # beyond the right sidewalk
    assert grass[..., 1].mean() > grass[..., 0].mean() + 15 and grass[..., 1].mean() > grass[..., 2].mean() + 15


def test_vehicle_ahead_changes_its_pixels(town01_map, renderer):
    pose = straight_pose(town01_map)
    car_xy = ego_to_world(np.array([[15.0, 0.0]]), pose)[0]
    car = np.array([[car_xy[0], car_xy[1], pose[2], 4.6, 1.9, 0.0]])
    base = renderer.render(empty_scene(town01_map, pose)).astype(int)
    with_car = renderer.render(empty_scene(town01_map, pose, vehicles=car)).astype(int)
    u, v = ego_to_pixel(np.array([[15.0 - 2.3, 0.0, 0.6]]))[0].astype(int)
    window = (slice(v - 3, v + 4), slice(u - 3, u + 4))
    assert np.abs(with_car[window] - base[window]).mean() > 12
    far = (slice(140, 160), slice(0, 40))  # the car does not cover the bottom-left corner
    np.testing.assert_array_equal(with_car[far], base[far])


def lamp_pixels(img: np.ndarray, uv: np.ndarray, colour: str) -> int:
    u, v = np.rint(uv).astype(int)
    win = img[max(v - 8, 0):v + 9, max(u - 8, 0):u + 9].astype(int)
    r, g, b = win[..., 0], win[..., 1], win[..., 2]
    mask = (r > 170) & (g < 110) & (b < 110) if colour == "red" else (g > 170) & (r < 130) & (b < 160)
    return int(mask.sum())


def assert_own_signal_readable(rm, renderer, index: int, ego_before_line_m: float, weather: str) -> float:
    """The signal of stop line ``index`` seen from ``ego_before_line_m`` before it: in view, red and green
    told apart; returns its distance from the camera."""
    pose = pose_before_stop_line(rm, index, ego_before_line_m)
    red = empty_scene(rm, pose, signal_states=SIGNAL_RED, weather=weather)
    green = empty_scene(rm, pose, signal_states=SIGNAL_GREEN, weather=weather)
    stop = rm.stop_lines[index]
    own = int(np.argmin(np.hypot(red.signals[:, 0] - stop.x_m, red.signals[:, 1] - stop.y_m)))
    head = renderer.signal_head_xyz(red.signals)[own]
    head_ego = np.append(world_to_ego(head[None, :2], pose)[0], head[2])
    uv = ego_to_pixel(head_ego[None])[0]
    assert 0 < uv[0] < CFG.width_px and 0 < uv[1] < CFG.height_px
    img_red, img_green = renderer.render(red), renderer.render(green)
    assert lamp_pixels(img_red, uv, "red") >= 3 and lamp_pixels(img_red, uv, "green") == 0
    assert lamp_pixels(img_green, uv, "green") >= 3 and lamp_pixels(img_green, uv, "red") == 0
    return math.hypot(*(head_ego[:2] - [CFG.mount_x_m, CFG.mount_y_m]))


@pytest.mark.parametrize("weather", ["ClearNoon", "HardRainNoon", "ClearSunset"])
def test_signal_state_is_readable_at_30_m(town01_map, renderer, weather):
    assert 30.0 < assert_own_signal_readable(town01_map, renderer, 0, 30.0, weather) < 30.0 + FAR_SIDE_MAX_M


def test_own_signal_is_in_view_while_standing_at_the_line(town01_map, renderer):
    """Far-side signals: a car whose front bumper is at the stop line still sees its own light (a pole at the
    near corner was outside the 90-degree view there)."""
    ego_half_length_m = 2.3
    for index in range(0, len(town01_map.stop_lines), 5):
        distance = assert_own_signal_readable(town01_map, renderer, index, ego_half_length_m, "ClearNoon")
        assert distance > FAR_SIDE_DEFAULT_M - 1.0


def test_far_side_pole_is_past_the_crossing_road():
    s_m = np.arange(0.5, 30.0, 0.25)
    crossing = (s_m > 4.0) & (s_m < 15.0)  # sidewalk, then the crossing road, then the far sidewalk
    assert far_side_m(crossing, s_m) == pytest.approx(15.5, abs=0.3)
    assert far_side_m(np.zeros_like(crossing), s_m) == FAR_SIDE_DEFAULT_M  # no road on the right


def test_weathers_look_different(town01_map, renderer):
    pose = straight_pose(town01_map)
    imgs = {w: renderer.render(demo_snapshot(town01_map, ego_pose=pose, seed=1, weather=w, time_s=2.0)).astype(float)
            for w in WEATHERS}
    clear = imgs["ClearNoon"]
    for name, img in imgs.items():
        if name != "ClearNoon":
            assert np.abs(img - clear).mean() > 8.0, name
    rain = imgs["HardRainNoon"]
    assert rain[80:].mean() < clear[80:].mean()  # darker road scene
    assert rain.std() < clear.std()  # hazier: less contrast
    sunset = imgs["ClearSunset"]
    assert sunset[80:].mean() < clear[80:].mean()  # lower sun
    assert (sunset[..., 0] - sunset[..., 2]).mean() > (clear[..., 0] - clear[..., 2]).mean() + 10  # warmer


def test_rain_streaks_are_deterministic_per_tick(town01_map, renderer):
    pose = straight_pose(town01_map)
    a = renderer.render(empty_scene(town01_map, pose, weather="HardRainNoon", time_s=3.0))
    b = renderer.render(empty_scene(town01_map, pose, weather="HardRainNoon", time_s=3.0))
    c = renderer.render(empty_scene(town01_map, pose, weather="HardRainNoon", time_s=3.1))
    np.testing.assert_array_equal(a, b)
    assert np.abs(a.astype(int) - c).mean() > 1.0


def test_unknown_weather_raises(town01_map, renderer):
    with pytest.raises(LbcError) as err:
        renderer.render(empty_scene(town01_map, straight_pose(town01_map), weather="Snowstorm"))
    for name in WEATHERS:
        assert name in str(err.value)


def test_objects_at_and_behind_the_camera_do_not_break_the_image(town01_map, renderer):
    pose = straight_pose(town01_map)
    rows = []
    for ex, ey in ((2.5, 1.0), (0.0, 2.2), (-3.0, 0.0), (2.0, 0.0), (4.0, -1.2)):  # around / through the camera
        x, y = ego_to_world(np.array([[ex, ey]]), pose)[0]
        rows.append([x, y, pose[2] + 0.7 * ex, 4.6, 1.9, 0.0])
    snap = empty_scene(town01_map, pose, vehicles=np.array(rows))
    img = renderer.render(snap)
    assert img.shape == (160, 384, 3)
    ahead = empty_scene(town01_map, pose)
    # A car straddling the camera fills much of the view, but the sky far up-left stays sky.
    assert np.abs(img.astype(int) - renderer.render(ahead)).mean() > 5


def test_empty_world_and_other_mountings_render(town01_map):
    snap = empty_scene(town01_map, straight_pose(town01_map))
    bare = WorldSnapshot(town="town01", weather="WetSunset", time_s=0.0, ego=snap.ego, vehicles=np.zeros((0, 6)),
                         pedestrians=np.zeros((0, 6)), signals=np.zeros((0, 4)), route_xy=np.zeros((0, 2)), command=4)
    assert CameraRenderer(town01_map).render(bare).shape == (160, 384, 3)
    down = CameraRenderer(town01_map, CameraConfig(pitch_deg=-10.0, mount_z_m=2.0)).render(snap)
    level = CameraRenderer(town01_map).render(snap)
    assert down.shape == level.shape
    # Looking down shows more road: the horizon (sky/ground boundary) moves up the image.
    assert down[:40].astype(int)[..., 2].mean() < level[:40].astype(int)[..., 2].mean()
