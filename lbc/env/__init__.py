"""Gymnasium env composing the SUMO world and the sensors; registry of env ids; wrappers."""

import gymnasium

from lbc.env.urban import UrbanDriveEnv, EnvConfig, SENSORS  # noqa: F401

ENV_ID = "lbc/UrbanDrive-v0"
if ENV_ID not in gymnasium.registry:
    gymnasium.register(ENV_ID, entry_point="lbc.env.urban:UrbanDriveEnv")
