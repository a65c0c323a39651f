"""Pedestrians yield to the ego car, as CARLA's walkers do.

SUMO's pedestrians know SUMO's vehicles only through the junction rules, so they walk on into the ego where it
stands or turns across their way.
CARLA's walker navigation, on which the paper's benchmarks ran, does not: every vehicle is an obstacle in the
walkers' crowd, its box grown by 1 m on each side (LibCarla ``Navigation::AddOrUpdateVehicle``; 0.8 m in later
releases), and a walker about to cross a road waits while a vehicle is within 6 m (``WalkerEventStopAndCheck``).

Ours, for the pedestrians near the ego (NPC vehicles keep SUMO's rules): a pedestrian stops where walking on at its
own speed would bring it against the ego's body within the next ``HORIZON_S`` seconds sooner than standing would,
or, body for body alike, inside the ego's grown box sooner (the ego taken on along its heading at its speed; 2 s at
the 4.2 m/s of a turn is about CARLA's 6 m), and walks on as soon as that no longer holds. Against a standing ego
the box is not grown: pedestrians walk past a car that stopped for them, never into it (CARLA's walkers would walk
round it; ours wait until it moves). A pedestrian held ``PATIENCE_S`` on end walks on until it would no longer be
held, as CARLA's check times out: a car and a pedestrian that wait for each other (the expert's pedestrian guard
holds the car for one standing at its bumper) are not stuck for good, and a contact then counts. Standing cannot
save a pedestrian the car drives into: that collision counts.
"""

from __future__ import annotations

import libsumo
import numpy as np

from lbc.geometry import world_to_ego
from lbc.sim.traffic import PEDESTRIAN_WIDTH_M

YIELD_MARGIN_M = 1.0  # CARLA's vehicle obstacle: its box grown this much on each side
NEAR_M = 20.0  # pedestrians farther than this from the ego's centre are never held
HORIZON_S = 2.0
SAMPLE_S = 0.25
STANDING_MPS = 0.1  # an ego slower than this stands: no margin, pedestrians pass it
PATIENCE_S = 10.0
PEDESTRIAN_RADIUS_M = 0.5 * PEDESTRIAN_WIDTH_M
_TIMES_S = np.arange(0.0, HORIZON_S + 1e-9, SAMPLE_S)


def first_meeting_s(ego_row: np.ndarray, points_xy: np.ndarray, velocities_mps: np.ndarray,
                    margin_m: float) -> np.ndarray:
    """Per pedestrian, the first sampled time (s) at which the point ``points + velocities * t`` lies inside the
    ego's box grown by ``margin_m``, the ego going on straight at its speed; inf where it never does."""
    x, y, yaw, length, width, speed = ego_row
    rel = world_to_ego(points_xy, (x, y, yaw))
    vel = world_to_ego(velocities_mps, (0.0, 0.0, yaw))
    t = _TIMES_S[None, :]
    px = rel[:, :1] + vel[:, :1] * t - speed * t
    py = rel[:, 1:2] + vel[:, 1:2] * t
    reach = margin_m + PEDESTRIAN_RADIUS_M
    inside = (np.abs(px) <= 0.5 * length + reach) & (np.abs(py) <= 0.5 * width + reach)
    return np.where(inside.any(axis=1), _TIMES_S[np.argmax(inside, axis=1)], np.inf)


def should_hold(ego_row: np.ndarray, pedestrians: np.ndarray, walk_speeds_mps: np.ndarray) -> np.ndarray:
    """Which pedestrians (rows of lbc.sim.snapshot.ACTOR_COLUMNS) are better off standing than walking on at
    ``walk_speeds_mps`` along their heading: standing meets the ego's body later, or as late and its grown box
    later (a tie walks on)."""
    if len(pedestrians) == 0:
        return np.zeros(0, dtype=bool)
    points = pedestrians[:, :2]
    heading = np.stack([np.cos(pedestrians[:, 2]), np.sin(pedestrians[:, 2])], axis=1)
    walking, standing = heading * walk_speeds_mps[:, None], np.zeros_like(points)
    walk_body, stand_body = (first_meeting_s(ego_row, points, v, 0.0) for v in (walking, standing))
    hold = walk_body < stand_body
    if ego_row[5] >= STANDING_MPS:  # a standing ego's box is not grown: the body alone decides
        walk_grown, stand_grown = (first_meeting_s(ego_row, points, v, YIELD_MARGIN_M) for v in (walking, standing))
        hold |= (walk_body == stand_body) & (walk_grown < stand_grown)
    return hold


class PedestrianYield:
    """Holds (SUMO speed 0) and releases the pedestrians near the ego, once per world step of ``step_s``."""

    def __init__(self, step_s: float) -> None:
        self.step_s = step_s
        self.walk_speed_mps: dict[str, float] = {}  # each pedestrian's own speed, read before it is ever held
        self.held_s: dict[str, float] = {}  # the pedestrians held now, and for how long
        self.impatient: set[str] = set()  # held PATIENCE_S on end: walk on until they would not be held

    @property
    def held(self) -> set[str]:
        return set(self.held_s)

    def update(self, ego_row: np.ndarray, pedestrians: np.ndarray, ids: list[str]) -> None:
        """Hold or release every pedestrian near the ego (``pedestrians``: rows of ACTOR_COLUMNS, ``ids`` theirs)."""
        near = np.hypot(pedestrians[:, 0] - ego_row[0], pedestrians[:, 1] - ego_row[1]) < NEAR_M
        near_ids = [pid for pid, n in zip(ids, near) if n]
        if not near_ids and not self.held_s and not self.impatient:
            return
        for pid in near_ids:
            if pid not in self.walk_speed_mps:
                self.walk_speed_mps[pid] = libsumo.person.getMaxSpeed(pid)
        speeds = np.array([self.walk_speed_mps[pid] for pid in near_ids], dtype=np.float64)
        hold = {pid for pid, h in zip(near_ids, should_hold(ego_row, pedestrians[near], speeds)) if h}
        self.impatient &= hold  # one that would walk on anyway is patient again
        for pid in hold - self.impatient:
            if pid not in self.held_s:
                libsumo.person.setSpeed(pid, 0.0)
            self.held_s[pid] = self.held_s.get(pid, 0.0) + self.step_s
            if self.held_s[pid] >= PATIENCE_S:
                self.impatient.add(pid)
        for pid in set(self.held_s) - (hold - self.impatient):  # free to walk, out of patience, out of range, gone
            del self.held_s[pid]
            try:
                libsumo.person.setSpeed(pid, self.walk_speed_mps[pid])
            except libsumo.TraCIException:
                pass  # it arrived and left the simulation
