"""World objects of the camera: vehicles, pedestrians, signals and buildings as mesh instances.

Buildings and signals are static: their faces are placed once (:class:`StaticFaces`) and only
culled per frame. Vehicles and pedestrians are culled to the view wedge and instanced in one
vectorised pass per frame; only faces facing the camera are kept.
``key`` (object distance) orders objects far-to-near; ``sub`` orders the parts of one object.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np

from lbc.sensors.camera_labels import GREEN_LIGHT, OTHER, RED_LIGHT, VEHICLE
from lbc.sensors.camera_labels import PEDESTRIAN as PEDESTRIAN_CLASS
from lbc.sensors.camera_meshes import Faces, Mesh, box, instance, upright_quad
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED, SIGNAL_YELLOW, WorldSnapshot

ACTOR_VIEW_M = 70.0  # vehicles, pedestrians and signals farther than this are not drawn
BUILDING_VIEW_M = 80.0
FADE_M = 25.0  # objects dissolve into the haze over this last stretch before their view limit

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

CAR_HEIGHT_M = 1.5
PEDESTRIAN_HEIGHT_M = 1.8
MIN_PEDESTRIAN_WIDTH_M = 0.4
# The signal pole stands on the far side of the junction (far-side signals), 0.6 m outside the line of the
# approach's right kerb, just past the drivable area that line crosses (the crossing road), or
# FAR_SIDE_DEFAULT_M past the stop line where it crosses none. A pole 2 m past the line (the near-side corner)
# left the head outside the 90-degree camera's view whenever the car stood at the line, so the camera agent
# could not see its own light turn green (docs/RESULTS.md).
POLE_BEYOND_KERB_M = 0.6
FAR_SIDE_DEFAULT_M = 8.0
FAR_SIDE_MAX_M = 30.0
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


_KIND_CLASS = np.array([OTHER, VEHICLE, PEDESTRIAN_CLASS, OTHER], np.uint8)  # BUILDING, CAR, PEDESTRIAN, SIGNAL


def face_classes(faces: Faces) -> np.ndarray:
    """(F,) uint8 semantic class of each face (``lbc.sensors.camera_labels``): its object's, a lit lamp's colour."""
    classes = _KIND_CLASS[MESHES.kind[faces.face]]
    code = _LAMP_CODE[faces.face]
    lit = (code >= 0) & faces.emissive
    classes[lit] = np.where(code[lit] == SIGNAL_GREEN, GREEN_LIGHT, RED_LIGHT)
    return classes


@dataclass(frozen=True)
class View:
    """The camera as the scene builders see it (world frame)."""

    cam_xyz: np.ndarray  # (3,)
    yaw_rad: float
    tan_half_fov: float  # horizontal
    f_px: float


def _cull(view: View, xy: np.ndarray, radius_m: np.ndarray | float, max_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(indices, distances) of objects (centre, bounding radius) that may be in the view wedge."""
    c, s = math.cos(view.yaw_rad), math.sin(view.yaw_rad)
    ahead, side = np.array([[c, s], [-s, c]]) @ (xy - view.cam_xyz[:2]).T  # camera-aligned, contiguous rows
    dist2 = ahead * ahead + side * side
    ok = ahead > -radius_m
    ok &= np.abs(side) < ahead * view.tan_half_fov + radius_m * (1 + view.tan_half_fov)
    ok &= dist2 < (max_m + radius_m) ** 2
    idx = np.flatnonzero(ok)
    return idx, np.sqrt(dist2[idx])


def _fade(dist_m: np.ndarray, view_m: float) -> np.ndarray:
    return np.maximum(np.minimum((view_m - dist_m) * (1.0 / FADE_M), 1.0), 0.0)


def _stable_palette_index(ids: tuple[str, ...], n_rows: int, n: int) -> np.ndarray:
    if ids and len(ids) == n_rows:
        return np.array([zlib.crc32(i.encode()) % n for i in ids], np.int64)
    return np.arange(n_rows) * 7 % n


@dataclass(frozen=True)
class StaticFaces:
    """Faces of static objects of one kind (buildings, or signals), world frame, placed once."""

    verts: np.ndarray  # (O, K, 4, 3)
    normal: np.ndarray  # (O, K, 3)
    plane: np.ndarray  # (O, K) normal . first vertex: the face is seen from points p with normal . p > plane
    albedo: np.ndarray  # (O, K, 3)
    emissive: np.ndarray  # (K,)
    sub: np.ndarray  # (K,)
    face: np.ndarray  # (K,) face index in MESHES
    centre_xy: np.ndarray  # (O, 2)
    radius_m: np.ndarray  # (O,)
    view_m: float

    @staticmethod
    def build(kind: int, pose: np.ndarray, scale_xyz: np.ndarray, paint: np.ndarray, radius_m: np.ndarray,
              view_m: float) -> "StaticFaces":
        assert not MESHES.always[MESHES.kind == kind].any(), "static meshes have no billboards"
        n, k = len(pose), int(np.sum(MESHES.kind == kind))
        f = instance(MESHES, np.full(n, kind), pose[:, :2], np.cos(pose[:, 2]), np.sin(pose[:, 2]), scale_xyz, paint,
                     np.zeros(n), None)
        verts, normal = f.verts.reshape(n, k, 4, 3), f.normal.reshape(n, k, 3)
        return StaticFaces(verts, normal, (normal * verts[:, :, 0]).sum(-1), f.albedo.reshape(n, k, 3),
                           f.emissive[:k].copy(), f.sub[:k].copy(), f.face[:k].copy(), pose[:, :2].copy(),
                           np.asarray(radius_m, float), view_m)

    def faces(self, view: View) -> Faces:
        """Faces that may be seen from the view (object culled to the view wedge, face turned to the camera)."""
        sel, dist = _cull(view, self.centre_xy, self.radius_m, self.view_m)
        k_count = len(self.sub)
        facing = self.normal[sel] @ view.cam_xyz > self.plane[sel]
        flat = np.flatnonzero(facing)
        o, k = np.divmod(flat, k_count)
        owner, d = sel[o], dist[o]
        return Faces(self.verts[owner, k], self.normal[owner, k], self.albedo[owner, k], self.emissive[k],
                     d, self.sub[k], owner, self.face[k], _fade(d, self.view_m))


def building_faces(rows: np.ndarray) -> StaticFaces:
    """The buildings of a road map (rows x, y, yaw, length, width, height) with colours from their position."""
    rows = np.asarray(rows, dtype=np.float64).reshape(-1, 6)
    pick = np.array([zlib.crc32(f"{x:.1f},{y:.1f}".encode()) for x, y in rows[:, :2]], np.int64)
    tint = 0.9 + 0.2 * ((pick // 7) % 5) / 4.0
    paint = np.clip(BUILDING_PALETTE[pick % len(BUILDING_PALETTE)] * tint[:, None], 0, 255)
    return StaticFaces.build(BUILDING, rows[:, :3], rows[:, 3:6], paint, 0.5 * np.hypot(rows[:, 3], rows[:, 4]),
                             BUILDING_VIEW_M)


def signal_poles(signals: np.ndarray, kerb_offset_m: np.ndarray, past_stop_m: np.ndarray) -> np.ndarray:
    """World (x, y) of the pole of each signal row: ``past_stop_m`` beyond the stop line, outside the right kerb."""
    c, s = np.cos(signals[:, 2]), np.sin(signals[:, 2])
    off = kerb_offset_m + POLE_BEYOND_KERB_M
    return signals[:, :2] + np.column_stack([past_stop_m * c + off * s, past_stop_m * s - off * c])


def far_side_m(drivable_along_pole_line: np.ndarray, s_m: np.ndarray) -> float:
    """Distance past the stop line of the far-side pole, from drivability sampled at ``s_m`` along the pole's
    line (``POLE_BEYOND_KERB_M`` outside the right kerb): just past the first drivable stretch, else the default."""
    hit = np.flatnonzero(drivable_along_pole_line)
    if len(hit) == 0:
        return FAR_SIDE_DEFAULT_M
    after = np.flatnonzero(~drivable_along_pole_line[hit[0]:])
    return float(s_m[hit[0] + after[0]]) + 0.5 if len(after) else FAR_SIDE_DEFAULT_M


def signal_faces(poles: np.ndarray, signals: np.ndarray) -> StaticFaces:
    """Poles, heads and (unlit) lamps of signal rows (x, y, yaw, state) at ``poles``, facing their approach."""
    n = len(signals)
    return StaticFaces.build(SIGNAL, np.column_stack([poles, signals[:, 2]]), np.ones((n, 3)), np.zeros((n, 3)),
                             np.full(n, 0.6), ACTOR_VIEW_M)


@dataclass(frozen=True)
class LitLamps:
    """The lit lamps among a frame's visible signal faces (the sources of wet-road reflections)."""

    xyz: np.ndarray  # (L, 3) world centres
    rgb: np.ndarray  # (L, 3) lit colours
    dist_m: np.ndarray  # (L,) camera distance of their signal


def lit_signal_faces(sf: StaticFaces, states: np.ndarray, view: View) -> tuple[Faces, LitLamps]:
    """Visible signal faces with the lamp of each signal's state lit (far lamps enlarged), and those lamps."""
    faces = sf.faces(view)
    code = _LAMP_CODE[faces.face]
    lamp = np.flatnonzero(code >= 0)
    lit = code[lamp] == states[faces.instance[lamp]].astype(np.int64)
    on = lamp[lit]
    faces.albedo[on] = _LIT[code[on]]
    faces.emissive[on] = True
    grow = np.clip(LAMP_MIN_PX / 2 * np.maximum(faces.key[lamp], 1.0) / view.f_px / LAMP_HALF_M, 1.0,
                   LAMP_MAX_HALF_M / LAMP_HALF_M)
    centre = faces.verts[lamp].mean(axis=1, keepdims=True)
    faces.verts[lamp] = centre + (faces.verts[lamp] - centre) * grow[:, None, None]
    return faces, LitLamps(centre[lit, 0], faces.albedo[on].copy(), faces.key[on].copy())


_PALETTE_CACHE: dict[tuple, np.ndarray] = {}


def _paints(ids: tuple[str, ...], nv: int, npd: int) -> np.ndarray:
    """Colours of (vehicles, pedestrians) rows: per vehicle id when given, else per row (cached)."""
    key = (ids if ids and len(ids) == nv else nv, npd)
    out = _PALETTE_CACHE.get(key)
    if out is None:
        if len(_PALETTE_CACHE) > 64:
            _PALETTE_CACHE.clear()
        out = np.concatenate([VEHICLE_PALETTE[_stable_palette_index(ids, nv, len(VEHICLE_PALETTE))],
                              SHIRT_PALETTE[np.arange(npd) * 5 % len(SHIRT_PALETTE)]])
        _PALETTE_CACHE[key] = out
    return out


def actor_faces(snapshot: WorldSnapshot, view: View) -> Faces:
    """Faces of vehicles and pedestrians (camera-facing billboards), instanced in one pass."""
    veh, ped = snapshot.vehicles, snapshot.pedestrians
    nv, npd = len(veh), len(ped)
    xy = np.concatenate([veh[:, :2], ped[:, :2]])
    radius = np.concatenate([0.5 * (veh[:, 3] + veh[:, 4]), np.full(npd, 0.6)])  # >= half the diagonal
    sel, dist = _cull(view, xy, radius, ACTOR_VIEW_M)
    is_ped = sel >= nv
    xy = xy[sel]
    scale = np.ones((len(sel), 3))
    car, walker = sel[~is_ped], sel[is_ped] - nv
    scale[~is_ped, :2] = veh[car, 3:5]
    scale[is_ped, 1] = np.maximum(ped[walker, 4], MIN_PEDESTRIAN_WIDTH_M)
    cos, sin = np.empty(len(sel)), np.empty(len(sel))
    cos[~is_ped], sin[~is_ped] = np.cos(veh[car, 2]), np.sin(veh[car, 2])
    to_cam = view.cam_xyz[:2] - xy[is_ped]  # billboards turn to the camera
    norm = np.sqrt((to_cam * to_cam).sum(1)).clip(1e-6)
    cos[is_ped], sin[is_ped] = to_cam[:, 0] / norm, to_cam[:, 1] / norm
    kind = np.where(is_ped, PEDESTRIAN, CAR)
    return instance(MESHES, kind, xy, cos, sin, scale, _paints(snapshot.vehicle_ids, nv, npd)[sel], dist,
                    view.cam_xyz, _fade(dist, ACTOR_VIEW_M))
