"""Waypoints -> control: LBC's two PID controllers (one implementation for both agents).

Waypoints are in the ego frame (x forward, y left, metres), ``WAYPOINT_GAP_S`` apart in time.
Target speed = mean gap between consecutive waypoints / gap time; lateral control steers toward
the command's chosen waypoint projected on the least-squares circle through the origin and
the waypoints; brake when the target speed is below a threshold.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from lbc.errors import LbcError, choose
from lbc.geometry import CONTROL_DT_S
from lbc.sim.ego import Control, VehicleModel
from lbc.sim.routes import Command
from lbc.sim.towns import LONGEST_RED_S

STEER_INPUTS = ("pure_pursuit", "angle")
N_WAYPOINTS = 5
WAYPOINT_GAP_S = 0.5  # 5 frames at 10 Hz
STRAIGHT_TOLERANCE = 0.01  # waypoints this close to their chord (share of its length) count as straight
STANDING_MPS = 0.1  # slower than this counts as standing, for the creep
TURN_COMMANDS = (int(Command.LEFT), int(Command.RIGHT))  # the commands ``turn_max_mps`` limits


@dataclass(frozen=True)
class PIDGains:
    kp: float
    ki: float
    kd: float


@dataclass(frozen=True)
class ControllerConfig:
    """Gains and choices of one controller (official LBC defaults; see DESIGN §3)."""

    # 1-based waypoint index per command (LEFT, RIGHT, STRAIGHT, FOLLOW)
    waypoint_index: dict[int, int] = field(default_factory=lambda: {1: 3, 2: 2, 3: 2, 4: 2})
    lateral: dict[int, PIDGains] = field(default_factory=lambda: {
        1: PIDGains(1.0, 0.1, 0.0), 2: PIDGains(1.0, 0.1, 0.0), 3: PIDGains(0.8, 0.1, 0.0), 4: PIDGains(0.8, 0.1, 0.0)})
    speed: PIDGains = PIDGains(1.0, 0.1, 2.5)
    brake_below_mps: float = 1.0
    lateral_window: int = 10
    speed_window: int = 30
    max_throttle: float = 0.75
    # Our addition: CARLA's cars slow down noticeably when coasting, ours (rolling + air resistance
    # only, lbc/sim/ego.py) hardly do, so a target well below the current speed brakes too.
    brake_per_mps: float = 0.25  # brake = -(speed PID output) * this, when the output is negative
    max_brake: float = 0.6
    # Our second addition: the lateral PID acts on the pure-pursuit wheel angle of our car (as a share of its
    # steering lock) instead of the bare angle to the waypoint. LBC's gains were tuned on CARLA's cars; on ours
    # the bare angle under-steers in town corners at 25 km/h (the wheel angle needed grows as the lookahead
    # shrinks). "angle" keeps the official behaviour.
    steer_input: str = "pure_pursuit"
    # where pure pursuit looks from, metres along the car's axis from its centre (the waypoints' origin).
    # 0 = the centre; -wheelbase/2 = the rear axle, the textbook choice: it moves along the heading, while our
    # centre moves at the slip angle to it, so pursuit from the centre over-steers in turns
    pursuit_origin_m: float = 0.0
    wheelbase_m: float = VehicleModel().wheelbase_m
    max_steer_rad: float = VehicleModel().max_steer_rad
    # Our third addition, off by default (0 = never): a car that has stood for ``creep_after_s`` seconds sets off at
    # ``creep_mps`` or its target speed, whichever is higher, for ``creep_for_s`` seconds, steering as its waypoints
    # say. TransFuser's CARLA agents creep the same way out of imitation learning's standstills (the "inertia
    # problem"); theirs check a LiDAR box ahead first, ours looks at nothing but its own waypoints.
    creep_after_s: float = 0.0
    creep_for_s: float = 2.0
    creep_mps: float = 2.0
    # Our fourth addition, off by default (0 = none): under a LEFT or RIGHT command the target speed is at most this.
    # The expert drives its junction turns at WorldConfig.autopilot_turn_speed_mps (15 km/h); a student's waypoint
    # gaps may ask for more there, and a turn driven faster swings wider or cuts deeper.
    turn_max_mps: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "steer_input", choose("controller steer input", self.steer_input, STEER_INPUTS))
        if min(self.lateral_window, self.speed_window) < 1:
            raise LbcError(f"controller windows must be >= 1 step, got lateral_window={self.lateral_window}, "
                           f"speed_window={self.speed_window}")
        if any(not 1 <= i <= N_WAYPOINTS for i in self.waypoint_index.values()):
            raise LbcError(f"controller waypoint_index entries must be waypoints 1 to {N_WAYPOINTS}, "
                           f"got {self.waypoint_index}")
        if self.turn_max_mps < 0.0:
            raise LbcError(f"controller turn_max_mps must be >= 0 m/s (0 = no limit), got {self.turn_max_mps}")
        if min(self.creep_after_s, self.creep_for_s) < 0.0:
            raise LbcError(f"controller creep times must be >= 0 s, got creep_after_s={self.creep_after_s}, "
                           f"creep_for_s={self.creep_for_s}")
        if self.creep_after_s > 0.0 and self.creep_mps <= self.brake_below_mps:
            raise LbcError(f"creep_mps ({self.creep_mps}) must exceed brake_below_mps ({self.brake_below_mps}), "
                           "or the creeping car brakes; raise creep_mps or turn the creep off (creep_after_s=0)")


# The privileged agent pursues from the rear axle, with the official turn gain and a raised lane gain (the teacher's
# waypoints bend late in town01's sharp FOLLOW bends).
PRIVILEGED_CONTROLLER = ControllerConfig(
    lateral={1: PIDGains(1.0, 0.1, 0.0), 2: PIDGains(1.0, 0.1, 0.0), 3: PIDGains(2.2, 0.1, 0.0),
             4: PIDGains(2.2, 0.1, 0.0)},
    pursuit_origin_m=-0.5 * VehicleModel().wheelbase_m)
CAMERA_CONTROLLER = ControllerConfig(
    waypoint_index={1: 4, 2: 3, 3: 2, 4: 2},
    # twice the official proportional gains (0.5 / 0.7 / 1.0 / 1.0) for LEFT, STRAIGHT and FOLLOW, the teacher's 1.0
    # for RIGHT, pursuing from the rear axle
    lateral={1: PIDGains(1.0, 0.2, 0.0), 2: PIDGains(1.0, 0.1, 0.0), 3: PIDGains(2.0, 0.1, 0.0),
             4: PIDGains(2.0, 0.5, 0.0)},
    pursuit_origin_m=-0.5 * VehicleModel().wheelbase_m,
    speed=PIDGains(0.8, 0.08, 0.0),
    # official code: 2 m/s (the paper's text: 2 km/h); with 2 m/s a standing student that asks for 1-2 m/s to set off
    # stays braked
    brake_below_mps=1.0,
    # creep after standing longer than the longest red of the built-in towns' signals (LONGEST_RED_S)
    creep_after_s=LONGEST_RED_S + 5.0,
)


def controller_to_dict(cfg: ControllerConfig) -> dict:
    """JSON-ready form (command keys as strings), as recorded next to checkpoints."""
    d = dataclasses.asdict(cfg)
    return {**d, "waypoint_index": {str(k): v for k, v in cfg.waypoint_index.items()},
            "lateral": {str(k): dataclasses.asdict(g) for k, g in cfg.lateral.items()}}


class PID:
    """PID with a sliding-window integral (mean of the last ``window`` errors), as the official code."""

    def __init__(self, gains: PIDGains, window: int):
        self.gains = gains
        self._errors: deque[float] = deque([0.0] * window, maxlen=window)

    def step(self, error: float) -> float:
        self._errors.append(error)
        integral = float(np.mean(self._errors))
        derivative = self._errors[-1] - self._errors[-2] if len(self._errors) > 1 else 0.0
        g = self.gains
        return g.kp * error + g.ki * integral + g.kd * derivative


def fit_circle_through_origin(points: np.ndarray) -> tuple[np.ndarray, float] | None:
    """Least-squares circle through (0, 0) and ``points``: (centre, radius), None if nearly straight."""
    p = np.asarray(points, dtype=np.float64)
    chord = p[-1]
    length = float(np.hypot(*chord))
    if length < 1e-6:
        return None
    off_chord = np.abs(p[:, 0] * chord[1] - p[:, 1] * chord[0]) / length
    if off_chord.max() < STRAIGHT_TOLERANCE * length + 0.02:  # collinear: no arc to fit
        return None
    # x^2 + y^2 = 2 a x + 2 b y  (circle through the origin with centre (a, b))
    A = 2.0 * p
    rhs = (p * p).sum(1)
    sol, *_ = np.linalg.lstsq(A, rhs, rcond=None)
    r = float(np.hypot(*sol))
    if not np.isfinite(r) or r > 1e3:
        return None
    return sol, r


def project_on_circle(point: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    d = np.asarray(point) - centre
    n = np.linalg.norm(d)
    return centre + d / max(n, 1e-9) * radius


def gap_speed_mps(waypoints):
    """Mean gap between consecutive waypoints divided by the gap time, over the trailing (K, 2) dims of a NumPy
    array or a torch tensor (ego metres): what the controller's speed PID aims at."""
    gaps = (((waypoints[..., 1:, :] - waypoints[..., :-1, :]) ** 2).sum(-1)) ** 0.5
    return gaps.mean(-1) / WAYPOINT_GAP_S


def target_speed_mps(waypoints: np.ndarray) -> float:
    """:func:`gap_speed_mps` of one waypoint set (K, 2)."""
    return float(gap_speed_mps(np.asarray(waypoints, dtype=np.float64)))


def _angle_to(point: np.ndarray) -> float:
    return math.atan2(point[1], max(point[0], 1e-3))


class WaypointController:
    """Turns predicted ego-frame waypoints + command + speed into a :class:`Control`."""

    def __init__(self, cfg: ControllerConfig = PRIVILEGED_CONTROLLER):
        self.cfg = cfg
        self.reset()

    def reset(self) -> None:
        self.lateral = {c: PID(g, self.cfg.lateral_window) for c, g in self.cfg.lateral.items()}
        self.speed = PID(self.cfg.speed, self.cfg.speed_window)
        self.steps = 0  # steps since reset
        self.standing_steps = 0
        self.creep_steps_left = 0
        self.creep_start_steps: list[int] = []  # the steps (0-based, since reset) at which a creep began

    def _creep_target(self, target_mps: float, speed_mps: float) -> float:
        """The target speed, raised to ``creep_mps`` while a creep lasts (see :class:`ControllerConfig`)."""
        self.standing_steps = self.standing_steps + 1 if speed_mps < STANDING_MPS else 0
        cfg = self.cfg
        if cfg.creep_after_s > 0.0 and not self.creep_steps_left and \
                self.standing_steps * CONTROL_DT_S >= cfg.creep_after_s - 1e-9:
            self.creep_steps_left = max(1, round(cfg.creep_for_s / CONTROL_DT_S))
            self.standing_steps = 0  # a car that cannot move waits another creep_after_s before the next creep
            self.creep_start_steps.append(self.steps)
        if not self.creep_steps_left:
            return target_mps
        self.creep_steps_left -= 1
        return max(target_mps, cfg.creep_mps)

    def steer_target(self, waypoints: np.ndarray, command: int) -> np.ndarray:
        """The command's waypoint projected on the fitted arc (ego metres)."""
        w = np.asarray(waypoints, dtype=np.float64)
        target = w[min(self.cfg.waypoint_index[int(command)], len(w)) - 1]
        circle = fit_circle_through_origin(w)
        return project_on_circle(target, *circle) if circle is not None else target

    def steer_angle_rad(self, waypoints: np.ndarray, command: int) -> float:
        """Signed angle (left positive) to the command's waypoint projected on the fitted arc."""
        return _angle_to(self.steer_target(waypoints, command))

    def lateral_error(self, waypoints: np.ndarray, command: int) -> float:
        """What the lateral PID acts on: the angle to the steering point, or (``pure_pursuit``) the wheel
        angle that puts our car's arc through it, as a share of the steering lock."""
        target = self.steer_target(waypoints, command)  # one arc fit per step
        if self.cfg.steer_input == "angle":
            return _angle_to(target)
        target = target - np.array([self.cfg.pursuit_origin_m, 0.0])
        alpha = _angle_to(target)
        lookahead = max(float(np.hypot(*target)), 1.0)
        return math.atan(2.0 * self.cfg.wheelbase_m * math.sin(alpha) / lookahead) / self.cfg.max_steer_rad

    def step(self, waypoints: np.ndarray, command: int, speed_mps: float) -> Control:
        """One control step."""
        command = int(command) if int(command) in self.cfg.lateral else int(Command.FOLLOW)
        target = self._creep_target(target_speed_mps(waypoints), speed_mps)
        if self.cfg.turn_max_mps > 0.0 and command in TURN_COMMANDS:
            target = min(target, self.cfg.turn_max_mps)
        self.steps += 1
        steer = self.lateral[command].step(self.lateral_error(waypoints, command))
        throttle = self.speed.step(target - speed_mps)
        if target < self.cfg.brake_below_mps:
            return Control(0.0, 0.0, 1.0)
        if throttle < 0.0:
            return Control(steer, 0.0, min(-throttle * self.cfg.brake_per_mps, self.cfg.max_brake))
        return Control(steer, min(throttle, self.cfg.max_throttle), 0.0)
