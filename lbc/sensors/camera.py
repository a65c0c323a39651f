"""Front RGB camera without OpenGL: perspective-correct ground by remapping a top-down town
texture, objects as shaded prisms filled far-to-near, weather as parameters of the same pass.

Modules: camera_geometry (projection), camera_texture (top-down town), camera_ground (ground
remap + shading), camera_sky, camera_meshes + camera_scene (objects as quads), camera_raster
(clip, project, fill), camera_light (sun, haze, wet road), camera_reflection (lamps on the wet
road), camera_rain.

Conventions (see :mod:`lbc.sensors.camera_geometry`): continuous pixel coordinates, the centre
of pixel (col i, row j) is ``(i + 0.5, j + 0.5)``; ``(c_x, c_y) = (w/2, h/2)``; mount in the ego
frame (x forward, y left, z up from the ground under the vehicle centre); pitch > 0 looks up.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass

import cv2
import numpy as np

from lbc.errors import LbcError
from lbc.sensors import camera_geometry as cg
from lbc.sensors.camera_ground import GroundView
from lbc.sensors.camera_labels import OTHER
from lbc.sensors.camera_light import FaceLight, GroundShading, shade_faces, transmission
from lbc.sensors.camera_meshes import Faces
from lbc.sensors.camera_rain import add_rain, rain_layer
from lbc.sensors.camera_raster import fill_polys, project_quads
from lbc.sensors.camera_reflection import add_lamp_reflections, mirrored_in_ground, smear_strength
from lbc.sensors.camera_scene import (FAR_SIDE_DEFAULT_M, FAR_SIDE_MAX_M, HEAD_DEPTH_M, LAMP_Z_M, POLE_BEYOND_KERB_M,
                                      LitLamps, StaticFaces, View, actor_faces, building_faces, face_classes,
                                      far_side_m, lit_signal_faces, signal_faces, signal_poles)
from lbc.sensors.camera_sky import SkyMap, render_sky, sky_map, sky_panorama
from lbc.sensors.camera_texture import GroundTexture, ground_labels, ground_texture
from lbc.sensors.weather import Weather, weather_params
from lbc.sim.roadmap import RoadMap
from lbc.sim.snapshot import SIGNAL_YELLOW, WorldSnapshot

PIXEL_CENTRE_OFFSET = cg.PIXEL_CENTRE_OFFSET
DEFAULT_KERB_OFFSET_M = 1.75  # half a lane: used for signal rows not found among the map's stop lines


@dataclass(frozen=True)
class CameraConfig:
    """Image size, field of view and mounting of the front camera (LBC: 384x160, 90 deg, (2, 0, 1.4) m)."""

    width_px: int = 384
    height_px: int = 160
    fov_deg: float = 90.0  # horizontal
    mount_x_m: float = 2.0
    mount_y_m: float = 0.0
    mount_z_m: float = 1.4
    pitch_deg: float = 0.0  # > 0 looks up

    def __post_init__(self) -> None:
        if self.width_px < 8 or self.height_px < 8:
            raise LbcError(f"camera image must be at least 8x8 pixels, got {self.width_px}x{self.height_px}")
        if not 1.0 <= self.fov_deg <= 170.0:
            raise LbcError(f"camera fov_deg must be within [1, 170], got {self.fov_deg}")
        if self.mount_z_m <= 0.05:
            raise LbcError(f"camera mount_z_m must be above the ground (> 0.05 m), got {self.mount_z_m}")
        if not -60.0 <= self.pitch_deg <= 60.0:
            raise LbcError(f"camera pitch_deg must be within [-60, 60], got {self.pitch_deg}")

    @property
    def mount_xyz(self) -> np.ndarray:
        return np.array([self.mount_x_m, self.mount_y_m, self.mount_z_m])


def camera_intrinsics(cfg: CameraConfig = CameraConfig()) -> tuple[float, float, float]:
    """(f_px, c_x, c_y): f = w / (2 tan(fov / 2)), (c_x, c_y) = (w/2, h/2), the image centre."""
    return cg.intrinsics(cfg.width_px, cfg.height_px, cfg.fov_deg)


def ego_to_pixel(points_ego_xyz: np.ndarray, cfg: CameraConfig = CameraConfig()) -> np.ndarray:
    """Ego-frame points (N, 3) -> image points (N, 2) ``(u, v)``; NaN for points behind the camera."""
    f, cx, cy = camera_intrinsics(cfg)
    cam = (np.asarray(points_ego_xyz, dtype=np.float64).reshape(-1, 3) - cfg.mount_xyz) @ cg.camera_axes(cfg.pitch_deg).T
    z = np.where(cam[:, 2] > 1e-9, cam[:, 2], np.nan)
    return np.stack([cx + f * cam[:, 0] / z, cy + f * cam[:, 1] / z], axis=1)


def pixel_to_ground(uv: np.ndarray, cfg: CameraConfig = CameraConfig()) -> np.ndarray:
    """Image points (N, 2) -> ego-frame ground points (N, 2) ``(x, y)`` on z = 0, any pitch.

    Pitch 0: ``x = mount_x + f h / (v - c_y)``, ``y = mount_y - (u - c_x) h / (v - c_y)`` (y left).
    NaN for points at or above the horizon (their ray never meets the ground).
    """
    f, cx, cy = camera_intrinsics(cfg)
    rays = cg.pixel_rays_ego(np.asarray(uv, dtype=np.float64).reshape(-1, 2), f, cx, cy, cg.camera_axes(cfg.pitch_deg))
    rz = np.where(rays[:, 2] < -1e-12, rays[:, 2], np.nan)
    t = -cfg.mount_z_m / rz
    return np.stack([cfg.mount_x_m + t * rays[:, 0], cfg.mount_y_m + t * rays[:, 1]], axis=1)


@dataclass(frozen=True)
class _WeatherAssets:
    weather: Weather
    light: FaceLight
    sky: np.ndarray
    shading: GroundShading
    rain: np.ndarray | None


class CameraRenderer:
    """Renders :class:`WorldSnapshot` s of one town; everything static is prepared here once.

    Static: the ground texture (shared per road map), each pixel's ground point and mip band,
    the sky map, building and signal faces. Per weather (on first use): sky panorama, ground
    shading images, rain layer. Holds work buffers: use one renderer per thread.
    """

    def __init__(self, roadmap: RoadMap, cfg: CameraConfig = CameraConfig()):
        self.roadmap, self.cfg = roadmap, cfg
        self.f_px, self.cx, self.cy = camera_intrinsics(cfg)
        self._axes = cg.camera_axes(cfg.pitch_deg)
        self._mount = cfg.mount_xyz
        u, v = np.meshgrid(np.arange(cfg.width_px) + PIXEL_CENTRE_OFFSET, np.arange(cfg.height_px) + PIXEL_CENTRE_OFFSET)
        rays = cg.pixel_rays_ego(np.stack([u, v], axis=-1), self.f_px, self.cx, self.cy, self._axes)
        self.texture: GroundTexture = ground_texture(roadmap)
        self._ground = GroundView(rays, self._mount, self.f_px, self.texture)
        self.horizon_row = self._ground.horizon_row  # rows above it show sky
        self._sky_map: SkyMap = sky_map(self.horizon_row, cfg.width_px, self.f_px, self.cx, self.cy, self._axes)
        self._buildings = building_faces(roadmap.buildings)
        self._pole_placement = {(round(s.x_m, 1), round(s.y_m, 1)): self._kerb_and_far_side(s)
                                for s in roadmap.stop_lines}  # (kerb offset, far side) per stop line
        self._signal_cache: tuple[np.ndarray, np.ndarray, StaticFaces] | None = None
        self._assets: dict[str, _WeatherAssets] = {}
        self._labels: GroundTexture | None = None  # the ground's classes, built by the first render_labels

    # ---- static preparation -------------------------------------------------------------------
    def _kerb_and_far_side(self, stop) -> tuple[float, float]:
        """(right kerb offset, far-side pole distance past the line) of a stop line, probed on the road map."""
        right = np.array([math.sin(stop.yaw_rad), -math.cos(stop.yaw_rad)])
        forward = np.array([math.cos(stop.yaw_rad), math.sin(stop.yaw_rad)])
        at = np.array([stop.x_m, stop.y_m])
        offsets = np.arange(0.25, 12.0, 0.25)
        off = np.flatnonzero(~self.roadmap.is_drivable(at + offsets[:, None] * right))
        kerb = float(offsets[off[0]]) if len(off) else stop.width_m / 2
        s_m = np.arange(0.5, FAR_SIDE_MAX_M, 0.25)
        line = at + (kerb + POLE_BEYOND_KERB_M) * right + s_m[:, None] * forward
        return kerb, far_side_m(self.roadmap.is_drivable(line), s_m)

    def _weather_assets(self, name: str) -> _WeatherAssets:
        assets = self._assets.get(name)
        if assets is None:
            w = weather_params(name)
            shading = self._ground.shading(w)
            rain = rain_layer(self.cfg.height_px, self.cfg.width_px, w.rain_intensity) if w.rain_intensity > 0 else None
            assets = _WeatherAssets(w, FaceLight.of(w), sky_panorama(w, self._sky_map), shading, rain)
            self._assets[name] = assets
        return assets

    def _signals(self, signals: np.ndarray) -> tuple[np.ndarray, StaticFaces]:
        """Pole positions and static faces of the signal rows (cached: their positions rarely change)."""
        cached = self._signal_cache
        if cached is not None and cached[0].shape == signals[:, :3].shape and np.array_equal(cached[0], signals[:, :3]):
            return cached[1], cached[2]
        default = (DEFAULT_KERB_OFFSET_M, FAR_SIDE_DEFAULT_M)
        placed = np.array([self._pole_placement.get((round(x, 1), round(y, 1)), default)
                           for x, y in signals[:, :2]], dtype=np.float64).reshape(-1, 2)
        poles = signal_poles(signals, placed[:, 0], placed[:, 1])
        self._signal_cache = (signals[:, :3].copy(), poles, signal_faces(poles, signals))
        return self._signal_cache[1], self._signal_cache[2]

    def signal_head_xyz(self, signals: np.ndarray) -> np.ndarray:
        """World (x, y, z) of the centre of each signal row's head front (its middle lamp)."""
        signals = np.asarray(signals, dtype=np.float64).reshape(-1, 4)
        poles, _ = self._signals(signals)
        front = (HEAD_DEPTH_M / 2 + 0.02) * np.column_stack([np.cos(signals[:, 2]), np.sin(signals[:, 2])])
        return np.column_stack([poles - front, np.full(len(signals), LAMP_Z_M[SIGNAL_YELLOW])])

    # ---- per frame ------------------------------------------------------------------------------
    def render(self, snapshot: WorldSnapshot) -> np.ndarray:
        """The (H, W, 3) uint8 RGB image of the snapshot, in ``snapshot.weather``."""
        assets = self._weather_assets(snapshot.weather)
        pose = snapshot.ego.pose
        img = np.empty((self.cfg.height_px, self.cfg.width_px, 3), np.uint8)
        render_sky(img[:self.horizon_row], assets.sky, self._sky_map, pose[2])
        if self.horizon_row < img.shape[0]:
            self._ground.render(img[self.horizon_row:], pose, assets.shading, assets.weather, self.f_px, self.cx)
        self._render_objects(img, snapshot, assets)
        if assets.rain is not None:
            add_rain(img, assets.rain, snapshot.time_s)
        return img

    def render_labels(self, snapshot: WorldSnapshot) -> np.ndarray:
        """The (H, W) uint8 semantic class (``lbc.sensors.camera_labels``) of every pixel of the snapshot's image:
        the same ground and faces as :meth:`render`, unshaded, without haze, rain or reflections."""
        out = np.full((self.cfg.height_px, self.cfg.width_px), OTHER, np.uint8)
        if self.horizon_row < out.shape[0]:
            if self._labels is None:
                self._labels = ground_labels(self.roadmap)
            self._ground.render_labels(out[self.horizon_row:], snapshot.ego.pose, self._labels)
        a, b, _, faces = self._visible_faces(snapshot)
        drawn = self._projected(faces, a, b)
        if drawn is not None:
            kept, polys, order = drawn
            fill_polys(out, polys, face_classes(faces)[kept, None], order)
        return out

    def _visible_faces(self, snapshot: WorldSnapshot) -> tuple[np.ndarray, np.ndarray, LitLamps, Faces]:
        """The world-to-camera transform (a, b), the lit lamps and the faces that may be seen in the snapshot."""
        pose = snapshot.ego.pose
        a, b = cg.world_to_camera_matrix(pose, self._mount, self._axes)
        view = View(-a.T @ b, pose[2], (self.cfg.width_px / 2) / self.f_px, self.f_px)  # a is orthonormal
        signal_set = self._signals(snapshot.signals)[1]
        signal_faces_lit, lamps = lit_signal_faces(signal_set, snapshot.signals[:, 3], view)
        faces = Faces.concat([self._buildings.faces(view), actor_faces(snapshot, view), signal_faces_lit])
        return a, b, lamps, faces

    def _projected(self, faces: Faces, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, list, np.ndarray] | None:
        """(kept face indices, their image polygons, the fill order far to near), None when no face is in view."""
        if len(faces.key) == 0:
            return None
        cam = cv2.transform(faces.verts.reshape(-1, 1, 3), np.hstack([a, b[:, None]])).reshape(-1, 4, 3)
        kept, polys = project_quads(cam, self.f_px, self.cx, self.cy, self.cfg.width_px, self.cfg.height_px)
        if len(kept) == 0:
            return None
        # Objects far to near, the parts of one object in their order.
        return kept, polys, np.argsort(faces.sub[kept] * 1e-4 - faces.key[kept], kind="stable")

    def _render_objects(self, img: np.ndarray, snapshot: WorldSnapshot, assets: _WeatherAssets) -> None:
        a, b, lamps, faces = self._visible_faces(snapshot)
        if assets.weather.wetness > 0 and len(lamps.dist_m):
            self._reflect(img, lamps, assets.weather, a, b)
        drawn = self._projected(faces, a, b)
        if drawn is None:
            return
        kept, polys, order = drawn
        colours = shade_faces(assets.light, faces.albedo[kept], faces.normal[kept], faces.emissive[kept],
                              faces.key[kept], faces.fade[kept])
        fill_polys(img, polys, colours, order)

    def _reflect(self, img: np.ndarray, lamps: LitLamps, weather: Weather, a: np.ndarray, b: np.ndarray) -> None:
        """Blend the lit lamps' wet-road reflections into the ground rows (before the objects cover them)."""
        cam = mirrored_in_ground(lamps.xyz) @ a.T + b
        ahead = cam[:, 2] > 1.0
        if not ahead.any():
            return
        cam = cam[ahead]
        uv = np.column_stack([self.cx + self.f_px * cam[:, 0] / cam[:, 2],
                              self.cy + self.f_px * cam[:, 1] / cam[:, 2] - self.horizon_row])
        dist = lamps.dist_m[ahead]
        strength = smear_strength(dist, weather.wetness, transmission(weather, dist))
        add_lamp_reflections(img[self.horizon_row:], self._ground.wet_mask, uv, cam[:, 2], lamps.rgb[ahead],
                             strength, self.f_px)


_RENDERERS: "OrderedDict[tuple[int, CameraConfig], tuple[RoadMap, CameraRenderer]]" = OrderedDict()
_MAX_RENDERERS = 4


def render_camera(snapshot: WorldSnapshot, roadmap: RoadMap, cfg: CameraConfig = CameraConfig()) -> np.ndarray:
    """Render with a renderer cached per (road map, config)."""
    key = (id(roadmap), cfg)
    hit = _RENDERERS.get(key)
    if hit is None or hit[0] is not roadmap:
        hit = (roadmap, CameraRenderer(roadmap, cfg))
        _RENDERERS[key] = hit
        while len(_RENDERERS) > _MAX_RENDERERS:
            _RENDERERS.popitem(last=False)
    _RENDERERS.move_to_end(key)
    return hit[1].render(snapshot)
