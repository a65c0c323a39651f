"""The ego car's vehicle model: a kinematic bicycle about the centre, throttle/brake -> acceleration.

State: centre pose (x_m, y_m, yaw_rad) and forward speed (no reverse). Control at 10 Hz:
``steer`` in [-1, 1] (positive = left, as the yaw convention), ``throttle`` and ``brake`` in [0, 1].
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class VehicleModel:
    """Parameters and limits of the ego car (a mid-size sedan)."""

    length_m: float = 4.6
    width_m: float = 1.9
    wheelbase_m: float = 2.7  # axles symmetric about the centre
    max_steer_rad: float = math.radians(35.0)  # front wheel angle at |steer| = 1 (turn radius ~3.9 m)
    max_accel_mps2: float = 3.5  # at full throttle
    max_brake_mps2: float = 8.0  # at full brake
    rolling_mps2: float = 0.2  # constant resistance while moving
    drag_per_m: float = 0.0008  # aerodynamic deceleration = drag_per_m * v^2
    max_speed_mps: float = 25.0


@dataclass(frozen=True)
class Control:
    """One control command, clipped to its valid range on construction."""

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "steer", float(min(max(self.steer, -1.0), 1.0)))
        object.__setattr__(self, "throttle", float(min(max(self.throttle, 0.0), 1.0)))
        object.__setattr__(self, "brake", float(min(max(self.brake, 0.0), 1.0)))


def _resistance_mps2(speed_mps: float, model: VehicleModel) -> float:
    return (model.rolling_mps2 if speed_mps > 1e-3 else 0.0) + model.drag_per_m * speed_mps * speed_mps


def step_bicycle(pose: tuple[float, float, float], speed_mps: float, control: Control, model: VehicleModel,
                 dt_s: float) -> tuple[tuple[float, float, float], float]:
    """Advance the kinematic bicycle one step; returns (new centre pose, new speed)."""
    accel = control.throttle * model.max_accel_mps2 - control.brake * model.max_brake_mps2
    accel -= _resistance_mps2(speed_mps, model)
    new_speed = min(max(speed_mps + accel * dt_s, 0.0), model.max_speed_mps)
    v = 0.5 * (speed_mps + new_speed)  # average speed over the step
    delta = control.steer * model.max_steer_rad
    beta = math.atan(0.5 * math.tan(delta))  # slip angle at the centre (lf = lr)
    x, y, yaw = pose
    yaw_rate = v * math.sin(beta) / (0.5 * model.wheelbase_m)
    mid_yaw = yaw + 0.5 * yaw_rate * dt_s
    x += v * math.cos(mid_yaw + beta) * dt_s
    y += v * math.sin(mid_yaw + beta) * dt_s
    return (x, y, yaw + yaw_rate * dt_s), new_speed


def control_from_motion(speed0_mps: float, speed1_mps: float, yaw_rate_rps: float, model: VehicleModel,
                        dt_s: float) -> Control:
    """The control that makes :func:`step_bicycle` reproduce an observed speed change and yaw rate
    (used to record what the autopilot effectively applied)."""
    accel = (speed1_mps - speed0_mps) / dt_s + _resistance_mps2(speed0_mps, model)
    throttle = accel / model.max_accel_mps2 if accel > 0 else 0.0
    brake = -accel / model.max_brake_mps2 if accel < 0 else 0.0
    v = 0.5 * (speed0_mps + speed1_mps)
    steer = 0.0
    if v > 0.5:
        s = max(min(yaw_rate_rps * 0.5 * model.wheelbase_m / v, 0.999), -0.999)
        steer = math.atan(2.0 * math.tan(math.asin(s))) / model.max_steer_rad
    return Control(steer, throttle, brake)
