"""Quad meshes of the camera's objects in their local frame, instanced per frame in one numpy pass.

Local frame: x forward, y left, z up, scaled per instance by ``scale_xyz`` (so a unit box
becomes a building, a car template is in units of length/width). Several meshes are joined
into one :class:`Mesh` whose faces carry the ``kind`` of object they belong to; every instance
has a kind and keeps only its kind's faces. A face is visible when its normal points at the
camera; ``always`` faces (camera-facing billboards) skip that test.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
    """Visible faces in camera coordinates (x right, y down, z forward) with their material."""

    verts: np.ndarray  # (F, 4, 3)
    normal: np.ndarray  # (F, 3) camera frame; zeros for billboards
    albedo: np.ndarray  # (F, 3)
    emissive: np.ndarray  # (F,) bool
    key: np.ndarray  # (F,) painter key: larger is drawn first
    sub: np.ndarray  # (F,) order of the parts of one object
    instance: np.ndarray  # (F,) index of the instance
    face: np.ndarray  # (F,) index of the face in the mesh

    @staticmethod
    def concat(parts: list["Faces"]) -> "Faces":
        fields = ("verts", "normal", "albedo", "emissive", "key", "sub", "instance", "face")
        return Faces(*(np.concatenate([getattr(p, k) for p in parts]) for k in fields))


def instance(mesh: Mesh, kind: np.ndarray, xy: np.ndarray, yaw: np.ndarray, scale_xyz: np.ndarray,
             paint: np.ndarray, key: np.ndarray, a: np.ndarray, b: np.ndarray) -> Faces:
    """Camera-facing faces of instances (N,) of ``mesh``, world -> camera by ``cam = a @ world + b``."""
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    # Columns of the instance's local axes in the camera frame: a[:, :2] @ R(yaw), then a[:, 2].
    rot = np.empty((len(xy), 3, 3))
    rot[:, :, 0] = a[None, :, 0] * c + a[None, :, 1] * s
    rot[:, :, 1] = a[None, :, 1] * c - a[None, :, 0] * s
    rot[:, :, 2] = a[None, :, 2]
    offset = xy @ a[:, :2].T + b  # (N, 3)
    n, t_count = len(xy), len(mesh.sub)
    scaled = (rot * scale_xyz[:, None, :]).reshape(-1, 3)
    cam = (scaled @ mesh.verts.reshape(-1, 3).T).reshape(n, 3, t_count, 4) + offset[:, :, None, None]
    normal = (rot.reshape(-1, 3) @ mesh.normal.T).reshape(n, 3, t_count)
    facing = (normal * cam[..., 0]).sum(1) < 0  # the camera is at the origin
    i, t = np.nonzero((kind[:, None] == mesh.kind[None]) & (facing | mesh.always[None]))
    verts = cam[i, :, t, :].transpose(0, 2, 1)  # (F, 4, 3)
    normal = normal[i, :, t]
    normal[mesh.always[t]] = 0.0
    albedo = np.where(mesh.paint[t, None], paint[i], mesh.albedo[t])
    return Faces(verts, normal, albedo, mesh.emissive[t].copy(), key[i], mesh.sub[t], i, t)
