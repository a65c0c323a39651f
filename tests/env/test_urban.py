import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from lbc.env.overlay import LEGEND_WIDTH_PX
from lbc.env.urban import EnvConfig, UrbanDriveEnv, default_time_limit_steps
from lbc.errors import LbcError
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import WorldConfig


def _env(sensors=("bev", "rgb"), **world):
    world.setdefault("town", "town02")
    world.setdefault("traffic", TrafficConfig("regular"))
    return UrbanDriveEnv(EnvConfig(world=WorldConfig(**world), sensors=sensors), render_mode="rgb_array")


def test_check_env_passes():
    env = _env()
    check_env(env, skip_render_check=False)
    env.close()


def test_only_requested_sensors_are_rendered():
    env = _env(sensors=("bev",))
    obs, _ = env.reset(seed=0)
    assert "bev" in obs and "rgb" not in obs
    assert obs["bev"].shape == (7, 320, 320) and obs["bev"].dtype == np.uint8
    env.close()
    env = _env(sensors=())
    obs, info = env.reset(seed=0)
    assert set(obs) == {"speed_mps", "command", "pose", "applied_control"}
    assert info["route_length_m"] > 0 and info["max_steps"] == default_time_limit_steps(info["route_length_m"])


def test_same_seed_same_episode():
    runs = []
    for _ in range(2):
        env = _env(sensors=("bev",))
        obs, _ = env.reset(seed=5)
        poses = []
        for _ in range(60):
            obs, r, term, trunc, info = env.step([0.0, 0.5, 0.0])
            poses.append(obs["pose"].copy())
        runs.append((np.array(poses), obs["bev"].copy()))
        env.close()
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])


def test_autopilot_mode_reports_applied_control_and_moves():
    env = _env(sensors=(), ego_driver="autopilot")
    env.reset(seed=1)
    top_speed = 0.0
    for _ in range(80):
        obs, r, term, trunc, info = env.step([0.0, 0.0, 0.0])  # action ignored
        top_speed = max(top_speed, float(obs["speed_mps"][0]))
    assert info["distance_m"] > 5.0 and top_speed > 2.0
    assert len(info["applied_control"]) == 3 and set(info) >= {"collisions", "red_lights", "arrived",
                                                                   "route_completion", "distance_to_goal_m"}


def test_reset_options_change_route_weather_and_reject_typos():
    env = _env(sensors=())
    _, info = env.reset(seed=0, options={"route": ["e0e1", "f1f2"], "weather": "WetSunset", "max_steps": 7})
    assert info["route_edges"][0] == "e0e1" and info["route_edges"][-1] == "f1f2" and info["weather"] == "WetSunset"
    for _ in range(7):
        *_, trunc, _ = env.step([0, 0, 0])
    assert trunc
    with pytest.raises(LbcError, match="unknown reset options"):
        env.reset(seed=0, options={"wether": "ClearNoon"})
    with pytest.raises(LbcError, match="unknown weather"):
        env.reset(seed=0, options={"weather": "Sunny"})
    env.close()


def test_render_composes_camera_and_bev():
    env = _env()
    env.reset(seed=0)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[0] == 320 and frame.shape[1] == 768 + 320 + LEGEND_WIDTH_PX
    env.close()
