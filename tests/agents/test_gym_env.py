"""The env as users and RL libraries take it: ``import lbc`` registers it, ``gymnasium.make`` takes natural keyword
arguments, RLReady passes Stable-Baselines3's checks and PPO learns from it, an lbc agent drives inside it."""

import json
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import lbc
from lbc.env.urban import UrbanDriveEnv
from lbc.agents.gym_env import AgentDriver
from lbc.env.wrappers import RLReady
from lbc.errors import LbcError
from lbc.sensors.bev import BevConfig

ROOT = Path(__file__).resolve().parents[2]
TEACHER = ROOT / "checkpoints" / "cpu" / "teacher.pt"
SMALL_BEV = BevConfig(size_px=64, px_per_m=2.0, ego_row_px=48, ego_col_px=32)


@pytest.fixture
def one_torch_thread():
    """Two busy cores: torch's own thread pool on top of them makes SB3's tiny batches crawl."""
    torch = pytest.importorskip("torch")
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def test_import_lbc_registers_the_env_without_importing_the_simulator():
    code = """if True:
        import json, sys
        import gymnasium, lbc
        heavy = [m for m in ("lbc.env", "libsumo", "torch", "cv2") if m in sys.modules]
        env = gymnasium.make("lbc/UrbanDrive-v0", town="town02", sensors=("bev", "rgb"), traffic="regular")
        obs, info = env.reset(seed=0)
        obs, reward, *_ = env.step(env.action_space.sample())
        base = env.unwrapped
        print(json.dumps({"heavy": heavy, "keys": sorted(obs), "bev": list(obs["bev"].shape),
                          "bev_max": int(obs["bev"].max()), "rgb": list(obs["rgb"].shape), "command": obs["command"],
                          "town": info["town"], "traffic": base.config.world.traffic.level,
                          "sensors": list(base.config.sensors), "spec": env.spec.id}))
        env.close()
    """
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["heavy"] == []
    assert got["keys"] == ["applied_control", "bev", "command", "pose", "rgb", "speed_mps"]
    assert got["bev"] == [7, 320, 320] and got["bev_max"] == 1 and got["rgb"] == [160, 384, 3]
    assert got["command"] in (1, 2, 3, 4)
    assert (got["town"], got["traffic"], got["sensors"], got["spec"]) == ("town02", "regular", ["bev", "rgb"],
                                                                           lbc.ENV_ID)


@pytest.mark.filterwarnings("ignore:.*render_mode")
@pytest.mark.parametrize("kwargs, message", [
    ({"twn": "town02"}, r"unknown keyword argument 'twn' \(did you mean 'town'\?\).*valid: town, weather"),
    ({"sensors": ("lidar",)}, r"unknown sensor 'lidar'; valid choices: bev, rgb"),
    ({"sensors": 3}, r"invalid sensors=3"),
    ({"traffic": "heavy"}, r"unknown traffic level 'heavy'; valid choices: empty, regular, dense"),
    ({"town": "town09"}, r"unknown town 'town09'; valid choices: town01, town02"),
    ({"weather": "Sunny"}, r"unknown weather 'Sunny'; valid choices: ClearNoon"),
    ({"max_steps": 0}, r"invalid max_steps=0"),
    ({"vehicles": "many"}, r"invalid vehicles='many'"),
    ({"camera": "wide"}, r"invalid camera='wide'.*WIDTHxHEIGHT"),
    ({"ego_driver": "me"}, r"unknown ego driver 'me'; valid choices: agent, autopilot"),
    ({"agent": "autopilott"}, r"unknown agent 'autopilott'; valid choices: autopilot, privileged"),
    ({"agent": "privileged"}, r"needs checkpoint="),
    ({"checkpoint": "model.pt"}, r"checkpoint= needs agent="),
    ({"render_mode": "rgb"}, r"unknown render_mode 'rgb'"),
])
def test_a_wrong_keyword_or_value_is_one_clear_error(kwargs, message):
    with pytest.raises(LbcError, match=message):
        gymnasium.make(lbc.ENV_ID, **kwargs)


def test_keywords_reach_the_config():
    env = UrbanDriveEnv(town="town02", sensors="bev", traffic="dense", vehicles=3, weather="wetsunset",
                        camera="192x96", max_steps=50, ego_driver="autopilot")
    cfg = env.config
    assert cfg.sensors == ("bev",) and cfg.max_steps == 50 and cfg.camera.width_px == 192
    assert (cfg.world.town, cfg.world.weather, cfg.world.ego_driver) == ("town02", "WetSunset", "autopilot")
    assert (cfg.world.traffic.level, cfg.world.traffic.vehicles) == ("dense", 3)
    assert set(env.observation_space) == {"speed_mps", "command", "pose", "applied_control", "bev"}
    env.close()
    with pytest.raises(LbcError, match="either config= or keyword arguments"):
        UrbanDriveEnv(cfg, town="town01")


def test_every_config_field_has_its_keyword():
    import dataclasses

    from lbc.env.urban import ENV_KWARGS, EnvConfig
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import WorldConfig

    fields = {f.name for c in (EnvConfig, WorldConfig, TrafficConfig) for f in dataclasses.fields(c)}
    assert fields - {"world", "level"} == set(ENV_KWARGS)


def test_rl_ready_passes_sb3_check_env_and_keeps_the_env_observation():
    env_checker = pytest.importorskip("stable_baselines3.common.env_checker")
    env = gymnasium.make(lbc.ENV_ID, town="town02", sensors=("bev", "rgb"), rl_ready=True)
    try:
        assert env.observation_space["command"] == gymnasium.spaces.Discrete(4)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # not one SB3 warning
            env_checker.check_env(env)
        for _ in range(3):
            obs, *_ = env.step(env.action_space.sample())
        raw = env.unwrapped._last_obs  # what the agents read, as before
        assert obs["command"] == raw["command"] - 1 and 1 <= raw["command"] <= 4
        assert np.array_equal(obs["bev"], raw["bev"] * 255) and set(np.unique(raw["bev"])) <= {0, 1}
        assert np.array_equal(obs["rgb"], raw["rgb"].transpose(2, 0, 1))
        steer, throttle, brake = env.get_wrapper_attr("action")([0.5, -1.0, 1.0])
        assert (steer, throttle, brake) == (0.5, 0.0, 1.0)
    finally:
        env.close()


def test_ppo_learns_from_the_rl_ready_env(one_torch_thread):
    sb3 = pytest.importorskip("stable_baselines3")
    import torch

    env = gymnasium.make(lbc.ENV_ID, town="town02", sensors=("bev",), bev=SMALL_BEV, rl_ready=True)
    try:
        model = sb3.PPO("MultiInputPolicy", env, n_steps=64, batch_size=32, n_epochs=2, seed=0, device="cpu")
        before = [p.detach().clone() for p in model.policy.parameters()]
        model.learn(total_timesteps=128)
        assert model.num_timesteps == 128
        assert any(not torch.equal(a, b) for a, b in zip(before, model.policy.parameters()))
        obs, _ = env.reset(seed=1)
        action, _ = model.predict(obs, deterministic=True)
        assert env.action_space.contains(action)
    finally:
        env.close()


def test_autopilot_drives_inside_the_env_as_lbc_drive_does():
    from lbc.agents.autopilot import AutopilotAgent
    from lbc.drive import drive
    from lbc.env.urban import EnvConfig
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import WorldConfig

    env = gymnasium.make(lbc.ENV_ID, town="town02", traffic="regular", agent="autopilot", max_steps=120)
    try:
        assert env.unwrapped.config.world.ego_driver == "autopilot" and env.unwrapped.config.sensors == ()
        obs, info = env.reset(seed=3)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())  # the action is ignored
            total += reward
            done = terminated or truncated
    finally:
        env.close()
    assert info["step"] == 120 and info["distance_m"] > 20.0 and info["route_completion"] > 0.0
    assert info["agent_control"] == info["applied_control"]
    if not info["collisions"]:  # the reward: metres of route progress (a collision or red light costs)
        assert total == pytest.approx(info["route_completion"] * env.unwrapped.world.route.length_m, abs=0.5)
    ref = drive(AutopilotAgent(), EnvConfig(world=WorldConfig(town="town02", traffic=TrafficConfig("regular"))),
                seed=3, steps=120, progress=False)
    assert ref["distance_m"] == round(info["distance_m"], 3)
    assert ref["route_completion"] == round(info["route_completion"], 4)


def test_agent_driver_checks_what_the_agent_reads():
    class Creep:  # any object with reset() and act(obs)
        sensors = ("bev",)

        def reset(self):
            self.steps = 0

        def act(self, obs):
            self.steps += 1
            assert obs["bev"].max() <= 1  # the env's own observation, not RLReady's
            return np.array([0.0, 0.6, 0.0], np.float32)

    with pytest.raises(LbcError, match="reads sensors bev"):
        AgentDriver(UrbanDriveEnv(town="town02", sensors=()), Creep())
    with pytest.raises(LbcError, match="ego_driver='autopilot'"):
        AgentDriver(UrbanDriveEnv(town="town02", sensors=()), "autopilot")
    with pytest.raises(LbcError, match="put RLReady outside"):
        AgentDriver(RLReady(UrbanDriveEnv(town="town02", sensors=("bev",))), Creep())
    env = gymnasium.make(lbc.ENV_ID, town="town02", traffic="empty", agent=Creep(), rl_ready=True)
    try:
        assert env.unwrapped.config.sensors == ("bev",)
        env.reset(seed=0)
        for _ in range(30):
            obs, *_, info = env.step(None)
        assert info["distance_m"] > 1.0 and obs["bev"].max() == 255
        assert env.get_wrapper_attr("agent").steps == 30
    finally:
        env.close()


def test_teacher_checkpoint_drives_inside_the_env_as_lbc_drive_does(one_torch_thread):
    from lbc.agents.registry import make_agent
    from lbc.drive import drive
    from lbc.env.urban import EnvConfig
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import WorldConfig

    env = gymnasium.make(lbc.ENV_ID, town="town02", traffic="regular", agent=str(TEACHER), max_steps=60,
                         rl_ready=True)
    try:
        assert env.get_wrapper_attr("agent").name == "privileged" and env.unwrapped.config.sensors == ("bev",)
        env.reset(seed=2)
        for _ in range(60):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    finally:
        env.close()
    assert truncated and info["distance_m"] > 1.0
    ref = drive(make_agent("privileged", TEACHER),
                EnvConfig(world=WorldConfig(town="town02", traffic=TrafficConfig("regular"))), seed=2, steps=60,
                progress=False)
    assert ref["distance_m"] == round(info["distance_m"], 3)
