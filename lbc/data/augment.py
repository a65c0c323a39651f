"""Training augmentation: random BEV rotation/shift (an ego-frame affine of :mod:`lbc.sensors.bev_affine`, applied to
map and targets alike); CIL-style photometric jitter for camera images (geometry untouched, so the projection stays
valid)."""

from __future__ import annotations

import math

import cv2
import numpy as np

from lbc.sensors.bev import BevConfig
from lbc.sensors.bev_affine import MAX_ROTATION_DEG, MAX_SHIFT_M, ego_transform


def random_view(rng: np.random.Generator, max_rotation_deg: float = MAX_ROTATION_DEG,
                max_shift_m: float = MAX_SHIFT_M, cfg: BevConfig = BevConfig()) -> tuple[float, float]:
    """(rotation rad, lateral shift m), uniform in +-max_rotation_deg and +-max_shift_m (the shift drawn in the
    BEV's pixels: the defaults are the paper's +-5 deg and +-5 px)."""
    rot = math.radians(rng.uniform(-max_rotation_deg, max_rotation_deg))
    shift_px = max_shift_m * cfg.px_per_m
    return rot, rng.uniform(-shift_px, shift_px) / cfg.px_per_m


def random_bev_transform(rng: np.random.Generator, max_rotation_deg: float = MAX_ROTATION_DEG,
                         max_shift_m: float = MAX_SHIFT_M, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Uniform rotation in +-max_rotation_deg and lateral shift in +-max_shift_m (the paper's 5 deg and 5 px by
    default), as an ego-frame affine."""
    return ego_transform(*random_view(rng, max_rotation_deg, max_shift_m, cfg))


def jitter_rgb(rgb: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Brightness, contrast, colour balance, blur and noise (CIL-style), uint8 in and out."""
    img = rgb.astype(np.float32)
    img = (img - 128.0) * rng.uniform(0.75, 1.25) + 128.0 + rng.uniform(-25, 25)
    img *= rng.uniform(0.9, 1.1, size=3).astype(np.float32)
    if rng.random() < 0.3:
        img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.3, 1.2))
    if rng.random() < 0.5:
        img += rng.normal(0.0, rng.uniform(1.0, 6.0), size=img.shape).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)
