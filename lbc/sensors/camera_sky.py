"""Sky of the camera: a 360-degree panorama per weather, sampled through a fixed per-pixel map.

The panorama's columns are world azimuth (counter-clockwise, ``cols_per_rad`` per radian),
its rows elevation from the horizon up. A camera yaw selects a window by integer column
offset (free slicing). The sky has no sharp detail, so it is sampled at 1/SKY_DOWNSAMPLE of
the image resolution and upscaled: one tiny ``cv2.remap`` and one ``cv2.resize`` per frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from lbc.sensors.camera_geometry import pixel_rays_ego
from lbc.sensors.weather import Weather

CLOUD_HEIGHT = 1.0  # clouds live on a plane at this (unitless) height: perspective-correct cover
CLOUD_CELL = 0.35  # feature size on that plane
_HORIZON_BAND_RAD = math.radians(2.5)  # the sky fades into the haze colour below this elevation
SKY_DOWNSAMPLE = 4


@dataclass(frozen=True)
class SkyMap:
    """Fixed sampling map of the sky rows of the image into a panorama window."""

    map1: np.ndarray  # CV_16SC2 integer map of the low-resolution sky (nearest sampling)
    rows: int  # sky rows of the full image
    width: int  # columns of the full image
    cols_per_rad: float
    pano_cols: int  # columns of a full turn
    window_cols: int  # columns of the window the map reads
    window_left_rad: float  # azimuth (relative to the camera yaw) of the window's column 0
    pano_rows: int
    rows_per_rad: float
    el_max_rad: float  # elevation of panorama row 1

    def window_start(self, yaw_rad: float) -> int:
        """Column of the (horizontally doubled) panorama where the window of a camera yaw starts."""
        return int(math.floor((yaw_rad + self.window_left_rad) * self.cols_per_rad)) % self.pano_cols


def sky_gradient(weather: Weather, elevation_rad: np.ndarray) -> np.ndarray:
    """Cloudless sky colour (..., 3) float32 at the given elevations."""
    top, horizon = np.array(weather.sky_top_rgb, np.float32), np.array(weather.sky_horizon_rgb, np.float32)
    t = np.clip(np.asarray(elevation_rad, np.float32) / math.radians(35.0), 0, 1)[..., None] ** 0.65
    return horizon + (top - horizon) * t


def sky_map(rows: int, width: int, f_px: float, cx: float, cy: float, axes: np.ndarray) -> SkyMap:
    """Map of the top ``rows`` image rows (at or above the horizon) for a camera with these intrinsics/axes."""
    hs, ws = -(-rows // SKY_DOWNSAMPLE), -(-width // SKY_DOWNSAMPLE)
    u, v = np.meshgrid((np.arange(ws) + 0.5) * width / ws, (np.arange(hs) + 0.5) * rows / max(hs, 1))
    rays_ego = pixel_rays_ego(np.stack([u, v], axis=-1), f_px, cx, cy, axes)
    f_px = f_px * ws / width  # low-resolution pixels per radian
    az = np.arctan2(rays_ego[..., 1], rays_ego[..., 0])  # relative to the camera yaw
    el = np.arctan2(rays_ego[..., 2], np.hypot(rays_ego[..., 0], rays_ego[..., 1]))
    cols_per_rad = rows_per_rad = f_px
    pano_cols = int(round(2 * math.pi * cols_per_rad))
    left = float(az.min()) - 2.0 / cols_per_rad if rows else 0.0
    win_cols = int(math.ceil((float(az.max()) - left) * cols_per_rad)) + 3 if rows else 1
    el_max = float(el.max()) if rows else 0.0
    pano_rows = int(math.ceil(el_max * rows_per_rad)) + 3
    mx = ((az - left) * cols_per_rad).astype(np.float32)
    my = ((el_max - el) * rows_per_rad + 1.0).astype(np.float32)
    map1 = cv2.convertMaps(mx, my, cv2.CV_16SC2, nninterpolation=True)[0] if rows else np.zeros((0, 0, 2), np.int16)
    return SkyMap(map1, rows, width, cols_per_rad, pano_cols, min(win_cols, pano_cols), left, pano_rows,
                  rows_per_rad, el_max)


def _cloud_noise(rng: np.random.Generator, size: int = 256) -> np.ndarray:
    """Tileable fractal value noise in [0, 1]."""
    out = np.zeros((size, size), np.float32)
    for octave, weight in ((4, 0.5), (8, 0.28), (16, 0.14), (32, 0.08)):
        small = rng.uniform(0, 1, (octave, octave)).astype(np.float32)
        tiled = np.tile(small, (3, 3))
        big = cv2.resize(tiled, (3 * size, 3 * size), interpolation=cv2.INTER_CUBIC)
        out += weight * big[size:2 * size, size:2 * size]
    return np.clip(out, 0, 1)


def sky_panorama(weather: Weather, sm: SkyMap) -> np.ndarray:
    """RGB uint8 panorama (pano_rows, pano_cols + window_cols) of a weather, doubled for wrap-around."""
    n_cols, n_rows = sm.pano_cols, sm.pano_rows
    az = np.arange(n_cols, dtype=np.float32) / sm.cols_per_rad
    el = np.clip(sm.el_max_rad - (np.arange(n_rows, dtype=np.float32) - 1.0) / sm.rows_per_rad, 0.0, math.pi / 2)
    az, el = np.meshgrid(az, el)
    sky = sky_gradient(weather, el)

    # Clouds on a plane above the camera: cover thins out and streaks towards the horizon.
    r = CLOUD_HEIGHT / np.tan(np.maximum(el, math.radians(1.0)))
    noise = _cloud_noise(np.random.default_rng(7))
    size = noise.shape[0]
    px = ((r * np.cos(az) / CLOUD_CELL) * size / 8) % size
    py = ((r * np.sin(az) / CLOUD_CELL) * size / 8) % size
    n = cv2.remap(noise, px.astype(np.float32), py.astype(np.float32), cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)
    cover = np.clip((n - (1.0 - weather.cloudiness) * 0.75 - 0.1) * 4.0, 0, 1) * np.clip(el / math.radians(4), 0, 1)
    cloud = np.array(weather.cloud_rgb, np.float32) * (0.85 + 0.3 * (n[..., None] - 0.5))
    sky = sky + (cloud - sky) * cover[..., None] * min(1.0, 0.4 + weather.cloudiness)

    # Sun glow (visible when low, e.g. at sunset).
    sd = np.array(weather.sun_direction, np.float32)
    ray = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], axis=-1)
    ang = np.arccos(np.clip(ray @ sd, -1, 1))
    glow = (np.exp(-ang / 0.03) * 1.6 + np.exp(-ang / 0.25) * 0.45) * (1.0 - 0.85 * weather.cloudiness)
    sun_colour = np.array([255, 214, 160], np.float32) * np.array(weather.sun_rgb, np.float32) / max(weather.sun_rgb)
    sky = sky + glow[..., None] * sun_colour

    haze = np.array(weather.haze_rgb, np.float32)
    fade = np.clip(1.0 - el / _HORIZON_BAND_RAD, 0, 1)[..., None] ** 1.5
    sky = sky + (haze - sky) * fade
    pano = np.clip(sky, 0, 255).astype(np.uint8)
    return np.ascontiguousarray(np.concatenate([pano, pano[:, :sm.window_cols]], axis=1))


def render_sky(out_rows: np.ndarray, pano: np.ndarray, sm: SkyMap, yaw_rad: float) -> None:
    """Fill the sky rows of the image (in place) for a camera at world ``yaw_rad``."""
    if sm.rows == 0:
        return
    start = sm.window_start(yaw_rad)
    window = pano[:, start:start + sm.window_cols]
    small = cv2.remap(window, sm.map1, None, cv2.INTER_NEAREST, borderMode=cv2.BORDER_REPLICATE)
    cv2.resize(small, (sm.width, sm.rows), dst=out_rows, interpolation=cv2.INTER_LINEAR)
