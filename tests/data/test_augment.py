import math

import numpy as np

from lbc.data.augment import jitter_rgb, random_bev_transform, random_view
from lbc.sensors.bev import VEHICLE, ego_to_bev_pixel
from lbc.sensors.bev_affine import MAX_ROTATION_DEG, MAX_SHIFT_M, apply_affine, ego_transform, transform_bev


def _blob(points_ego):
    bev = np.zeros((7, 320, 320), np.uint8)
    for p in points_ego:
        c, r = np.round(ego_to_bev_pixel(np.array([p]))[0]).astype(int)
        bev[VEHICLE, r - 1:r + 2, c - 1:c + 2] = 1
    return bev


def test_augmentation_moves_targets_with_the_map():
    target = np.array([[14.0, -2.5]])
    bev = _blob(target)
    for m in (ego_transform(math.radians(5.0), 0.0), ego_transform(math.radians(-4.0), -1.0),
              random_bev_transform(np.random.default_rng(3))):
        moved = transform_bev(bev, m)
        rows, cols = np.nonzero(moved[VEHICLE])
        expected = ego_to_bev_pixel(apply_affine(m, target))[0]
        assert abs(cols.mean() - expected[0]) < 0.8 and abs(rows.mean() - expected[1]) < 0.8
        assert set(np.unique(moved)) <= {0, 1}


def test_rotation_is_about_the_ego():
    m = ego_transform(math.radians(5.0), 0.0)
    assert np.allclose(apply_affine(m, np.zeros((1, 2))), 0.0)
    assert apply_affine(m, np.array([[10.0, 0.0]]))[0, 1] > 0  # counter-clockwise: ahead moves left


def test_rgb_jitter_keeps_shape_and_is_seeded():
    img = (np.random.default_rng(0).random((64, 96, 3)) * 255).astype(np.uint8)
    a, b = jitter_rgb(img, np.random.default_rng(5)), jitter_rgb(img, np.random.default_rng(5))
    assert a.shape == img.shape and a.dtype == np.uint8 and np.array_equal(a, b)


def test_the_bev_augmentation_draws_within_its_range_the_papers_by_default():
    rng = np.random.default_rng(7)
    paper = [random_view(rng) for _ in range(2000)]
    assert max(abs(r) for r, _ in paper) <= math.radians(MAX_ROTATION_DEG) + 1e-12
    assert max(abs(s) for _, s in paper) <= MAX_SHIFT_M + 1e-12 and MAX_SHIFT_M == 1.0
    # the default transform is the paper's draw: +-5 deg, then +-5 px of the BEV's 5 px / m
    rng_paper = np.random.default_rng(3)
    rotation_rad = math.radians(rng_paper.uniform(-5.0, 5.0))
    assert np.array_equal(random_bev_transform(np.random.default_rng(3)),
                          ego_transform(rotation_rad, rng_paper.uniform(-5.0, 5.0) / 5.0))
    wide = np.array([np.arctan2(m[1, 0], m[0, 0]) for m in
                     (random_bev_transform(rng, 10.0, 2.0) for _ in range(2000))])
    shifts = np.array([random_bev_transform(rng, 10.0, 2.0)[1, 2] for _ in range(2000)])
    assert np.abs(wide).max() <= math.radians(10.0) + 1e-9 and np.abs(wide).max() > math.radians(9.0)
    assert np.abs(shifts).max() <= 2.0 + 1e-9 and np.abs(shifts).max() > 1.8
