"""Buildings of any net: footprints along the frontage of every block, in the free land a setback
away from every lane, junction, crossing and walking area of the net.

The free land is rasterised once; each block's frontage (the setback line) is simplified to straight
runs, and rectangles are laid along each run facing the road, as deep as the block allows, never
overlapping each other. The built-in towns keep the grid scenery their camera checkpoints were
trained on (:func:`is_builtin_net`).
"""

from __future__ import annotations

import math
import zlib
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np

from lbc.sim.towns import BUILTIN_TOWNS, cache_dir, resolve_town

if TYPE_CHECKING:
    import sumolib

SCENERY_PX_PER_M = 2.0  # resolution of the free-land raster
FRONTAGE_TOLERANCE_M = 1.0  # frontage lines are simplified to straight runs within this distance
MIN_FRONTAGE_M = 6.0  # shorter runs carry no building
FRONTAGE_M = (8.0, 16.0)  # range of a building's length along its run ...
DEPTH_M = (9.0, 14.0)  # ... of its depth into the block ...
MIN_DEPTH_M = 5.0  # ... at least this deep where the block is narrower ...
HEIGHT_M = (6.0, 22.0)  # ... and of its height
GAP_M = 1.0  # free space between neighbouring buildings
SLIDE_M = 2.0  # a building that does not fit slides this far along its run and tries again
SAMPLE_M = 0.5  # a footprint fits when its points on this grid all lie in free land
RASTER_MARGIN_M = 12.0  # the raster reaches this far past the deepest building behind the net's boundary


def is_builtin_net(net_path: Path) -> bool:
    """Whether ``net_path`` is the net :func:`~lbc.sim.towns.resolve_town` builds for a built-in town."""
    path = Path(net_path).resolve()
    if path.parent != cache_dir().resolve():
        return False
    return any(path.name.startswith(f"{name}-") and path == resolve_town(name).net_path.resolve()
               for name in BUILTIN_TOWNS)


class _Raster:
    """World metres <-> pixels of a raster over the net's bounds plus a margin (row 0 at max y)."""

    def __init__(self, bounds_m: tuple[float, float, float, float], margin_m: float):
        xmin, ymin, xmax, ymax = bounds_m
        self.x0_m, self.y1_m = xmin - margin_m, ymax + margin_m
        self.hw = (int(math.ceil((ymax - ymin + 2 * margin_m) * SCENERY_PX_PER_M)),
                   int(math.ceil((xmax - xmin + 2 * margin_m) * SCENERY_PX_PER_M)))

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64)
        return np.stack([(xy[..., 0] - self.x0_m) * SCENERY_PX_PER_M, (self.y1_m - xy[..., 1]) * SCENERY_PX_PER_M], -1)

    def to_world(self, px: np.ndarray) -> np.ndarray:
        px = np.asarray(px, dtype=np.float64)
        return np.stack([self.x0_m + px[..., 0] / SCENERY_PX_PER_M, self.y1_m - px[..., 1] / SCENERY_PX_PER_M], -1)

    def lookup(self, mask: np.ndarray, xy: np.ndarray) -> np.ndarray:
        cr = np.floor(self.to_px(xy)).astype(np.int64)
        h, w = mask.shape
        inside = (cr[..., 0] >= 0) & (cr[..., 0] < w) & (cr[..., 1] >= 0) & (cr[..., 1] < h)
        out = np.zeros(cr.shape[:-1], dtype=mask.dtype)
        out[inside] = mask[cr[inside][:, 1], cr[inside][:, 0]]
        return out


def _occupied(net: "sumolib.net.Net", raster: _Raster) -> np.ndarray:
    """uint8 mask of every lane (any class, internal ones included), crossing, walking area and junction."""
    mask = np.zeros(raster.hw, np.uint8)
    shift = 2  # fixed-point bits

    def px(shape) -> np.ndarray:
        return np.round(raster.to_px(np.asarray(shape, dtype=np.float64)[:, :2]) * (1 << shift)).astype(np.int32)

    for edge in net.getEdges():
        for lane in edge.getLanes():
            shape = lane.getShape()
            if len(shape) < 2:
                continue
            if edge.getFunction() == "walkingarea" and len(shape) >= 3:
                cv2.fillPoly(mask, [px(shape)], 1, cv2.LINE_8, shift)
            thickness = max(1, int(math.ceil(lane.getWidth() * SCENERY_PX_PER_M)))
            cv2.polylines(mask, [px(shape)], False, 1, thickness, cv2.LINE_8, shift)
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            cv2.fillPoly(mask, [px(shape)], 1, cv2.LINE_8, shift)
    return mask


def _pick(key: str, lo_hi: tuple[float, float]) -> float:
    """A value in ``lo_hi`` fixed by ``key`` (stable across runs and platforms)."""
    return lo_hi[0] + (lo_hi[1] - lo_hi[0]) * (zlib.crc32(key.encode()) / 2**32)


def _footprint_points(centre: np.ndarray, along: np.ndarray, inward: np.ndarray, length_m: float,
                      depth_m: float) -> np.ndarray:
    """Points (N, 2) covering a rectangle (its edges included) on a SAMPLE_M grid."""
    s = np.linspace(-length_m / 2, length_m / 2, max(2, int(length_m / SAMPLE_M) + 1))
    t = np.linspace(-depth_m / 2, depth_m / 2, max(2, int(depth_m / SAMPLE_M) + 1))
    ss, tt = np.meshgrid(s, t)
    return centre + ss.reshape(-1, 1) * along + tt.reshape(-1, 1) * inward


def _runs(free: np.ndarray, dist_px: np.ndarray, setback_m: float, raster: _Raster):
    """Straight frontage runs (start, end, inward unit normal) in world metres, along the setback line."""
    contours, _ = cv2.findContours(free, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
    for contour in contours:
        poly = cv2.approxPolyDP(contour, FRONTAGE_TOLERANCE_M * SCENERY_PX_PER_M, True).reshape(-1, 2)
        if len(poly) < 2:
            continue
        pts = raster.to_world(poly + 0.5)
        for a, b in zip(pts, np.roll(pts, -1, axis=0)):
            length = float(np.hypot(*(b - a)))
            if length < MIN_FRONTAGE_M:
                continue
            along = (b - a) / length
            normal = np.array([-along[1], along[0]])
            mid = (a + b) / 2
            probe = np.stack([mid, mid + normal, mid - normal])
            mid_m, left_m, right_m = raster.lookup(dist_px, probe) / SCENERY_PX_PER_M
            if mid_m > setback_m + 2 * FRONTAGE_TOLERANCE_M:  # the raster's border, not a road's frontage
                continue
            yield a, b, (normal if left_m >= right_m else -normal)


def frontage_buildings(net: "sumolib.net.Net", bounds_m: tuple[float, float, float, float],
                       setback_m: float) -> np.ndarray:
    """Buildings along every block's frontage: read-only rows (x, y, yaw, length, width, height) in metres;
    length runs along the road (yaw), width into the block."""
    raster = _Raster(bounds_m, setback_m + DEPTH_M[1] + RASTER_MARGIN_M)
    occupied = _occupied(net, raster)
    dist_px = cv2.distanceTransform((1 - occupied).astype(np.uint8), cv2.DIST_L2, 5)
    free = (dist_px >= setback_m * SCENERY_PX_PER_M).astype(np.uint8)
    placed = np.zeros(raster.hw, np.uint8)
    rows = []
    for a, b, inward in _runs(free, dist_px, setback_m, raster):
        run_m = float(np.hypot(*(b - a)))
        along = (b - a) / run_m
        yaw = math.atan2(along[1], along[0])
        s = GAP_M / 2
        while s + MIN_FRONTAGE_M <= run_m:
            key = f"{a[0]:.0f},{a[1]:.0f},{s:.0f}"
            length = min(_pick(key + "l", FRONTAGE_M), run_m - s)
            for depth in (_pick(key + "d", DEPTH_M), MIN_DEPTH_M):
                centre = a + (s + length / 2) * along + (depth / 2 + SAMPLE_M / 2) * inward
                pts = _footprint_points(centre, along, inward, length, depth)
                if raster.lookup(free, pts).all() and not raster.lookup(placed, pts).any():
                    break
            else:
                s += SLIDE_M
                continue
            half_l, half_d = (length + GAP_M) / 2 * along, (depth + GAP_M) / 2 * inward
            rect = raster.to_px(np.stack([centre - half_l - half_d, centre + half_l - half_d,
                                          centre + half_l + half_d, centre - half_l + half_d]))
            cv2.fillConvexPoly(placed, np.round(rect).astype(np.int32), 1)
            rows.append((centre[0], centre[1], yaw, length, depth, _pick(key + "h", HEIGHT_M)))
            s += length + GAP_M
    out = np.array(rows, dtype=np.float64).reshape(-1, 6)
    out.flags.writeable = False
    return out
