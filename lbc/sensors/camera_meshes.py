"""Quad meshes of the camera's objects in their local frame, instanced per frame in one numpy pass.

Local frame: x forward, y left, z up, scaled per instance by ``scale_xyz`` (so a unit box
becomes a building, a car template is in units of length/width). Several meshes are joined
into one :class:`Mesh` whose faces carry the ``kind`` of object they belong to; every instance
has a kind and keeps only its kind's faces. A face is visible when its normal points at the
camera; ``always`` faces (camera-facing billboards) skip that test.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

BILLBOARD_SUN_SHARE = 0.5  # a billboard receives this share of the sun's elevation term


@dataclass(frozen=True)
class Mesh:
    """Faces of one or more object kinds: local quads and their fixed material."""

    verts: np.ndarray  # (T, 4, 3)
    normal: np.ndarray  # (T, 3) local outward normals (axis-aligned, so scaling keeps them)
    albedo: np.ndarray  # (T, 3) RGB 0-255 (overridden per instance where ``paint``)
    paint: np.ndarray  # (T,) bool: take the instance colour
    emissive: np.ndarray  # (T,) bool
    sub: np.ndarray  # (T,) draw order inside the object
    always: np.ndarray  # (T,) bool: drawn whatever its normal
    kind: np.ndarray  # (T,) object kind the face belongs to

    @functools.cached_property
    def light_normal(self) -> np.ndarray:
        """Normals for shading: billboards (``always`` faces) get a short upward one, i.e. a share of
        the sun that grows with its elevation, whatever its azimuth."""
        return np.where(self.always[:, None], np.array([0.0, 0.0, BILLBOARD_SUN_SHARE]), self.normal)

    @functools.cached_property
    def facing(self) -> np.ndarray:
        """(6, T): ``[cam_x, cam_y, cam_z, -sx, -sy, -sz] @ facing > 0`` where a face of a scaled
        instance faces a camera given in the instance's (rotated, unscaled) frame: the normal ``n``
        dots ``cam - s * v0`` positively (``v0`` the face's first local vertex)."""
        n, v0 = self.normal, self.verts[:, 0]
        return np.stack([n[:, 0], n[:, 1], n[:, 2], n[:, 0] * v0[:, 0], n[:, 1] * v0[:, 1], n[:, 2] * v0[:, 2]])

    @staticmethod
    def join(parts: list["Mesh"], kind: int = 0) -> "Mesh":
        """One mesh of all parts' faces, all of ``kind``."""
        fields = ("verts", "normal", "albedo", "paint", "emissive", "sub", "always")
        joined = {k: np.concatenate([getattr(p, k) for p in parts]) for k in fields}
        return Mesh(**joined, kind=np.full(len(joined["sub"]), kind))

    @staticmethod
    def library(meshes: list["Mesh"]) -> "Mesh":
        """Meshes of different kinds side by side (kinds kept)."""
        fields = ("verts", "normal", "albedo", "paint", "emissive", "sub", "always", "kind")
        return Mesh(**{k: np.concatenate([getattr(m, k) for m in meshes]) for k in fields})


def _faces(verts: list, normals: list, albedo, sub: int, paint: bool = False, emissive: bool = False,
           always: bool = False) -> Mesh:
    t = len(verts)
    return Mesh(np.array(verts, float).reshape(t, 4, 3), np.array(normals, float).reshape(t, 3),
                np.tile(np.array(albedo, float), (t, 1)), np.full(t, paint), np.full(t, emissive),
                np.full(t, sub), np.full(t, always), np.zeros(t, np.int64))


def box(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float, albedo, sub: int, *,
        top: bool = True, bottom: bool = False, paint: bool = False) -> Mesh:
    """Side faces (+ top/bottom) of an axis-aligned box."""
    v = [[[x1, y1, z0], [x0, y1, z0], [x0, y1, z1], [x1, y1, z1]],  # left (+y)
         [[x0, y1, z0], [x0, y0, z0], [x0, y0, z1], [x0, y1, z1]],  # rear (-x)
         [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]],  # right (-y)
         [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]]]  # front (+x)
    n = [[0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, 0, 0]]
    if top:
        v.append([[x1, y1, z1], [x0, y1, z1], [x0, y0, z1], [x1, y0, z1]])
        n.append([0, 0, 1])
    if bottom:
        v.append([[x1, y1, z0], [x1, y0, z0], [x0, y0, z0], [x0, y1, z0]])
        n.append([0, 0, -1])
    return _faces(v, n, albedo, sub, paint=paint)


def upright_quad(x: float, y0: float, y1: float, z0: float, z1: float, normal_x: float, albedo, sub: int,
                 **kw) -> Mesh:
    """A rectangle in the plane x = const, facing +x (normal_x = 1) or -x."""
    return _faces([[[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]]], [[normal_x, 0, 0]], albedo, sub, **kw)


@dataclass
class Faces:
    """Visible faces in world coordinates with their material."""

    verts: np.ndarray  # (F, 4, 3)
    normal: np.ndarray  # (F, 3) unit normals for shading (billboards: see Mesh.light_normal)
    albedo: np.ndarray  # (F, 3)
    emissive: np.ndarray  # (F,) bool
    key: np.ndarray  # (F,) painter key: larger is drawn first
    sub: np.ndarray  # (F,) order of the parts of one object
    instance: np.ndarray  # (F,) index of the instance (-1: none)
    face: np.ndarray  # (F,) index of the face in its mesh (-1: none)
    fade: np.ndarray  # (F,) 1 = seen through the haze as usual .. 0 = lost in it (objects at the view limit)

    FIELDS = ("verts", "normal", "albedo", "emissive", "key", "sub", "instance", "face", "fade")

    @staticmethod
    def concat(parts: list["Faces"]) -> "Faces":
        return Faces(*(np.concatenate([getattr(p, k) for p in parts]) for k in Faces.FIELDS))


def instance(mesh: Mesh, kind: np.ndarray, xy: np.ndarray, cos: np.ndarray, sin: np.ndarray, scale_xyz: np.ndarray,
             paint: np.ndarray, key: np.ndarray, cam_xyz: np.ndarray | None, fade: np.ndarray | None = None) -> Faces:
    """World faces of instances (N,) of ``mesh`` at ``xy`` with heading (``cos``, ``sin``), scaled per axis.

    Keeps an instance's faces of its own ``kind`` that face ``cam_xyz`` (all of them if None) or
    are ``always`` faces.
    """
    t_count = len(mesh.sub)
    keep = kind[:, None] == mesh.kind[None]
    if cam_xyz is not None:
        dx, dy = cam_xyz[0] - xy[:, 0], cam_xyz[1] - xy[:, 1]
        cam_local = np.empty((len(xy), 6))  # the camera in each instance's frame, and minus the scale
        cam_local[:, 0] = cos * dx + sin * dy
        cam_local[:, 1] = cos * dy - sin * dx
        cam_local[:, 2] = cam_xyz[2]
        np.negative(scale_xyz, out=cam_local[:, 3:])
        keep &= (cam_local @ mesh.facing > 0) | mesh.always[None]
    i, t = np.divmod(np.flatnonzero(keep), t_count)
    local = mesh.verts[t]  # (F, 4, 3)
    sc = scale_xyz[i]
    ci, si = cos[i][:, None], sin[i][:, None]
    lx, ly = local[..., 0] * sc[:, 0:1], local[..., 1] * sc[:, 1:2]
    verts = np.empty(local.shape)
    verts[..., 0] = xy[i, 0:1] + ci * lx - si * ly
    verts[..., 1] = xy[i, 1:2] + si * lx + ci * ly
    verts[..., 2] = local[..., 2] * sc[:, 2:3]
    nl = mesh.light_normal[t]
    normal = np.empty(nl.shape)
    normal[:, 0] = ci[:, 0] * nl[:, 0] - si[:, 0] * nl[:, 1]
    normal[:, 1] = si[:, 0] * nl[:, 0] + ci[:, 0] * nl[:, 1]
    normal[:, 2] = nl[:, 2]
    albedo = np.where(mesh.paint[t, None], paint[i], mesh.albedo[t])
    return Faces(verts, normal, albedo, mesh.emissive[t], key[i], mesh.sub[t], i, t,
                 np.ones(len(i)) if fade is None else fade[i])
