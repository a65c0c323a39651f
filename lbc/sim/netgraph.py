"""The net as a graph for cars: connections between edges, U-turns, the lanes a route drives, shortest paths."""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Mapping

from lbc.sim.town_defs import CAR_CLASS


def reachable(start: str, neighbours: Mapping[str, Iterable[str]]) -> set[str]:
    """Every node reachable from ``start`` (itself included) along ``neighbours``."""
    seen, todo = set(), [start]
    while todo:
        node = todo.pop()
        if node not in seen:
            seen.add(node)
            todo += [n for n in neighbours[node] if n not in seen]
    return seen


def is_u_turn(edge, next_edge) -> bool:
    """Whether driving from ``edge`` onto ``next_edge`` turns back: a turnaround connection, or the reverse edge."""
    if edge.getFromNode() is next_edge.getToNode() and edge.getToNode() is next_edge.getFromNode():
        return True
    return any(c.getDirection() == "t" for c in car_connections(edge, next_edge))


def car_connections(edge, next_edge) -> list:
    """The connections from ``edge``'s car lanes onto ``next_edge``'s, in lane order."""
    return [c for lane in edge.getLanes() if lane.allows(CAR_CLASS) for c in lane.getOutgoing()
            if c.getTo() is next_edge and c.getToLane().allows(CAR_CLASS)]


def _default_connection(connections: list):
    """The connection a route takes where no lane is needed: the last straight one, else the first."""
    straight = [c for c in connections if c.getDirection() == "s"]
    return straight[-1] if straight else connections[0]


def plan_connections(edges: list) -> list | None:
    """One connection per consecutive pair of ``edges`` (sumolib edges), chosen from the goal back: each arrives on
    the lane nearest the one the next junction leaves from, so the route changes lane as little as it can. None
    where a pair is not connected for cars."""
    options = [car_connections(a, b) for a, b in zip(edges[:-1], edges[1:])]
    if any(not o for o in options):
        return None
    chosen: list = []
    for connections in reversed(options):
        default = _default_connection(connections)
        if not chosen:
            chosen.append(default)
            continue
        needed = chosen[-1].getFromLane().getIndex()
        chosen.append(min(connections, key=lambda c: (abs(c.getToLane().getIndex() - needed), c is not default)))
    return chosen[::-1]


def shortest_path_without_u_turns(net, start_edge, goal_edge) -> list | None:
    """The shortest sequence of edges from ``start_edge`` to ``goal_edge`` of ``net`` for cars that never turns back
    (:func:`is_u_turn`); cost: the lengths of the edges and junction passages driven. None when none exists."""
    best = {start_edge.getID(): 0.0}
    previous: dict[str, object] = {}
    queue = [(0.0, start_edge.getID(), start_edge)]
    while queue:
        cost, edge_id, edge = heapq.heappop(queue)
        if cost > best[edge_id]:
            continue
        if edge is goal_edge:
            path = [edge]
            while path[-1].getID() in previous:
                path.append(previous[path[-1].getID()])
            return path[::-1]
        for next_edge in sorted(edge.getOutgoing(), key=lambda e: e.getID()):
            if next_edge.getFunction() or not next_edge.allows(CAR_CLASS) or is_u_turn(edge, next_edge):
                continue
            connections = car_connections(edge, next_edge)
            if not connections:
                continue
            new_cost = cost + edge.getLength() + _passage_length_m(net, connections[0], next_edge)
            if new_cost < best.get(next_edge.getID(), float("inf")) - 1e-9:
                best[next_edge.getID()] = new_cost
                previous[next_edge.getID()] = edge
                heapq.heappush(queue, (new_cost, next_edge.getID(), next_edge))
    return None


def _passage_length_m(net, connection, next_edge) -> float:
    """Length of a connection's internal lanes (a chain where its junction has internal junctions)."""
    total, via = 0.0, connection.getViaLaneID()
    while via:
        lane = net.getLane(via)
        total += lane.getLength()
        via = next((c.getViaLaneID() for c in lane.getOutgoing() if c.getTo() is next_edge), "")
    return total
