"""The expert ("AT"): SUMO's own driver model drives the ego along the route, obeying signals,
yielding and following. Its policy lives inside the simulation, so the env is told to hand the
ego to SUMO (``ego_driver = "autopilot"``); ``act`` reports the control that the autopilot
effectively applied on the last step (recovered from its motion by the inverse vehicle model)."""

from __future__ import annotations

from typing import Any

import numpy as np


class AutopilotAgent:
    name = "autopilot"
    sensors: tuple[str, ...] = ()
    ego_driver = "autopilot"

    def reset(self) -> None:
        pass

    def act(self, obs: dict[str, Any]) -> np.ndarray:
        return np.asarray(obs["applied_control"], dtype=np.float32)
