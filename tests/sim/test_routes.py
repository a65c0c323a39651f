import numpy as np
import pytest

from lbc.errors import LbcError
from lbc.sim.routes import COMMAND_HOLD_M, OFF_ROUTE_M, Command, RouteTracker, random_route, shortest_route


def test_commands_on_a_route_with_left_and_right_turns(town01_map):
    # a0 -> a1 (left at a1, T), b1 (right, 4-way), b2 (left), c2 (right), c3 (straight)
    route = shortest_route(town01_map, "a0a1", "c3c4")
    assert [j.command for j in route.junctions] == [Command.LEFT, Command.RIGHT, Command.LEFT, Command.RIGHT,
                                                     Command.STRAIGHT]
    first = route.junctions[0]
    assert route.command_at(first.s_entry_m - 40.0) == Command.FOLLOW
    assert route.command_at(first.s_entry_m - 5.0) == Command.LEFT
    assert route.command_at(first.s_exit_m - 1.0) == Command.LEFT
    assert route.command_at(first.s_exit_m + COMMAND_HOLD_M - 1.0) == Command.LEFT  # held while leaving the turn
    assert route.command_at(first.s_exit_m + COMMAND_HOLD_M - 1.0, hold_m=0.0) == Command.FOLLOW
    assert route.command_at(first.s_exit_m + 20.0) == Command.FOLLOW
    assert all(j.tls_id for j in route.junctions)


def test_corner_bend_is_follow(town01_map):
    route = shortest_route(town01_map, "a1a0", "a0b0")  # the corner at a0 has two legs
    assert [j.command for j in route.junctions] == [Command.FOLLOW]
    assert not route.junctions[0].tls_id


@pytest.mark.parametrize("seed", [3, 4, 5])
def test_route_polyline_stays_on_the_road(town01_map, seed):
    route = random_route(town01_map, np.random.default_rng(seed))
    samples = np.array([route.point_at(s)[:2] for s in np.arange(0.0, route.length_m, 1.0)])
    assert town01_map.is_drivable(samples).all()
    assert 200.0 <= route.length_m <= 800.0


def test_random_route_is_seeded(town01_map):
    a = random_route(town01_map, np.random.default_rng(7))
    b = random_route(town01_map, np.random.default_rng(7))
    assert a.edges == b.edges


def test_tracker_projects_progress(town01_map):
    route = shortest_route(town01_map, "a0a1", "c3c4")
    tracker = RouteTracker(route)
    for s in np.arange(0.0, route.length_m, 3.0):
        x, y, _ = route.point_at(s)
        s_hat, lateral = tracker.project((x, y + 0.5))
        assert abs(s_hat - s) < 1.0 and lateral < 1.0


def _beside(route, s_m: float, left_m: float) -> tuple[np.ndarray, float]:
    """A point ``left_m`` to the left of the route at ``s_m``, and the route's heading there."""
    x, y, yaw = route.point_at(s_m)
    return np.array([x - left_m * np.sin(yaw), y + left_m * np.cos(yaw)]), yaw


def test_tracker_holds_a_car_off_its_route_where_it_left(town01_map):
    route = shortest_route(town01_map, "a0a1", "c3c4")
    tracker = RouteTracker(route)
    for s in np.arange(0.0, 60.0, 2.0):
        tracker.project(route.point_at(s)[:2])
    left_at = tracker.s_m
    for s in np.arange(60.0, 200.0, 2.0):  # drives on 12 m beside the route: a wrong way, however far it goes
        xy, yaw = _beside(route, s, 12.0)
        s_hat, off_m = tracker.project(xy, yaw_rad=yaw)
        assert s_hat == left_at and off_m > OFF_ROUTE_M
    assert tracker.s_m == left_at


def test_tracker_takes_a_car_back_where_it_rejoins_its_route(town01_map):
    route = shortest_route(town01_map, "a0a1", "c3c4")
    tracker = RouteTracker(route)
    tracker.project(route.point_at(50.0)[:2])
    assert tracker.project(_beside(route, 60.0, 12.0)[0])[0] < 60.0  # left the route at s ~ 50
    xy, yaw = _beside(route, 250.0, 0.5)
    crossing_s, _ = tracker.project(xy, yaw_rad=yaw + np.pi / 2)
    assert crossing_s < 60.0 and tracker.s_m < 60.0  # crossing the route further on is no rejoin
    s_hat, off_m = tracker.project(xy, yaw_rad=yaw)  # driving along it there is
    assert abs(s_hat - 250.0) < 1.0 and off_m < 1.0 and abs(tracker.s_m - 250.0) < 1.0


def test_unreachable_and_unknown_edges(town01_map):
    with pytest.raises(LbcError, match="not a drivable edge"):
        shortest_route(town01_map, "a0a1", "nope")
    with pytest.raises(LbcError, match="not connected"):
        from lbc.sim.routes import build_route
        build_route(town01_map, ["a0a1", "c3c4"])


def test_a_held_command_ends_where_the_next_junctions_command_begins():
    from lbc.sim.routes import COMMAND_LOOKAHEAD_M, Route, RouteJunction

    near = 20.0 + COMMAND_LOOKAHEAD_M + 3.0  # the second junction's command begins 3 m after the first's end
    junctions = (RouteJunction("a", 10.0, 20.0, Command.LEFT, "", -1),
                 RouteJunction("b", near, near + 10.0, Command.RIGHT, "", -1))
    xy = np.stack([np.arange(0.0, 100.0), np.zeros(100)], axis=1)
    route = Route(("e",), ("e_0",), xy, np.arange(0.0, 100.0), junctions, 0.0, 99.0)
    assert route.command_at(22.0) == Command.LEFT  # held past the first junction's end ...
    assert route.command_at(23.5) == Command.RIGHT  # ... only until the next junction's command begins
    assert route.command_at(near + 10.0 + COMMAND_HOLD_M - 0.5) == Command.RIGHT
    assert route.command_at(near + 10.0 + COMMAND_HOLD_M + 0.5) == Command.FOLLOW


def test_curve_speed_profile_of_a_quarter_circle():
    from lbc.sim.routes import CURVE_LATERAL_ACCEL_MPS2, CURVE_LOOKAHEAD_M, Route, curve_speed_at, curve_speed_profile

    radius = 10.0
    arc = np.linspace(0.0, np.pi / 2, 33)
    xy = np.concatenate([np.stack([np.arange(-30.0, 0.0), np.zeros(30)], axis=1),  # east for 30 m ...
                         np.stack([radius * np.sin(arc), radius - radius * np.cos(arc)], axis=1),  # ... left on R 10 m
                         np.stack([np.full(30, radius), radius + np.arange(1.0, 31.0)], axis=1)])  # ... north 30 m
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    route = Route(("e",), ("e_0",), xy, s, (), 0.0, float(s[-1]))
    profile = curve_speed_profile(route)
    assert len(profile) == int(route.length_m) + 1
    curve_start = 30.0
    assert np.isinf(curve_speed_at(profile, curve_start - CURVE_LOOKAHEAD_M - 5.0))  # straight, curve out of sight
    assert np.isinf(curve_speed_at(profile, route.length_m - 5.0))
    slowest = float(profile.min())
    assert slowest == pytest.approx(np.sqrt(CURVE_LATERAL_ACCEL_MPS2 * radius), rel=0.05)
    assert curve_speed_at(profile, curve_start - 5.0) == pytest.approx(slowest, rel=0.05)  # slow before it
    assert curve_speed_at(profile, -3.0) == profile[0] and curve_speed_at(profile, 1e6) == profile[-1]
