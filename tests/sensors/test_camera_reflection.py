"""Wet-road reflections of signal lamps: soft, low-contrast smears, never solid objects."""

from __future__ import annotations

import numpy as np
import pytest

from lbc.sensors.camera import CameraRenderer
from lbc.sensors.camera_demo import demo_snapshot, pose_before_stop_line
from lbc.sensors.camera_reflection import SMEAR_OPACITY, SMEAR_VIEW_M, add_lamp_reflections, smear_strength
from lbc.sim.snapshot import SIGNAL_GREEN, SIGNAL_RED

MAX_TINT = 40  # a reflection shifts no ground pixel's channel by more than this (a solid bar shifted 60-136)
MAX_STEP = 12  # ... nor differs from its neighbour's shift by more than this (a solid bar's edge jumped 60+)


@pytest.fixture(scope="module")
def renderer(town01_map):
    return CameraRenderer(town01_map)


def reflection_shift(renderer, rm, weather: str, before_line_m: float) -> np.ndarray:
    """Per ground pixel, the largest channel change between all signals red and all green: the lamps'
    reflections (the heads are above the horizon, the poles do not change)."""
    pose = pose_before_stop_line(rm, 0, before_line_m)
    red, green = (renderer.render(demo_snapshot(rm, weather=weather, n_vehicles=0, n_pedestrians=0, ego_pose=pose,
                                                signal_states=s)).astype(int)[renderer.horizon_row:]
                  for s in (SIGNAL_RED, SIGNAL_GREEN))
    return np.abs(red - green).max(axis=-1)


@pytest.mark.parametrize("weather", ["WetSunset", "HardRainNoon", "WetNoon"])
@pytest.mark.parametrize("before_line_m", [6.0, 12.0])
def test_lamp_reflections_are_soft_low_contrast_smears(town01_map, renderer, weather, before_line_m):
    shift = reflection_shift(renderer, town01_map, weather, before_line_m)
    assert shift.max() >= 8  # the wet road does reflect the lit lamps ...
    assert shift.max() <= MAX_TINT  # ... as a tint of the asphalt, not an opaque colour ...
    steps = max(np.abs(np.diff(shift, axis=0)).max(), np.abs(np.diff(shift, axis=1)).max())
    assert steps <= MAX_STEP  # ... with no hard edge that would read as a post on the road


def test_dry_road_reflects_nothing(town01_map, renderer):
    assert reflection_shift(renderer, town01_map, "ClearNoon", 12.0).max() == 0


def test_reflections_fade_with_distance_and_stay_translucent():
    dist = np.array([5.0, 20.0, 35.0, SMEAR_VIEW_M, SMEAR_VIEW_M + 10.0])
    strength = smear_strength(dist, wetness=1.0, transmission=np.ones(len(dist)))
    assert np.all(np.diff(strength) <= 0) and strength[0] > 0 and strength[-2:].max() == 0
    assert strength.max() <= SMEAR_OPACITY < 0.5
    ground = np.full((60, 80, 3), 40, np.uint8)  # a puddle: full wet response
    add_lamp_reflections(ground, np.full((60, 80), 255, np.uint8), np.array([[40.0, 30.0]]), np.array([8.0]),
                         np.array([[255.0, 36.0, 24.0]]), np.array([strength.max()]), f_px=192.0)
    assert 40 < ground[..., 0].max() <= 40 + SMEAR_OPACITY * (255 - 40) + 1  # never the lamp's own colour
    assert ground[0, 0, 0] == 40  # the smear stays local
