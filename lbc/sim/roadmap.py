"""Static geometry of a town read once from its SUMO net: road surface, lanes, sidewalks,
crossings, stop lines with their signals, and scenery (buildings) derived from the net."""

from __future__ import annotations

import functools
import math
import zlib
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import sumolib

from lbc.errors import LbcError
from lbc.geometry import extend_polyline_ends
from lbc.sim.scenery import frontage_buildings, is_builtin_net
from lbc.sim.town_defs import CAR_CLASS, CROSSING_SETBACK_M

MASK_PX_PER_M = 4.0  # resolution of the drivable/occupancy masks
BUILDING_SETBACK_M = 3.0  # free margin between sidewalk/road and a building
BUILDING_CELL_M = 14.0  # building footprint grid
BUILDING_REACH_M = 22.0  # buildings only this close to a road (blocks' interiors stay empty)


@dataclass(frozen=True)
class StopLine:
    """Where an incoming car lane meets a signalised junction."""

    lane_id: str
    x_m: float
    y_m: float
    yaw_rad: float  # direction of travel on the approach
    width_m: float
    tls_id: str
    link_indices: tuple[int, ...]  # this lane's links in the signal's state string


def polyline_quads(shape: np.ndarray, width_m: float) -> list[np.ndarray]:
    """Quads (4, 2) covering a polyline buffered by half its width on each side."""
    quads = []
    for (x0, y0), (x1, y1) in zip(shape[:-1], shape[1:]):
        dx, dy = x1 - x0, y1 - y0
        n = math.hypot(dx, dy)
        if n < 1e-6:
            continue
        ox, oy = -dy / n * width_m / 2, dx / n * width_m / 2
        quads.append(np.array([[x0 + ox, y0 + oy], [x1 + ox, y1 + oy], [x1 - ox, y1 - oy], [x0 - ox, y0 - oy]]))
    return quads


def offset_polyline(shape: np.ndarray, offset_m: float) -> np.ndarray:
    """Polyline shifted sideways (positive = left of travel) by ``offset_m``."""
    d = np.gradient(shape, axis=0)
    n = np.linalg.norm(d, axis=1, keepdims=True)
    n[n < 1e-9] = 1.0
    left = np.stack([-d[:, 1], d[:, 0]], axis=1) / n
    return shape + left * offset_m


class RoadMap:
    """Geometry of one net. Build with :func:`load_roadmap` (cached per net path)."""

    def __init__(self, net_path: Path):
        try:
            net = sumolib.net.readNet(str(net_path), withInternal=True, withPedestrianConnections=True)
        except Exception as exc:  # sumolib raises plain exceptions on malformed nets
            raise LbcError(f"cannot read SUMO net {str(net_path)!r}: {exc}") from None
        self.net = net
        self.net_path = Path(net_path)
        self.car_edges = [e for e in net.getEdges() if e.getFunction() == "" and e.allows(CAR_CLASS)]
        if not self.car_edges:
            raise LbcError(f"{str(net_path)!r} has no drivable lanes (no edge allows passenger cars)")
        xmin, ymin, xmax, ymax = net.getBoundary()
        self.bounds_m = (xmin, ymin, xmax, ymax)

        self.road_quads: list[np.ndarray] = []  # drivable surface: car lanes, incl. inside junctions
        self.lane_lines: list[np.ndarray] = []  # lane boundaries (road edges and centre lines)
        self.centre_lines: list[np.ndarray] = []  # boundary between opposite directions
        self.sidewalks: list[np.ndarray] = []
        self.crossings: list[np.ndarray] = []
        self.walking_areas: list[np.ndarray] = []
        self.junctions: list[np.ndarray] = []
        self.drivable_length_m = 0.0
        for edge in net.getEdges():
            fn = edge.getFunction()
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape(), dtype=np.float64)
                if len(shape) < 2:
                    continue
                width = lane.getWidth()
                if fn == "crossing":  # the painted crossing ends at the kerb, where the prepared net's walk begins
                    self.crossings.extend(polyline_quads(extend_polyline_ends(shape, -CROSSING_SETBACK_M), width))
                elif fn == "walkingarea":
                    self.walking_areas.append(shape)
                elif lane.allows(CAR_CLASS):
                    self.road_quads.extend(polyline_quads(shape, width))
                    if fn == "":
                        self.drivable_length_m += lane.getLength()
                        self._add_lane_lines(edge, lane, shape, width)
                elif lane.allows("pedestrian") and fn == "":
                    self.sidewalks.extend(polyline_quads(shape, width))
        for node in net.getNodes():  # every junction's outline, dead ends' included (a car may turn there)
            shape = np.asarray(node.getShape(), dtype=np.float64)
            if len(shape) >= 3:
                self.junctions.append(shape)
        self.has_sidewalks = bool(self.sidewalks or self.walking_areas)
        self.stop_lines = self._stop_lines()
        self._mask_origin = (xmin - BUILDING_REACH_M - 10, ymin - BUILDING_REACH_M - 10)
        w = int((xmax - xmin + 2 * (BUILDING_REACH_M + 10)) * MASK_PX_PER_M)
        h = int((ymax - ymin + 2 * (BUILDING_REACH_M + 10)) * MASK_PX_PER_M)
        self.mask_hw = (h, w)
        self.drivable_mask = self._rasterise(self.road_quads + self.junctions)
        # lanes + crossings, without the walking areas (kerb corners) that tight turns sweep over
        self.carriageway_mask = self._rasterise(self.road_quads + self.crossings) & ~self._rasterise(self.walking_areas)
        self.buildings = (self._derive_buildings() if is_builtin_net(self.net_path)
                          else frontage_buildings(net, self.bounds_m, BUILDING_SETBACK_M))

    def _add_lane_lines(self, edge, lane, shape: np.ndarray, width: float) -> None:
        car_lanes = [l for l in edge.getLanes() if l.allows(CAR_CLASS)]
        right_border = offset_polyline(shape, -width / 2)
        left_border = offset_polyline(shape, width / 2)
        if lane is car_lanes[0]:
            self.lane_lines.append(right_border)
        if lane is car_lanes[-1]:
            (self.centre_lines if self._has_opposite(edge) else self.lane_lines).append(left_border)
        else:
            self.lane_lines.append(left_border)

    @staticmethod
    def _has_opposite(edge) -> bool:
        return any(o.getToNode() == edge.getFromNode() and o.getFunction() == "" for o in edge.getToNode().getOutgoing())

    def _stop_lines(self) -> list[StopLine]:
        by_lane: dict[str, StopLine] = {}
        for edge in self.car_edges:
            for lane in edge.getLanes():
                if not lane.allows(CAR_CLASS):
                    continue
                links = [c for c in lane.getOutgoing() if c.getTLSID()]
                if not links:
                    continue
                shape = np.asarray(lane.getShape())
                (x0, y0), (x1, y1) = shape[-2], shape[-1]
                by_lane[lane.getID()] = StopLine(
                    lane.getID(), float(x1), float(y1), math.atan2(y1 - y0, x1 - x0), lane.getWidth(),
                    links[0].getTLSID(), tuple(sorted({c.getTLLinkIndex() for c in links})))
        return list(by_lane.values())

    def world_to_mask(self, xy: np.ndarray) -> np.ndarray:
        """World metres -> (col, row) pixels of the masks (row 0 at the top = max y)."""
        xy = np.asarray(xy, dtype=np.float64)
        h = self.mask_hw[0]
        col = (xy[..., 0] - self._mask_origin[0]) * MASK_PX_PER_M
        row = h - 1 - (xy[..., 1] - self._mask_origin[1]) * MASK_PX_PER_M
        return np.stack([col, row], axis=-1)

    def _rasterise(self, polygons: list[np.ndarray]) -> np.ndarray:
        mask = np.zeros(self.mask_hw, dtype=np.uint8)
        for polygon in polygons:  # one call each: a multi-polygon fillPoly XORs overlaps
            cv2.fillPoly(mask, [np.round(self.world_to_mask(polygon)).astype(np.int32)], 1)
        return mask.astype(bool)

    def _lookup(self, mask: np.ndarray, xy: np.ndarray) -> np.ndarray:
        cr = np.round(self.world_to_mask(xy)).astype(np.int64)
        h, w = mask.shape
        inside = (cr[..., 0] >= 0) & (cr[..., 0] < w) & (cr[..., 1] >= 0) & (cr[..., 1] < h)
        out = np.zeros(cr.shape[:-1], dtype=bool)
        out[inside] = mask[cr[inside][:, 1], cr[inside][:, 0]]
        return out

    def is_drivable(self, xy: np.ndarray) -> np.ndarray:
        """Whether each world point (N, 2) lies on the car-drivable surface (junction areas included)."""
        return self._lookup(self.drivable_mask, xy)

    def on_carriageway(self, xy: np.ndarray) -> np.ndarray:
        """Whether each world point (N, 2) is on a car lane or a crossing (not a sidewalk or kerb corner)."""
        return self._lookup(self.carriageway_mask, xy)

    def _derive_buildings(self) -> np.ndarray:
        """Buildings fill the free land near roads on a grid: rows (x, y, yaw, length, width, height)."""
        occupied = self._rasterise(self.road_quads + self.junctions + self.sidewalks + self.crossings
                                   + self.walking_areas).astype(np.uint8)
        setback = int(BUILDING_SETBACK_M * MASK_PX_PER_M)
        occupied = cv2.dilate(occupied, np.ones((2 * setback + 1, 2 * setback + 1), np.uint8))
        dist_px = cv2.distanceTransform((1 - occupied).astype(np.uint8), cv2.DIST_L2, 5)
        free = occupied == 0
        # Integral image: a cell is usable when every pixel in it is free.
        integral = cv2.integral(free.astype(np.uint8))
        cell = int(BUILDING_CELL_M * MASK_PX_PER_M)
        rows = []
        h, w = self.mask_hw
        for r0 in range(0, h - cell, cell):
            for c0 in range(0, w - cell, cell):
                total = integral[r0 + cell, c0 + cell] - integral[r0, c0 + cell] - integral[r0 + cell, c0] + integral[r0, c0]
                if total < cell * cell:
                    continue
                rc, cc = r0 + cell // 2, c0 + cell // 2
                if dist_px[rc, cc] > BUILDING_REACH_M * MASK_PX_PER_M:
                    continue
                x = self._mask_origin[0] + cc / MASK_PX_PER_M
                y = self._mask_origin[1] + (h - 1 - rc) / MASK_PX_PER_M
                rnd = zlib.crc32(f"{r0},{c0}".encode()) / 2**32
                height = 6.0 + 16.0 * rnd
                size = BUILDING_CELL_M - 1.0
                rows.append((x, y, 0.0, size, size, height))
        out = np.array(rows, dtype=np.float64).reshape(-1, 6)
        out.flags.writeable = False
        return out


@functools.lru_cache(maxsize=4)
def load_roadmap(net_path: Path) -> RoadMap:
    """The :class:`RoadMap` of a net, parsed once per process."""
    return RoadMap(Path(net_path))
