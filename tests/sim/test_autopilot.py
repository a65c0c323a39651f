import numpy as np

from lbc.sim.autopilot import Guard
from lbc.sim.routes import shortest_route


def _ped(x, y, yaw=0.0, speed=0.0):
    return np.array([[x, y, yaw, 0.5, 0.5, speed]])


def test_guard_brakes_for_pedestrians_in_the_path_only(town01_map):
    route = shortest_route(town01_map, "a0a1", "a1a2")  # eastbound along y = -1.75
    guard = Guard(4.6, 1.9)
    s0 = 10.0
    x0, y0, _ = route.point_at(s0)
    on_lane = _ped(x0 + 12.0, y0)
    on_sidewalk = _ped(x0 + 12.0, y0 - 3.5)
    stepping_in = _ped(x0 + 12.0, y0 - 3.2, yaw=np.pi / 2, speed=1.4)  # walking north into the lane
    far = _ped(x0 + 60.0, y0)
    assert guard.hazard(route, s0, 8.0, on_lane, town01_map)
    assert not guard.hazard(route, s0, 8.0, on_sidewalk, town01_map)
    assert guard.hazard(route, s0, 8.0, stepping_in, town01_map)
    assert not guard.hazard(route, s0, 8.0, far, town01_map)
    behind = _ped(x0 - 8.0, y0)
    assert not guard.hazard(route, s0, 8.0, behind, town01_map)


def test_guard_holds_then_releases(town01_map):
    route = shortest_route(town01_map, "a0a1", "a1a2")
    guard = Guard(4.6, 1.9)
    x0, y0, _ = route.point_at(10.0)
    assert guard.update(route, 10.0, 5.0, _ped(x0 + 8.0, y0), town01_map) is True
    assert guard.update(route, 10.0, 0.0, _ped(x0 + 8.0, y0), town01_map) is None
    results = [guard.update(route, 10.0, 0.0, np.zeros((0, 6)), town01_map) for _ in range(6)]
    assert False in results and guard.active is False


def _car(x, y, yaw=0.0, speed=0.0):
    return np.array([[x, y, yaw, 4.5, 1.8, speed]])


def test_guard_brakes_for_cars_standing_in_or_crossing_its_way_not_for_a_leader(town01_map):
    route = shortest_route(town01_map, "a0a1", "a1a2")  # eastbound along y = -1.75
    guard = Guard(4.6, 1.9)
    x0, y0, _ = route.point_at(10.0)
    # at 5 m/s the way on is 3.1 m of braking + 3 m from the ego's centre: a car whose body reaches into it counts
    assert guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 9.0, y0 + 1.5, yaw=np.pi / 2))  # across the lane
    assert guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 9.0, y0))  # standing ahead in the lane
    assert guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 9.0, y0 + 2.0, yaw=-np.pi / 2, speed=5.0))  # crossing
    assert not guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 9.0, y0, speed=4.0))  # a leader: SUMO follows it
    assert not guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 9.0, y0 + 3.5, yaw=np.pi))  # the oncoming lane
    assert not guard.vehicle_hazard(route, 10.0, 5.0, _car(x0 + 25.0, y0))  # beyond the way on
