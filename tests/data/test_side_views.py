"""Side views: the view's pose, its BEV equal to the expert's BEV warped by the view's affine (real town01
world), the episode stream, and the camera stages' draws of them."""

import math

import numpy as np
import pytest

from lbc.data.dataset import DrivingFrames, future_waypoints
from lbc.data.episodes import Episode, EpisodeWriter
from lbc.data.side_views import view_pose, view_snapshot
from lbc.errors import LbcError
from lbc.geometry import ego_to_world, world_to_ego
from lbc.profiles import get_profile
from lbc.sensors.bev import CROP_COLS, CROP_ROWS, BevRenderer, crop
from lbc.sensors.bev_affine import apply_affine, ego_transform, transform_bev

SMOKE = get_profile("smoke")


@pytest.mark.parametrize("view", [(0.0, 1.0), (math.radians(5.0), 0.0), (math.radians(-4.0), -0.7)])
def test_view_pose_is_the_frame_of_the_affine(view):
    pose = (12.0, -3.0, 0.9)
    points_ego = np.array([[5.0, 1.0], [20.0, -3.0], [0.0, 0.0]])
    in_view = world_to_ego(ego_to_world(points_ego, pose), view_pose(pose, view))
    assert np.allclose(in_view, apply_affine(ego_transform(*view), points_ego), atol=1e-9)


def test_bev_of_the_view_is_the_warped_bev(town01_map):
    """What the teacher is given for a side view (the expert's BEV warped) is what a BEV rendered at the view's
    pose shows, on a real town01 snapshot with traffic."""
    from lbc.sim.world import World, WorldConfig
    from lbc.sim.traffic import TrafficConfig

    world = World(WorldConfig(town="town01", traffic=TrafficConfig("regular"), ego_driver="autopilot"))
    try:
        world.reset(seed=3)
        for _ in range(30):
            world.step(None)
        snap = world.snapshot()
    finally:
        world.close()
    renderer = BevRenderer(town01_map)
    for view in ((math.radians(5.0), 1.0), (math.radians(-5.0), -1.0)):
        warped = transform_bev(renderer.render(snap), ego_transform(*view), window=(*CROP_ROWS, *CROP_COLS))
        direct = crop(renderer.render(view_snapshot(snap, view)))
        road = direct[0].astype(bool)
        assert road.mean() > 0.05  # the crop shows road
        agree = (warped == direct).mean(axis=(1, 2))
        assert agree.min() > 0.97, agree  # nearest-neighbour warp vs rasterisation: edge pixels differ


def _episode_with_side_views(tmp_path, n=40):
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert"})
    rng = np.random.default_rng(0)
    views = []
    for t in range(n):
        view = (float(rng.uniform(-0.08, 0.08)), float(rng.uniform(-1, 1)))
        views.append(view)
        w.add(pose=(t * 0.5, 0.0, 0.0), speed_mps=5.0, command=4, control=(0.0, 0.0, 0.0), time_s=t * 0.1,
              bev=np.zeros((7, 320, 320), np.uint8), rgb=np.full((64, 96, 3), 10, np.uint8),
              side_rgb=np.full((64, 96, 3), 200, np.uint8), side_view=view)
    w.drop_last(2)
    return Episode(w.finish({"end": "timeout"})), views[:n - 2]


def test_episode_keeps_side_views(tmp_path):
    ep, views = _episode_with_side_views(tmp_path)
    assert ep.has_side_views and len(ep["side_view"]) == len(ep) == len(views)
    assert np.allclose(ep["side_view"], views, atol=1e-6)
    assert ep.side_rgb(len(ep) - 1).mean() > 150 and ep.rgb(0).mean() < 50


def test_side_draws_move_the_targets_with_the_view(tmp_path):
    ep, _ = _episode_with_side_views(tmp_path)
    ds = DrivingFrames([ep], SMOKE, bev=False, rgb=True, need_future=True, side_view_share=1.0)
    for i in range(len(ds)):
        s = ds[i]
        t = int(ds.index.pairs[i, 1])
        assert float(s["rgb"].mean()) > 0.5  # the side image
        expected = apply_affine(ego_transform(*ep["side_view"][t].astype(np.float64)), future_waypoints(ep, t))
        assert np.allclose(s["target_ego"].numpy(), expected, atol=1e-5)
    plain = DrivingFrames([ep], SMOKE, bev=False, rgb=True, need_future=True)
    assert float(plain[0]["rgb"].mean()) < 0.1
    half = DrivingFrames([ep], SMOKE, bev=False, rgb=True, need_future=True, side_view_share=0.5)
    share = np.mean([float(half[i]["rgb"].mean()) > 0.5 for i in range(len(half))])
    assert 0.2 < share < 0.8


def test_side_view_share_is_checked(tmp_path):
    ep, _ = _episode_with_side_views(tmp_path)
    with pytest.raises(LbcError, match="side_view_share"):
        DrivingFrames([ep], SMOKE, bev=False, rgb=True, need_future=True, side_view_share=1.5)
    with pytest.raises(LbcError, match="camera stages"):
        DrivingFrames([ep], SMOKE, bev=True, rgb=False, need_future=True, augment_bev=True, side_view_share=0.5)
