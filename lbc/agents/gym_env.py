"""The Gymnasium entry point of ``lbc/UrbanDrive-v0`` (registered by ``import lbc``): the env, optionally driven
by an lbc agent (:class:`AgentDriver`) and optionally with RL-ready spaces (:class:`~lbc.env.wrappers.RLReady`).
It sits at the agents' layer, since it builds agents by name or checkpoint."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from lbc.agents.checkpoints import load_checkpoint
from lbc.agents.registry import AGENT_NAMES, make_agent
from lbc.env.episode import env_config_for
from lbc.env.urban import EnvConfig, UrbanDriveEnv, env_config
from lbc.env.wrappers import RLReady
from lbc.errors import LbcError
from lbc.sensors.bev import BevConfig


def make_env(config: EnvConfig | None = None, render_mode: str | None = None, *, agent: Any = None,
             checkpoint: Path | str | None = None, rl_ready: bool = False, **kwargs: Any) -> gym.Env:
    """An :class:`~lbc.env.urban.UrbanDriveEnv` of ``config`` or of the keyword arguments of
    :func:`~lbc.env.urban.env_config` (``town``, ``weather``, ``traffic``, ``sensors``, ``max_steps``, ...).

    ``agent``: an lbc agent drives (:class:`AgentDriver`; ``step``'s action is ignored):
    ``"autopilot"``, ``"privileged"`` / ``"camera"`` / ``"direct"`` with ``checkpoint``, a checkpoint path, or
    an object with ``reset()`` and ``act(obs)``. The env is set up as the agent needs, as ``lbc drive`` does:
    its sensors (only them unless ``sensors`` is given too), its camera, SUMO driving for the autopilot.

    ``rl_ready``: wrap in :class:`~lbc.env.wrappers.RLReady` (``command`` 0..3 ``Discrete(4)``, BEV 0/255,
    actions in [-1, 1]) for RL libraries such as Stable-Baselines3.
    """
    if not isinstance(rl_ready, bool):
        raise LbcError(f"invalid rl_ready={rl_ready!r}; rl_ready must be True or False")
    if agent is None:
        if checkpoint is not None:
            raise LbcError("checkpoint= needs agent= (privileged, camera or direct)")
        env: gym.Env = UrbanDriveEnv(config, render_mode=render_mode, **kwargs)
    else:
        if config is not None and kwargs:
            raise LbcError(f"pass either config= or keyword arguments ({', '.join(kwargs)}), not both")
        cfg = config if config is not None else env_config(**kwargs)
        the_agent = load_agent(agent, checkpoint)
        if config is None:  # set up as the agent needs; a config given whole is checked, not changed
            cfg = config_for_agent(cfg, the_agent, frozenset(kwargs))
        env = AgentDriver(UrbanDriveEnv(cfg, render_mode=render_mode), the_agent)
    if rl_ready:
        env = RLReady(env)
    return env


make_env.metadata = UrbanDriveEnv.metadata  # gymnasium.make reads the render modes here


def load_agent(agent: Any, checkpoint: Path | str | None = None):
    """An agent for :class:`AgentDriver`: ``agent`` is an object with ``reset()`` and ``act(obs)`` (used as it
    is), an agent name (``"autopilot"``, or ``"privileged"`` / ``"camera"`` / ``"direct"`` with ``checkpoint``)
    or the path of an lbc checkpoint (``.pt``; its kind picks the agent)."""
    if hasattr(agent, "act") and hasattr(agent, "reset"):
        if checkpoint is not None:
            raise LbcError("checkpoint= is for an agent given by name; this agent object is used as it is")
        return agent
    if not isinstance(agent, (str, Path)):
        raise LbcError(f"agent must be one of {', '.join(AGENT_NAMES)}, the path of a checkpoint (.pt) or an "
                       f"object with reset() and act(obs); got {type(agent).__name__}")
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
    payload = load_checkpoint(path)
    name = "privileged" if payload["kind"] == "privileged" else "direct" if payload.get("stage") == "direct" \
        else "camera"
    return make_agent(name, path)


def config_for_agent(config, agent, given: frozenset[str] = frozenset()):
    """``config`` (an :class:`~lbc.env.urban.EnvConfig`) changed as ``agent`` needs it, as ``lbc drive`` does:
    the agent's sensors added (only them, where ``"sensors"`` is not in ``given``), its camera and who drives
    the ego (SUMO for the autopilot), as :func:`lbc.env.episode.env_config_for` makes it for every caller. One
    clear error where ``given`` (the keyword arguments the user set) asks for something else."""
    ego_driver = getattr(agent, "ego_driver", "agent")
    camera = getattr(agent, "camera_config", None)
    name = getattr(agent, "name", type(agent).__name__)
    if "ego_driver" in given and config.world.ego_driver != ego_driver:
        raise LbcError(f"the {name} agent needs ego_driver={ego_driver!r}, not {config.world.ego_driver!r}; "
                       "leave ego_driver out with agent=")
    if camera is not None and "camera" in given and config.camera != camera:
        raise LbcError(f"the {name} agent reads a {camera.width_px}x{camera.height_px} camera as its checkpoint "
                       "records; leave camera out with agent=")
    return env_config_for(agent, config=config, sensors=config.sensors if "sensors" in given else ())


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
    :func:`load_agent` builds. The env must give the agent what it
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
