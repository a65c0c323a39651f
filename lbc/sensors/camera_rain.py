"""Rain streaks over the camera image: one pre-drawn layer per intensity, a window chosen per frame.

The window offset is a hash of the control tick ``round(time_s * 10)``, so a frame re-rendered
from the same snapshot is identical and no global RNG is touched.
"""

from __future__ import annotations

import cv2
import numpy as np

STREAKS_PER_KPX_AT_FULL = 7.0  # streaks per 1000 layer pixels at rain_intensity = 1
STREAK_SLANT = 0.18  # horizontal drift per pixel of fall


def rain_layer(height_px: int, width_px: int, intensity: float, seed: int = 11) -> np.ndarray:
    """An RGB uint8 layer (2H, 2W, 3) of bright slanted streaks to add onto the image."""
    rng = np.random.default_rng(seed)
    h, w = 2 * height_px, 2 * width_px
    layer = np.zeros((h, w), np.uint8)
    n = int(STREAKS_PER_KPX_AT_FULL * intensity * h * w / 1000)
    scale = height_px / 160.0
    x0 = rng.uniform(0, w, n)
    y0 = rng.uniform(0, h, n)
    length = rng.uniform(6, 22, n) * scale
    value = rng.integers(15, 52, n)
    for x, y, ln, val in zip(x0, y0, length, value):
        cv2.line(layer, (int(x), int(y)), (int(x + ln * STREAK_SLANT), int(y + ln)), int(val), 1, cv2.LINE_AA)
    layer = cv2.GaussianBlur(layer, (3, 3), 0.6)
    return np.ascontiguousarray(np.repeat(layer[..., None], 3, axis=2))


def _hash32(n: int) -> int:
    """A well-mixed 32-bit hash of an integer (lowbias32)."""
    x = n & 0xFFFFFFFF
    x = ((x ^ (x >> 16)) * 0x7FEB352D) & 0xFFFFFFFF
    x = ((x ^ (x >> 15)) * 0x846CA68B) & 0xFFFFFFFF
    return x ^ (x >> 16)


def add_rain(img: np.ndarray, layer: np.ndarray, time_s: float) -> None:
    """Add the streak layer's window for this instant onto ``img`` in place."""
    h, w = img.shape[:2]
    mix = _hash32(int(round(time_s * 10)))
    dy, dx = mix % (layer.shape[0] - h + 1), (mix >> 16) % (layer.shape[1] - w + 1)
    cv2.add(img, layer[dy:dy + h, dx:dx + w], dst=img)
