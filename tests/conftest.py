"""Shared fixtures: small built-in towns and their road maps (built once per test run)."""

from pathlib import Path

import pytest

CARLA_TOWNS = Path(__file__).resolve().parents[2] / "shared" / "carla-towns"


def carla_net(name: str) -> Path:
    path = CARLA_TOWNS / f"{name}.net.xml"
    if not path.exists():
        pytest.skip(f"{path} not present")
    return path


@pytest.fixture(scope="session")
def town01_map():
    from lbc.sim.roadmap import load_roadmap
    from lbc.sim.towns import resolve_town

    return load_roadmap(resolve_town("town01").net_path)
