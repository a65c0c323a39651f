"""Agents by name, as the CLI and benchmarks refer to them."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from lbc.agents.autopilot import AutopilotAgent
from lbc.agents.base import Agent
from lbc.errors import LbcError, choose

AGENT_NAMES: tuple[str, ...] = ("autopilot", "privileged", "camera", "direct")


def make_agent(name: str, checkpoint: Path | None = None,
               controller_overrides: Mapping[str, str] | None = None) -> Agent:
    """Build the named agent; learned agents load ``checkpoint`` and drive with its controller, single fields
    replaced by ``controller_overrides``."""
    name = choose("agent", name, AGENT_NAMES)
    if name == "autopilot":
        if checkpoint is not None:
            raise LbcError("the autopilot takes no --checkpoint")
        if controller_overrides:
            raise LbcError("the autopilot drives with SUMO's car following, not the waypoint controller; "
                           "--set controller.KEY=VALUE applies to the learned agents")
        return AutopilotAgent()
    if checkpoint is None:
        raise LbcError(f"the {name} agent needs --checkpoint (a model.pt written by `lbc train`)")
    from lbc.agents.learned import load_learned_agent

    return load_learned_agent(name, Path(checkpoint), controller_overrides)
