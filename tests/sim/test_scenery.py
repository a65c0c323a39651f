"""Scenery of any net: buildings fill every block's frontage, clear of every lane; built-in towns keep theirs."""

from __future__ import annotations

import hashlib
import shutil

import cv2
import numpy as np
import pytest

from lbc.sim.roadmap import BUILDING_SETBACK_M, load_roadmap
from lbc.sim.scenery import is_builtin_net
from lbc.sim.towns import resolve_town
from tests.conftest import carla_net

# sha256 of the built-in towns' building rows: their camera checkpoints were trained on this scenery
BUILTIN_BUILDINGS_SHA256 = {"town01": "ef2f78236ac0cd00", "town02": "9276247378e4bdb8"}
RASTER_SLACK_M = 1.0  # the free land is found on a 0.5 m raster


@pytest.fixture(scope="module")
def carla02():
    return load_roadmap(resolve_town(str(carla_net("Town02"))).net_path)


def footprint_points(rows: np.ndarray, inset_m: float = 0.0, step_m: float = 0.5,
                     outline: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Points (N, 2) covering each building (shrunk by ``inset_m``; only its outline if asked) and the row each
    belongs to."""
    pts, owner = [], []
    for i, (x, y, yaw, length, width, _) in enumerate(rows):
        s = np.linspace(-length / 2 + inset_m, length / 2 - inset_m, max(2, int(length / step_m)))
        t = np.linspace(-width / 2 + inset_m, width / 2 - inset_m, max(2, int(width / step_m)))
        ss, tt = (a.ravel() for a in np.meshgrid(s, t))
        if outline:
            edge = (np.abs(ss) == s.max()) | (np.abs(tt) == t.max())
            ss, tt = ss[edge], tt[edge]
        c, n = np.cos(yaw), np.sin(yaw)
        pts.append(np.column_stack([x + ss * c - tt * n, y + ss * n + tt * c]))
        owner.append(np.full(len(ss), i))
    return np.concatenate(pts), np.concatenate(owner)


def clearance_m(points: np.ndarray, net) -> np.ndarray:
    """Per point, the distance to the nearest lane's surface (centre-line distance minus half its width), or
    inf where no lane is within twice the setback."""
    starts, ends, half = [], [], []
    for edge in net.getEdges():
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=np.float64)[:, :2]
            starts.append(shape[:-1])
            ends.append(shape[1:])
            half.append(np.full(len(shape) - 1, lane.getWidth() / 2))
    a, b, half = np.concatenate(starts), np.concatenate(ends), np.concatenate(half)
    out = np.full(len(points), np.inf)
    order = np.lexsort(points.T[::-1])  # spatially sorted chunks meet few segments
    reach = half.max() + 2 * BUILDING_SETBACK_M  # farther segments cannot hold a chunk's minimum below the setback
    for chunk in np.array_split(order, max(1, len(order) // 500)):
        lo, hi = points[chunk].min(axis=0) - reach, points[chunk].max(axis=0) + reach
        seg = ((np.maximum(a, b) >= lo) & (np.minimum(a, b) <= hi)).all(axis=1)
        if not seg.any():
            continue
        sa, sb = a[seg], b[seg]
        p, ab = points[chunk, None, :], sb - sa
        t = np.clip(((p - sa) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
        out[chunk] = (np.linalg.norm(p - (sa + t[..., None] * ab), axis=-1) - half[seg]).min(axis=1)
    return out


def test_builtin_towns_keep_their_scenery():
    for town, digest in BUILTIN_BUILDINGS_SHA256.items():
        net = resolve_town(town).net_path
        assert is_builtin_net(net)
        assert hashlib.sha256(load_roadmap(net).buildings.tobytes()).hexdigest()[:16] == digest, town


def test_a_copy_of_a_builtin_net_is_any_net(tmp_path):
    copy = tmp_path / "town02.net.xml"
    shutil.copy(resolve_town("town02").net_path, copy)
    assert not is_builtin_net(copy)
    assert not is_builtin_net(carla_net("Town02"))


def test_buildings_stand_clear_of_every_lane_and_junction(carla02):
    pts, _ = footprint_points(carla02.buildings, step_m=1.0, outline=True)  # a lane would cross an outline
    assert clearance_m(pts, carla02.net).min() >= BUILDING_SETBACK_M - RASTER_SLACK_M
    for node in carla02.net.getNodes():
        shape = np.asarray(node.getShape(), dtype=np.float32)[:, :2]
        if len(shape) < 3:
            continue
        near = pts[((pts >= shape.min(axis=0)) & (pts <= shape.max(axis=0))).all(axis=1)]
        assert all(cv2.pointPolygonTest(shape, (float(x), float(y)), False) < 0 for x, y in near)


def test_buildings_do_not_overlap_each_other(carla02):
    rows = carla02.buildings
    pts, owner = footprint_points(rows, inset_m=0.05, step_m=1.0)
    for j, (x, y, yaw, length, width, _) in enumerate(rows):
        c, s = np.cos(yaw), np.sin(yaw)
        local_x = (pts[:, 0] - x) * c + (pts[:, 1] - y) * s
        local_y = -(pts[:, 0] - x) * s + (pts[:, 1] - y) * c
        inside = (np.abs(local_x) < length / 2) & (np.abs(local_y) < width / 2)
        assert np.all(owner[inside] == j)


def test_buildings_line_the_roads_of_any_net(carla02):
    """Along nearly every driving lane, a building stands within a block's frontage depth on some side."""
    lane_pts = np.concatenate([np.asarray(l.getShape(), dtype=np.float64)[:, :2] for e in carla02.car_edges
                               for l in e.getLanes() if l.allows("passenger")])
    dense = np.concatenate([a + np.linspace(0, 1, 8, endpoint=False)[:, None] * (b - a)
                            for a, b in zip(lane_pts[:-1], lane_pts[1:]) if np.hypot(*(b - a)) < 60])
    centres = carla02.buildings[:, :2]
    nearest = np.sqrt(((dense[:, None] - centres[None]) ** 2).sum(-1)).min(axis=1)
    assert len(carla02.buildings) >= 120
    assert np.mean(nearest < 20.0) > 0.95
