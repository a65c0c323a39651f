"""Gymnasium env composing the SUMO world and the sensors; its entry point; wrappers.

``import lbc`` registers ``lbc/UrbanDrive-v0`` (entry point :func:`lbc.env.factory.make_env`)."""

from lbc import ENV_ID  # noqa: F401
from lbc.env.factory import make_env  # noqa: F401
from lbc.env.urban import ENV_KWARGS, SENSORS, EnvConfig, UrbanDriveEnv, env_config  # noqa: F401
from lbc.env.wrappers import AgentDriver, RLReady  # noqa: F401
