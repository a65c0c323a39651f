"""Per-step events: collisions (our own oriented-box checks) and red-light violations."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from lbc.geometry import box_corners, boxes_corners, boxes_overlap, world_to_ego
from lbc.sim.roadmap import RoadMap

COLLISION_KINDS: tuple[str, ...] = ("vehicle", "pedestrian", "static")
EGO_SIDES: tuple[str, ...] = ("front", "rear", "left", "right")
EGO_STANDING_MPS = 0.1  # an ego slower than this stands (SUMO's halting speed): at a contact, the other party moved
OFF_ROAD_CORNERS = 2  # ego corners off the drivable surface that count as hitting static scenery


@dataclass(frozen=True)
class Collision:
    """The start of a contact between the ego and another party, and who moved into whom."""

    kind: str  # one of COLLISION_KINDS
    other: str  # actor id, "building:<i>" or "off_road"
    relative_speed_mps: float
    x_m: float
    y_m: float
    time_s: float
    ego_speed_mps: float  # below EGO_STANDING_MPS: the ego stood, the other party moved into it
    other_speed_mps: float  # 0 for static scenery
    ego_side: str  # where on the ego's box the contact is: one of EGO_SIDES
    contact_x_m: float  # the contact point in the ego's frame: metres ahead of its centre ...
    contact_y_m: float  # ... and to its left

    @property
    def ego_standing(self) -> bool:
        return self.ego_speed_mps < EGO_STANDING_MPS

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Contact:
    """One step's overlap of the ego's box with another party's."""

    relative_speed_mps: float
    other_speed_mps: float
    point_ego_xy_m: tuple[float, float]  # the point of the ego's box nearest the other's centre, in the ego's frame


@dataclass(frozen=True)
class RedLightViolation:
    """The ego crossed a stop line while its signal was red."""

    tls_id: str
    x_m: float
    y_m: float
    time_s: float

    def to_dict(self) -> dict:
        return asdict(self)


def _velocity(yaw_rad: float, speed_mps: float) -> np.ndarray:
    return np.array([math.cos(yaw_rad), math.sin(yaw_rad)]) * speed_mps


def _contact_point(ego_row: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """The point of the ego's box nearest ``xy`` (world), in the ego's frame."""
    rel = world_to_ego(np.asarray(xy, np.float64).reshape(1, 2), tuple(ego_row[:3]))[0]
    half_l, half_w = 0.5 * ego_row[3], 0.5 * ego_row[4]
    return float(np.clip(rel[0], -half_l, half_l)), float(np.clip(rel[1], -half_w, half_w))


def ego_side(ego_length_m: float, ego_width_m: float, point_ego_xy_m: tuple[float, float]) -> str:
    """Which side of the ego's box a point on it (ego frame) lies on: the side it is relatively nearest."""
    x, y = point_ego_xy_m
    if abs(x) / (0.5 * ego_length_m) >= abs(y) / (0.5 * ego_width_m):
        return "front" if x >= 0 else "rear"
    return "left" if y >= 0 else "right"


def find_contacts(ego_row: np.ndarray, actors: np.ndarray) -> dict[int, Contact]:
    """Rows of ``actors`` (x, y, yaw, length, width[, speed]) whose box overlaps the ego's, and the contacts."""
    if len(actors) == 0:
        return {}
    reach = 0.5 * (np.hypot(ego_row[3], ego_row[4]) + np.hypot(actors[:, 3], actors[:, 4]))
    near = np.flatnonzero(np.hypot(actors[:, 0] - ego_row[0], actors[:, 1] - ego_row[1]) <= reach)
    if len(near) == 0:
        return {}
    ego_quad = box_corners(*ego_row[:5])
    quads = boxes_corners(actors[near])
    v_ego = _velocity(ego_row[2], ego_row[5])
    out = {}
    for k, i in enumerate(near):
        if boxes_overlap(ego_quad, quads[k]):
            other_speed = float(actors[i, 5]) if actors.shape[1] > 5 else 0.0
            rel = float(np.linalg.norm(v_ego - _velocity(actors[i, 2], other_speed)))
            out[int(i)] = Contact(rel, other_speed, _contact_point(ego_row, actors[i, :2]))
    return out


def static_contacts(ego_row: np.ndarray, roadmap: RoadMap) -> dict[str, Contact]:
    """Contacts with buildings, and leaving the drivable surface (``off_road``), keyed ``static:<what>``."""
    out = {f"static:building:{i}": c for i, c in find_contacts(ego_row, roadmap.buildings[:, :5]).items()}
    corners = box_corners(*ego_row[:5])
    off = ~roadmap.is_drivable(corners)
    if int(off.sum()) >= OFF_ROAD_CORNERS:
        out["static:off_road"] = Contact(float(ego_row[5]), 0.0, _contact_point(ego_row, corners[off].mean(axis=0)))
    return out


class ContactTracker:
    """Turns per-step contact sets into collision events at contact onset."""

    def __init__(self) -> None:
        self._current: set[str] = set()

    def update(self, contacts: dict[str, Contact], ego_row: np.ndarray, time_s: float) -> list[Collision]:
        """Collisions for the contacts (keyed ``<kind>:<other>``) that were not there the step before."""
        events = []
        for key, c in contacts.items():
            if key in self._current:
                continue
            kind, other = key.split(":", 1)
            events.append(Collision(kind, other, round(c.relative_speed_mps, 3), float(ego_row[0]), float(ego_row[1]),
                                    time_s, round(float(ego_row[5]), 3), round(c.other_speed_mps, 3),
                                    ego_side(ego_row[3], ego_row[4], c.point_ego_xy_m),
                                    round(c.point_ego_xy_m[0], 2), round(c.point_ego_xy_m[1], 2)))
        self._current = set(contacts)
        return events
