"""Bird's-eye-view sensor: the 7-channel privileged input of LBC, rendered from a snapshot.

BEV pixels: ``(col, row)``, ego centre at ``(ego_col_px, ego_row_px)``, forward = up (row
decreases), left = left (col decreases), ``px_per_m`` pixels per metre. Static layers (road,
lane) are rasterised once per town in a world-aligned image and warped into the ego frame
with one ``cv2.warpAffine``; lights, vehicles and pedestrians are drawn per frame.
"""

from __future__ import annotations

import dataclasses
import math
import weakref
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from lbc.errors import LbcError
from lbc.geometry import boxes_corners, ego_to_world, world_to_ego
from lbc.sim.autopilot import PREDICT_S
from lbc.sim.roadmap import RoadMap
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED, SIGNAL_YELLOW, WorldSnapshot

BEV_CHANNELS: tuple[str, ...] = ("road", "lane", "red_light", "yellow_light", "green_light", "vehicle", "pedestrian")
ROAD, LANE, RED_LIGHT, YELLOW_LIGHT, GREEN_LIGHT, VEHICLE, PEDESTRIAN = range(len(BEV_CHANNELS))
SIGNAL_CHANNEL: dict[int, int] = {SIGNAL_RED: RED_LIGHT, SIGNAL_YELLOW: YELLOW_LIGHT, SIGNAL_GREEN: GREEN_LIGHT}

# The network input: rows/cols of the 320x320 BEV kept by :func:`crop` (192x192, official LBC).
# The official agent's rows 58-250 leave the ego 10 px below the crop, so waypoints within 2 m of the
# ego (every start from standstill) cannot be expressed by a soft-argmax over the crop; we shift the
# crop 20 px down (rows 78-270): same 38.4 m x 38.4 m, the ego 10 px above the bottom edge.
CROP_ROWS: tuple[int, int] = (78, 270)
CROP_COLS: tuple[int, int] = (64, 256)

STATIC_MARGIN_M = 20.0  # free border around the town in the pre-rendered static image
# a pedestrian is drawn at least this wide and long: at the cpu profile's 0.4 m per pixel a true-size
# pedestrian (0.5 m) is one faint pixel of the pooled map
MIN_PEDESTRIAN_M = 1.0
DEFAULT_LIGHT_RADIUS_M = 1.75  # light disc radius when the net has no stop lines
_SHIFT = 4  # fixed-point bits for sub-pixel polygon/circle drawing
_ONE = 1 << _SHIFT
_AXIS_PHASES = np.array([0.0, 0.5 * math.pi, 0.5 * math.pi, math.pi])  # sin(h + .) = sin, cos, cos, -sin


@dataclass(frozen=True)
class BevConfig:
    """Geometry of the BEV (official LBC: 320x320 at 5 px/m, ego 100 px below the centre)."""

    size_px: int = 320
    px_per_m: float = 5.0
    ego_row_px: int = 260
    ego_col_px: int = 160
    # Our addition: a walking pedestrian's box is stretched forward over where its current velocity takes it in
    # this many seconds (0 = the paper's box at its position). The expert's pedestrian guard
    # (lbc/sim/autopilot.py) brakes for pedestrians it predicts on its path over the same horizon; a single
    # frame of boxes cannot show which way a pedestrian walks, so the privileged net could not tell those
    # frames from ones where the expert drives on
    pedestrian_sweep_s: float = max(PREDICT_S)


def bev_record(cfg: BevConfig = BevConfig()) -> dict[str, Any]:
    """The BEV config as datasets and privileged checkpoints record it."""
    return dataclasses.asdict(cfg)


def check_bev_record(record: dict[str, Any] | None, what: str, fix: str) -> None:
    """One clear error when ``what`` records no BEV, or was made with another BEV than this lbc renders."""
    if record is None:
        raise LbcError(f"{what} records no BEV; {fix}")
    if not isinstance(record, dict):
        raise LbcError(f"{what} holds an unreadable BEV record ({record!r}); {fix}")
    now = bev_record()
    diff = sorted(k for k in set(record) | set(now) if record.get(k) != now.get(k))
    if diff:
        there = ", ".join(f"{k}: {record.get(k)!r} there, {now.get(k)!r} now" for k in diff)
        raise LbcError(f"{what} was made with another BEV ({there}); {fix}")


def crop(bev: np.ndarray) -> np.ndarray:
    """The 192x192 network input of a (..., 320, 320) BEV (a view, not a copy)."""
    return bev[..., CROP_ROWS[0]:CROP_ROWS[1], CROP_COLS[0]:CROP_COLS[1]]


def ego_to_bev_pixel(points_ego_xy: np.ndarray, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Ego-frame metres (N, 2) (x forward, y left) -> float BEV pixels (N, 2) as (col, row)."""
    p = np.asarray(points_ego_xy, dtype=np.float64)
    return np.stack([cfg.ego_col_px - p[..., 1] * cfg.px_per_m, cfg.ego_row_px - p[..., 0] * cfg.px_per_m], axis=-1)


def bev_pixel_to_ego(colrow: np.ndarray, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Inverse of :func:`ego_to_bev_pixel`: (col, row) pixels (N, 2) -> ego metres (N, 2)."""
    q = np.asarray(colrow, dtype=np.float64)
    return np.stack([(cfg.ego_row_px - q[..., 1]) / cfg.px_per_m, (cfg.ego_col_px - q[..., 0]) / cfg.px_per_m], axis=-1)


def world_to_bev_pixel(points_world_xy: np.ndarray, ego_pose: tuple[float, float, float],
                       cfg: BevConfig = BevConfig()) -> np.ndarray:
    """World metres (N, 2) -> BEV (col, row) pixels of an ego at ``ego_pose``."""
    return ego_to_bev_pixel(world_to_ego(points_world_xy, ego_pose), cfg)


def bev_pixel_to_world(colrow: np.ndarray, ego_pose: tuple[float, float, float],
                       cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Inverse of :func:`world_to_bev_pixel`."""
    return ego_to_world(bev_pixel_to_ego(colrow, cfg), ego_pose)


def world_to_bev_matrix(ego_pose: tuple[float, float, float], cfg: BevConfig = BevConfig()) -> np.ndarray:
    """The 2x3 affine of :func:`world_to_bev_pixel`: ``colrow = m[:, :2] @ xy + m[:, 2]``."""
    x, y, yaw = ego_pose
    ps, pc = cfg.px_per_m * math.sin(yaw), cfg.px_per_m * math.cos(yaw)
    # col = ego_col - ppm * y_ego, row = ego_row - ppm * x_ego, with the ego frame of world_to_ego.
    return np.array([[ps, -pc, cfg.ego_col_px - ps * x + pc * y],
                     [-pc, -ps, cfg.ego_row_px + pc * x + ps * y]])


def ego_to_crop_pixel(points_ego_xy: np.ndarray, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Ego-frame metres (N, 2) -> (col, row) pixels of the :func:`crop`-ped BEV."""
    return ego_to_bev_pixel(points_ego_xy, cfg) - (CROP_COLS[0], CROP_ROWS[0])


def crop_pixel_to_ego(colrow: np.ndarray, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """Inverse of :func:`ego_to_crop_pixel`."""
    return bev_pixel_to_ego(np.asarray(colrow, dtype=np.float64) + (CROP_COLS[0], CROP_ROWS[0]), cfg)


class BevRenderer:
    """Renders snapshots of one town; the static layers are rasterised once at construction."""

    def __init__(self, roadmap: RoadMap, cfg: BevConfig = BevConfig()):
        self.cfg = cfg  # (no reference to the roadmap: render_bev's cache is weak on it)
        xmin, ymin, xmax, ymax = roadmap.bounds_m
        ppm = cfg.px_per_m
        # Static image, north up: col = ppm * (x - x0), row = ppm * (y0 - y); pixel centres at integers.
        x0, y0 = xmin - STATIC_MARGIN_M, ymax + STATIC_MARGIN_M
        self._world_to_static = np.array([[ppm, 0.0, -ppm * x0], [0.0, -ppm, ppm * y0]])
        w = int(math.ceil((xmax - xmin + 2 * STATIC_MARGIN_M) * ppm)) + 1
        h = int(math.ceil((ymax - ymin + 2 * STATIC_MARGIN_M) * ppm)) + 1
        road = np.zeros((h, w), np.uint8)
        lane = np.zeros((h, w), np.uint8)
        # Road: junction areas less their sidewalk corners (walking areas), then every car lane
        # (internal lanes included). One fillPoly per polygon: one call with many XORs overlaps.
        for polys, value in ((roadmap.junctions, 1), (roadmap.walking_areas, 0), (roadmap.road_quads, 1)):
            for poly in polys:
                cv2.fillPoly(road, [self._static_px(poly)], value, cv2.LINE_8, _SHIFT)
        # Lane boundaries 2 px wide: a 1 px line half a pixel up-left, grown by a 2x2 dilation
        # (cv2 thickness 2 gives 3 px); the warp keeps them 1-2 px and unbroken at any heading.
        lines = [self._static_px(line) - _ONE // 2 for line in [*roadmap.lane_lines, *roadmap.centre_lines]]
        cv2.polylines(lane, lines, False, 1, 1, cv2.LINE_8, _SHIFT)
        lane = cv2.dilate(lane, np.ones((2, 2), np.uint8))
        # Packed: bit 0 road, bit 1 lane -> one warp per frame for both static channels.
        self.static_packed = road | (lane << 1)
        widths = [s.width_m for s in roadmap.stop_lines]
        radius_m = float(np.median(widths)) / 2 if widths else DEFAULT_LIGHT_RADIUS_M
        self.light_radius_px = max(1, int(round(radius_m * ppm)))
        # Signs of the two axis rows of _quads_fixed_point (each minus a half axis) per corner, in the
        # order of geometry.boxes_corners: front-left, rear-left, rear-right, front-right.
        self._corner_signs = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]) * (0.5 * ppm * _ONE)

    def world_to_static_px(self, xy: np.ndarray) -> np.ndarray:
        """World metres (N, 2) -> float (col, row) pixels of the static town image."""
        s = self._world_to_static
        return np.asarray(xy, dtype=np.float64) @ s[:, :2].T + s[:, 2]

    def _static_px(self, xy: np.ndarray) -> np.ndarray:
        return np.round(self.world_to_static_px(xy) * _ONE).astype(np.int32)

    def warp_matrix(self, ego_pose: tuple[float, float, float]) -> np.ndarray:
        """2x3 affine: BEV pixel (col, row) -> static-image pixel (for ``WARP_INVERSE_MAP``)."""
        return self._warp_from(world_to_bev_matrix(ego_pose, self.cfg))

    def _warp_from(self, world_to_bev: np.ndarray) -> np.ndarray:
        """world->static composed with the inverse of world->BEV, in plain floats (a few us)."""
        (a, b, tc), (c, d, tr) = world_to_bev.tolist()
        det = a * d - b * c
        ia, ib, ic, id_ = d / det, -b / det, -c / det, a / det
        tx, ty = -(ia * tc + ib * tr), -(ic * tc + id_ * tr)  # BEV pixel -> world: [[ia, ib, tx], [ic, id_, ty]]
        (sx, _, ox), (_, sy, oy) = self._world_to_static.tolist()  # axis-aligned scale + offset
        return np.array([[sx * ia, sx * ib, sx * tx + ox], [sy * ic, sy * id_, sy * ty + oy]])

    def render(self, snapshot: WorldSnapshot) -> np.ndarray:
        """The (7, size, size) uint8 0/1 BEV of ``snapshot`` in :data:`BEV_CHANNELS` order."""
        n = self.cfg.size_px
        m = world_to_bev_matrix(snapshot.ego.pose, self.cfg)
        out = np.empty((len(BEV_CHANNELS), n, n), np.uint8)
        road = out[ROAD]
        cv2.warpAffine(self.static_packed, self._warp_from(m), (n, n), dst=road,
                       flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        np.right_shift(road, 1, out=out[LANE])
        np.bitwise_and(road, 1, out=road)
        out[RED_LIGHT:] = 0
        self._draw_dynamic(out, snapshot, m)
        return out

    def _draw_dynamic(self, out: np.ndarray, snapshot: WorldSnapshot, m: np.ndarray) -> None:
        """Lights, vehicles and pedestrians: one vectorised cull and corner pass, then C fills."""
        cfg = self.cfg
        veh, ped, sig = snapshot.vehicles, snapshot.pedestrians, snapshot.signals
        nv, na = len(veh), len(veh) + len(ped)
        if na + len(sig) == 0:
            return
        # Few numpy calls on small arrays: per-call overhead, not arithmetic, is the cost here.
        actors = np.concatenate((veh, ped))
        if na > nv:
            sweep_pedestrians(actors[nv:], cfg.pedestrian_sweep_s)
        px = cv2.transform(np.concatenate((actors[:, :2], sig[:, :2]))[:, None, :], m)[:, 0]
        reach_px = float(self.light_radius_px)
        if na:  # half-diagonal of the largest actor box
            reach_px = max(reach_px, math.sqrt(0.5) * float(actors[:, 3:5].max()) * cfg.px_per_m)
        lo, hi = -reach_px - 1.0, cfg.size_px + reach_px
        idx = np.flatnonzero(cv2.inRange(px[:, None, :], (lo, lo), (hi, hi)))
        kv, ka = np.searchsorted(idx, (nv, na)).tolist()
        if ka:
            boxes = actors[idx[:ka]]
            quads = self._quads_fixed_point(px[idx[:ka]], boxes, snapshot.ego.yaw_rad)
            vehicle, pedestrian = out[VEHICLE], out[PEDESTRIAN]
            for quad in quads[:kv]:  # one call per box: a multi-polygon fillPoly XORs overlaps
                cv2.fillConvexPoly(vehicle, quad, 1, cv2.LINE_8, _SHIFT)
            for quad in quads[kv:]:
                cv2.fillConvexPoly(pedestrian, quad, 1, cv2.LINE_8, _SHIFT)
        if len(idx) > ka:
            radius = self.light_radius_px * _ONE
            centres = np.rint(px[idx[ka:]] * _ONE).astype(np.int64).tolist()
            for (col, row), state in zip(centres, sig[idx[ka:] - na, 3].tolist()):
                channel = SIGNAL_CHANNEL.get(int(state))
                if channel is not None:
                    cv2.circle(out[channel], (col, row), radius, 1, -1, cv2.LINE_8, _SHIFT)

    def _quads_fixed_point(self, centres_px: np.ndarray, boxes: np.ndarray, ego_yaw_rad: float) -> np.ndarray:
        """Corners (k, 4, 2) int32, fixed point, of boxes (x, y, yaw, length, width) at BEV centres."""
        # In BEV pixels the unit axes of a box at ego-frame heading h are forward = -(sin h, cos h),
        # left = -(cos h, -sin h): rows of R = [[sin h, cos h], [cos h, -sin h]], one sin call.
        rot = np.sin(boxes[:, 2:3] + (_AXIS_PHASES - ego_yaw_rad)).reshape(-1, 2, 2)
        corners = (self._corner_signs * boxes[:, None, 3:5]) @ rot
        corners += centres_px[:, None, :] * _ONE
        return np.rint(corners, out=corners).astype(np.int32)


def sweep_pedestrians(pedestrians: np.ndarray, sweep_s: float) -> None:
    """In place on rows of ``ACTOR_COLUMNS``: each box grown to :data:`MIN_PEDESTRIAN_M` (pedestrians never
    vanish), then stretched forward along its heading by speed x ``sweep_s`` (its back edge stays put)."""
    np.maximum(pedestrians[:, 3:5], MIN_PEDESTRIAN_M, out=pedestrians[:, 3:5])
    if sweep_s <= 0.0:
        return
    reach_m = pedestrians[:, 5] * sweep_s
    pedestrians[:, 0] += 0.5 * reach_m * np.cos(pedestrians[:, 2])
    pedestrians[:, 1] += 0.5 * reach_m * np.sin(pedestrians[:, 2])
    pedestrians[:, 3] += reach_m


_RENDERERS: "weakref.WeakKeyDictionary[RoadMap, dict[BevConfig, BevRenderer]]" = weakref.WeakKeyDictionary()


def render_bev(snapshot: WorldSnapshot, roadmap: RoadMap, cfg: BevConfig = BevConfig()) -> np.ndarray:
    """:meth:`BevRenderer.render` with one cached renderer per (roadmap, cfg)."""
    per_map = _RENDERERS.setdefault(roadmap, {})
    renderer = per_map.get(cfg)
    if renderer is None:
        renderer = per_map[cfg] = BevRenderer(roadmap, cfg)
    return renderer.render(snapshot)


# Colours (RGB) of :func:`bev_to_rgb`, painted in this order over a dark background.
BEV_COLOURS_RGB: dict[str, tuple[int, int, int]] = {
    "road": (90, 90, 90), "lane": (235, 235, 235), "red_light": (230, 40, 40), "yellow_light": (240, 210, 40),
    "green_light": (40, 200, 60), "vehicle": (50, 110, 255), "pedestrian": (255, 60, 220),
}
BACKGROUND_RGB = (20, 20, 24)
EGO_RGB = (255, 150, 30)


def bev_to_rgb(bev: np.ndarray, cfg: BevConfig = BevConfig(), ego_size_m: tuple[float, float] = (4.6, 1.9)) -> np.ndarray:
    """A colour picture (H, W, 3) uint8 of a full or :func:`crop`-ped BEV, for people.

    The ego box (length, width ``ego_size_m``) is drawn at the ego position when the shape
    tells which it is (full ``size_px`` square or the crop); it is not part of the BEV itself.
    """
    bev = np.asarray(bev)
    h, w = bev.shape[-2:]
    rgb = np.empty((h, w, 3), np.uint8)
    rgb[:] = BACKGROUND_RGB
    for name, layer in zip(BEV_CHANNELS, bev):
        rgb[layer > 0] = BEV_COLOURS_RGB[name]
    if (h, w) == (cfg.size_px, cfg.size_px):
        to_px = ego_to_bev_pixel
    elif (h, w) == (CROP_ROWS[1] - CROP_ROWS[0], CROP_COLS[1] - CROP_COLS[0]):
        to_px = ego_to_crop_pixel
    else:
        return rgb
    length, width = ego_size_m
    quad = to_px(boxes_corners(np.array([[0.0, 0.0, 0.0, length, width]]))[0], cfg)
    cv2.fillConvexPoly(rgb, np.round(quad * _ONE).astype(np.int32), EGO_RGB, cv2.LINE_8, _SHIFT)
    return rgb
