"""run_episode (the one episode loop) and env_config_for (the one env-config factory)."""

import numpy as np
import pytest

from lbc.env.episode import env_config_for, run_episode
from lbc.env.urban import SENSORS, EnvConfig, UrbanDriveEnv
from lbc.geometry import CONTROL_DT_S
from lbc.sensors.camera import CameraConfig
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import WorldConfig


class FakeEnv:
    """Scripted events: collisions and red lights at given steps, truncated after ``limit`` steps."""

    def __init__(self, collisions=(), red_lights=(), limit=100):
        self.collisions, self.red_lights, self.limit, self.calls = set(collisions), set(red_lights), limit, []
        self.unwrapped = self

    @property
    def snapshot(self):
        return ("snapshot", self.n)

    def reset(self, *, seed=None, options=None):
        self.calls.append(("reset", seed, options))
        self.n = 0
        return {"n": 0}, {"max_steps": self.limit}

    def step(self, action):
        self.calls.append(("step", action))
        self.n += 1
        info = {"time_s": self.n * CONTROL_DT_S, "applied_control": [float(a) for a in action],
                "collisions": [{"step": self.n}] if self.n in self.collisions else [],
                "red_lights": [{"step": self.n}] if self.n in self.red_lights else []}
        return {"n": self.n}, 1.0, False, self.n >= self.limit, info


class Counter:
    """Acts with its observation's step number; records its resets."""

    def __init__(self, env):
        self.env, self.resets = env, []

    def reset(self):
        self.resets.append(len(self.env.calls))  # after the env's reset

    def act(self, obs):
        return np.array([0.0, obs["n"], 0.0])


def test_run_episode_stops_where_on_step_says_and_counts_the_events():
    env = FakeEnv(collisions=(3, 5, 9), red_lights=(4,))
    agent = Counter(env)
    seen = []

    def on_step(step):
        seen.append(step)
        return "enough" if step.episode.steps == 7 else None

    episode = run_episode(env, agent, seed=11, options={"route": "r"}, on_step=on_step)
    assert env.calls[0] == ("reset", 11, {"route": "r"}) and agent.resets == [1]
    assert episode.reason == "enough" and episode.steps == 7 == len(seen) == len(env.calls) - 1
    assert [c["step"] for c in episode.collisions] == [3, 5] and [r["step"] for r in episode.red_lights] == [4]
    assert not (episode.terminated or episode.truncated) and episode.reset_info == {"max_steps": 100}
    assert episode.info is seen[-1].info and episode.obs == {"n": 7}
    for i, step in enumerate(seen):  # the step record: the observation acted on and its snapshot, from before
        assert step.obs == {"n": i} and step.next_obs == {"n": i + 1} and step.snapshot == ("snapshot", i)
        assert step.action[1] == i and step.control == [0.0, float(i), 0.0]
        assert step.time_s == pytest.approx(i * CONTROL_DT_S)


def test_run_episode_runs_to_the_env_s_end_without_a_hook_reason():
    env = FakeEnv(collisions=(2,), limit=4)
    episode = run_episode(env, Counter(env), on_step=lambda step: None)
    assert episode.steps == 4 and episode.truncated and episode.reason is None and len(episode.collisions) == 1
    assert run_episode(env, Counter(env)).steps == 4  # no hook at all


def test_env_config_for_takes_the_agent_s_sensors_camera_and_driver():
    class Camera:
        sensors, ego_driver, camera_config = ("rgb",), "agent", CameraConfig(width_px=96, height_px=64)

    class Autopilot:
        sensors, ego_driver = (), "autopilot"

    world = WorldConfig(town="town02", traffic=TrafficConfig("empty"))
    cfg = env_config_for(Camera(), world=world, camera=CameraConfig(width_px=128, height_px=96), max_steps=7)
    assert cfg.sensors == ("rgb",) and cfg.camera == Camera.camera_config and cfg.max_steps == 7
    assert cfg.world == world  # "agent" drives: WorldConfig's default
    cfg = env_config_for(Autopilot(), world=world, sensors=SENSORS, camera=CameraConfig(width_px=128, height_px=96))
    assert cfg.sensors == SENSORS and cfg.camera.width_px == 128 and cfg.world.ego_driver == "autopilot"
    base = EnvConfig(world=world, sensors=("bev",), terminate_on_collision=True)
    cfg = env_config_for(object(), config=base)  # a bare agent: no sensors, the config's camera, "agent" drives
    assert cfg.sensors == () and cfg.camera == base.camera and cfg.terminate_on_collision and cfg.world == world


def test_run_episode_on_the_real_env_hands_the_hook_the_pre_step_frame():
    class Creep:
        sensors = ("bev",)

        def reset(self):
            pass

        def act(self, obs):
            return np.array([0.0, 0.7, 0.0], np.float32)

    agent = Creep()
    env = UrbanDriveEnv(env_config_for(agent, world=WorldConfig(town="town02", traffic=TrafficConfig("empty"))))
    frames = []

    def on_step(step):
        assert step.snapshot.ego.pose == pytest.approx(tuple(step.obs["pose"]))  # obs was rendered from it
        assert step.time_s == pytest.approx(step.snapshot.time_s)
        frames.append((step.obs, step.next_obs, step.control))
        return "far enough" if step.info["distance_m"] > 5.0 else None

    try:
        episode = run_episode(env, agent, seed=0, on_step=on_step)
    finally:
        env.close()
    assert episode.reason == "far enough" and episode.steps == len(frames) > 5
    assert all(prev[1] is cur[0] for prev, cur in zip(frames, frames[1:]))  # each step starts where the last ended
    assert frames[-1][2] == pytest.approx([0.0, 0.7, 0.0])
