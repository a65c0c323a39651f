"""The agent interface every driver implements (autopilot and learned agents alike)."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np


class Agent(Protocol):
    """``sensors``: the observations it needs (the env renders only those);
    ``ego_driver``: "agent" when ``act`` drives the car, "autopilot" when SUMO's driver does."""

    name: str
    sensors: tuple[str, ...]
    ego_driver: str

    def reset(self) -> None:
        """Forget any state of the previous episode."""

    def act(self, obs: dict[str, Any]) -> np.ndarray:
        """The control ``[steer, throttle, brake]`` for this observation."""
