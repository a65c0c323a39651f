import numpy as np

from lbc.sim.autopilot import PedestrianGuard
from lbc.sim.routes import shortest_route


def _ped(x, y, yaw=0.0, speed=0.0):
    return np.array([[x, y, yaw, 0.5, 0.5, speed]])


def test_guard_brakes_for_pedestrians_in_the_path_only(town01_map):
    route = shortest_route(town01_map, "a0a1", "a1a2")  # eastbound along y = -1.75
    guard = PedestrianGuard(4.6, 1.9)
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
    guard = PedestrianGuard(4.6, 1.9)
    x0, y0, _ = route.point_at(10.0)
    assert guard.update(route, 10.0, 5.0, _ped(x0 + 8.0, y0), town01_map) is True
    assert guard.update(route, 10.0, 0.0, _ped(x0 + 8.0, y0), town01_map) is None
    results = [guard.update(route, 10.0, 0.0, np.zeros((0, 6)), town01_map) for _ in range(6)]
    assert False in results and guard.active is False
