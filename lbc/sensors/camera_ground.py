"""The camera's ground: every pixel below the horizon sees a fixed ego-frame ground point, so
the ground is one ``cv2.remap`` of the top-down texture per mip band, then per-weather shading.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from lbc.sensors.camera_labels import OTHER
from lbc.sensors.camera_light import GAIN_ONE, GroundShading, ground_shading
from lbc.sensors.camera_texture import TEXTURE_LEVELS, GroundTexture
from lbc.sensors.weather import Weather

MAX_GROUND_M = 3000.0  # rays meeting the ground farther than this count as sky


class GroundView:
    """Static ground geometry of one camera: the ground point, distance and mip level of each pixel."""

    def __init__(self, rays_ego: np.ndarray, mount_xyz: np.ndarray, f_px: float, texture: GroundTexture):
        """``rays_ego``: (H, W, 3) ray directions of the pixel centres in the ego frame (z_cam = 1)."""
        self.texture = texture
        h, w = rays_ego.shape[:2]
        rz = rays_ego[:, 0, 2]  # no roll: the ray's climb is the same along a row
        with np.errstate(divide="ignore"):
            t_row = np.where(rz < 0, -mount_xyz[2] / np.where(rz < 0, rz, -1.0), np.inf)
        ground_rows = np.flatnonzero(t_row * np.linalg.norm(rays_ego[:, 0], axis=1) <= MAX_GROUND_M)
        self.horizon_row = int(ground_rows[0]) if len(ground_rows) else h  # first ground row
        rays = rays_ego[self.horizon_row:]
        t = -mount_xyz[2] / rays[..., 2]
        hit = mount_xyz + t[..., None] * rays
        self.ground_xy = np.ascontiguousarray(hit[..., :2].astype(np.float32))  # (Hg, W, 2) ego-frame points
        self.dist_m = t * np.linalg.norm(rays, axis=-1)  # camera -> ground point
        self.cos_view = mount_xyz[2] / self.dist_m  # cosine between view ray and ground normal
        self.depression_rad = np.arcsin(np.clip(self.cos_view[:, w // 2], 0, 1))  # per row, at the centre
        self.bands = self._mip_bands(hit[:, w // 2, 0], t[:, w // 2] / f_px)
        # Per-frame work buffers, allocated once (the camera runs in a loop with a simulator).
        hg = self.ground_xy.shape[0]
        self._buf = np.empty((hg, w, 4), np.uint8)  # RGB + wet mask
        self._maps = [(np.empty((r1 - r0, w, 2), np.float32), np.empty((r1 - r0, w, 2), np.int16),
                       np.empty((r1 - r0, w), np.uint16)) for r0, r1, _ in self.bands]
        self._mask1, self._wet, self._tmp = np.empty((hg, w), np.uint8), np.empty((hg, w, 3), np.uint8), np.empty((hg, w, 3), np.uint8)

    def _mip_bands(self, forward_m: np.ndarray, lateral_m_per_px: np.ndarray) -> list[tuple[int, int, int]]:
        """Row bands (r0, r1, level) counted from the horizon row: the texel matches the pixel footprint."""
        if len(forward_m) == 0:
            return []
        depth_m_per_px = np.abs(np.gradient(forward_m)) if len(forward_m) > 1 else np.ones(1)
        footprint = np.sqrt(depth_m_per_px * lateral_m_per_px)
        level = np.clip(np.round(np.log2(np.maximum(footprint * self.texture.px_per_m, 1e-9))), 0,
                        TEXTURE_LEVELS - 1).astype(int)
        bands, r0 = [], 0
        for r in range(1, len(level) + 1):
            if r == len(level) or level[r] != level[r0]:
                bands.append((r0, r, int(level[r0])))
                r0 = r
        return bands

    @property
    def wet_mask(self) -> np.ndarray:
        """(Hg, W) uint8 wet response under each ground pixel of the last wet frame rendered (255 = puddle)."""
        return self._mask1

    def shading(self, weather: Weather) -> GroundShading:
        return ground_shading(weather, self.dist_m, self.cos_view, self.depression_rad)

    def render_labels(self, out: np.ndarray, pose: tuple[float, float, float], labels: GroundTexture) -> None:
        """Fill the ground rows ``out`` (Hg, W) uint8 with the class of the texel under each pixel (nearest) of the
        one-level class texture ``labels`` (``lbc.sensors.camera_texture.ground_labels``)."""
        maps = cv2.transform(self.ground_xy, labels.ego_to_texel(0, pose))
        cv2.remap(labels.levels[0], maps, None, cv2.INTER_NEAREST, dst=out, borderMode=cv2.BORDER_CONSTANT,
                  borderValue=OTHER)

    def render(self, g: np.ndarray, pose: tuple[float, float, float], sh: GroundShading, weather: Weather,
               f_px: float, cx: float) -> None:
        """Fill the ground rows ``g`` (Hg, W, 3) for an ego at world ``pose``."""
        tex, buf, tmp = self.texture, self._buf, self._tmp
        for (r0, r1, level), (maps, map1, map2) in zip(self.bands, self._maps):
            cv2.transform(self.ground_xy[r0:r1], tex.ego_to_texel(level, pose), dst=maps)
            cv2.convertMaps(maps, None, cv2.CV_16SC2, dstmap1=map1, dstmap2=map2)  # fixed point: faster remap
            cv2.remap(tex.levels[level], map1, map2, cv2.INTER_LINEAR, dst=buf[r0:r1], borderMode=cv2.BORDER_REPLICATE)
        cv2.cvtColor(buf, cv2.COLOR_RGBA2RGB, dst=g)
        cv2.multiply(g, sh.gain, dst=g, scale=1.0 / GAIN_ONE)
        if sh.reflection is not None:  # wet: darken by the wet mask, add the sky's reflection
            wet = cv2.cvtColor(cv2.extractChannel(buf, 3, dst=self._mask1), cv2.COLOR_GRAY2RGB, dst=self._wet)
            cv2.subtract(g, cv2.multiply(g, wet, dst=tmp, scale=sh.wet_darkening / 255.0), dst=g)
            cv2.add(g, cv2.multiply(wet, sh.reflection, dst=tmp, scale=1.0 / 255.0), dst=g)
            if sh.glare is not None:
                _add_glare(g, wet, sh.glare, weather, pose[2], f_px, cx)
        cv2.add(g, sh.airlight, dst=g)


def _add_glare(g: np.ndarray, wet_rgb: np.ndarray, glare: np.ndarray, weather: Weather, yaw_rad: float,
               f_px: float, cx: float) -> None:
    """Add the low sun's glare streak on wet surfaces below the sun's column."""
    rel = (math.radians(weather.sun_azimuth_deg) - yaw_rad + math.pi) % (2 * math.pi) - math.pi
    if abs(rel) > math.radians(80):
        return
    u = int(round(cx - f_px * math.tan(rel)))
    half = glare.shape[1] // 2
    a, b = max(0, u - half), min(g.shape[1], u + half + 1)
    if a < b:
        streak = cv2.multiply(glare[:, a - (u - half):b - (u - half)], wet_rgb[:, a:b], scale=1.0 / 255.0)
        cv2.add(g[:, a:b], streak, dst=g[:, a:b])
