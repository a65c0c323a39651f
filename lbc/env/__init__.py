"""Gymnasium env composing the SUMO world and the sensors; wrappers.

``import lbc`` registers ``lbc/UrbanDrive-v0`` (entry point :func:`lbc.agents.gym_env.make_env`, which can also let
an lbc agent drive); the one episode loop (:func:`run_episode`) and env config of an agent (:func:`env_config_for`)
that every driving caller shares."""

from lbc.env.episode import Episode, Step, env_config_for, run_episode  # noqa: F401
from lbc.env.urban import ENV_KWARGS, SENSORS, EnvConfig, UrbanDriveEnv, env_config  # noqa: F401
from lbc.env.wrappers import RLReady  # noqa: F401
