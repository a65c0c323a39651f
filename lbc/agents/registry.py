"""Agents by name, as the CLI and benchmarks refer to them."""

from __future__ import annotations

from pathlib import Path

from lbc.agents.autopilot import AutopilotAgent
from lbc.agents.base import Agent
from lbc.errors import LbcError, choose

AGENT_NAMES: tuple[str, ...] = ("autopilot",)


def make_agent(name: str, checkpoint: Path | None = None) -> Agent:
    """Build the named agent; learned agents load ``checkpoint``."""
    name = choose("agent", name, AGENT_NAMES)
    if name == "autopilot":
        if checkpoint is not None:
            raise LbcError("the autopilot takes no --checkpoint")
        return AutopilotAgent()
    raise AssertionError(name)
