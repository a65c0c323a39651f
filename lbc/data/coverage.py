"""How often episodes drove each junction passage of a town (entry edge -> exit edge), and the test for a route
that passes one of the rarest early on: DAgger's rollouts can aim at the places the data leaves out."""

from __future__ import annotations

from typing import Any, Iterable

from lbc.errors import LbcError
from lbc.sim.roadmap import RoadMap
from lbc.sim.routes import Route, build_route

Passage = tuple[str, str]  # (the edge before the junction, the edge after it)


def town_passages(roadmap: RoadMap) -> list[Passage]:
    """Every passage a car can take from one road to another (turnarounds left out)."""
    car_edges = {e.getID() for e in roadmap.car_edges}
    passages = set()
    for edge in roadmap.car_edges:
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                to = conn.getTo().getID()
                if to in car_edges and conn.getDirection() != "t":
                    passages.add((edge.getID(), to))
    return sorted(passages)


def route_passages(route: Route) -> list[Passage]:
    """The passages of ``route`` in order (junction i joins edges i and i + 1)."""
    return list(zip(route.edges[:-1], route.edges[1:]))


class PassageCounts:
    """Driven passages per town passage, from episodes' ``meta.json`` (route edges and route completion)."""

    def __init__(self, roadmap: RoadMap, metas: Iterable[dict[str, Any]] = ()):
        self.roadmap = roadmap
        self.counts: dict[Passage, int] = dict.fromkeys(town_passages(roadmap), 0)
        for meta in metas:
            self.add_meta(meta)

    def add(self, route: Route, driven_m: float) -> None:
        """Count the passages of ``route`` whose junction the car left within its first ``driven_m``."""
        for passage, junction in zip(route_passages(route), route.junctions):
            if junction.s_exit_m <= driven_m and passage in self.counts:
                self.counts[passage] += 1

    def add_meta(self, meta: dict[str, Any]) -> None:
        """Count an episode's driven passages from its ``meta.json``."""
        edges, completion = meta.get("route_edges"), meta.get("route_completion")
        if not edges or completion is None:
            return  # an episode without its route (none written by lbc) adds nothing
        try:
            route = build_route(self.roadmap, list(edges))
        except LbcError:
            return  # a route of another net
        self.add(route, float(completion) * route.length_m)

    def rare(self) -> set[Passage]:
        """The passages driven least (those at the lowest count)."""
        low = min(self.counts.values(), default=0)
        return {p for p, c in self.counts.items() if c == low}

    def passes_rare_within(self, route: Route, within_m: float) -> bool:
        """Whether ``route`` enters one of the least-driven passages within its first ``within_m``."""
        rare = self.rare()
        return any(p in rare and j.s_entry_m <= within_m for p, j in zip(route_passages(route), route.junctions))
