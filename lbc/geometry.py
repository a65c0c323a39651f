"""The one definition of the world/ego frame conventions and their transforms.

World frame: SUMO's x east, y north, metres. Heading ``yaw_rad``: counter-clockwise from +x.
SUMO angles are degrees clockwise from north. Ego frame: x forward, y left, origin at the
vehicle's centre on the ground. Poses are ``(x_m, y_m, yaw_rad)`` of the vehicle centre.
"""

from __future__ import annotations

import math

import numpy as np

CONTROL_DT_S = 0.1  # 10 Hz control, as in LBC


def yaw_from_sumo_angle(angle_deg: float | np.ndarray) -> float | np.ndarray:
    """SUMO angle (deg, 0 = north, clockwise) -> yaw (rad, 0 = east, counter-clockwise)."""
    return np.deg2rad(90.0 - np.asarray(angle_deg)) if isinstance(angle_deg, np.ndarray) else math.radians(90.0 - angle_deg)


def sumo_angle_from_yaw(yaw_rad: float) -> float:
    """Inverse of :func:`yaw_from_sumo_angle`, wrapped to [0, 360)."""
    return (90.0 - math.degrees(yaw_rad)) % 360.0


def wrap_angle(angle_rad: float | np.ndarray) -> float | np.ndarray:
    """Wrap to (-pi, pi]."""
    return (np.asarray(angle_rad) + np.pi) % (2 * np.pi) - np.pi if isinstance(angle_rad, np.ndarray) else (angle_rad + math.pi) % (2 * math.pi) - math.pi


def world_to_ego(points_xy: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """World points (N, 2) -> ego frame (N, 2) of a vehicle at ``pose``."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.asarray(points_xy, dtype=np.float64) - (x, y)
    return np.stack([d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c], axis=-1)


def ego_to_world(points_xy: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Ego-frame points (N, 2) -> world (N, 2); inverse of :func:`world_to_ego`."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    p = np.asarray(points_xy, dtype=np.float64)
    return np.stack([x + p[..., 0] * c - p[..., 1] * s, y + p[..., 0] * s + p[..., 1] * c], axis=-1)


def box_corners(x_m: float, y_m: float, yaw_rad: float, length_m: float, width_m: float) -> np.ndarray:
    """Corners (4, 2) of an oriented box, counter-clockwise from front-left."""
    return boxes_corners(np.array([[x_m, y_m, yaw_rad, length_m, width_m]]))[0]


def boxes_corners(boxes: np.ndarray) -> np.ndarray:
    """Corners (N, 4, 2) of boxes given as rows ``(x, y, yaw, length, width, ...)``."""
    b = np.asarray(boxes, dtype=np.float64)
    if b.size == 0:
        return np.zeros((0, 4, 2))
    c, s = np.cos(b[:, 2])[:, None], np.sin(b[:, 2])[:, None]
    lx = np.array([0.5, -0.5, -0.5, 0.5])[None] * b[:, 3:4]
    ly = np.array([0.5, 0.5, -0.5, -0.5])[None] * b[:, 4:5]
    return np.stack([b[:, 0:1] + lx * c - ly * s, b[:, 1:2] + lx * s + ly * c], axis=2)


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test for two convex quads given as (4, 2) corners."""
    for quad in (a, b):
        edges = np.roll(quad, -1, axis=0) - quad
        normals = np.stack([-edges[:, 1], edges[:, 0]], axis=1)
        pa, pb = a @ normals.T, b @ normals.T
        if np.any(pa.max(0) < pb.min(0)) or np.any(pb.max(0) < pa.min(0)):
            return False
    return True


def extend_polyline_ends(points_xy: np.ndarray, d_m: float) -> np.ndarray:
    """A polyline (N >= 2, 2) with its first and last points moved ``d_m`` outward along the end segments
    (inward where ``d_m`` < 0)."""
    p = np.array(points_xy, dtype=np.float64)
    for end, inner in ((0, 1), (-1, -2)):
        v = p[end] - p[inner]
        n = float(np.hypot(*v))
        if n > 1e-9:
            p[end] = p[end] + v / n * d_m
    return p
