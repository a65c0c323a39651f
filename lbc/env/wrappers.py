"""Env wrappers: video recording of the composed camera | BEV frame; RL-ready spaces (:class:`RLReady`).
An lbc agent driving inside the env is :class:`lbc.agents.gym_env.AgentDriver` (the agents sit above the env)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lbc.env.overlay import EventMarks, FrameLabels, compose_frame
from lbc.errors import LbcError

class VideoRecorder(gym.Wrapper):
    """Writes one composed frame per step to an .mp4 (atomically: a temp file renamed on close).

    ``agent``: the agent that drives (optional): each step's frame names it and overlays its predicted waypoints,
    read from its ``waypoints_bev_px`` / ``waypoints_rgb_px`` after it acted (the reset's frame has none: it has
    not acted yet). Without one, set ``waypoints_bev_px`` / ``waypoints_rgb_px`` here before a step.
    Every frame shows the route completion; a collision or red light marks the frames of the next second.
    """

    def __init__(self, env: gym.Env, path: Path, fps: int = 10, agent: Any = None):
        super().__init__(env)
        self.agent = agent
        import imageio.v2 as imageio

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._tmp = self.path.with_name(f".{self.path.stem}.{os.getpid()}.tmp{self.path.suffix}")
        self._writer = imageio.get_writer(self._tmp, fps=fps, codec="libx264", quality=7, macro_block_size=16)
        self.waypoints_bev_px: np.ndarray | None = None
        self.waypoints_rgb_px: np.ndarray | None = None
        self.frames = 0
        self._marks = EventMarks(fps)

    def _write(self, obs: dict, info: dict) -> None:
        base = self.env.unwrapped
        labels = FrameLabels(agent=str(getattr(self.agent, "name", "") or ""),
                             route_completion=info.get("route_completion", 0.0), events=self._marks.update(info))
        frame = compose_frame(base.snapshot, obs.get("rgb"), obs.get("bev"), base.config.bev,
                              self.waypoints_bev_px, self.waypoints_rgb_px, labels)
        self._writer.append_data(frame)
        self.frames += 1

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        if self.agent is not None:
            self.waypoints_bev_px = self.waypoints_rgb_px = None
        self._marks.reset()
        self._write(obs, info)
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if self.agent is not None:
            self.waypoints_bev_px = getattr(self.agent, "waypoints_bev_px", None)
            self.waypoints_rgb_px = getattr(self.agent, "waypoints_rgb_px", None)
        self._write(obs, info)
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
