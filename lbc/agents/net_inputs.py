"""The learned nets' inputs, built alike for training samples and for driving: the privileged net's downsampled BEV
crop (of the frame's own pose or of another view), the camera net's image as floats."""

from __future__ import annotations

import numpy as np

from lbc.profiles import Profile
from lbc.sensors.bev import CROP_COLS, CROP_ROWS, crop
from lbc.sensors.bev_affine import transform_bev


def downsample(bev_crop: np.ndarray, size_px: int) -> np.ndarray:
    """(7, 192, 192) binary -> (7, size, size) float32 by mean pooling (size divides 192)."""
    s = bev_crop.shape[-1]
    if s % size_px:
        raise ValueError(f"crop size {s} is not a multiple of {size_px}")
    f = s // size_px
    total = np.zeros((bev_crop.shape[0], size_px, size_px), np.uint16)
    for i in range(f):  # sum of f x f strided views: much faster than a 5-d mean
        for j in range(f):
            total += bev_crop[:, i::f, j::f]
    return total.astype(np.float32) * (1.0 / (f * f))


def bev_input(bev: np.ndarray, profile: Profile) -> np.ndarray:
    """The privileged net's input for a full (7, 320, 320) BEV."""
    return view_bev_input(bev, None, profile)


def view_bev_input(bev: np.ndarray, view_m: np.ndarray | None, profile: Profile) -> np.ndarray:
    """The privileged net's input for a full BEV seen from another ego pose (the ego-frame affine ``view_m``: an
    augmentation or a side view) or from the frame's own (None)."""
    cropped = transform_bev(bev, view_m, window=(*CROP_ROWS, *CROP_COLS)) if view_m is not None else crop(bev)
    return downsample(cropped, profile.bev_crop_px)


def rgb_input(rgb: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 -> (3, H, W) float32 in [0, 1]."""
    return np.ascontiguousarray(rgb.transpose(2, 0, 1), dtype=np.float32) / 255.0
