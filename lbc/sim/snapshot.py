"""The immutable world snapshot that every sensor renders from (no SUMO needed to read it)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Columns of the actor arrays (vehicles, pedestrians): centre pose, footprint, speed.
ACTOR_COLUMNS: tuple[str, ...] = ("x_m", "y_m", "yaw_rad", "length_m", "width_m", "speed_mps")
# Columns of the signal array: stop-line centre, heading of the approach, state code.
SIGNAL_COLUMNS: tuple[str, ...] = ("x_m", "y_m", "yaw_rad", "state")
SIGNAL_RED, SIGNAL_YELLOW, SIGNAL_GREEN = 0, 1, 2
SIGNAL_STATE_CODES: dict[str, int] = {"r": SIGNAL_RED, "s": SIGNAL_RED, "u": SIGNAL_YELLOW, "y": SIGNAL_YELLOW,
                                      "Y": SIGNAL_YELLOW, "g": SIGNAL_GREEN, "G": SIGNAL_GREEN, "o": SIGNAL_GREEN,
                                      "O": SIGNAL_GREEN}


def _frozen(array: np.ndarray, columns: int) -> np.ndarray:
    out = np.array(array, dtype=np.float64).reshape(-1, columns)
    out.flags.writeable = False
    return out


@dataclass(frozen=True)
class EgoState:
    """The ego vehicle: centre pose, footprint, speed and the last applied control."""

    x_m: float
    y_m: float
    yaw_rad: float
    speed_mps: float
    length_m: float
    width_m: float
    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0

    @property
    def pose(self) -> tuple[float, float, float]:
        return (self.x_m, self.y_m, self.yaw_rad)


@dataclass(frozen=True)
class WorldSnapshot:
    """Everything a sensor may see at one instant. Arrays are read-only, world frame.

    ``vehicles``/``pedestrians``: rows of :data:`ACTOR_COLUMNS` (ego excluded);
    ``signals``: rows of :data:`SIGNAL_COLUMNS`, one per signalised incoming lane;
    ``route_xy``: the ego's planned path (lane centre line) from start to goal.
    """

    town: str
    weather: str
    time_s: float
    ego: EgoState
    vehicles: np.ndarray
    pedestrians: np.ndarray
    signals: np.ndarray
    route_xy: np.ndarray
    command: int
    vehicle_ids: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "vehicles", _frozen(self.vehicles, len(ACTOR_COLUMNS)))
        object.__setattr__(self, "pedestrians", _frozen(self.pedestrians, len(ACTOR_COLUMNS)))
        object.__setattr__(self, "signals", _frozen(self.signals, len(SIGNAL_COLUMNS)))
        object.__setattr__(self, "route_xy", _frozen(self.route_xy, 2))
