"""Per-step events: collisions (our own oriented-box checks) and red-light violations."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from lbc.geometry import box_corners, boxes_corners, boxes_overlap
from lbc.sim.roadmap import RoadMap

COLLISION_KINDS: tuple[str, ...] = ("vehicle", "pedestrian", "static")
OFF_ROAD_CORNERS = 2  # ego corners off the drivable surface that count as hitting static scenery


@dataclass(frozen=True)
class Collision:
    """The start of a contact between the ego and another party."""

    kind: str  # one of COLLISION_KINDS
    other: str  # actor id, "building:<i>" or "off_road"
    relative_speed_mps: float
    x_m: float
    y_m: float
    time_s: float
    ego_speed_mps: float = 0.0  # ~0: the other party ran into the standing ego

    def to_dict(self) -> dict:
        return asdict(self)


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


def find_contacts(ego_row: np.ndarray, actors: np.ndarray) -> dict[int, float]:
    """Rows of ``actors`` (x, y, yaw, length, width, speed) whose box overlaps the ego's -> relative speed."""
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
            other_speed = actors[i, 5] if actors.shape[1] > 5 else 0.0
            out[int(i)] = float(np.linalg.norm(v_ego - _velocity(actors[i, 2], other_speed)))
    return out


def static_contacts(ego_row: np.ndarray, roadmap: RoadMap) -> dict[str, float]:
    """Contacts with buildings, and leaving the drivable surface (``off_road``), keyed ``static:<what>``."""
    out = {f"static:building:{i}": rel for i, rel in find_contacts(ego_row, roadmap.buildings[:, :5]).items()}
    corners = box_corners(*ego_row[:5])
    if int((~roadmap.is_drivable(corners)).sum()) >= OFF_ROAD_CORNERS:
        out["static:off_road"] = float(ego_row[5])
    return out


class ContactTracker:
    """Turns per-step contact sets into collision events at contact onset."""

    def __init__(self) -> None:
        self._current: set[str] = set()

    def update(self, contacts: dict[str, float], ego_xy: tuple[float, float], time_s: float,
               ego_speed_mps: float) -> list[Collision]:
        events = [Collision(key.split(":", 1)[0], key.split(":", 1)[1], round(rel, 3), ego_xy[0], ego_xy[1], time_s,
                            round(ego_speed_mps, 3))
                  for key, rel in contacts.items() if key not in self._current]
        self._current = set(contacts)
        return events
