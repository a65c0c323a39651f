"""Pinhole camera geometry shared by the public camera API and its renderer (no drawing here).

Image coordinates ``(u, v)`` are continuous, u to the right, v down, in pixels: pixel
(column i, row j) covers ``[i, i+1) x [j, j+1)`` and its centre is ``(i + 0.5, j + 0.5)``
(:data:`PIXEL_CENTRE_OFFSET`). The principal point ``(c_x, c_y) = (w/2, h/2)`` is thus the
image centre, and the normalised coordinate ``2 u / w - 1`` is 0 there (LBC's convention).

Camera frame: x right, y down, z along the optical axis. ``pitch`` > 0 tilts the axis up
(CARLA's sign). Mount position is in the ego frame (x forward, y left, z up from the ground).
"""

from __future__ import annotations

import math

import numpy as np

PIXEL_CENTRE_OFFSET = 0.5  # pixel index i has its centre at u = i + 0.5


def intrinsics(width_px: int, height_px: int, fov_deg: float) -> tuple[float, float, float]:
    """(f_px, c_x, c_y) with f = w / (2 tan(fov / 2)), c = image centre."""
    f = width_px / (2.0 * math.tan(math.radians(fov_deg) / 2.0))
    return f, width_px / 2.0, height_px / 2.0


def camera_axes(pitch_deg: float) -> np.ndarray:
    """(3, 3) rows = camera right, down, forward unit vectors in the ego frame."""
    p = math.radians(pitch_deg)
    c, s = math.cos(p), math.sin(p)
    return np.array([[0.0, -1.0, 0.0], [s, 0.0, -c], [c, 0.0, s]])


def pixel_rays_ego(uv: np.ndarray, f: float, cx: float, cy: float, axes: np.ndarray) -> np.ndarray:
    """Ray directions (..., 3) in the ego frame through image points ``uv`` (..., 2); z_cam = 1."""
    uv = np.asarray(uv, dtype=np.float64)
    cam = np.stack([(uv[..., 0] - cx) / f, (uv[..., 1] - cy) / f, np.ones(uv.shape[:-1])], axis=-1)
    return cam @ axes


def world_to_camera_matrix(pose: tuple[float, float, float], mount_xyz: np.ndarray,
                           axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A (3, 3), b (3,)) with camera = A @ world_xyz + b for an ego at world ``pose``."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    world_to_ego = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    a = axes @ world_to_ego
    b = -axes @ (world_to_ego @ np.array([x, y, 0.0]) + mount_xyz)
    return a, b
