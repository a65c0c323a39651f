"""The checks a generated town's net passes before it is handed out: every road reachable from every other by car
without turning back (a route never asks for a U-turn), and no road shorter than a command's window."""

from __future__ import annotations

from pathlib import Path

import sumolib

from lbc.sim.netgraph import car_connections, is_u_turn, reachable
from lbc.sim.town_defs import CAR_CLASS

MIN_ROAD_M = 25.0  # a turn command holds from 15 m before a junction to 8 m past it (lbc.sim.routes)


def net_problems(net_path: Path) -> list[str]:
    """What is wrong with a net for driving (empty: nothing)."""
    net = sumolib.net.readNet(str(net_path), withInternal=False)
    edges = [e for e in net.getEdges() if not e.getFunction() and e.allows(CAR_CLASS)]
    if not edges:
        return ["no road for cars"]
    problems = [f"road {e.getID()} is {e.getLength():.1f} m long (shortest allowed {MIN_ROAD_M:.0f} m)"
                for e in edges if e.getLength() < MIN_ROAD_M]
    ids = {e.getID() for e in edges}
    forward: dict[str, set[str]] = {e.getID(): set() for e in edges}
    backward: dict[str, set[str]] = {e.getID(): set() for e in edges}
    for e in edges:
        for nxt in e.getOutgoing():
            if nxt.getID() in ids and not is_u_turn(e, nxt) and car_connections(e, nxt):
                forward[e.getID()].add(nxt.getID())
                backward[nxt.getID()].add(e.getID())
    start = min(ids)
    for graph, fails in ((forward, "cannot be reached from road"), (backward, "cannot reach road")):
        if missing := sorted(ids - reachable(start, graph)):
            problems.append(f"{len(missing)} roads {fails} {start} without a U-turn (e.g. {missing[0]})")
    return problems
