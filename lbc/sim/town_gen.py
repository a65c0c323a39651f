"""Procedural towns: a town definition drawn from a seed, in the manner of the paper's towns (two-lane roads, T- and
four-way junctions with signals, a ring road, blocks of buildings), with the variety theirs lack: roads meeting
at 60-120°, curved roads, blocks of 50-200 m, junctions of different sizes.

A draw is a jittered grid: column and row spacings, each node moved off the grid, inner roads removed (T-junctions,
larger blocks), some roads bent into arcs, a junction radius per junction. :mod:`lbc.sim.town_checks` checks the
built net; a draw whose net fails them is redrawn from the next sub-seed, so a town name always stands for the
same net.

Names: ``gen:S[:SIZE[:STYLE]]`` (seed S, size small | medium | large, style carla | grid | random; default medium,
carla), and the named splits ``gen:train:K`` (seed K, K < 1000), ``gen:val:K`` (seed 1000 + K) and
``gen:test:K`` (seed 2000 + K), K = 0..4 for validation and test: choose on validation towns, report on test towns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lbc.errors import LbcError, choose
from lbc.sim.netgraph import reachable
from lbc.sim.town_defs import CAR_CLASS

SIZES: dict[str, int] = {"small": 3, "medium": 4, "large": 5}  # grid nodes per side
STYLES: tuple[str, ...] = ("carla", "grid", "random")
SPLIT_SEEDS: dict[str, tuple[int, int]] = {"train": (0, 1000), "val": (1000, 5), "test": (2000, 5)}  # first, count
SPACING_M = (60.0, 200.0)  # of neighbouring grid lines: blocks of about 50-200 m once the nodes are moved
MIN_ANGLE_DEG = 60.0  # the sharpest angle at which two roads may meet
JUNCTION_RADIUS_M = (4.0, 7.0)  # SUMO's default radius up to the built-in towns'
GEN_PREFIX = "gen:"


@dataclass(frozen=True)
class StyleParams:
    jitter: float  # node moved by up to this share of its neighbouring spacings
    removal: float  # chance of an inner road to be left out
    curve: float  # chance of a road of 80 m or more to be bent
    sagitta: tuple[float, float]  # a bent road's bulge, as a share of its length


STYLE_PARAMS: dict[str, StyleParams] = {
    "carla": StyleParams(0.18, 0.25, 0.3, (0.06, 0.14)),
    "grid": StyleParams(0.0, 0.25, 0.0, (0.0, 0.0)),
    "random": StyleParams(0.24, 0.35, 0.5, (0.05, 0.11)),
}


@dataclass(frozen=True)
class TownSpec:
    """What a generated town is drawn from."""

    seed: int
    size: str = "medium"
    style: str = "carla"

    @property
    def name(self) -> str:
        return f"{GEN_PREFIX}{self.seed}:{self.size}:{self.style}"


def is_generated_name(town: str) -> bool:
    return town.lower().startswith(GEN_PREFIX)


def parse_generated_name(town: str) -> TownSpec:
    """``gen:S[:SIZE[:STYLE]]`` or ``gen:SPLIT:K[:SIZE[:STYLE]]`` -> its spec; one clear error otherwise."""
    parts = town.lower()[len(GEN_PREFIX):].split(":")
    usage = ("use gen:SEED[:SIZE[:STYLE]] or gen:train|val|test:K[:SIZE[:STYLE]] "
             f"(sizes {', '.join(SIZES)}; styles {', '.join(STYLES)})")
    try:
        if parts[0] in SPLIT_SEEDS:
            first, count = SPLIT_SEEDS[parts[0]]
            k = int(parts[1])
            if not 0 <= k < count:
                raise LbcError(f"town {town!r}: the {parts[0]} split has towns 0..{count - 1}; {usage}")
            seed, rest = first + k, parts[2:]
        else:
            seed, rest = int(parts[0]), parts[1:]
    except (ValueError, IndexError):
        raise LbcError(f"town {town!r} is not a generated town's name; {usage}") from None
    if seed < 0 or len(rest) > 2:
        raise LbcError(f"town {town!r} is not a generated town's name; {usage}")
    size = choose("town size", rest[0], tuple(SIZES)) if rest else "medium"
    style = choose("town style", rest[1], STYLES) if len(rest) > 1 else "carla"
    return TownSpec(seed, size, style)


def _sharpest_angle_deg(node: str, nodes: dict[str, tuple[float, float]], roads: list[tuple[str, str]],
                        shapes: dict[str, list]) -> float:
    """The sharpest angle between two roads at ``node`` (a road's direction there taken along its course's first
    segment); 180 where fewer than two roads meet."""
    directions = []
    for a, b in roads:
        if node not in (a, b):
            continue
        course = shapes.get(f"{a} {b}") or [nodes[a], nodes[b]]
        p, q = (course[0], course[1]) if node == a else (course[-1], course[-2])
        directions.append(math.atan2(q[1] - p[1], q[0] - p[0]))
    if len(directions) < 2:
        return 180.0
    directions.sort()
    gaps = np.diff([*directions, directions[0] + 2 * math.pi])
    return float(math.degrees(gaps.min()))


def _angles_ok(touched, nodes, roads, shapes) -> bool:
    return all(_sharpest_angle_deg(n, nodes, roads, shapes) >= MIN_ANGLE_DEG for n in touched)


def _connected(nodes, roads) -> bool:
    neighbours: dict[str, set[str]] = {n: set() for n in nodes}
    for a, b in roads:
        neighbours[a].add(b)
        neighbours[b].add(a)
    return len(reachable(next(iter(nodes)), neighbours)) == len(nodes)


def _arc(p: tuple[float, float], q: tuple[float, float], sagitta_m: float, points: int = 9) -> list:
    """A circular arc from ``p`` to ``q`` bulging ``sagitta_m`` to the left of p -> q (negative: right)."""
    (x0, y0), (x1, y1) = p, q
    chord = math.hypot(x1 - x0, y1 - y0)
    radius = (chord ** 2 / 4 + sagitta_m ** 2) / (2 * abs(sagitta_m))
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    nx, ny = -(y1 - y0) / chord, (x1 - x0) / chord  # left normal
    sign = 1.0 if sagitta_m > 0 else -1.0
    cx, cy = mx - sign * nx * (radius - abs(sagitta_m)), my - sign * ny * (radius - abs(sagitta_m))
    a0, a1 = math.atan2(y0 - cy, x0 - cx), math.atan2(y1 - cy, x1 - cx)
    sweep = (a1 - a0 + math.pi) % (2 * math.pi) - math.pi
    return [(round(cx + radius * math.cos(a0 + sweep * t), 2), round(cy + radius * math.sin(a0 + sweep * t), 2))
            for t in np.linspace(0.0, 1.0, points)]


def draw_definition(spec: TownSpec, attempt: int = 0) -> dict:
    """One draw of the town definition (:func:`lbc.sim.towns.build_defined_town`'s format) for ``spec`` and sub-seed
    ``attempt``: connected (a road is left out only where the rest stays connected and no node keeps fewer than two
    roads), no two roads meeting under :data:`MIN_ANGLE_DEG`."""
    rng = np.random.default_rng([spec.seed, SIZES[spec.size], STYLES.index(spec.style), attempt])
    p = STYLE_PARAMS[spec.style]
    n = SIZES[spec.size]
    spacing = [rng.uniform(*SPACING_M) for _ in range(2 * (n - 1))]
    xs = np.concatenate([[0.0], np.cumsum(spacing[:n - 1])])
    ys = np.concatenate([[0.0], np.cumsum(spacing[n - 1:])])
    nodes = {f"n{i}{j}": (float(xs[i]), float(ys[j])) for i in range(n) for j in range(n)}
    grid_roads = [(f"n{i}{j}", f"n{i + 1}{j}") for j in range(n) for i in range(n - 1)]
    grid_roads += [(f"n{i}{j}", f"n{i}{j + 1}") for i in range(n) for j in range(n - 1)]
    for i in range(n):  # each node off the grid, as far as the roads it and its neighbours meet stay wide
        for j in range(n):
            dx = min(xs[max(i, 1)] - xs[max(i, 1) - 1], xs[min(i + 1, n - 1)] - xs[min(i, n - 2)])
            dy = min(ys[max(j, 1)] - ys[max(j, 1) - 1], ys[min(j + 1, n - 1)] - ys[min(j, n - 2)])
            node, grid = f"n{i}{j}", (float(xs[i]), float(ys[j]))
            around = {node, *(b if a == node else a for a, b in grid_roads if node in (a, b))}
            for scale in (1.0, 0.5, 0.25, 0.0):
                jx, jy = rng.uniform(-1, 1, 2) * p.jitter * scale * np.array([dx, dy])
                nodes[node] = (round(grid[0] + float(jx), 2), round(grid[1] + float(jy), 2))
                if _angles_ok(around, nodes, grid_roads, {}):
                    break
    roads = list(grid_roads)
    inner = [r for r in roads if not all(_on_ring(node, n) for node in r)]
    for road in [inner[k] for k in rng.permutation(len(inner))]:
        if rng.random() >= p.removal:
            continue
        kept = [r for r in roads if r != road]
        degree = {nd: sum(nd in r for r in kept) for nd in road}
        if min(degree.values()) >= 2 and _connected(nodes, kept):
            roads = kept
    shapes: dict[str, list] = {}
    for a, b in roads:  # some roads bent into arcs, where the angles at both ends stay wide
        (x0, y0), (x1, y1) = nodes[a], nodes[b]
        length = math.hypot(x1 - x0, y1 - y0)
        if length >= 80.0 and rng.random() < p.curve:
            sagitta = rng.uniform(*p.sagitta) * length * rng.choice([-1.0, 1.0])
            shapes[f"{a} {b}"] = _arc(nodes[a], nodes[b], sagitta)
            if not _angles_ok((a, b), nodes, roads, shapes):
                del shapes[f"{a} {b}"]
    legs = {nd: sum(nd in r for r in roads) for nd in nodes}
    radii = {nd: round(float(rng.uniform(*JUNCTION_RADIUS_M)) * 2) / 2 for nd in nodes if legs[nd] >= 3}
    return {"nodes": nodes, "roads": roads, "shapes": shapes, "radii_m": radii}


def _on_ring(node: str, n: int) -> bool:
    i, j = int(node[1]), int(node[2])
    return i in (0, n - 1) or j in (0, n - 1)


def describe_net(net_path) -> dict:
    """A net's size: junctions (signalled ones), roads and their length, curved roads, and ``skew_deg``: the most
    that the angle between two neighbouring roads at a junction differs from 90° or 180°."""
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    roads = [e for e in net.getEdges() if not e.getFunction() and e.allows(CAR_CLASS)]
    junctions = [n for n in net.getNodes() if len({e.getFromNode().getID() for e in n.getIncoming()}) >= 3]
    skew = 0.0
    for node in junctions:
        away = sorted(math.atan2(s[-2][1] - s[-1][1], s[-2][0] - s[-1][0])
                      for s in (e.getShape() for e in node.getIncoming() if not e.getFunction()))
        gaps = np.degrees(np.diff([*away, away[0] + 2 * math.pi]))
        skew = max(skew, float(np.minimum(abs(gaps - 90), abs(gaps - 180)).max()))
    return {"junctions": len(junctions), "signals": len(net.getTrafficLights()), "roads": len(roads) // 2,
            "road_length_m": round(sum(e.getLength() for e in roads) / 2, 1),
            "curved_roads": sum(len(e.getShape()) > 2 for e in roads) // 2, "skew_deg": round(skew, 1)}
