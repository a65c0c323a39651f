"""Env wrappers: video recording of the composed camera | BEV frame; RL-ready spaces (:class:`RLReady`);
an lbc agent driving inside the env (:class:`AgentDriver`)."""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lbc.env.overlay import compose_frame
from lbc.errors import LbcError
from lbc.sensors.bev import BevConfig

AGENT_NAMES: tuple[str, ...] = ("autopilot", "privileged", "camera", "direct")  # lbc.agents.registry's


class VideoRecorder(gym.Wrapper):
    """Writes one composed frame per step to an .mp4 (atomically: a temp file renamed on close).

    Set ``waypoints_bev_px`` / ``waypoints_rgb_px`` before a step to overlay an agent's prediction.
    """

    def __init__(self, env: gym.Env, path: Path, fps: int = 10):
        super().__init__(env)
        import imageio.v2 as imageio

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._tmp = self.path.with_name(f".{self.path.stem}.{os.getpid()}.tmp{self.path.suffix}")
        self._writer = imageio.get_writer(self._tmp, fps=fps, codec="libx264", quality=7, macro_block_size=16)
        self.waypoints_bev_px: np.ndarray | None = None
        self.waypoints_rgb_px: np.ndarray | None = None
        self.frames = 0

    def _write(self, obs: dict) -> None:
        base = self.env.unwrapped
        frame = compose_frame(base.snapshot, obs.get("rgb"), obs.get("bev"), base.config.bev,
                              self.waypoints_bev_px, self.waypoints_rgb_px)
        self._writer.append_data(frame)
        self.frames += 1

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._write(obs)
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._write(obs)
        return obs, reward, terminated, truncated, info

    def close(self):
        if self._writer is not None:
            self._writer.close()
            self._writer = None
            if self.frames:
                os.replace(self._tmp, self.path)
            else:
                self._tmp.unlink(missing_ok=True)
        super().close()


class RLReady(gym.Wrapper):
    """The env with the spaces RL libraries take as they are (Stable-Baselines3's ``check_env`` passes
    without a warning; ``PPO("MultiInputPolicy", env)`` learns from it):

    - ``command``: ``Discrete(4)``, 0..3 = LEFT, RIGHT, STRAIGHT, FOLLOW (the env's LBC ids 1..4 minus 1);
    - ``bev``: ``uint8`` (7, H, W) of 0 / 255 (the env's 0 / 1 times 255: an image to SB3, channels first);
    - ``rgb``: ``uint8`` (3, H, W) of 0..255, the env's (H, W, 3) channels first like the BEV (SB3 takes a
      dict's images all channels first or all last);
    - ``pose``: ``float32``; ``speed_mps`` and ``applied_control`` as they are;
    - action (``normalize_actions=True``): ``Box(-1, 1, (3,))``; steer as it is, throttle and brake mapped
      from [-1, 1] onto the env's [0, 1] (``(a + 1) / 2``).

    Reward, termination and info are the env's. Only what this wrapper returns changes: wrap it outermost
    (an :class:`AgentDriver` inside it still hands its agent the env's own observation). libsumo runs one
    simulation per process: for several envs use subprocesses (SB3's ``SubprocVecEnv``).
    """

    def __init__(self, env: gym.Env, normalize_actions: bool = True):
        super().__init__(env)
        inner = env.observation_space
        if not isinstance(inner, spaces.Dict) or not isinstance(inner.spaces.get("command"), spaces.Discrete):
            raise LbcError("RLReady wraps an lbc UrbanDriveEnv (or a wrapper of it that keeps its observations)")
        self._command_start = int(inner["command"].start)
        obs: dict[str, spaces.Space] = {}
        for key, space in inner.spaces.items():
            if key == "command":
                space = spaces.Discrete(int(space.n))
            elif key == "bev":
                space = spaces.Box(0, 255, space.shape, np.uint8)
            elif key == "rgb":
                h, w, c = space.shape
                space = spaces.Box(0, 255, (c, h, w), np.uint8)
            elif key == "pose":
                space = spaces.Box(-np.inf, np.inf, space.shape, np.float32)
            obs[key] = space
        self.observation_space = spaces.Dict(obs)
        self.normalize_actions = normalize_actions
        if normalize_actions:
            low, high = env.action_space.low, env.action_space.high
            self._scale, self._offset = (high - low) / 2.0, (high + low) / 2.0
            self.action_space = spaces.Box(-1.0, 1.0, env.action_space.shape, np.float32)

    def observation(self, obs: dict[str, Any]) -> dict[str, Any]:
        out = dict(obs)
        out["command"] = int(obs["command"]) - self._command_start
        if "bev" in obs:
            out["bev"] = obs["bev"] * np.uint8(255)
        if "rgb" in obs:
            out["rgb"] = np.ascontiguousarray(obs["rgb"].transpose(2, 0, 1))
        out["pose"] = np.asarray(obs["pose"], np.float32)
        return out

    def action(self, action) -> np.ndarray:
        """The env's ``[steer, throttle, brake]`` of this wrapper's action (None, for an AgentDriver inside, as is)."""
        if action is None:
            return None
        a = np.asarray(action, np.float32).reshape(self.env.action_space.shape)
        if not self.normalize_actions:
            return a
        return (np.clip(a, -1.0, 1.0) * self._scale + self._offset).astype(np.float32)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        return self.observation(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(self.action(action))
        return self.observation(obs), reward, terminated, truncated, info


def load_agent(agent: Any, checkpoint: Path | str | None = None):
    """An agent for :class:`AgentDriver`: ``agent`` is an object with ``reset()`` and ``act(obs)`` (used as it
    is), an agent name (``"autopilot"``, or ``"privileged"`` / ``"camera"`` / ``"direct"`` with ``checkpoint``)
    or the path of an lbc checkpoint (``.pt``; its kind picks the agent). Builds it with
    :func:`lbc.agents.registry.make_agent`, imported here, lazily: the env sits below the agents."""
    if hasattr(agent, "act") and hasattr(agent, "reset"):
        if checkpoint is not None:
            raise LbcError("checkpoint= is for an agent given by name; this agent object is used as it is")
        return agent
    if not isinstance(agent, (str, Path)):
        raise LbcError(f"agent must be one of {', '.join(AGENT_NAMES)}, the path of a checkpoint (.pt) or an "
                       f"object with reset() and act(obs); got {type(agent).__name__}")
    from lbc.agents.registry import make_agent

    if isinstance(agent, str) and agent.lower() in AGENT_NAMES:
        name = agent.lower()
        if name == "autopilot" and checkpoint is not None:
            raise LbcError("the autopilot takes no checkpoint=")
        if name != "autopilot" and checkpoint is None:
            raise LbcError(f"the {name} agent needs checkpoint= (a model.pt written by `lbc train`, e.g. "
                           f"checkpoints/cpu/{'teacher' if name == 'privileged' else 'student'}.pt)")
        return make_agent(name, None if checkpoint is None else Path(checkpoint))
    path = Path(agent)
    if not path.is_file() and path.suffix != ".pt":
        raise LbcError(f"unknown agent {str(agent)!r}; valid choices: {', '.join(AGENT_NAMES)} or the path of a "
                       "checkpoint (.pt)")
    if checkpoint is not None:
        raise LbcError("give the checkpoint either as agent= or as checkpoint=, not both")
    from lbc.train.common import load_checkpoint

    payload = load_checkpoint(path)
    name = "privileged" if payload["kind"] == "privileged" else "direct" if payload.get("stage") == "direct" \
        else "camera"
    return make_agent(name, path)


def config_for_agent(config, agent, given: frozenset[str] = frozenset()):
    """``config`` (an :class:`~lbc.env.urban.EnvConfig`) changed as ``agent`` needs it, as ``lbc drive`` does:
    the agent's sensors added (only them, where ``"sensors"`` is not in ``given``), its camera and who drives
    the ego (SUMO for the autopilot). One clear error where ``given`` (the keyword arguments the user set)
    asks for something else."""
    sensors = tuple(getattr(agent, "sensors", ()))
    ego_driver = getattr(agent, "ego_driver", "agent")
    camera = getattr(agent, "camera_config", None)
    name = getattr(agent, "name", type(agent).__name__)
    if "ego_driver" in given and config.world.ego_driver != ego_driver:
        raise LbcError(f"the {name} agent needs ego_driver={ego_driver!r}, not {config.world.ego_driver!r}; "
                       "leave ego_driver out with agent=")
    if camera is not None and "camera" in given and config.camera != camera:
        raise LbcError(f"the {name} agent reads a {camera.width_px}x{camera.height_px} camera as its checkpoint "
                       "records; leave camera out with agent=")
    base = config.sensors if "sensors" in given else ()
    return dataclasses.replace(config, sensors=tuple(dict.fromkeys((*base, *sensors))),
                               camera=camera or config.camera,
                               world=dataclasses.replace(config.world, ego_driver=ego_driver))


def check_agent_fits(config, agent) -> None:
    """One clear error where an env of ``config`` cannot give ``agent`` what it reads (sensors, camera, who
    drives the ego, the BEV of its checkpoint)."""
    name = getattr(agent, "name", type(agent).__name__)
    missing = [s for s in getattr(agent, "sensors", ()) if s not in config.sensors]
    if missing:
        raise LbcError(f"the {name} agent reads sensors {', '.join(missing)}, which this env does not render; "
                       f"make it with sensors including {', '.join(missing)}")
    ego_driver = getattr(agent, "ego_driver", "agent")
    if config.world.ego_driver != ego_driver:
        raise LbcError(f"the {name} agent needs an env made with ego_driver={ego_driver!r}, this one has "
                       f"{config.world.ego_driver!r}")
    camera = getattr(agent, "camera_config", None)
    if camera is not None and "rgb" in getattr(agent, "sensors", ()) and config.camera != camera:
        raise LbcError(f"the {name} agent reads the {camera.width_px}x{camera.height_px} camera its checkpoint "
                       f"records; this env renders {config.camera.width_px}x{config.camera.height_px}: make it with "
                       "camera=agent.camera_config")
    if getattr(agent, "profile", None) is not None and "bev" in getattr(agent, "sensors", ()) \
            and config.bev != BevConfig():
        raise LbcError(f"the {name} agent reads lbc's default BEV (BevConfig()); this env renders {config.bev}")


class AgentDriver(gym.Wrapper):
    """An agent drives inside the env: ``step(action)`` ignores ``action`` and applies ``agent.act(obs)`` to the
    observation the env returned last (``reset()`` resets the agent after the env, as ``lbc drive`` does, so an
    episode is the one ``lbc drive`` drives, bit for bit). ``info["agent_control"]`` is the agent's
    ``[steer, throttle, brake]``.

    ``agent``: an object with ``reset()`` and ``act(obs)`` (optionally ``sensors``, ``ego_driver``,
    ``camera_config`` as :class:`lbc.agents.base.Agent` has them), or a name / checkpoint path that
    :func:`load_agent` builds (lbc.agents is imported then, not before). The env must give the agent what it
    reads (:func:`check_agent_fits`); ``gymnasium.make("lbc/UrbanDrive-v0", agent=...)`` makes it so.
    Wrap the env itself (an :class:`RLReady` goes outside this wrapper, never inside).
    """

    def __init__(self, env: gym.Env, agent: Any, checkpoint: Path | str | None = None):
        super().__init__(env)
        if env.observation_space != env.unwrapped.observation_space:
            raise LbcError("AgentDriver must wrap the env's own observations: put RLReady outside it")
        self.agent = load_agent(agent, checkpoint)
        check_agent_fits(env.unwrapped.config, self.agent)
        self._obs: dict[str, Any] | None = None

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.agent.reset()
        self._obs = obs
        return obs, info

    def step(self, action=None):
        if self._obs is None:
            raise LbcError("reset() the env before step()")
        control = self.agent.act(self._obs)
        obs, reward, terminated, truncated, info = self.env.step(control)
        info["agent_control"] = np.asarray(control, np.float64).tolist()
        self._obs = obs
        return obs, reward, terminated, truncated, info
