"""lbc: Learning by Cheating on an embedded SUMO urban world.

``import lbc`` registers the Gymnasium env ``lbc/UrbanDrive-v0`` (by its entry-point string: nothing of the
simulator is imported until ``gymnasium.make``); ``gymnasium.make("lbc:lbc/UrbanDrive-v0")`` imports lbc itself.
"""

__version__ = "0.1.0"

ENV_ID = "lbc/UrbanDrive-v0"


def _register_envs() -> None:
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(ENV_ID, entry_point="lbc.agents.gym_env:make_env")


_register_envs()
