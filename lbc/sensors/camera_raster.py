"""Project world quads into the image and fill them far-to-near (painter's algorithm).

Faces entirely in front of the near plane are projected vectorised; the rare faces crossing
it are clipped (Sutherland-Hodgman) so points behind the camera never reach the image, and
huge projections are clipped to a guard band so fixed-point coordinates cannot overflow.
"""

from __future__ import annotations

import cv2
import numpy as np

NEAR_M = 0.1
SHIFT = 4  # fixed-point bits of polygon vertices
GUARD_PX = 2048  # projected polygons are clipped to the image +- this margin


def _clip(poly: list[tuple[float, ...]], axis: int, limit: float, keep_greater: bool) -> list[tuple[float, ...]]:
    """Clip a convex polygon (list of points) against the half-space ``p[axis] >= limit`` (or <=)."""
    out = []
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        ina = (a[axis] >= limit) == keep_greater
        inb = (b[axis] >= limit) == keep_greater
        if ina:
            out.append(a)
        if ina != inb:
            t = (limit - a[axis]) / (b[axis] - a[axis])
            out.append(tuple(pa + t * (pb - pa) for pa, pb in zip(a, b)))
    return out


def _clip_face(face: list[tuple[float, float, float]], f: float, cx: float, cy: float, w: int,
               h: int) -> np.ndarray | None:
    """Near-plane clip, project and guard-band clip one face; None when nothing is left."""
    poly = _clip(face, 2, NEAR_M, True)
    uv = [(cx + f * x / z, cy + f * y / z) for x, y, z in poly]
    for axis, lo, hi in ((0, -GUARD_PX, w + GUARD_PX), (1, -GUARD_PX, h + GUARD_PX)):
        uv = _clip(_clip(uv, axis, lo, True), axis, hi, False)
    if len(uv) < 3:
        return None
    return (np.array(uv) * (1 << SHIFT)).astype(np.int32)


def project_quads(cam: np.ndarray, f: float, cx: float, cy: float, w: int, h: int) -> tuple[np.ndarray, list[np.ndarray]]:
    """Visible quads of (F, 4, 3) camera-frame vertices (x right, y down, z forward).

    Returns (kept face indices (K,), fixed-point int32 polygons (K) for ``cv2.fillConvexPoly``
    with ``shift=SHIFT``).
    """
    z = cam[..., 2]
    front = z > NEAR_M
    all_front = front.all(axis=1)
    uv = cam[..., :2] * (f / np.where(front, z, 1.0))[..., None]  # relative to the principal point
    inside = (np.abs(uv) < np.array([cx + GUARD_PX, cy + GUARD_PX])).all(axis=(1, 2))
    simple = all_front & inside
    idx = np.flatnonzero(simple)
    fixed = ((uv[idx] + np.array([cx, cy])) * (1 << SHIFT)).astype(np.int32)
    polys = list(fixed)
    extra = []
    for i in np.flatnonzero(front.any(axis=1) & ~simple).tolist():  # rare: near plane or far outside
        poly = _clip_face([tuple(p) for p in cam[i].tolist()], f, cx, cy, w, h)
        if poly is not None:
            polys.append(poly)
            extra.append(i)
    return (np.concatenate([idx, np.array(extra, np.int64)]) if extra else idx), polys


def fill_polys(img: np.ndarray, polys: list[np.ndarray], colours: np.ndarray, order: np.ndarray) -> None:
    """Fill ``polys[i]`` with ``colours[i]`` for i in ``order`` (first = drawn first, i.e. farthest)."""
    cols = colours.tolist()
    fill = cv2.fillConvexPoly
    for i in order.tolist():
        fill(img, polys[i], cols[i], cv2.LINE_8, SHIFT)
