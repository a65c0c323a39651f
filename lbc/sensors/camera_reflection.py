"""Reflections of lit signal lamps on the wet road: soft smears blended into the ground.

A lamp's mirror image lies below the road, at the lamp mirrored in the ground plane; ripples
stretch it towards the camera. Each reflection is a separable Gaussian smear in the image,
opaque at most ``SMEAR_OPACITY`` on a fully wet mirror-like puddle, scaled by the ground's wet
response under it and faded by haze and distance, so it tints the asphalt and never reads as
an object. It is drawn on the ground before the objects, which cover it.
"""

from __future__ import annotations

import numpy as np

SMEAR_OPACITY = 0.3  # blend weight of the lamp colour at a smear's core (puddle, wetness 1, no haze)
SMEAR_SIGMA_M = 0.3  # 1-sigma half width across a smear, metres at the mirror image's depth
SMEAR_MIN_SIGMA_PX = 1.5  # far smears stay at least this wide (a blur, not a line)
SMEAR_STRETCH = 3.0  # vertical sigma / horizontal sigma: ripples smear the image down the road
SMEAR_SPAN_SIGMAS = 2.5  # a smear is drawn this many sigmas either side of its centre
SMEAR_VIEW_M = 45.0  # lamps farther than this leave no reflection ...
SMEAR_FADE_M = 20.0  # ... and their reflection fades out over this last stretch


def mirrored_in_ground(lamp_xyz: np.ndarray) -> np.ndarray:
    """World points (L, 3) mirrored in the ground plane z = 0 (where a still wet road shows them)."""
    out = np.array(lamp_xyz, dtype=np.float64).reshape(-1, 3)
    out[:, 2] *= -1.0
    return out


def smear_strength(dist_m: np.ndarray, wetness: float, transmission: np.ndarray) -> np.ndarray:
    """Peak blend weight (L,) of each lamp's smear: wetness x haze transmission x fade with distance."""
    fade = np.clip((SMEAR_VIEW_M - np.asarray(dist_m, dtype=np.float64)) / SMEAR_FADE_M, 0.0, 1.0)
    return SMEAR_OPACITY * wetness * fade * np.asarray(transmission, dtype=np.float64)


def add_lamp_reflections(ground: np.ndarray, wet_mask: np.ndarray, uv_px: np.ndarray, depth_m: np.ndarray,
                         rgb: np.ndarray, strength: np.ndarray, f_px: float) -> None:
    """Blend lamp reflections into the ground rows ``ground`` (Hg, W, 3) uint8, in place.

    ``wet_mask``: (Hg, W) wet response of the frame's ground pixels (255 = puddle); ``uv_px``: (L, 2)
    image points of the mirror images, rows counted from the first ground row; ``depth_m``: (L,) their
    camera depth; ``rgb``: (L, 3) lamp colours; ``strength``: (L,) peak blend weights.
    """
    hg, w = ground.shape[:2]
    sigma_u = np.maximum(SMEAR_SIGMA_M * f_px / np.maximum(depth_m, 1e-3), SMEAR_MIN_SIGMA_PX)
    for (u, v), su, colour, peak in zip(uv_px.tolist(), sigma_u.tolist(), np.asarray(rgb, float), strength.tolist()):
        sv = su * SMEAR_STRETCH
        c0, c1 = max(int(u - SMEAR_SPAN_SIGMAS * su), 0), min(int(u + SMEAR_SPAN_SIGMAS * su) + 1, w)
        r0, r1 = max(int(v - SMEAR_SPAN_SIGMAS * sv), 0), min(int(v + SMEAR_SPAN_SIGMAS * sv) + 1, hg)
        if peak <= 0 or c0 >= c1 or r0 >= r1:
            continue
        across = np.exp(-0.5 * ((np.arange(c0, c1) + 0.5 - u) / su) ** 2)
        down = np.exp(-0.5 * ((np.arange(r0, r1) + 0.5 - v) / sv) ** 2)
        alpha = np.outer(down, across) * (wet_mask[r0:r1, c0:c1] * (peak / 255.0))
        patch = ground[r0:r1, c0:c1].astype(np.float32)
        patch += alpha[..., None].astype(np.float32) * (colour.astype(np.float32) - patch)
        ground[r0:r1, c0:c1] = np.rint(patch).astype(np.uint8)
