"""The benchmark suites as data: tasks, traffic, time limits, success rules, weather splits, and
fixed route files generated deterministically from the net.

Time limits are those of the official LBC release, whose tables the paper reports (its CARLA 0.9.6 benchmark,
``benchmark/goal_suite.py`` with ``LocalPlannerNew.calculate_timeout``): every suite, CoRL2017 included, gives a
route ``length / 5 km/h + 20 s``, 10,000 steps at most. (CARLA 0.8's own CoRL2017 gave ``length / 10 km/h + 10 s``,
to agents that did not stop at red lights; an expert that does waits at most 32 s at each T-junction and misses
about one route in eight so: docs/EXPERIMENTS.md.)
CoRL2017: straight / one_turn / navigation (empty) / navigation_dynamic (regular traffic); collisions are logged,
not failures. NoCrash: empty / regular / dense navigation; any collision fails. Success everywhere: within 5 m of
the goal in time.
"""

from __future__ import annotations

import hashlib
import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lbc.errors import LbcError, choose
from lbc.fileio import write_json_atomic
from lbc.geometry import CONTROL_DT_S
from lbc.sim.roadmap import RoadMap
from lbc.sim.routes import Command, Route, build_route, shortest_route

ROUTES_PER_TASK = 25
ROUTE_KINDS: tuple[str, ...] = ("straight", "one_turn", "navigation")
MAX_STEPS = 10_000
ROUTE_FILE_VERSION = 1
# bumped when the rules that pick routes change (2: no U-turns); it names the route files cached for other nets (the
# built-in towns' shipped files are generated alike: tests/benchmark/test_suites.py)
ROUTE_RULES_VERSION = 2
BUILTIN_ROUTES_DIR = Path(__file__).with_name("routes")
# no route progress for this long: a timeout is "stuck", and an ego far from its route ends "off_route" at once
# (lbc.benchmark.records)
STUCK_S = 90.0


@dataclass(frozen=True)
class Task:
    """One benchmark task: which routes, how much traffic, how long, whether a collision fails."""

    suite: str
    name: str
    route_kind: str
    traffic: str  # empty | regular | dense (per-town counts in lbc.sim.traffic)
    speed_kmh: float  # time limit = route length at this speed ...
    extra_s: float  # ... plus this (the LBC release's formula: this module's docstring)
    collision_fails: bool

    def time_limit_steps(self, route_length_m: float) -> int:
        seconds = route_length_m / (self.speed_kmh / 3.6) + self.extra_s
        return int(min(math.ceil(seconds / CONTROL_DT_S), MAX_STEPS))


SUITES: dict[str, dict[str, Task]] = {
    "corl2017": {t.name: t for t in (
        Task("corl2017", "straight", "straight", "empty", 5.0, 20.0, False),
        Task("corl2017", "one_turn", "one_turn", "empty", 5.0, 20.0, False),
        Task("corl2017", "navigation", "navigation", "empty", 5.0, 20.0, False),
        Task("corl2017", "navigation_dynamic", "navigation", "regular", 5.0, 20.0, False),
    )},
    "nocrash": {t.name: t for t in (
        Task("nocrash", "empty", "navigation", "empty", 5.0, 20.0, True),
        Task("nocrash", "regular", "navigation", "regular", 5.0, 20.0, True),
        Task("nocrash", "dense", "navigation", "dense", 5.0, 20.0, True),
    )},
}
WEATHER_SPLITS: dict[str, dict[str, tuple[str, ...]]] = {
    "corl2017": {"train": ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset"),
                 "test": ("WetCloudyNoon", "SoftRainSunset")},
    "nocrash": {"train": ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset"),
                "test": ("WetSunset", "SoftRainSunset")},
}


def get_tasks(suite: str, tasks: str | None = None) -> list[Task]:
    """The suite's tasks, or the comma-separated subset ``tasks``."""
    suite = choose("suite", suite, tuple(SUITES))
    if not tasks:
        return list(SUITES[suite].values())
    return [SUITES[suite][choose(f"{suite} task", t.strip(), tuple(SUITES[suite]))] for t in tasks.split(",")]


def get_weathers(suite: str, spec: str) -> list[tuple[str, str]]:
    """(weather, split) pairs for ``spec``: train, test, all, or a comma list of names of the suite."""
    suite = choose("suite", suite, tuple(SUITES))
    splits = WEATHER_SPLITS[suite]
    if spec in splits:
        return [(w, spec) for w in splits[spec]]
    if spec == "all":
        return [(w, s) for s in ("train", "test") for w in splits[s]]
    by_name = {w: s for s, ws in splits.items() for w in ws}
    return [(choose(f"{suite} weather", w.strip(), tuple(by_name)),
             by_name[choose(f"{suite} weather", w.strip(), tuple(by_name))]) for w in spec.split(",")]


# ----------------------------------------------------------------------------- routes
def turns(route: Route) -> int:
    return sum(j.command in (Command.LEFT, Command.RIGHT) for j in route.junctions)


def length_band_m(kind: str, roadmap: RoadMap) -> tuple[float, float]:
    """Route length band of a kind, scaled to the town (small towns get shorter navigation)."""
    size = math.sqrt(max((roadmap.bounds_m[2] - roadmap.bounds_m[0]) * (roadmap.bounds_m[3] - roadmap.bounds_m[1]), 1.0))
    if kind == "straight":
        return (60.0, min(300.0, 1.2 * size))
    if kind == "one_turn":
        return (80.0, min(400.0, 1.5 * size))
    return (max(200.0, 0.8 * size), max(400.0, 2.5 * size))


def route_matches(kind: str, route: Route, band: tuple[float, float]) -> bool:
    n = turns(route)
    wanted = {"straight": n == 0, "one_turn": n == 1, "navigation": n >= 2}[kind]
    return wanted and band[0] <= route.length_m <= band[1]


def generate_routes(roadmap: RoadMap, town: str, n: int = ROUTES_PER_TASK, seed: int = 2017) -> dict:
    """``n`` distinct routes of each kind (fewer, with a warning, where the net has fewer; none is an LbcError),
    deterministic for a net (seeded by the town name)."""
    edges = sorted(e.getID() for e in roadmap.car_edges if e.getLength() > 15.0)
    out: dict[str, list[dict]] = {}
    for kind in ROUTE_KINDS:
        rng = np.random.default_rng([seed, ROUTE_KINDS.index(kind), int(hashlib.sha1(town.encode()).hexdigest()[:8], 16)])
        band = length_band_m(kind, roadmap)
        chosen: list[dict] = []
        seen: set[tuple[str, str]] = set()
        for _ in range(40_000):
            if len(chosen) == n:
                break
            a, b = rng.choice(len(edges), size=2, replace=kind == "straight")
            pair = (edges[a], edges[b])
            if pair in seen:
                continue
            seen.add(pair)
            try:
                start_pos = float(roadmap.net.getEdge(edges[a]).getLength() * 0.15)
                goal_pos = float(roadmap.net.getEdge(edges[b]).getLength() * 0.6)
                route = shortest_route(roadmap, edges[a], edges[b], start_pos, goal_pos)
            except LbcError:
                continue
            if route_matches(kind, route, band):
                chosen.append({"id": len(chosen), "edges": list(route.edges), "start_pos_m": start_pos,
                               "goal_pos_m": goal_pos, "length_m": round(route.length_m, 2), "turns": turns(route)})
        if not chosen:
            raise LbcError(f"{town}: found no {kind} route of {band[0]:.0f}-{band[1]:.0f} m (need {n}); the net is "
                           f"too small or too sparse for this suite")
        if len(chosen) < n:  # a small net (a few blocks, dead ends no route turns back from) has fewer
            warnings.warn(f"{town}: found only {len(chosen)} {kind} routes of {band[0]:.0f}-{band[1]:.0f} m "
                          f"(of {n}); its tasks drive those")
        out[kind] = chosen
    return {"version": ROUTE_FILE_VERSION, "town": town, "bands_m": {k: length_band_m(k, roadmap) for k in ROUTE_KINDS},
            "routes": out}


def net_digest(roadmap: RoadMap) -> str:
    return hashlib.sha256(roadmap.net_path.read_bytes()).hexdigest()[:12]


def route_file(town_name: str, builtin: bool, roadmap: RoadMap) -> Path:
    """Where a town's route file lives: shipped in the package for built-in towns, else the cache."""
    if builtin:
        return BUILTIN_ROUTES_DIR / f"{town_name}.json"
    from lbc.sim.towns import cache_dir

    return cache_dir().parent / "routes" / f"{town_name}-{net_digest(roadmap)}-r{ROUTE_RULES_VERSION}.json"


def load_routes(town_name: str, builtin: bool, roadmap: RoadMap) -> dict:
    """The town's fixed routes; generated and written once when the file does not exist yet."""
    path = route_file(town_name, builtin, roadmap)
    if not path.exists():
        write_json_atomic(path, generate_routes(roadmap, town_name))
    data = json.loads(path.read_text())
    if data.get("version") != ROUTE_FILE_VERSION:
        raise LbcError(f"route file {path} has version {data.get('version')}, expected {ROUTE_FILE_VERSION}; delete it")
    return data


def route_from_entry(roadmap: RoadMap, entry: dict) -> Route:
    return build_route(roadmap, entry["edges"], entry["start_pos_m"], entry["goal_pos_m"])
