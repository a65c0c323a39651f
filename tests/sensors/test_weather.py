"""Weathers: names, lookup, and the parameters that make them look different."""

from __future__ import annotations

import math

import pytest

from lbc.errors import LbcError
from lbc.sensors.weather import TRAIN_WEATHERS, WEATHERS, Weather, weather_params


def test_names_are_the_papers_seven():
    assert WEATHERS == ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset", "WetCloudyNoon",
                        "SoftRainSunset", "WetSunset")
    assert TRAIN_WEATHERS == ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset")


@pytest.mark.parametrize("name", WEATHERS)
def test_lookup_returns_named_frozen_params(name):
    w = weather_params(name)
    assert isinstance(w, Weather) and w.name == name
    assert weather_params(name.lower()) is w
    with pytest.raises(AttributeError):
        w.wetness = 0.5  # frozen
    assert math.isclose(sum(c * c for c in w.sun_direction), 1.0)
    assert 0 <= w.wetness <= 1 and 0 <= w.rain_intensity <= 1 and 0 <= w.cloudiness <= 1 and w.haze_per_m > 0


def test_unknown_weather_names_the_valid_ones():
    with pytest.raises(LbcError) as err:
        weather_params("FoggyMidnight")
    for name in WEATHERS:
        assert name in str(err.value)


def test_weathers_differ_where_they_should():
    p = {n: weather_params(n) for n in WEATHERS}
    assert p["HardRainNoon"].rain_intensity > p["SoftRainSunset"].rain_intensity > 0
    assert all(p[n].rain_intensity == 0 for n in ("ClearNoon", "WetNoon", "ClearSunset", "WetCloudyNoon", "WetSunset"))
    assert p["ClearNoon"].wetness == 0 == p["ClearSunset"].wetness
    assert all(p[n].wetness > 0 for n in ("WetNoon", "HardRainNoon", "WetCloudyNoon", "SoftRainSunset", "WetSunset"))
    for sunset in ("ClearSunset", "SoftRainSunset", "WetSunset"):
        w = p[sunset]
        assert w.sun_elevation_deg < 20 < p["ClearNoon"].sun_elevation_deg
        assert w.sun_rgb[0] > 1.5 * w.sun_rgb[2]  # warm light
    for hazy in ("HardRainNoon", "WetCloudyNoon"):
        assert p[hazy].haze_per_m > 3 * p["ClearNoon"].haze_per_m
