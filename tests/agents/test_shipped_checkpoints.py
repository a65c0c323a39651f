"""The shipped checkpoints load with their configs and drive: a short episode of each in the test town."""

import json
from pathlib import Path

import pytest

from lbc.agents.checkpoints import load_checkpoint
from lbc.agents.registry import make_agent
from lbc.drive import drive
from lbc.env.urban import EnvConfig
from lbc.profiles import get_profile
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import WorldConfig

CHECKPOINTS = Path(__file__).resolve().parents[2] / "checkpoints" / "cpu"
SHIPPED = [("teacher", "privileged", "privileged"), ("student", "camera", "dagger"), ("direct", "direct", "direct")]


@pytest.mark.parametrize("name, agent, stage", SHIPPED)
def test_a_shipped_checkpoint_is_its_stage_of_the_cpu_profile_and_drives(name, agent, stage):
    payload = load_checkpoint(CHECKPOINTS / f"{name}.pt")
    config = json.loads((CHECKPOINTS / f"{name}.json").read_text())
    assert payload["stage"] == config["stage"] == stage
    assert config["profile"] == json.loads(json.dumps(get_profile("cpu").to_dict()))  # the cpu profile of today
    world = WorldConfig(town="town02", weather="WetSunset", traffic=TrafficConfig("empty"))
    metrics = drive(make_agent(agent, CHECKPOINTS / f"{name}.pt"), EnvConfig(world=world), seed=0, steps=80,
                    progress=False)
    assert metrics["steps"] == 80 and metrics["distance_m"] > 20.0 and not metrics["collisions"]
