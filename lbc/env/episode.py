"""One episode loop and one env-config factory for every caller that drives the env: ``lbc drive``, expert
collection, the DAgger and recovery rollouts, the benchmark runner (and the Gymnasium entry point's config).

An agent here is duck-typed: ``reset()`` and ``act(obs)``, and for :func:`env_config_for` optionally ``sensors``,
``ego_driver`` and ``camera_config`` as :class:`lbc.agents.base.Agent` has them (the env sits below the agents).
What a caller does around a step (record a frame, render a side view, mix two policies, hand the wheel to SUMO)
is its hook's or its agent's: a small agent object can wrap the mixing, and the hook gets the observation the
action was chosen from and the snapshot it was rendered from."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from lbc.env.urban import EnvConfig
from lbc.geometry import CONTROL_DT_S
from lbc.sensors.camera import CameraConfig
from lbc.sim.world import WorldConfig


def env_config_for(agent: Any, *, world: WorldConfig | None = None, config: EnvConfig | None = None,
                   sensors: Iterable[str] = (), camera: CameraConfig | None = None, **fields: Any) -> EnvConfig:
    """The env config ``agent`` drives in: ``config`` (default :class:`EnvConfig`), its world replaced by ``world``
    and its other fields by ``fields`` (``max_steps=...``), with

    - the sensors ``sensors`` (extra ones, e.g. both for a video or a dataset) and then the agent's ``sensors``;
    - the agent's ``camera_config`` (a camera agent reads the camera its checkpoint records), else ``camera``,
      else the config's;
    - ``ego_driver`` the agent's (``"autopilot"``: SUMO drives the ego; ``"agent"`` when it has none).
    """
    config = config if config is not None else EnvConfig()
    world = world if world is not None else config.world
    own = tuple(getattr(agent, "sensors", ()))
    return dataclasses.replace(
        config, **fields, sensors=tuple(dict.fromkeys((*sensors, *own))),
        camera=getattr(agent, "camera_config", None) or camera or config.camera,
        world=dataclasses.replace(world, ego_driver=getattr(agent, "ego_driver", "agent")))


@dataclass
class Episode:
    """An episode as :func:`run_episode` drives it (its hook sees it grow): the reset's info, the steps taken, every
    collision and red light, the last step's info and observation; ``reason``: what the hook stopped it with
    (``None`` where the env ended it, terminated or truncated)."""

    reset_info: dict[str, Any]
    steps: int = 0
    collisions: list[dict] = field(default_factory=list)
    red_lights: list[dict] = field(default_factory=list)
    info: dict[str, Any] | None = None
    obs: dict[str, Any] | None = None
    terminated: bool = False
    truncated: bool = False
    reason: Any = None


@dataclass
class Step:
    """One step, for :func:`run_episode`'s hook: ``obs`` the observation the agent acted on and ``snapshot`` the
    world snapshot it was rendered from (both from before the step), ``action`` what the agent returned, then
    what ``env.step`` returned; ``episode`` the episode so far (this step's events counted)."""

    episode: Episode
    obs: dict[str, Any]
    snapshot: Any
    action: Any
    next_obs: dict[str, Any]
    reward: float
    terminated: bool
    truncated: bool
    info: dict[str, Any]

    @property
    def time_s(self) -> float:
        """Simulation time of ``obs`` (the step began there)."""
        return self.info["time_s"] - CONTROL_DT_S

    @property
    def control(self) -> list[float]:
        """The control the ego applied this step (the action clipped, or what SUMO's autopilot did)."""
        return self.info["applied_control"]


def run_episode(env, agent, *, seed: int | None = None, options: dict[str, Any] | None = None,
                on_step: Callable[[Step], Any] | None = None) -> Episode:
    """Reset ``env`` (``seed``, ``options``) and then ``agent``; step with ``agent.act(obs)`` until the env ends the
    episode (terminated or truncated) or ``on_step`` returns something other than ``None`` (the stop reason,
    kept as ``Episode.reason``; the hook sees every step, the last one too)."""
    obs, reset_info = env.reset(seed=seed, options=options)
    agent.reset()
    episode = Episode(reset_info=reset_info, obs=obs)
    base = env.unwrapped
    while True:
        snapshot = base.snapshot
        action = agent.act(obs)
        next_obs, reward, terminated, truncated, info = env.step(action)
        episode.steps += 1
        episode.collisions += info["collisions"]
        episode.red_lights += info["red_lights"]
        episode.info, episode.obs, episode.terminated, episode.truncated = info, next_obs, terminated, truncated
        if on_step is not None:
            episode.reason = on_step(Step(episode, obs, snapshot, action, next_obs, reward, terminated, truncated,
                                          info))
        obs = next_obs
        if episode.reason is not None or terminated or truncated:
            return episode

