"""The learned agents: predicted waypoints of the commanded branch -> PID controller."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch

from lbc.agents.control import CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, ControllerConfig, WaypointController
from lbc.agents.inference import NetForward, backend_name, compile_forward
from lbc.agents.net_inputs import bev_input, rgb_input
from lbc.agents.projection import GroundProjection, crop_norm_to_ego, norm_to_pixel
from lbc.overrides import apply_overrides
from lbc.profiles import Profile
from lbc.sensors.bev import ego_to_bev_pixel
from lbc.sensors.camera import PIXEL_CENTRE_OFFSET, CameraConfig


class _WaypointAgent:
    ego_driver = "agent"
    controller_config: ControllerConfig
    input_shape: tuple[int, int, int]

    def __init__(self, net: torch.nn.Module, profile: Profile, controller: ControllerConfig | None = None,
                 inference: str | None = None):
        self.net = net.eval()
        self.profile = profile
        self.controller = WaypointController(controller or self.controller_config)
        self.inference = inference  # the backend (lbc.agents.inference); None: OpenVINO on the CPU, else eager
        self.forward: NetForward | None = None  # compiled at the first prediction
        self.waypoints_bev_px: np.ndarray | None = None
        self.waypoints_rgb_px: np.ndarray | None = None
        self.waypoints_ego: np.ndarray | None = None  # the last waypoints driven to (ego frame, metres)

    def reset(self) -> None:
        self.controller.reset()

    def _control(self, waypoints_ego: np.ndarray, obs: dict[str, Any]) -> np.ndarray:
        self.waypoints_ego = waypoints_ego
        self.waypoints_bev_px = ego_to_bev_pixel(waypoints_ego)
        c = self.controller.step(waypoints_ego, int(obs["command"]), float(obs["speed_mps"][0]))
        return np.array([c.steer, c.throttle, c.brake], np.float32)

    @property
    def inference_backend(self) -> str:
        """The backend this agent's net runs on (lbc.agents.inference.INFERENCE_BACKENDS)."""
        return backend_name(self.net, self.inference)

    def refresh_net(self) -> None:
        """Drive with the net's weights as they are now (after training changed them, say): the next prediction
        compiles the net again."""
        self.forward = None

    def predict_all(self, image: np.ndarray, speed_mps: float) -> torch.Tensor:
        """All branches (C, K, 2) in the net's normalised frame for one input array (C, H, W)."""
        if self.forward is None:
            self.forward = compile_forward(self.net, self.input_shape, self.inference)
        return torch.from_numpy(self.forward(image[None], np.array([speed_mps], np.float32))[0])


class PrivilegedAgent(_WaypointAgent):
    """Drives from the ground-truth BEV (the teacher)."""

    name = "privileged"
    sensors: tuple[str, ...] = ("bev",)
    camera_config: CameraConfig | None = None
    controller_config = PRIVILEGED_CONTROLLER

    @property
    def input_shape(self) -> tuple[int, int, int]:
        """The net's input (C, H, W): the downsampled BEV crop."""
        return (self.net.cfg.in_channels, self.profile.bev_crop_px, self.profile.bev_crop_px)

    def waypoints(self, obs: dict[str, Any]) -> np.ndarray:
        """Ego-frame waypoints (K, 2) of the commanded branch."""
        allb = self.predict_all(bev_input(obs["bev"], self.profile), float(obs["speed_mps"][0]))
        return crop_norm_to_ego(allb[int(obs["command"]) - 1]).numpy()

    def act(self, obs: dict[str, Any]) -> np.ndarray:
        return self._control(self.waypoints(obs), obs)


class CameraAgent(_WaypointAgent):
    """Drives from the camera alone (the student)."""

    name = "camera"
    sensors: tuple[str, ...] = ("rgb",)
    controller_config = CAMERA_CONTROLLER

    def __init__(self, net: torch.nn.Module, profile: Profile, controller: ControllerConfig | None = None,
                 inference: str | None = None):
        super().__init__(net, profile, controller, inference)
        self.camera_config = profile.camera
        self.projection = GroundProjection(profile.camera)

    @property
    def input_shape(self) -> tuple[int, int, int]:
        """The net's input (C, H, W): the camera's image."""
        return (3, self.camera_config.height_px, self.camera_config.width_px)

    def act(self, obs: dict[str, Any]) -> np.ndarray:
        branch = self.predict_all(rgb_input(obs["rgb"]), float(obs["speed_mps"][0]))[int(obs["command"]) - 1]
        self.waypoints_rgb_px = (norm_to_pixel(branch, self.projection.size) + PIXEL_CENTRE_OFFSET).numpy()
        return self._control(self.projection.image_norm_to_ego(branch).numpy(), obs)


def agent_controller(name: str, overrides: Mapping[str, str] | None = None) -> ControllerConfig:
    """The controller a learned agent of kind ``name`` drives with: its kind's, with ``overrides`` (the keys of
    ``--set controller.KEY=VALUE`` without the prefix) applied."""
    base = (PrivilegedAgent if name == "privileged" else CameraAgent).controller_config
    return apply_overrides(base, overrides or {}, "controller.")


def load_learned_agent(name: str, checkpoint: Path,
                       controller_overrides: Mapping[str, str] | None = None) -> _WaypointAgent:
    """A privileged or camera agent from its checkpoint (the kind must match the name)."""
    from lbc.agents.checkpoints import load_checkpoint, net_from_checkpoint

    payload = load_checkpoint(checkpoint, "privileged" if name == "privileged" else "camera")
    net, profile = net_from_checkpoint(payload)
    agent = (PrivilegedAgent if name == "privileged" else CameraAgent)(
        net, profile, agent_controller(name, controller_overrides))
    agent.name = name
    return agent
