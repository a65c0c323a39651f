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


def _clip(poly: np.ndarray, axis: int, limit: float, keep_greater: bool) -> np.ndarray:
    """Clip a convex polygon (n, d) against the half-space ``x[axis] >= limit`` (or <=)."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        ina = (a[axis] >= limit) if keep_greater else (a[axis] <= limit)
        inb = (b[axis] >= limit) if keep_greater else (b[axis] <= limit)
        if ina:
            out.append(a)
        if ina != inb:
            t = (limit - a[axis]) / (b[axis] - a[axis])
            out.append(a + t * (b - a))
    return np.array(out).reshape(-1, poly.shape[1])


def _guard_clip(uv: np.ndarray, w: int, h: int) -> np.ndarray:
    for axis, lo, hi in ((0, -GUARD_PX, w + GUARD_PX), (1, -GUARD_PX, h + GUARD_PX)):
        uv = _clip(uv, axis, lo, True)
        if len(uv):
            uv = _clip(uv, axis, hi, False)
        if not len(uv):
            break
    return uv


def project_quads(cam: np.ndarray, f: float, cx: float, cy: float,
                  w: int, h: int) -> tuple[np.ndarray, list[np.ndarray], np.ndarray]:
    """Visible quads of (F, 4, 3) camera-frame vertices (x right, y down, z forward).

    Returns (kept face indices (K,), fixed-point int32 polygons (K) for ``cv2.fillConvexPoly``
    with ``shift=SHIFT``, camera distance of each kept face's centroid (K,)).
    """
    if len(cam) == 0:
        return np.zeros(0, np.int64), [], np.zeros(0)
    z = cam[..., 2]
    front = z > NEAR_M
    all_front = front.all(axis=1)
    zs = np.where(front, z, 1.0)
    u = cx + f * cam[..., 0] / zs
    v = cy + f * cam[..., 1] / zs
    on_screen = ~((u.max(1) < 0) | (u.min(1) > w) | (v.max(1) < 0) | (v.min(1) > h))
    simple = all_front & on_screen & (np.abs(u) < w + GUARD_PX).all(1) & (np.abs(v) < h + GUARD_PX).all(1)
    idx = np.flatnonzero(simple)
    fixed = np.round(np.stack([u[idx], v[idx]], axis=-1) * (1 << SHIFT)).astype(np.int32)
    polys = list(fixed)
    kept = [idx]
    hard = np.flatnonzero(front.any(axis=1) & ~simple & (on_screen | ~all_front))
    extra = []
    for i in hard:  # rare: crosses the near plane or projects far outside the image
        poly = _clip(cam[i], 2, NEAR_M, True)
        if len(poly) < 3:
            continue
        uv = np.stack([cx + f * poly[:, 0] / poly[:, 2], cy + f * poly[:, 1] / poly[:, 2]], axis=1)
        uv = _guard_clip(uv, w, h)
        if len(uv) < 3:
            continue
        polys.append(np.round(uv * (1 << SHIFT)).astype(np.int32))
        extra.append(i)
    kept.append(np.array(extra, np.int64))
    kept_idx = np.concatenate(kept)
    depth = np.linalg.norm(cam[kept_idx].mean(axis=1), axis=1)
    return kept_idx, polys, depth


def fill_polys(img: np.ndarray, polys: list[np.ndarray], colours: np.ndarray, order: np.ndarray) -> None:
    """Fill ``polys[i]`` with ``colours[i]`` for i in ``order`` (first = drawn first, i.e. farthest)."""
    cols = colours.tolist()
    fill = cv2.fillConvexPoly
    for i in order.tolist():
        fill(img, polys[i], cols[i], cv2.LINE_8, SHIFT)
