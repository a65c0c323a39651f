"""The entry point of ``gymnasium.make("lbc/UrbanDrive-v0", ...)`` (registered by ``import lbc``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from lbc.env.urban import EnvConfig, UrbanDriveEnv, env_config
from lbc.errors import LbcError


def make_env(config: EnvConfig | None = None, render_mode: str | None = None, *, agent: Any = None,
             checkpoint: Path | str | None = None, rl_ready: bool = False, **kwargs: Any) -> gym.Env:
    """An :class:`~lbc.env.urban.UrbanDriveEnv` of ``config`` or of the keyword arguments of
    :func:`~lbc.env.urban.env_config` (``town``, ``weather``, ``traffic``, ``sensors``, ``max_steps``, ...).

    ``agent``: an lbc agent drives (:class:`~lbc.env.wrappers.AgentDriver`; ``step``'s action is ignored):
    ``"autopilot"``, ``"privileged"`` / ``"camera"`` / ``"direct"`` with ``checkpoint``, a checkpoint path, or
    an object with ``reset()`` and ``act(obs)``. The env is set up as the agent needs, as ``lbc drive`` does:
    its sensors (only them unless ``sensors`` is given too), its camera, SUMO driving for the autopilot.
    lbc.agents is imported then, lazily (the env sits below the agents).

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
        from lbc.env.wrappers import AgentDriver, config_for_agent, load_agent

        if config is not None and kwargs:
            raise LbcError(f"pass either config= or keyword arguments ({', '.join(kwargs)}), not both")
        cfg = config if config is not None else env_config(**kwargs)
        the_agent = load_agent(agent, checkpoint)
        if config is None:  # set up as the agent needs; a config given whole is checked, not changed
            cfg = config_for_agent(cfg, the_agent, frozenset(kwargs))
        env = AgentDriver(UrbanDriveEnv(cfg, render_mode=render_mode), the_agent)
    if rl_ready:
        from lbc.env.wrappers import RLReady

        env = RLReady(env)
    return env


make_env.metadata = UrbanDriveEnv.metadata  # gymnasium.make reads the render modes here
