"""Traffic levels and the NPC population: vehicles on random routes, pedestrians on random walks,
a share of them crossing against the signal. Population is kept constant (arrivals replaced)."""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import libsumo
import numpy as np

from lbc.errors import LbcError, choose
from lbc.sim.roadmap import CAR_CLASS, RoadMap

TRAFFIC_LEVELS: tuple[str, ...] = ("empty", "regular", "dense")
# NoCrash counts (vehicles, pedestrians) per built-in town.
NOCRASH_COUNTS: dict[str, dict[str, tuple[int, int]]] = {
    "town01": {"empty": (0, 0), "regular": (20, 50), "dense": (100, 250)},
    "town02": {"empty": (0, 0), "regular": (15, 50), "dense": (70, 150)},
}
REFERENCE_TOWN = "town01"  # other nets scale its counts by drivable length
NPC_TYPES: dict[str, tuple[float, float]] = {"npc_car": (4.5, 1.8), "npc_van": (5.2, 2.0)}  # length, width
JAYWALKER_TYPE = "ped_jaywalker"
PEDESTRIAN_TYPE = "ped_walker"
PEDESTRIAN_LENGTH_M, PEDESTRIAN_WIDTH_M = 0.5, 0.5  # footprint used for pedestrians everywhere
MIN_SPAWN_DISTANCE_M = 25.0  # replacements never appear closer than this to the ego
JAM_TIMEOUT_S = 60.0  # an NPC vehicle standing this long (a gridlock: no teleports here) is removed and replaced
NPC_ACCEL_MPS2, NPC_DECEL_MPS2 = 2.6, 4.5


@dataclass(frozen=True)
class TrafficConfig:
    """Traffic level and optional explicit counts (overriding the level's)."""

    level: str = "regular"
    vehicles: int | None = None
    pedestrians: int | None = None
    jaywalk_share: float = 0.1  # share of pedestrians that cross against the signal

    def __post_init__(self) -> None:
        object.__setattr__(self, "level", choose("traffic level", self.level, TRAFFIC_LEVELS))
        for name in ("vehicles", "pedestrians"):
            n = getattr(self, name)
            if n is not None and n < 0:
                raise LbcError(f"{name} count must be >= 0, got {n}")
        if not 0.0 <= self.jaywalk_share <= 1.0:
            raise LbcError(f"jaywalk_share must be in [0, 1], got {self.jaywalk_share}")


@functools.lru_cache(maxsize=1)
def _reference_length_m() -> float:
    from lbc.sim.roadmap import load_roadmap
    from lbc.sim.towns import resolve_town

    return load_roadmap(resolve_town(REFERENCE_TOWN).net_path).drivable_length_m


def traffic_counts(cfg: TrafficConfig, town: str, roadmap: RoadMap) -> tuple[int, int]:
    """(vehicles, pedestrians) for a town: NoCrash counts, scaled by drivable length on other nets."""
    if town in NOCRASH_COUNTS:
        nv, np_ = NOCRASH_COUNTS[town][cfg.level]
    else:
        ref_v, ref_p = NOCRASH_COUNTS[REFERENCE_TOWN][cfg.level]
        scale = roadmap.drivable_length_m / _reference_length_m()
        nv, np_ = round(ref_v * scale), round(ref_p * scale)
    nv = nv if cfg.vehicles is None else cfg.vehicles
    np_ = np_ if cfg.pedestrians is None else cfg.pedestrians
    return nv, np_


def additional_file(cache: Path) -> Path:
    """SUMO additional file with the NPC vehicle and pedestrian types."""
    lines = ['<additional>']
    for tid, (length, width) in NPC_TYPES.items():
        lines.append(f'  <vType id="{tid}" vClass="passenger" length="{length}" width="{width}" '
                     'accel="2.6" decel="4.5" sigma="0.5" speedFactor="normc(0.9,0.1,0.6,1.1)"/>')
    size = f'width="{PEDESTRIAN_WIDTH_M}" length="{PEDESTRIAN_LENGTH_M}"'
    lines.append(f'  <vType id="{PEDESTRIAN_TYPE}" vClass="pedestrian" {size}/>')
    lines.append(f'  <vType id="{JAYWALKER_TYPE}" vClass="pedestrian" {size} '
                 'jmDriveAfterRedTime="300"/>')
    lines.append('</additional>')
    text = "\n".join(lines) + "\n"
    path = cache / f"lbc-types-{abs(hash(text)) % 10**10}.add.xml"
    if not path.exists() or path.read_text() != text:
        tmp = path.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(path)
    return path


class Population:
    """Spawns and replenishes NPC vehicles and pedestrians in the running libsumo simulation."""

    def __init__(self, roadmap: RoadMap, n_vehicles: int, n_pedestrians: int, jaywalk_share: float,
                 rng: np.random.Generator):
        self.roadmap = roadmap
        self.rng = rng
        self.n_vehicles = n_vehicles
        self.jaywalk_share = jaywalk_share
        self.car_edges = [e for e in roadmap.car_edges if e.getLength() > 8.0]
        self.walk_edges = [e for e in roadmap.net.getEdges() if e.getFunction() == "" and e.getLength() > 5.0
                           and any(l.allows("pedestrian") and not l.allows(CAR_CLASS) for l in e.getLanes())]
        if n_pedestrians and not self.walk_edges:
            warnings.warn(f"{roadmap.net_path.name} has no sidewalks: pedestrians are skipped", stacklevel=2)
            n_pedestrians = 0
        self.n_pedestrians = n_pedestrians
        self._next_id = 0

    def _far_from(self, edge, pos_m: float, ego_xy: tuple[float, float] | None) -> bool:
        """Whether ``pos_m`` along ``edge`` is at least MIN_SPAWN_DISTANCE_M from the ego."""
        if ego_xy is None:
            return True
        return math.dist(libsumo.simulation.convert2D(edge.getID(), pos_m), ego_xy) >= MIN_SPAWN_DISTANCE_M

    def _add_vehicle(self, ego_xy) -> bool:
        for _ in range(20):
            a, b = self.rng.choice(len(self.car_edges), size=2, replace=False)
            start, goal = self.car_edges[a], self.car_edges[b]
            depart_m = float(self.rng.uniform(0.0, start.getLength()))
            if not self._far_from(start, depart_m, ego_xy):
                continue
            route = libsumo.simulation.findRoute(start.getID(), goal.getID(), vType="npc_car")
            if len(route.edges) < 2:
                continue
            vid = f"npc{self._next_id}"
            self._next_id += 1
            libsumo.route.add(f"r_{vid}", list(route.edges))
            vtype = "npc_car" if self.rng.random() < 0.8 else "npc_van"
            libsumo.vehicle.add(vid, f"r_{vid}", typeID=vtype, departPos=f"{depart_m:.2f}", departSpeed="0",
                                departLane="best")
            return True
        return False

    def _add_pedestrian(self, ego_xy) -> bool:
        for _ in range(20):
            a, b = self.rng.choice(len(self.walk_edges), size=2, replace=False)
            start, goal = self.walk_edges[a], self.walk_edges[b]
            depart_m = float(self.rng.uniform(0.0, start.getLength()))
            if not self._far_from(start, depart_m, ego_xy):
                continue
            stages = libsumo.simulation.findIntermodalRoute(start.getID(), goal.getID(), modes="")
            if not stages:
                continue
            pid = f"ped{self._next_id}"
            self._next_id += 1
            ptype = JAYWALKER_TYPE if self.rng.random() < self.jaywalk_share else PEDESTRIAN_TYPE
            libsumo.person.add(pid, start.getID(), depart_m, typeID=ptype)
            for stage in stages:
                libsumo.person.appendStage(pid, stage)
            return True
        return False

    def clear_jams(self, ego_id: str) -> int:
        """Remove NPC vehicles that stood longer than JAM_TIMEOUT_S; returns how many."""
        removed = 0
        for vid in libsumo.vehicle.getIDList():
            if vid != ego_id and libsumo.vehicle.getWaitingTime(vid) > JAM_TIMEOUT_S:
                libsumo.vehicle.remove(vid)
                removed += 1
        return removed

    def replenish(self, ego_xy: tuple[float, float] | None, ego_id: str) -> None:
        """Top both populations up to their targets (vehicles waiting for insertion count)."""
        ids = list(libsumo.vehicle.getIDList()) + list(libsumo.simulation.getPendingVehicles())
        vehicles = sum(1 for v in ids if v != ego_id)
        for _ in range(max(self.n_vehicles - vehicles, 0)):
            if not self._add_vehicle(ego_xy):
                break
        for _ in range(max(self.n_pedestrians - libsumo.person.getIDCount(), 0)):
            if not self._add_pedestrian(ego_xy):
                break
