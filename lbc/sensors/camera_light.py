"""Light and atmosphere of the camera: sun/ambient shading, haze by depth, wet-road response.

Ground pixels see fixed ego-frame points, so their haze, Fresnel reflection and lighting are
per-weather images computed once; objects get per-face colours from the same model.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from lbc.sensors.camera_sky import sky_gradient
from lbc.sensors.weather import Weather

GAIN_ONE = 128  # uint8 gain image value meaning x1.0 (multiply with scale 1 / GAIN_ONE)
WET_DARKENING = 0.6  # fraction of the albedo lost by a fully wet, mirror-like surface
WATER_F0 = 0.03  # Fresnel reflectance of water at normal incidence
EMISSIVE_FOG_GLOW = 0.4  # lamps keep this share of their light through haze
GLARE_HALF_W = 24  # half width (px) of the low sun's glare streak on a wet road


@dataclass(frozen=True)
class GroundShading:
    """Per-weather images over the ground rows: out = tex * gain + wet terms + airlight."""

    gain: np.ndarray  # (Hg, W, 3) uint8, GAIN_ONE = 1.0: light x haze transmission
    airlight: np.ndarray  # (Hg, W, 3) uint8 haze colour x (1 - transmission)
    wet_darkening: float  # multiply the wet mask by this (0..1) to get the lost albedo fraction
    reflection: np.ndarray | None  # (Hg, W, 3) uint8 sky reflection at mask = 255 (None when dry)
    glare: np.ndarray | None  # (Hg, 2 GLARE_HALF_W + 1, 3) uint8 glare streak under a low sun (or None)


def ground_light(weather: Weather) -> np.ndarray:
    """Light (3,) on a horizontal surface."""
    sun_z = max(0.0, weather.sun_direction[2])
    return np.array(weather.ambient_rgb) + np.array(weather.sun_rgb) * sun_z


def transmission(weather: Weather, dist_m: np.ndarray) -> np.ndarray:
    """Haze transmission exp(-k d) for distances in metres."""
    return np.exp(-weather.haze_per_m * np.asarray(dist_m, dtype=np.float64))


def ground_shading(weather: Weather, dist_m: np.ndarray, cos_view: np.ndarray, depression_rad: np.ndarray) -> GroundShading:
    """Shading images of the ground rows.

    ``dist_m``: camera-to-ground distance per pixel; ``cos_view``: cosine between the view ray
    and the ground normal; ``depression_rad``: per ground row, the angle below the horizon (the
    glare streak's profile).
    """
    t = transmission(weather, dist_m)[..., None]
    gain = np.clip(ground_light(weather)[None, None] * t * GAIN_ONE, 0, 255).astype(np.uint8)
    airlight = np.clip(np.array(weather.haze_rgb)[None, None] * (1 - t), 0, 255).astype(np.uint8)
    reflection = glare = None
    if weather.wetness > 0:
        fresnel = WATER_F0 + (1 - WATER_F0) * (1 - np.clip(cos_view, 0, 1)) ** 5
        mirrored_el = np.arcsin(np.clip(cos_view, 0, 1))  # reflected ray elevation
        sky = sky_gradient(weather, mirrored_el)
        refl = sky * (weather.wetness * fresnel * 1.1)[..., None] * t
        reflection = np.clip(refl, 0, 255).astype(np.uint8)
        if weather.sun_elevation_deg < 20 and weather.cloudiness < 0.9:
            glare = _glare_strip(weather, depression_rad, t[:, :1, 0])
    return GroundShading(gain, airlight, WET_DARKENING * weather.wetness, reflection, glare)


def _glare_strip(weather: Weather, depression_rad: np.ndarray, t_rows: np.ndarray) -> np.ndarray:
    """A vertical streak of reflected low sun, strongest just below the horizon."""
    rows = depression_rad.shape[0]
    x = np.arange(-GLARE_HALF_W, GLARE_HALF_W + 1, dtype=np.float64)
    across = np.exp(-(x / (GLARE_HALF_W / 3.0)) ** 2)[None, :]
    down = np.exp(-depression_rad / 0.12)[:, None]
    rng = np.random.default_rng(3)
    ripples = cv2.GaussianBlur(rng.uniform(0.4, 1.0, (rows, x.size)).astype(np.float32), (0, 0), sigmaX=0.5, sigmaY=1.5)
    strength = weather.wetness * (1 - weather.cloudiness) * 2.2
    sun = np.array([255, 205, 150]) * np.array(weather.sun_rgb) / max(weather.sun_rgb)
    img = (across * down * ripples * t_rows * strength)[..., None] * sun
    return np.clip(img, 0, 255).astype(np.uint8)


@dataclass(frozen=True)
class FaceLight:
    """A weather's light as arrays, for shading many faces at once."""

    sun_dir: np.ndarray  # (3,) towards the sun
    sun_rgb: np.ndarray  # (3,)
    ambient_rgb: np.ndarray  # (3,)
    haze_rgb: np.ndarray  # (3,)
    haze_per_m: float

    @staticmethod
    def of(weather: Weather) -> "FaceLight":
        return FaceLight(np.array(weather.sun_direction), np.array(weather.sun_rgb), np.array(weather.ambient_rgb),
                         np.array(weather.haze_rgb, float), weather.haze_per_m)


def shade_faces(light: FaceLight, albedo: np.ndarray, normals: np.ndarray, emissive: np.ndarray,
                dist_m: np.ndarray, fade: np.ndarray) -> np.ndarray:
    """Final colours (F, 3) uint8 of faces: albedo x (ambient + sun x cos), lamps self-lit, hazed by distance.

    ``normals``: world, unit for real faces (billboards carry a short upward one, see the meshes);
    ``fade`` (F,) scales the haze transmission (0 = the haze colour), for objects at the view limit.
    """
    cos = normals @ light.sun_dir
    np.maximum(cos, 0.0, out=cos)
    lit = albedo * (light.ambient_rgb + cos[:, None] * light.sun_rgb)
    t = np.exp(dist_m * -light.haze_per_m)
    if emissive.any():
        lit[emissive] = albedo[emissive]
        t[emissive] += (1 - t[emissive]) * EMISSIVE_FOG_GLOW
    t *= fade
    out = light.haze_rgb + (lit - light.haze_rgb) * t[:, None]
    np.clip(out, 0, 255, out=out)
    return out.astype(np.uint8)
