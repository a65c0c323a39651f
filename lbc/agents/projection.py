"""Coordinate frames of the networks, each transform defined once, in torch (differentiable).

- normalised image coords in [-1, 1] (-1 = left/top edge, +1 = right/bottom edge of the image):
  the BEV crop's pixel i has its centre at coordinate i (OpenCV drawing), the camera's at
  u = i + 0.5 (see ``lbc.sensors.camera.PIXEL_CENTRE_OFFSET``);
- BEV crop pixels <-> ego metres (through the BEV sensor's convention);
- camera pixels <-> ego ground plane (pinhole at the camera mount, any pitch; the paper's is 0) with LBC's
  4 m offset: the camera is treated as 4 m behind its mount, so waypoints close to the car stay in view.
"""

from __future__ import annotations

import torch

from lbc.sensors import camera_geometry as cg
from lbc.sensors.bev import CROP_COLS, CROP_ROWS, BevConfig
from lbc.sensors.camera import PIXEL_CENTRE_OFFSET, CameraConfig, camera_intrinsics

PROJECTION_OFFSET_M = 4.0  # LBC's: how far behind the camera mount the virtual camera stands
_MIN_DEPTH_M = 0.5  # clamp so a point at/above the horizon does not project to infinity
CROP_SIZE_PX = CROP_ROWS[1] - CROP_ROWS[0]


def norm_to_pixel(n: torch.Tensor, size: torch.Tensor | tuple[float, float]) -> torch.Tensor:
    """[-1, 1] -> pixel-index coordinates (pixel i's centre at i); ``size`` is (width, height)."""
    size_t = torch.as_tensor(size, dtype=n.dtype, device=n.device)
    return (n + 1) / 2 * size_t - 0.5


def pixel_to_norm(p: torch.Tensor, size: torch.Tensor | tuple[float, float]) -> torch.Tensor:
    """Inverse of :func:`norm_to_pixel`."""
    size_t = torch.as_tensor(size, dtype=p.dtype, device=p.device)
    return (p + 0.5) / size_t * 2 - 1


def crop_norm_to_ego(n: torch.Tensor, bev: BevConfig = BevConfig()) -> torch.Tensor:
    """Normalised BEV-crop coords (..., 2) -> ego metres (x forward, y left)."""
    colrow = norm_to_pixel(n, (CROP_SIZE_PX, CROP_SIZE_PX))
    col, row = colrow[..., 0] + CROP_COLS[0], colrow[..., 1] + CROP_ROWS[0]
    return torch.stack([(bev.ego_row_px - row) / bev.px_per_m, (bev.ego_col_px - col) / bev.px_per_m], dim=-1)


def ego_to_crop_norm(xy: torch.Tensor, bev: BevConfig = BevConfig()) -> torch.Tensor:
    """Inverse of :func:`crop_norm_to_ego`."""
    col = bev.ego_col_px - xy[..., 1] * bev.px_per_m - CROP_COLS[0]
    row = bev.ego_row_px - xy[..., 0] * bev.px_per_m - CROP_ROWS[0]
    return pixel_to_norm(torch.stack([col, row], dim=-1), (CROP_SIZE_PX, CROP_SIZE_PX))


class GroundProjection:
    """Camera pixel (u, v) <-> ego ground point (x, y) for one camera config, in closed form.

    A pixel's ray, scaled so its camera-frame depth is ``f``, is ``du * right + dv * down + f * forward`` (ego frame,
    the renderer's axes: ``lbc.sensors.camera_geometry.camera_axes``); it meets the ground at ``h / (dv cos p - f sin
    p)`` times itself (p the pitch). At pitch 0 this is the paper's ``x = f h / dv``, ``y = -du h / dv``, bit for bit
    (the terms in sin p vanish exactly)."""

    def __init__(self, camera: CameraConfig, offset_m: float = PROJECTION_OFFSET_M):
        """``offset_m``: how far behind the camera mount the virtual camera stands."""
        self.camera = camera
        self.f_px, self.cx, self.cy = camera_intrinsics(camera)
        self.h_m = camera.mount_z_m
        self.offset_m = offset_m
        axes = cg.camera_axes(camera.pitch_deg)  # rows: right, down, forward in the ego frame
        self.cos_p, self.sin_p = float(axes[2, 0]), float(axes[2, 2])

    @property
    def size(self) -> tuple[int, int]:
        return (self.camera.width_px, self.camera.height_px)

    def image_to_ego(self, uv: torch.Tensor) -> torch.Tensor:
        """Pixels (..., 2) below the horizon -> ego ground metres (..., 2); pixels at or above it are clamped to a
        point 1 km away."""
        du, dv = uv[..., 0] - self.cx, uv[..., 1] - self.cy
        below = (dv * self.cos_p - self.f_px * self.sin_p).clamp(min=self.f_px * self.h_m / 1e3)
        depth = self.f_px * self.h_m * self.cos_p / below + self.h_m * self.sin_p * dv / below
        lateral = -du * self.h_m / below
        return torch.stack([depth + self.camera.mount_x_m - self.offset_m, lateral + self.camera.mount_y_m], dim=-1)

    def ego_to_image(self, xy: torch.Tensor) -> torch.Tensor:
        """Ego ground metres (..., 2) -> pixels (..., 2); inverse of :meth:`image_to_ego`."""
        ahead = xy[..., 0] - self.camera.mount_x_m + self.offset_m
        left = xy[..., 1] - self.camera.mount_y_m
        depth = (ahead * self.cos_p - self.h_m * self.sin_p).clamp(min=_MIN_DEPTH_M)
        u = self.cx - left * self.f_px / depth
        v = self.cy + self.f_px * self.h_m * self.cos_p / depth + self.f_px * self.sin_p * ahead / depth
        return torch.stack([u, v], dim=-1)

    def image_norm_to_ego(self, n: torch.Tensor) -> torch.Tensor:
        return self.image_to_ego(norm_to_pixel(n, self.size) + PIXEL_CENTRE_OFFSET)

    def ego_to_image_norm(self, xy: torch.Tensor) -> torch.Tensor:
        return pixel_to_norm(self.ego_to_image(xy) - PIXEL_CENTRE_OFFSET, self.size)
