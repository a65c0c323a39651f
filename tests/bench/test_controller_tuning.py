import numpy as np
import pytest

from lbc.agents.control import PRIVILEGED_CONTROLLER
from lbc.bench.controller_tuning import ideal_speed_mps, ideal_waypoints, scaled, score
from lbc.sim.routes import Command, random_route


@pytest.fixture(scope="module")
def world():
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import World, WorldConfig

    w = World(WorldConfig(town="town02", traffic=TrafficConfig("empty")))
    yield w
    w.close()


def test_ideal_waypoints_are_spaced_by_speed_and_slow_in_curves(world):
    rm = world.roadmap
    route = random_route(rm, np.random.default_rng(3), 150.0, 400.0)
    speeds = np.array([ideal_speed_mps(route, s, 6.9) for s in np.arange(0.0, route.length_m, 2.0)])
    assert speeds.max() == pytest.approx(6.9)
    assert speeds.min() < 5.0  # the route turns somewhere
    x, y, yaw = route.point_at(0.0)
    wp = ideal_waypoints(route, 0.0, (x, y, yaw), 6.9)
    gaps = np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], wp]), axis=0), axis=1)
    assert np.all(gaps <= 6.9 * 0.5 + 1e-6) and np.all(gaps > 0.5)
    end = ideal_waypoints(route, route.length_m, route.point_at(route.length_m), 6.9)
    assert end[-1, 0] > 5.0  # the ideal driver carries on past the goal instead of stopping short


def test_scaled_sets_turn_and_lane_gains():
    cfg = scaled(PRIVILEGED_CONTROLLER, 1.7, 0.9)
    assert cfg.lateral[Command.LEFT].kp == cfg.lateral[Command.RIGHT].kp == 1.7
    assert cfg.lateral[Command.FOLLOW].kp == cfg.lateral[Command.STRAIGHT].kp == 0.9
    assert cfg.lateral[Command.LEFT].ki == PRIVILEGED_CONTROLLER.lateral[Command.LEFT].ki


def test_default_privileged_controller_follows_ideal_waypoints(world):
    routes = [random_route(world.roadmap, np.random.default_rng(s), 150.0, 300.0) for s in (0, 1)]
    result = score(PRIVILEGED_CONTROLLER, routes, world, 6.9)
    assert result["off_road"] == 0 and result["arrived"] == 2
    # the raised lateral gains (tuned with the learned agent, which under-predicts curvature) overshoot ideal
    # waypoints by up to ~1.4 m in town02's corners; the lane edge is ~0.8 m further out
    assert result["max_lateral_m"] < 1.6
