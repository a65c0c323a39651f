"""Ego-frame affines of the BEV: a view rotated about the ego and shifted sideways, applied to the map (one warp)
and to points (waypoints) alike; the paper's range of them (+-5 deg, +-5 px), which the teacher's augmentation and
the side views use by default."""

from __future__ import annotations

import math

import cv2
import numpy as np

from lbc.sensors.bev import BevConfig, bev_pixel_to_ego, ego_to_bev_pixel

MAX_ROTATION_DEG = 5.0
MAX_SHIFT_PX = 5.0  # lateral, at the BEV's 5 px/m (1 m)
MAX_SHIFT_M = MAX_SHIFT_PX / BevConfig().px_per_m  # the same shift in metres at the BEV's own scale


def ego_transform(rotation_rad: float, shift_m: float) -> np.ndarray:
    """2x3 affine on ego metres: rotate about the ego, then shift laterally (left positive)."""
    c, s = math.cos(rotation_rad), math.sin(rotation_rad)
    return np.array([[c, -s, 0.0], [s, c, shift_m]])


def apply_affine(m: np.ndarray, xy: np.ndarray) -> np.ndarray:
    return np.asarray(xy, np.float64) @ m[:, :2].T + m[:, 2]


def _pixel_affine(ego_m: np.ndarray, cfg: BevConfig) -> np.ndarray:
    """The BEV-pixel affine equal to ``ego_m`` in ego metres (pixel -> ego -> transform -> pixel)."""
    src = np.array([[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]])
    dst = ego_to_bev_pixel(apply_affine(ego_m, bev_pixel_to_ego(src, cfg)), cfg)
    return cv2.getAffineTransform(src.astype(np.float32), dst.astype(np.float32))


def transform_bev(bev: np.ndarray, ego_m: np.ndarray, cfg: BevConfig = BevConfig(),
                  window: tuple[int, int, int, int] | None = None) -> np.ndarray:
    """Warp a (7, H, W) binary BEV by an ego-frame affine (one nearest-neighbour warp of packed bits).

    ``window`` = (row0, row1, col0, col1) returns only that part of the result (e.g. the crop)."""
    packed = np.zeros(bev.shape[1:], np.uint8)
    for k in range(bev.shape[0]):  # channel k -> bit k of one uint8 image
        packed |= (bev[k] != 0).view(np.uint8) << k
    m = _pixel_affine(ego_m, cfg)
    r0, r1, c0, c1 = window or (0, bev.shape[1], 0, bev.shape[2])
    m[:, 2] -= (c0, r0)
    warped = cv2.warpAffine(packed, m, (c1 - c0, r1 - r0), flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT,
                            borderValue=0)
    return np.stack([(warped >> k) & 1 for k in range(bev.shape[0])])
