"""Env wrappers: video recording of the composed camera | BEV frame."""

from __future__ import annotations

import os
from pathlib import Path

import gymnasium as gym
import numpy as np

from lbc.env.overlay import compose_frame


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
