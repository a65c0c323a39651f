import math

from lbc.sim.ego import Control, VehicleModel, control_from_motion, step_bicycle

MODEL = VehicleModel()


def test_straight_acceleration_and_braking():
    pose, v = (0.0, 0.0, 0.0), 0.0
    for _ in range(30):
        pose, v = step_bicycle(pose, v, Control(0.0, 1.0, 0.0), MODEL, 0.1)
    assert 8.0 < v < 3.0 * MODEL.max_accel_mps2 and abs(pose[1]) < 1e-9 and pose[0] > 10.0
    for _ in range(30):
        pose, v = step_bicycle(pose, v, Control(0.0, 0.0, 1.0), MODEL, 0.1)
    assert v == 0.0  # no reverse


def test_full_lock_turn_radius_and_direction():
    pose, v = (0.0, 0.0, 0.0), 5.0
    for _ in range(5):
        pose, v = step_bicycle(pose, v, Control(1.0, 0.06, 0.0), MODEL, 0.1)
    assert pose[1] > 0 and pose[2] > 0  # positive steer turns left (counter-clockwise)
    beta = math.atan(0.5 * math.tan(MODEL.max_steer_rad))
    radius = 0.5 * MODEL.wheelbase_m / math.sin(beta)
    assert 3.0 < radius < 6.0


def test_control_clipped():
    c = Control(3.0, -1.0, 2.0)
    assert (c.steer, c.throttle, c.brake) == (1.0, 0.0, 1.0)


def test_inverse_model_recovers_control():
    for control in (Control(0.3, 0.4, 0.0), Control(-0.5, 0.0, 0.3)):
        v0 = 8.0
        (x, y, yaw), v1 = step_bicycle((0.0, 0.0, 0.0), v0, control, MODEL, 0.1)
        back = control_from_motion(v0, v1, yaw / 0.1, MODEL, 0.1)
        assert abs(back.steer - control.steer) < 1e-6
        assert abs(back.throttle - control.throttle) < 1e-6 and abs(back.brake - control.brake) < 1e-6
