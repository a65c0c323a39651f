"""The camera's static top-down ground texture of a town: grass, road, markings, kerbs, crossings.

Built once per road map. Texel (col, row) of level ``k`` covers world x from
``x0 + col / s_k`` and y down from ``y1 - row / s_k`` with ``s_k = px_per_m / 2**k``; the
texel centre convention is OpenCV's (integer coordinate = texel centre), hence the ``- 0.5``
in :meth:`GroundTexture.ego_to_texel`. Levels 1.. are area-averaged copies for far rows.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from lbc.sensors.camera_labels import LANE_MARKING, OTHER, ROAD, SIDEWALK
from lbc.sim.roadmap import RoadMap, offset_polyline

TEXTURE_PX_PER_M = 8.0  # finest level
TEXTURE_MAX_PX = 24_000_000  # cap on the finest level's texel count (large nets get coarser texels)
TEXTURE_MARGIN_M = 45.0  # grass drawn around the net's bounds (buildings sit up to ~35 m outside roads)
TEXTURE_LEVELS = 5  # 8, 4, 2, 1, 0.5 px/m

GRASS_RGB = (78, 108, 56)
ASPHALT_RGB = (92, 92, 95)
SIDEWALK_RGB = (158, 153, 146)
KERB_RGB = (196, 193, 186)
PAINT_RGB = (226, 226, 220)

LINE_WIDTH_M = 0.18
KERB_WIDTH_M = 0.25
EDGE_LINE_INSET_M = 0.45  # solid edge line this far inside the kerb
DASH_M, DASH_PERIOD_M = 3.0, 7.0  # dashed centre lines
ZEBRA_BAR_M, ZEBRA_PERIOD_M = 0.5, 1.0
STOP_LINE_M = 0.4

# Wet-response mask values (255 = mirror-like puddle): how strongly each surface darkens and reflects.
WET_ROAD, WET_PUDDLE, WET_SIDEWALK, WET_GRASS = 150, 255, 100, 25


@dataclass(frozen=True)
class GroundTexture:
    """Mip levels of the ground texture: RGBA, A = wet response (255 = mirror-like puddle)."""

    levels: tuple[np.ndarray, ...]
    x0_m: float  # world x of the left texture edge
    y1_m: float  # world y of the top texture edge
    px_per_m: float  # texels per metre of level 0

    def ego_to_texel(self, level: int, pose: tuple[float, float, float]) -> np.ndarray:
        """(2, 3) float32 affine map: ego-frame ground (x, y, 1) of an ego at world ``pose`` -> texel (col, row)."""
        x, y, yaw = pose
        k = self.px_per_m / 2**level
        c, s = math.cos(yaw), math.sin(yaw)
        return np.array([[k * c, -k * s, k * (x - self.x0_m) - 0.5],
                         [-k * s, -k * c, k * (self.y1_m - y) - 0.5]], np.float32)


class _Canvas:
    """Draws world-frame polygons and lines onto one texture level with sub-pixel precision."""

    SHIFT = 3

    def __init__(self, img: np.ndarray, x0_m: float, y1_m: float, px_per_m: float, line_type: int = cv2.LINE_AA):
        self.img, self.x0, self.y1, self.s, self.line_type = img, x0_m, y1_m, px_per_m, line_type

    def _px(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64)
        px = np.stack([(xy[..., 0] - self.x0) * self.s - 0.5, (self.y1 - xy[..., 1]) * self.s - 0.5], axis=-1)
        return np.round(px * (1 << self.SHIFT)).astype(np.int32)

    def polygons(self, polys: list[np.ndarray], colour) -> None:
        if polys:
            cv2.fillPoly(self.img, [self._px(p) for p in polys], colour, self.line_type, self.SHIFT)

    def polylines(self, lines: list[np.ndarray], colour, width_m: float, closed: bool = False) -> None:
        if lines:
            thick = max(1, int(round(width_m * self.s)))
            cv2.polylines(self.img, [self._px(l) for l in lines], closed, colour, thick, self.line_type, self.SHIFT)


def _lut(values: list[int], dtype) -> np.ndarray:
    """A 256-entry look-up table starting with ``values`` (surface code -> value)."""
    lut = np.zeros(256, dtype)
    lut[:len(values)] = values
    return lut


def _noise(shape: tuple[int, int], cell_px: float, rng: np.random.Generator, amp_scale: int = 1) -> np.ndarray:
    """Smooth value noise, int16 in about [-amp_scale, amp_scale], features ~``cell_px`` texels across."""
    small = rng.uniform(-amp_scale, amp_scale, (max(2, int(shape[0] / cell_px) + 2), max(2, int(shape[1] / cell_px) + 2)))
    return cv2.resize(small.astype(np.int16), (shape[1], shape[0]), interpolation=cv2.INTER_LINEAR)


def _dashes(line: np.ndarray, dash_m: float, period_m: float) -> list[np.ndarray]:
    """Dash segments of a polyline, phase anchored to the world so both copies of a line agree."""
    out = []
    for a, b in zip(line[:-1], line[1:]):
        d = b - a
        n = math.hypot(*d)
        if n < 1e-6:
            continue
        u = d / n
        if u[0] < -1e-9 or (abs(u[0]) <= 1e-9 and u[1] < 0):  # canonical direction
            a, b, u = b, a, -u
        t0, t1 = float(a @ u), float(b @ u)
        k = math.floor(t0 / period_m)
        while k * period_m < t1:
            s0, s1 = max(t0, k * period_m), min(t1, k * period_m + dash_m)
            if s1 > s0:
                out.append(np.array([a + (s0 - t0) * u, a + (s1 - t0) * u]))
            k += 1
    return out


def _zebra_bars(quad: np.ndarray) -> list[np.ndarray]:
    """Bars of a zebra crossing quad ``[p0+o, p1+o, p1-o, p0-o]`` (p0 -> p1 along the walk)."""
    p0, p1 = (quad[0] + quad[3]) / 2, (quad[1] + quad[2]) / 2
    o = (quad[0] - quad[3]) / 2 * 0.92
    length = float(np.linalg.norm(p1 - p0))
    if length < 1e-6:
        return []
    u = (p1 - p0) / length
    bars = []
    t = (length % ZEBRA_PERIOD_M + ZEBRA_PERIOD_M - ZEBRA_BAR_M) / 2
    while t + ZEBRA_BAR_M <= length + 1e-6:
        a, b = p0 + u * t, p0 + u * (t + ZEBRA_BAR_M)
        bars.append(np.array([a + o, b + o, b - o, a - o]))
        t += ZEBRA_PERIOD_M
    return bars


def _classify_lane_lines(rm: RoadMap) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Split ``rm.lane_lines`` into kerbs, inset edge lines and dashed separators (road on both sides)."""
    kerbs, edges, separators = [], [], []
    for line in rm.lane_lines:
        k = max(len(line) // 2 - 1, 0)  # probe beside the middle of the middle segment (ends touch junctions)
        a, b = line[k], line[k + 1]
        d = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
        mid, left_dir = (a + b) / 2, np.array([-d[1], d[0]])
        left, right = rm.is_drivable(np.array([mid + left_dir, mid - left_dir]))
        if left and right:
            separators.append(line)
        else:
            kerbs.append(line)
            edges.append(offset_polyline(line, EDGE_LINE_INSET_M if left else -EDGE_LINE_INSET_M))
    return kerbs, edges, separators


def _stop_bars(rm: RoadMap) -> list[np.ndarray]:
    bars = []
    for sl in rm.stop_lines:
        u = np.array([math.cos(sl.yaw_rad), math.sin(sl.yaw_rad)])
        left = np.array([-u[1], u[0]]) * sl.width_m / 2
        c = np.array([sl.x_m, sl.y_m]) - u * (STOP_LINE_M / 2 + 0.2)
        a, b = c - u * STOP_LINE_M / 2, c + u * STOP_LINE_M / 2
        bars.append(np.array([a + left, b + left, b - left, a - left]))
    return bars


@dataclass(frozen=True)
class _TextureFrame:
    """Where a road map's textures lie: world x of the left edge, world y of the top edge, texels per metre, size."""

    x0_m: float
    y1_m: float
    px_per_m: float
    height_px: int
    width_px: int

    @staticmethod
    def of(rm: RoadMap) -> "_TextureFrame":
        xmin, ymin, xmax, ymax = rm.bounds_m
        w_m, h_m = xmax - xmin + 2 * TEXTURE_MARGIN_M, ymax - ymin + 2 * TEXTURE_MARGIN_M
        s = min(TEXTURE_PX_PER_M, math.sqrt(TEXTURE_MAX_PX / (w_m * h_m)))
        align = 2 ** (TEXTURE_LEVELS - 1)  # so every level halves exactly
        h, w = (int(math.ceil(v * s / align)) * align for v in (h_m, w_m))
        return _TextureFrame(xmin - TEXTURE_MARGIN_M, ymax + TEXTURE_MARGIN_M, s, h, w)

    def canvas(self, img: np.ndarray, line_type: int = cv2.LINE_AA) -> _Canvas:
        return _Canvas(img, self.x0_m, self.y1_m, self.px_per_m, line_type)


def _surfaces(rm: RoadMap, frame: _TextureFrame) -> np.ndarray:
    """(H, W) uint8 surface codes: 0 grass, 1 road, 2 sidewalk."""
    surface = np.zeros((frame.height_px, frame.width_px), np.uint8)
    mat = frame.canvas(surface, cv2.LINE_8)  # codes: no blending
    mat.polygons(rm.sidewalks + rm.walking_areas, 2)
    mat.polygons(rm.junctions + rm.road_quads, 1)
    mat.polygons(rm.crossings, 1)
    return surface


def _paint_markings(paint: _Canvas, rm: RoadMap, kerb, marking, asphalt) -> None:
    """Kerbs, junction floors, edge and centre lines, zebra crossings and stop bars, in the given colours."""
    kerbs, edges, separators = _classify_lane_lines(rm)
    paint.polylines(kerbs, kerb, KERB_WIDTH_M)
    paint.polylines(rm.walking_areas, kerb, KERB_WIDTH_M * 0.6, closed=True)
    paint.polygons(rm.junctions, asphalt)
    paint.polylines(edges, marking, LINE_WIDTH_M)
    paint.polylines([d for line in rm.centre_lines + separators for d in _dashes(line, DASH_M, DASH_PERIOD_M)],
                    marking, LINE_WIDTH_M)
    paint.polygons([bar for q in rm.crossings for bar in _zebra_bars(q)], marking)
    paint.polygons(_stop_bars(rm), marking)


@functools.lru_cache(maxsize=2)
def ground_labels(rm: RoadMap) -> GroundTexture:
    """The ground's semantic classes (``lbc.sensors.camera_labels``: road, lane marking, sidewalk, else other) as a
    one-level texture in the frame of :func:`ground_texture`'s finest level (built on first use)."""
    frame = _TextureFrame.of(rm)
    labels = cv2.LUT(_surfaces(rm, frame), _lut([OTHER, ROAD, SIDEWALK], np.uint8))
    _paint_markings(frame.canvas(labels, cv2.LINE_8), rm, SIDEWALK, LANE_MARKING, ROAD)
    labels.flags.writeable = False
    return GroundTexture((labels,), frame.x0_m, frame.y1_m, frame.px_per_m)


@functools.lru_cache(maxsize=2)
def ground_texture(rm: RoadMap) -> GroundTexture:
    """The ground texture of a road map (built once per map; ~1 s and ~70 MB for town01)."""
    frame = _TextureFrame.of(rm)
    x0, y1, s, h, w = frame.x0_m, frame.y1_m, frame.px_per_m, frame.height_px, frame.width_px
    rng = np.random.default_rng(12345)
    surface = _surfaces(rm, frame)

    amp = cv2.LUT(surface, _lut([14, 5, 4], np.int16))  # coarse variation per surface, RGB units
    shade = _noise((h, w), 6 * s, rng, amp_scale=16)
    shade *= amp
    shade //= 16
    grain = rng.integers(-4, 5, (509, 521), dtype=np.int16)  # per-texel grain, tiled (period ~64 m)
    shade += np.tile(grain, (h // 509 + 1, w // 521 + 1))[:h, :w]
    rgb = cv2.merge([cv2.add(cv2.LUT(surface, _lut([GRASS_RGB[c], ASPHALT_RGB[c], SIDEWALK_RGB[c]], np.uint8)),
                             shade, dtype=cv2.CV_8U) for c in range(3)])
    del amp, shade
    _paint_markings(frame.canvas(rgb), rm, KERB_RGB, PAINT_RGB, ASPHALT_RGB)

    wet = cv2.LUT(surface, _lut([WET_GRASS, WET_ROAD, WET_SIDEWALK], np.uint8))
    puddles = (_noise((h, w), 3 * s, rng, amp_scale=100) > 55) & (surface == 1)
    wet[puddles] = WET_PUDDLE
    wet = cv2.GaussianBlur(wet, (0, 0), 0.4 * s)

    levels = [cv2.merge([*cv2.split(rgb), wet])]
    del rgb, wet
    for _ in range(1, TEXTURE_LEVELS):
        levels.append(cv2.resize(levels[-1], None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA))
    for level in levels:
        level.flags.writeable = False
    return GroundTexture(tuple(levels), x0, y1, s)
