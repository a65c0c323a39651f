"""World objects of the camera: vehicles, pedestrians, signals and buildings as mesh instances.

One vectorised pass per frame: gather every object's pose/size/colour, cull them to the view
wedge, instance the joined mesh library into camera coordinates, keep faces facing the camera.
``key`` (object distance) orders objects far-to-near; ``sub`` orders the parts of one object.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np

from lbc.sensors.camera_meshes import Faces, Mesh, box, instance, upright_quad
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED, SIGNAL_YELLOW, WorldSnapshot

ACTOR_VIEW_M = 90.0  # vehicles, pedestrians and signals farther than this are not drawn
BUILDING_VIEW_M = 150.0
DECAL_KEY = 1e9  # ground decals (wet reflections) are drawn before every object

VEHICLE_PALETTE = np.array([(200, 202, 206), (28, 28, 32), (232, 232, 230), (150, 22, 24), (28, 58, 140),
                            (92, 96, 102), (32, 84, 52), (206, 164, 36), (112, 64, 34), (120, 150, 190)], float)
SHIRT_PALETTE = np.array([(180, 40, 40), (40, 70, 160), (220, 220, 210), (60, 60, 60), (200, 150, 40),
                          (50, 130, 70), (150, 60, 140), (230, 120, 40)], float)
BUILDING_PALETTE = np.array([(188, 168, 140), (150, 88, 72), (172, 172, 168), (208, 198, 178), (122, 112, 102),
                             (164, 142, 120), (186, 180, 196), (140, 150, 160)], float)
CHASSIS_RGB, GLASS_RGB, TAIL_RGB, HEAD_LAMP_RGB = (24, 24, 26), (44, 54, 66), (200, 24, 18), (215, 215, 200)
TROUSERS_RGB, SKIN_RGB = (44, 44, 62), (204, 162, 132)
POLE_RGB, HOUSING_RGB = (70, 72, 76), (34, 36, 34)
LAMP_LIT_RGB = {SIGNAL_RED: (255, 36, 24), SIGNAL_YELLOW: (255, 196, 24), SIGNAL_GREEN: (36, 255, 96)}
LAMP_OFF_RGB = {SIGNAL_RED: (62, 22, 20), SIGNAL_YELLOW: (62, 52, 18), SIGNAL_GREEN: (18, 52, 28)}
STREAK_ROAD_RGB = np.array([40.0, 40.0, 42.0])  # wet asphalt that lamp reflections are mixed into

CAR_HEIGHT_M = 1.5
PEDESTRIAN_HEIGHT_M = 1.8
MIN_PEDESTRIAN_WIDTH_M = 0.4
POLE_PAST_STOP_M = 2.0  # the signal pole stands this far past the stop line ...
POLE_BEYOND_KERB_M = 0.6  # ... and this far outside the kerb on the right of the approach
HEAD_BOTTOM_M, HEAD_TOP_M = 3.0, 4.8
HEAD_WIDTH_M, HEAD_DEPTH_M = 0.8, 0.4
LAMP_HALF_M = 0.22  # lamps are at least this big ...
LAMP_MIN_PX = 3.2  # ... and grow with distance so the lit one stays about this many pixels wide ...
LAMP_MAX_HALF_M = 0.36  # ... up to this half-size
LAMP_Z_M = {SIGNAL_RED: 4.35, SIGNAL_YELLOW: 3.9, SIGNAL_GREEN: 3.45}

BUILDING, CAR, PEDESTRIAN, SIGNAL = 0, 1, 2, 3
_LAMP_CODES = (SIGNAL_RED, SIGNAL_YELLOW, SIGNAL_GREEN)
MESHES = Mesh.library([
    Mesh.join([box(-0.5, 0.5, -0.5, 0.5, 0.0, 1.0, (0, 0, 0), 0, top=False, paint=True)], BUILDING),
    Mesh.join([  # x, y in units of the vehicle's length, width
        box(-0.45, 0.45, -0.46, 0.46, 0.0, 0.36, CHASSIS_RGB, 0, top=False),
        box(-0.5, 0.5, -0.5, 0.5, 0.32, 0.95, (0, 0, 0), 1, paint=True),
        box(-0.33, 0.17, -0.43, 0.43, 0.95, CAR_HEIGHT_M, GLASS_RGB, 2),
        *(upright_quad(-0.505, y0, y1, 0.62, 0.82, -1.0, TAIL_RGB, 3, emissive=True)
          for y0, y1 in ((0.2, 0.42), (-0.42, -0.2))),
        *(upright_quad(0.505, y0, y1, 0.62, 0.82, 1.0, HEAD_LAMP_RGB, 3) for y0, y1 in ((0.2, 0.42), (-0.42, -0.2))),
    ], CAR),
    Mesh.join([  # a billboard turned to the camera (local x towards it); y in units of width
        upright_quad(0.0, -0.4, 0.4, 0.0, 0.86, 1.0, TROUSERS_RGB, 0, always=True),
        upright_quad(0.0, -0.5, 0.5, 0.86, 1.52, 1.0, (0, 0, 0), 1, always=True, paint=True),
        upright_quad(0.0, -0.22, 0.22, 1.52, PEDESTRIAN_HEIGHT_M, 1.0, SKIN_RGB, 2, always=True),
    ], PEDESTRIAN),
    Mesh.join([  # local x = direction of travel of the approach; lamps face -x
        box(-0.08, 0.08, -0.08, 0.08, 0.0, HEAD_TOP_M, POLE_RGB, 0, top=False),
        box(-HEAD_DEPTH_M / 2, HEAD_DEPTH_M / 2, -HEAD_WIDTH_M / 2, HEAD_WIDTH_M / 2, HEAD_BOTTOM_M, HEAD_TOP_M,
            HOUSING_RGB, 1, bottom=True),
        *(upright_quad(-HEAD_DEPTH_M / 2 - 0.02, -LAMP_HALF_M, LAMP_HALF_M, LAMP_Z_M[c] - LAMP_HALF_M,
                       LAMP_Z_M[c] + LAMP_HALF_M, -1.0, LAMP_OFF_RGB[c], 2) for c in _LAMP_CODES),
    ], SIGNAL),
])
_LAMP_CODE = np.full(len(MESHES.sub), -1)
_LAMP_CODE[-3:] = _LAMP_CODES
_LIT = np.array([LAMP_LIT_RGB[c] for c in _LAMP_CODES], float)


@dataclass(frozen=True)
class View:
    """The camera for scene building: world pose and the world -> camera transform."""

    cam_xyz: np.ndarray  # (3,) world
    yaw_rad: float
    tan_half_fov: float  # horizontal
    f_px: float
    a: np.ndarray  # (3, 3): camera = a @ world + b
    b: np.ndarray  # (3,)


def _cull(view: View, xy: np.ndarray, radius_m: np.ndarray, max_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(indices, distances) of objects (centre, bounding radius) that may be in the view wedge."""
    d = xy - view.cam_xyz[:2]
    c, s = math.cos(view.yaw_rad), math.sin(view.yaw_rad)
    ahead = d[:, 0] * c + d[:, 1] * s
    side = -d[:, 0] * s + d[:, 1] * c
    dist2 = ahead * ahead + side * side
    ok = (ahead > -radius_m) & (np.abs(side) < ahead * view.tan_half_fov + radius_m * (1 + view.tan_half_fov))
    ok &= dist2 < (max_m + radius_m) ** 2
    idx = np.flatnonzero(ok)
    return idx, np.sqrt(dist2[idx])


def _stable_palette_index(ids: tuple[str, ...], n_rows: int, n: int) -> np.ndarray:
    if ids and len(ids) == n_rows:
        return np.array([zlib.crc32(i.encode()) % n for i in ids], np.int64)
    return np.arange(n_rows) * 7 % n


@dataclass(frozen=True)
class StaticScene:
    """Per-town instance rows that never change: buildings (x, y, yaw, scale xyz, colour)."""

    xy: np.ndarray
    yaw: np.ndarray
    scale: np.ndarray
    paint: np.ndarray
    radius_m: np.ndarray

    @staticmethod
    def from_buildings(rows: np.ndarray) -> "StaticScene":
        rows = np.asarray(rows, dtype=np.float64).reshape(-1, 6)
        pick = np.array([zlib.crc32(f"{x:.1f},{y:.1f}".encode()) for x, y in rows[:, :2]], np.int64)
        tint = 0.9 + 0.2 * ((pick // 7) % 5) / 4.0
        paint = np.clip(BUILDING_PALETTE[pick % len(BUILDING_PALETTE)] * tint[:, None], 0, 255)
        return StaticScene(rows[:, :2].copy(), rows[:, 2].copy(), rows[:, 3:6].copy(), paint,
                           0.5 * np.hypot(rows[:, 3], rows[:, 4]))


def signal_poles(signals: np.ndarray, kerb_offset_m: np.ndarray) -> np.ndarray:
    """World (x, y) of the pole of each signal row: past the stop line, outside the right kerb."""
    c, s = np.cos(signals[:, 2]), np.sin(signals[:, 2])
    off = kerb_offset_m + POLE_BEYOND_KERB_M
    return signals[:, :2] + np.column_stack([POLE_PAST_STOP_M * c + off * s, POLE_PAST_STOP_M * s - off * c])


def scene_faces(snapshot: WorldSnapshot, static: StaticScene, pole_xy: np.ndarray, view: View,
                wetness: float) -> Faces:
    """All camera-facing faces of the snapshot's objects (+ wet lamp reflections) in camera coordinates."""
    veh, ped, sig = snapshot.vehicles, snapshot.pedestrians, snapshot.signals
    nv, npd, ns, nb = len(veh), len(ped), len(sig), len(static.xy)
    kind = np.concatenate([np.full(nb, BUILDING), np.full(nv, CAR), np.full(npd, PEDESTRIAN), np.full(ns, SIGNAL)])
    xy = np.concatenate([static.xy, veh[:, :2], ped[:, :2], pole_xy])
    radius = np.concatenate([static.radius_m, 0.5 * np.hypot(veh[:, 3], veh[:, 4]), np.full(npd + ns, 0.6)])
    max_m = np.where(kind == BUILDING, BUILDING_VIEW_M, ACTOR_VIEW_M)
    sel, dist = _cull(view, xy, radius, max_m)
    kind, xy = kind[sel], xy[sel]

    ped_scale = np.column_stack([np.ones(npd), np.maximum(ped[:, 4], MIN_PEDESTRIAN_WIDTH_M), np.ones(npd)])
    scale = np.concatenate([static.scale, np.column_stack([veh[:, 3:5], np.ones(nv)]), ped_scale,
                            np.ones((ns, 3))])[sel]
    yaw = np.concatenate([static.yaw, veh[:, 2], np.zeros(npd), sig[:, 2]])[sel]
    is_ped = kind == PEDESTRIAN
    yaw[is_ped] = np.arctan2(view.cam_xyz[1] - xy[is_ped, 1], view.cam_xyz[0] - xy[is_ped, 0])
    paint = np.concatenate([static.paint,
                            VEHICLE_PALETTE[_stable_palette_index(snapshot.vehicle_ids, nv, len(VEHICLE_PALETTE))],
                            SHIRT_PALETTE[np.arange(npd) * 5 % len(SHIRT_PALETTE)], np.zeros((ns, 3))])[sel]
    faces = instance(MESHES, kind, xy, yaw, scale, paint, dist, view.a, view.b)
    return _light_lamps(faces, sel, nb + nv + npd, sig, view, wetness)


def _light_lamps(faces: Faces, sel: np.ndarray, first_signal: int, signals: np.ndarray, view: View,
                 wetness: float) -> Faces:
    """Colour the signal lamps by state, enlarge far ones, add their wet-road reflections."""
    code = _LAMP_CODE[faces.face]
    lamp = np.flatnonzero(code >= 0)
    if len(lamp) == 0:
        return faces
    state = signals[sel[faces.instance[lamp]] - first_signal, 3].astype(np.int64)
    lit = code[lamp] == state
    faces.albedo[lamp[lit]] = _LIT[code[lamp[lit]]]
    faces.emissive[lamp[lit]] = True
    grow = np.clip(LAMP_MIN_PX / 2 * np.maximum(faces.key[lamp], 1.0) / view.f_px / LAMP_HALF_M, 1.0,
                   LAMP_MAX_HALF_M / LAMP_HALF_M)
    centre = faces.verts[lamp].mean(axis=1, keepdims=True)
    faces.verts[lamp] = centre + (faces.verts[lamp] - centre) * grow[:, None, None]
    if wetness <= 0 or not lit.any():
        return faces
    lamp_world = (centre[lit, 0] - view.b) @ view.a  # a is orthonormal: world = a.T (cam - b)
    return Faces.concat([faces, _lamp_streaks(lamp_world, faces.albedo[lamp[lit]], wetness, view)])


def _lamp_streaks(lamp_xyz: np.ndarray, rgb: np.ndarray, wetness: float, view: View) -> Faces:
    """Reflections of lamps (L, 3) on the wet road: thin strips around the mirror bounce point."""
    cam = view.cam_xyz[:2]
    bounce = cam + (lamp_xyz[:, :2] - cam) * (view.cam_xyz[2] / (view.cam_xyz[2] + lamp_xyz[:, 2:3]))
    to_cam = cam - bounce
    dist = np.linalg.norm(to_cam, axis=1, keepdims=True).clip(1e-6)
    along = to_cam / dist
    side = np.column_stack([-along[:, 1], along[:, 0]]) * 0.08
    p, q = bounce - along * dist * 0.18, bounce + along * dist * 0.22
    z = np.full((len(p), 1), 0.02)
    world = np.stack([np.hstack([p - side, z]), np.hstack([q - side, z]), np.hstack([q + side, z]),
                      np.hstack([p + side, z])], axis=1)
    n = len(p)
    albedo = STREAK_ROAD_RGB + (rgb - STREAK_ROAD_RGB) * (0.2 + 0.25 * wetness)
    return Faces(world @ view.a.T + view.b, np.zeros((n, 3)), albedo, np.ones(n, bool), np.full(n, DECAL_KEY),
                 np.zeros(n, np.int64), np.full(n, -1), np.full(n, -1))
