"""BEV sensor: pixel transforms, static layers, dynamic layers, crop and colour rendering."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lbc.geometry import ego_to_world, world_to_ego
from lbc.sensors.bev import (
    BEV_CHANNELS, CROP_COLS, MIN_PEDESTRIAN_M, CROP_ROWS, BevConfig, BevRenderer, bev_pixel_to_ego, bev_pixel_to_world,
    bev_to_rgb, crop, crop_pixel_to_ego, ego_to_bev_pixel, ego_to_crop_pixel, render_bev, world_to_bev_matrix,
    world_to_bev_pixel)
from lbc.sim.roadmap import load_roadmap
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED, SIGNAL_YELLOW, EgoState, WorldSnapshot
from lbc.sim.towns import resolve_town

CH = {name: i for i, name in enumerate(BEV_CHANNELS)}
CFG = BevConfig()


@pytest.fixture(scope="module")
def roadmap():
    return load_roadmap(resolve_town("town01").net_path)


@pytest.fixture(scope="module")
def renderer(roadmap):
    return BevRenderer(roadmap)


def snapshot(pose, vehicles=(), pedestrians=(), signals=()) -> WorldSnapshot:
    x, y, yaw = pose
    return WorldSnapshot(
        town="town01", weather="ClearNoon", time_s=0.0,
        ego=EgoState(x_m=x, y_m=y, yaw_rad=yaw, speed_mps=0.0, length_m=4.6, width_m=1.9),
        vehicles=np.asarray(vehicles, dtype=np.float64).reshape(-1, 6),
        pedestrians=np.asarray(pedestrians, dtype=np.float64).reshape(-1, 6),
        signals=np.asarray(signals, dtype=np.float64).reshape(-1, 4),
        route_xy=np.zeros((0, 2)), command=4)


def car_lane_pose(roadmap, frac: float = 0.5) -> tuple[float, float, float]:
    """A pose on the centre line of the longest car lane, heading along it."""
    lane = max((l for e in roadmap.car_edges for l in e.getLanes() if l.allows("passenger")), key=lambda l: l.getLength())
    shape = np.asarray(lane.getShape())
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    s = frac * seg.sum()
    i = min(int(np.searchsorted(np.cumsum(seg), s)), len(seg) - 1)
    t = (s - seg[:i].sum()) / seg[i]
    p = shape[i] + t * (shape[i + 1] - shape[i])
    d = shape[i + 1] - shape[i]
    return float(p[0]), float(p[1]), math.atan2(d[1], d[0])


def centroid(layer: np.ndarray) -> tuple[float, float]:
    rows, cols = np.nonzero(layer)
    assert rows.size, "layer is empty"
    return float(cols.mean()), float(rows.mean())


def vehicle_at(pose, ego_xy, yaw_offset=0.0, length=4.6, width=1.9, speed=5.0):
    (x, y), = ego_to_world(np.array([ego_xy]), pose)
    return [x, y, pose[2] + yaw_offset, length, width, speed]


# --- transforms ----------------------------------------------------------------------------

def test_pixel_round_trips():
    rng = np.random.default_rng(0)
    pts = rng.uniform(-60, 60, (100, 2))
    for cfg in (CFG, BevConfig(size_px=160, px_per_m=2.5, ego_row_px=130, ego_col_px=80)):
        np.testing.assert_allclose(bev_pixel_to_ego(ego_to_bev_pixel(pts, cfg), cfg), pts, atol=1e-9)
        np.testing.assert_allclose(crop_pixel_to_ego(ego_to_crop_pixel(pts, cfg), cfg), pts, atol=1e-9)
    for _ in range(10):
        pose = (*rng.uniform(-500, 500, 2), rng.uniform(-math.pi, math.pi))
        world = rng.uniform(-500, 500, (50, 2))
        px = world_to_bev_pixel(world, pose)
        np.testing.assert_allclose(px, ego_to_bev_pixel(world_to_ego(world, pose)), atol=1e-9)
        np.testing.assert_allclose(bev_pixel_to_world(px, pose), world, atol=1e-9)


def test_world_to_bev_matrix_matches_transform():
    rng = np.random.default_rng(3)
    cfg = BevConfig(size_px=160, px_per_m=2.5, ego_row_px=130, ego_col_px=80)
    for c in (CFG, cfg):
        for _ in range(10):
            pose = (*rng.uniform(-500, 500, 2), rng.uniform(-4, 4))
            world = rng.uniform(-500, 500, (20, 2))
            m = world_to_bev_matrix(pose, c)
            np.testing.assert_allclose(world @ m[:, :2].T + m[:, 2], world_to_bev_pixel(world, pose, c), atol=1e-8)


def test_pixel_axes():
    # Ego centre, forward decreases the row, left decreases the column.
    np.testing.assert_allclose(ego_to_bev_pixel(np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 5.0]])),
                               [[160, 260], [160, 210], [135, 260]])
    np.testing.assert_allclose(ego_to_crop_pixel(np.zeros((1, 2))), [[160 - CROP_COLS[0], 260 - CROP_ROWS[0]]])


def test_warp_matches_public_transform(renderer):
    """The static warp samples exactly where bev_pixel_to_world says each pixel is."""
    rng = np.random.default_rng(1)
    rows, cols = np.mgrid[0:CFG.size_px, 0:CFG.size_px]
    colrow = np.stack([cols.ravel(), rows.ravel()], axis=1).astype(np.float64)
    h, w = renderer.static_packed.shape
    for _ in range(5):
        pose = (*rng.uniform(50, 350, 2), rng.uniform(-math.pi, math.pi))
        m = renderer.warp_matrix(pose)
        src = renderer.world_to_static_px(bev_pixel_to_world(colrow, pose))
        np.testing.assert_allclose(colrow @ m[:, :2].T + m[:, 2], src, atol=1e-6)
        idx = np.clip(np.round(src).astype(int), 0, [w - 1, h - 1])
        expected = (renderer.static_packed[idx[:, 1], idx[:, 0]] & 1).reshape(rows.shape)
        got = renderer.render(snapshot(pose))[CH["road"]]
        assert (got == expected).mean() > 0.999


# --- static layers -------------------------------------------------------------------------

def test_road_under_ego_on_lane_centre(renderer, roadmap):
    for frac in (0.3, 0.5, 0.7):
        bev = renderer.render(snapshot(car_lane_pose(roadmap, frac)))
        assert bev[CH["road"], 255:266, 158:163].all()
        assert bev[CH["lane"]].any()


def test_road_mostly_empty_off_road(renderer, roadmap):
    xmin, ymin, xmax, ymax = roadmap.bounds_m
    assert not renderer.render(snapshot((xmax + 500.0, ymax + 500.0, 0.3))).any()
    # Inside a town01 block (between roads at x = 0, 90 and y = 0, 110), facing south.
    bev = renderer.render(snapshot((45.0, 80.0, -math.pi / 2)))
    assert bev[CH["road"]].mean() < 0.05


def test_lane_lines_two_px_on_the_boundaries(renderer):
    # Ego on the centre of b1b2 (eastbound, y = 108.25): its lane's boundaries are 1.75 m to each side.
    for yaw in (0.0, math.pi):
        bev = renderer.render(snapshot((150.0, 108.25, yaw)))
        row = bev[CH["lane"], 200].astype(int)
        edges = np.flatnonzero(np.diff(np.r_[0, row, 0]))
        runs, centres = edges[1::2] - edges[::2], (edges[::2] + edges[1::2] - 1) / 2
        assert (runs == 2).all()
        for offset_px in (-8.75, 8.75):
            assert np.abs(centres - (160 + offset_px)).min() <= 0.5


# --- dynamic layers ------------------------------------------------------------------------

@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.0])
def test_vehicle_ahead_and_left(renderer, yaw):
    pose = (150.0, 108.25, yaw)
    bev = renderer.render(snapshot(pose, vehicles=[vehicle_at(pose, (10.0, 0.0))]))
    assert bev[CH["vehicle"], CFG.ego_row_px - 50, 160] == 1
    col, row = centroid(bev[CH["vehicle"]])
    assert abs(col - 160) < 0.6 and abs(row - (CFG.ego_row_px - 50)) < 0.6
    bev = renderer.render(snapshot(pose, vehicles=[vehicle_at(pose, (0.0, 5.0))]))
    assert bev[CH["vehicle"], CFG.ego_row_px, 160 - 25] == 1
    col, row = centroid(bev[CH["vehicle"]])
    assert abs(col - 135) < 0.6 and abs(row - CFG.ego_row_px) < 0.6


def test_vehicle_box_size_and_orientation(renderer):
    pose = (150.0, 108.25, 0.4)
    bev = renderer.render(snapshot(pose, vehicles=[vehicle_at(pose, (10.0, 0.0), length=5.0, width=2.0)]))
    rows, cols = np.nonzero(bev[CH["vehicle"]])
    assert 20 <= np.ptp(rows) + 1 <= 27 and 8 <= np.ptp(cols) + 1 <= 12  # 25 x 10 px, long axis up
    bev = renderer.render(snapshot(pose, vehicles=[vehicle_at(pose, (10.0, 0.0), math.pi / 2, 5.0, 2.0)]))
    rows, cols = np.nonzero(bev[CH["vehicle"]])
    assert 20 <= np.ptp(cols) + 1 <= 27 and 8 <= np.ptp(rows) + 1 <= 12


def test_ego_heading_rotation(renderer):
    world_vehicle = [160.0, 100.0, 0.0, 4.6, 1.9, 0.0]  # 10 m east of the ego
    east = renderer.render(snapshot((150.0, 100.0, 0.0), vehicles=[world_vehicle]))
    north = renderer.render(snapshot((150.0, 100.0, math.pi / 2), vehicles=[world_vehicle]))
    col, row = centroid(east[CH["vehicle"]])
    assert abs(col - 160) < 0.6 and abs(row - 210) < 0.6  # ahead
    col, row = centroid(north[CH["vehicle"]])
    assert abs(col - 210) < 0.6 and abs(row - 260) < 0.6  # to the right


def test_ego_not_drawn_and_far_actors_culled(renderer):
    pose = (150.0, 108.25, 0.0)
    far = [[1000.0, 1000.0, 0.0, 4.6, 1.9, 0.0], [150.0, 300.0, 0.0, 4.6, 1.9, 0.0]]
    bev = renderer.render(snapshot(pose, vehicles=far, pedestrians=far))
    assert not bev[CH["vehicle"]].any() and not bev[CH["pedestrian"]].any()


def test_actor_on_view_edge_is_partly_drawn(renderer):
    pose = (150.0, 108.25, 0.0)
    bev = renderer.render(snapshot(pose, vehicles=[vehicle_at(pose, (52.0, 0.0))]))  # centre on row 0
    assert bev[CH["vehicle"], 0:12, 155:166].any()


def test_overlapping_actors_have_no_holes(renderer):
    pose = (150.0, 108.25, 0.0)
    a, b = vehicle_at(pose, (10.0, 0.0)), vehicle_at(pose, (10.5, 0.3))
    one = renderer.render(snapshot(pose, vehicles=[a]))[CH["vehicle"]]
    both = renderer.render(snapshot(pose, vehicles=[a, b]))[CH["vehicle"]]
    assert (both >= one).all()


def test_tiny_pedestrian_never_vanishes(renderer):
    rng = np.random.default_rng(2)
    pose = (150.0, 108.25, 0.3)
    for _ in range(50):
        ex, ey = rng.uniform(-5, 30), rng.uniform(-20, 20)
        ped = vehicle_at(pose, (ex, ey), rng.uniform(-3, 3), length=0.05, width=0.05, speed=0.0)
        layer = renderer.render(snapshot(pose, pedestrians=[ped]))[CH["pedestrian"]]
        side_px = MIN_PEDESTRIAN_M * renderer.cfg.px_per_m
        assert 0.7 * side_px ** 2 <= layer.sum() <= 1.5 * (side_px + 1) ** 2
        col, row = centroid(layer)
        c, r = ego_to_bev_pixel(np.array([[ex, ey]]))[0]
        assert abs(col - c) <= 1.0 and abs(row - r) <= 1.0


@pytest.mark.parametrize("heading", [0.0, math.pi / 2, 2.5])
def test_walking_pedestrian_is_swept_along_its_velocity(renderer, roadmap, heading):
    pose = (150.0, 108.25, 0.3)
    speed, sweep_s = 1.2, renderer.cfg.pedestrian_sweep_s
    assert sweep_s > 0
    standing = renderer.render(snapshot(pose, pedestrians=[vehicle_at(pose, (12.0, 3.0), heading, 0.5, 0.5, 0.0)]))
    walking = renderer.render(snapshot(pose, pedestrians=[vehicle_at(pose, (12.0, 3.0), heading, 0.5, 0.5, speed)]))
    standing, walking = standing[CH["pedestrian"]], walking[CH["pedestrian"]]
    assert (walking >= standing).all()  # the box where it stands is still drawn
    side_px, reach_px = MIN_PEDESTRIAN_M * renderer.cfg.px_per_m, speed * sweep_s * renderer.cfg.px_per_m
    assert 0.8 * side_px * (side_px + reach_px) <= walking.sum() <= 1.3 * (side_px + 1) * (side_px + reach_px + 1)
    # the stretch lies ahead of the pedestrian along its heading: the centroid moves by half the reach
    step = (np.array(centroid(walking)) - centroid(standing)) / (0.5 * reach_px)
    ahead = ego_to_bev_pixel(np.array([[math.cos(heading), math.sin(heading)]])) - ego_to_bev_pixel(np.zeros((1, 2)))
    assert np.allclose(step, ahead[0] / renderer.cfg.px_per_m, atol=0.15)
    paper = render_bev(snapshot(pose, pedestrians=[vehicle_at(pose, (12.0, 3.0), heading, 0.5, 0.5, speed)]),
                       roadmap, BevConfig(pedestrian_sweep_s=0.0))  # the paper's BEV: the box where it stands
    assert (paper[CH["pedestrian"]] == standing).all()


def test_signal_channel_follows_state(renderer, roadmap):
    stop = roadmap.stop_lines[0]
    pose = (stop.x_m - 20 * math.cos(stop.yaw_rad), stop.y_m - 20 * math.sin(stop.yaw_rad), stop.yaw_rad)
    lights = [CH["red_light"], CH["yellow_light"], CH["green_light"]]
    for state, channel in zip((SIGNAL_RED, SIGNAL_YELLOW, SIGNAL_GREEN), lights):
        bev = renderer.render(snapshot(pose, signals=[[stop.x_m, stop.y_m, stop.yaw_rad, state]]))
        assert bev[channel, CFG.ego_row_px - 100, 160] == 1
        col, row = centroid(bev[channel])
        assert abs(col - 160) < 0.6 and abs(row - (CFG.ego_row_px - 100)) < 0.6
        assert 0.7 < math.sqrt(bev[channel].sum() / math.pi) / (stop.width_m / 2 * CFG.px_per_m) < 1.2
        assert all(not bev[c].any() for c in lights if c != channel)


# --- output contract, crop, cache, colours -------------------------------------------------

def dense_snapshot(roadmap, pose, n_veh=100, n_ped=250, seed=0):
    rng = np.random.default_rng(seed)
    def actors(n, length, width):
        xy = np.asarray(pose[:2]) + rng.uniform(-40, 40, (n, 2))
        return np.column_stack([xy, rng.uniform(-math.pi, math.pi, n), np.full(n, length), np.full(n, width), np.zeros(n)])
    stops = sorted(roadmap.stop_lines, key=lambda s: math.hypot(s.x_m - pose[0], s.y_m - pose[1]))
    signals = [[s.x_m, s.y_m, s.yaw_rad, i % 3] for i, s in enumerate(stops)]  # nearest: all three states
    return snapshot(pose, actors(n_veh, 4.6, 1.9), actors(n_ped, 0.3, 0.5), signals)


def test_output_contract_and_crop(renderer, roadmap):
    snap = dense_snapshot(roadmap, (200.0, 110.0, 1.0))
    bev = renderer.render(snap)
    assert bev.shape == (len(BEV_CHANNELS), 320, 320) and bev.dtype == np.uint8
    assert set(np.unique(bev)) <= {0, 1}
    assert all(bev[i].any() for i in range(len(BEV_CHANNELS)))
    assert crop(bev).shape == (7, 192, 192)
    assert crop(np.stack([bev, bev])).shape == (2, 7, 192, 192)
    np.testing.assert_array_equal(render_bev(snap, roadmap), bev)


def test_render_bev_caches_per_roadmap_and_config(roadmap):
    from lbc.sensors import bev as bev_module
    snap = snapshot((150.0, 108.25, 0.0))
    render_bev(snap, roadmap)
    small = BevConfig(size_px=160, px_per_m=2.5, ego_row_px=130, ego_col_px=80)
    out = render_bev(snap, roadmap, small)
    assert out.shape == (7, 160, 160)
    assert set(bev_module._RENDERERS[roadmap]) >= {CFG, small}
    first = bev_module._RENDERERS[roadmap][CFG]
    render_bev(snap, roadmap)
    assert bev_module._RENDERERS[roadmap][CFG] is first


def test_other_config_geometry(roadmap):
    cfg = BevConfig(size_px=160, px_per_m=2.5, ego_row_px=130, ego_col_px=80)
    pose = (150.0, 108.25, 0.5)
    bev = BevRenderer(roadmap, cfg).render(snapshot(pose, vehicles=[vehicle_at(pose, (10.0, 0.0))]))
    col, row = centroid(bev[CH["vehicle"]])
    assert abs(col - 80) < 0.6 and abs(row - 105) < 0.6
    assert bev[CH["road"], 130, 80] == 1


def test_bev_to_rgb(renderer, roadmap):
    bev = renderer.render(dense_snapshot(roadmap, (200.0, 110.0, 1.0)))
    rgb = bev_to_rgb(bev)
    assert rgb.shape == (320, 320, 3) and rgb.dtype == np.uint8
    ego_colour = tuple(rgb[260, 160])
    assert ego_colour != tuple(rgb[0, 0])
    small = bev_to_rgb(crop(bev))
    assert small.shape == (192, 192, 3)
    # The crop ends 10 px behind the ego centre: the ego is inside it, near the bottom.
    col, row = ego_to_crop_pixel(np.array([[0.0, 0.0]]))[0]
    assert 180 < row < 192 and tuple(small[int(row), int(col)]) == ego_colour
    assert bev_to_rgb(bev[:, :100, :50]).shape == (100, 50, 3)  # other shapes: no ego box, no error


def test_render_bev_cache_does_not_keep_roadmap_alive():
    import gc
    import weakref

    from lbc.sim.roadmap import RoadMap
    rm = RoadMap(resolve_town("town02").net_path)
    render_bev(snapshot((50.0, 50.0, 0.0)), rm)
    ref = weakref.ref(rm)
    del rm
    gc.collect()
    assert ref() is None


def test_empty_and_signal_only_snapshots(renderer, roadmap):
    stop = roadmap.stop_lines[0]
    pose = (stop.x_m - 20 * math.cos(stop.yaw_rad), stop.y_m - 20 * math.sin(stop.yaw_rad), stop.yaw_rad)
    bev = renderer.render(snapshot(pose))
    assert not bev[CH["red_light"]:].any() and bev[CH["road"]].any()
    bev = renderer.render(snapshot(pose, signals=[[stop.x_m, stop.y_m, stop.yaw_rad, SIGNAL_RED]]))
    assert bev[CH["red_light"]].any() and not bev[CH["vehicle"]:].any()
