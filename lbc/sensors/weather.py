"""The seven LBC weathers as rendering parameters of the camera (the BEV ignores weather).

Colours are RGB 0-255. Light terms multiply surface albedo: a surface facing the sun receives
``ambient_rgb + sun_rgb * cos(incidence)``; 1.0 renders the albedo as stored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lbc.errors import choose

WEATHERS: tuple[str, ...] = ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset", "WetCloudyNoon",
                             "SoftRainSunset", "WetSunset")
TRAIN_WEATHERS: tuple[str, ...] = ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset")

RGB = tuple[float, float, float]


@dataclass(frozen=True)
class Weather:
    """Rendering parameters of one weather (sky, sun, wet road, rain, haze)."""

    name: str
    sky_top_rgb: RGB  # sky colour ~35 deg above the horizon and higher
    sky_horizon_rgb: RGB  # sky colour at the horizon
    cloud_rgb: RGB
    cloudiness: float  # 0 clear .. 1 overcast
    sun_rgb: RGB  # direct sunlight (colour x strength)
    ambient_rgb: RGB  # sky light reaching every surface
    sun_azimuth_deg: float  # world frame, counter-clockwise from +x (east)
    sun_elevation_deg: float
    wetness: float  # 0 dry .. 1 soaked: road darkening, sky reflections, puddles, light streaks
    rain_intensity: float  # 0 none .. 1 heavy: density of rain streaks over the image
    haze_rgb: RGB  # colour of fog/aerial perspective
    haze_per_m: float  # extinction coefficient: transmission = exp(-haze_per_m * distance_m)

    @property
    def sun_direction(self) -> tuple[float, float, float]:
        """Unit vector towards the sun, world frame (x east, y north, z up)."""
        az, el = math.radians(self.sun_azimuth_deg), math.radians(self.sun_elevation_deg)
        return (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))


_NOON = dict(sun_azimuth_deg=120.0, sun_elevation_deg=65.0)
_SUNSET = dict(sun_azimuth_deg=200.0, sun_elevation_deg=9.0)

_PARAMS: dict[str, Weather] = {w.name: w for w in (
    Weather("ClearNoon", sky_top_rgb=(62, 122, 212), sky_horizon_rgb=(178, 206, 236), cloud_rgb=(245, 245, 248),
            cloudiness=0.2, sun_rgb=(0.72, 0.70, 0.64), ambient_rgb=(0.44, 0.46, 0.52), wetness=0.0,
            rain_intensity=0.0, haze_rgb=(182, 206, 232), haze_per_m=0.0035, **_NOON),
    Weather("WetNoon", sky_top_rgb=(70, 120, 200), sky_horizon_rgb=(180, 200, 222), cloud_rgb=(232, 234, 238),
            cloudiness=0.4, sun_rgb=(0.62, 0.61, 0.58), ambient_rgb=(0.45, 0.47, 0.52), wetness=0.75,
            rain_intensity=0.0, haze_rgb=(182, 198, 218), haze_per_m=0.005, **_NOON),
    Weather("HardRainNoon", sky_top_rgb=(88, 94, 102), sky_horizon_rgb=(132, 138, 144), cloud_rgb=(122, 126, 132),
            cloudiness=0.95, sun_rgb=(0.08, 0.08, 0.09), ambient_rgb=(0.52, 0.54, 0.57), wetness=1.0,
            rain_intensity=1.0, haze_rgb=(128, 133, 139), haze_per_m=0.028, **_NOON),
    Weather("ClearSunset", sky_top_rgb=(52, 80, 150), sky_horizon_rgb=(250, 168, 105), cloud_rgb=(240, 150, 120),
            cloudiness=0.25, sun_rgb=(0.95, 0.55, 0.26), ambient_rgb=(0.36, 0.32, 0.38), wetness=0.0,
            rain_intensity=0.0, haze_rgb=(228, 160, 118), haze_per_m=0.005, **_SUNSET),
    Weather("WetCloudyNoon", sky_top_rgb=(122, 130, 142), sky_horizon_rgb=(176, 181, 188), cloud_rgb=(170, 174, 180),
            cloudiness=0.8, sun_rgb=(0.22, 0.22, 0.22), ambient_rgb=(0.58, 0.60, 0.63), wetness=0.8,
            rain_intensity=0.0, haze_rgb=(172, 177, 184), haze_per_m=0.014, **_NOON),
    Weather("SoftRainSunset", sky_top_rgb=(72, 74, 98), sky_horizon_rgb=(196, 140, 112), cloud_rgb=(132, 112, 112),
            cloudiness=0.75, sun_rgb=(0.40, 0.24, 0.13), ambient_rgb=(0.37, 0.34, 0.38), wetness=0.7,
            rain_intensity=0.35, haze_rgb=(176, 132, 112), haze_per_m=0.011, **_SUNSET),
    Weather("WetSunset", sky_top_rgb=(55, 82, 150), sky_horizon_rgb=(246, 162, 108), cloud_rgb=(236, 146, 118),
            cloudiness=0.3, sun_rgb=(0.90, 0.52, 0.25), ambient_rgb=(0.36, 0.32, 0.38), wetness=0.8,
            rain_intensity=0.0, haze_rgb=(222, 156, 116), haze_per_m=0.006, **_SUNSET),
)}
assert tuple(_PARAMS) == WEATHERS


def weather_params(name: str) -> Weather:
    """The :class:`Weather` of one of :data:`WEATHERS` (case-insensitive); LbcError otherwise."""
    return _PARAMS[choose("weather", name, WEATHERS)]
