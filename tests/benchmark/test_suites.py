import pytest

from lbc.benchmark.suites import (ROUTES_PER_TASK, SUITES, generate_routes, get_tasks, get_weathers, length_band_m,
                              load_routes, route_file, route_from_entry, turns)
from lbc.errors import LbcError
from lbc.fileio import write_json_atomic
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town


@pytest.fixture(scope="module")
def town02():
    town = resolve_town("town02")
    return town, load_roadmap(town.net_path)


def test_route_generation_is_deterministic_and_matches_the_shipped_file(town02):
    town, rm = town02
    a, b = generate_routes(rm, town.name), generate_routes(rm, town.name)
    assert a == b
    assert load_routes(town.name, True, rm)["routes"] == a["routes"]


@pytest.mark.parametrize("name", ["town01", "town02"])
def test_regenerating_a_built_in_towns_routes_writes_its_shipped_file_byte_for_byte(name, tmp_path):
    """The rules that pick routes (no U-turns) leave the shipped files, and so every table, as they are."""
    town = resolve_town(name)
    out = tmp_path / f"{name}.json"
    write_json_atomic(out, generate_routes(load_roadmap(town.net_path), town.name))
    assert out.read_bytes() == route_file(town.name, True, load_roadmap(town.net_path)).read_bytes()


def test_routes_respect_task_definitions(town02):
    town, rm = town02
    routes = load_routes(town.name, True, rm)["routes"]
    for kind, want in (("straight", lambda n: n == 0), ("one_turn", lambda n: n == 1), ("navigation", lambda n: n >= 2)):
        lo, hi = length_band_m(kind, rm)
        assert len(routes[kind]) == ROUTES_PER_TASK
        assert len({tuple(r["edges"]) for r in routes[kind]}) == ROUTES_PER_TASK  # distinct
        for entry in routes[kind]:
            route = route_from_entry(rm, entry)
            assert want(turns(route)) and lo <= route.length_m <= hi


def test_time_limits_and_rules():
    corl, nocrash = SUITES["corl2017"]["navigation"], SUITES["nocrash"]["dense"]
    assert corl.time_limit_steps(1000.0) == nocrash.time_limit_steps(1000.0)  # the LBC release's one formula
    assert nocrash.time_limit_steps(1000.0) == 7400  # 720 s + 20 s
    assert nocrash.time_limit_steps(1e6) == 10_000  # capped
    assert not corl.collision_fails and nocrash.collision_fails
    assert SUITES["corl2017"]["navigation_dynamic"].traffic == "regular"
    assert [t.traffic for t in get_tasks("nocrash")] == ["empty", "regular", "dense"]


def test_weather_splits():
    assert get_weathers("nocrash", "test") == [("WetSunset", "test"), ("SoftRainSunset", "test")]
    assert get_weathers("corl2017", "test") == [("WetCloudyNoon", "test"), ("SoftRainSunset", "test")]
    assert len(get_weathers("corl2017", "all")) == 6


@pytest.mark.parametrize("call, message", [
    (lambda: get_tasks("carla"), "unknown suite 'carla'; valid choices: corl2017, nocrash"),
    (lambda: get_tasks("nocrash", "busy"), "unknown nocrash task 'busy'; valid choices: empty, regular, dense"),
    (lambda: get_weathers("nocrash", "Sunny"), "unknown nocrash weather 'Sunny'"),
])
def test_bad_names(call, message):
    with pytest.raises(LbcError, match=message):
        call()
