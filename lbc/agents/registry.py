"""Agents by name, as the CLI and benchmarks refer to them."""

from __future__ import annotations

from pathlib import Path

from lbc.agents.autopilot import AutopilotAgent
from lbc.agents.base import Agent
from lbc.errors import LbcError, choose

AGENT_NAMES: tuple[str, ...] = ("autopilot", "privileged", "camera", "direct")


def make_agent(name: str, checkpoint: Path | None = None) -> Agent:
    """Build the named agent; learned agents load ``checkpoint``."""
    name = choose("agent", name, AGENT_NAMES)
    if name == "autopilot":
        if checkpoint is not None:
            raise LbcError("the autopilot takes no --checkpoint")
        return AutopilotAgent()
    if checkpoint is None:
        raise LbcError(f"the {name} agent needs --checkpoint (a model.pt written by `lbc train`)")
    from lbc.agents.learned import load_learned_agent

    return load_learned_agent(name, Path(checkpoint))
