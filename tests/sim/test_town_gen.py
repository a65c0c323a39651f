"""Procedural towns on real netconvert and SUMO: names, determinism, checks and redraws, the autopilot driving one."""

import math

import pytest

import lbc.sim.towns as towns
from lbc.benchmark.runner import BenchmarkConfig, run_benchmark
from lbc.errors import LbcError
from lbc.sim.town_checks import MIN_ROAD_M, net_problems
from lbc.sim.town_gen import MIN_ANGLE_DEG, TownSpec, describe_net, draw_definition, parse_generated_name


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("LBC_CACHE", str(tmp_path / "cache"))
    return tmp_path


def test_names_and_splits():
    assert parse_generated_name("gen:3") == TownSpec(3, "medium", "carla")
    assert parse_generated_name("gen:7:small:grid") == TownSpec(7, "small", "grid")
    assert parse_generated_name("gen:val:2") == TownSpec(1002, "medium", "carla")
    assert parse_generated_name("gen:test:4:large") == TownSpec(2004, "large", "carla")
    assert parse_generated_name("gen:train:12").seed == 12
    for bad, why in (("gen:test:5", "test split has towns 0..4"), ("gen:x", "not a generated town"),
                     ("gen:3:huge", "unknown town size 'huge'"), ("gen:-1", "not a generated town")):
        with pytest.raises(LbcError, match=why):
            parse_generated_name(bad)
    with pytest.raises(LbcError, match="unknown town 'nowhere'.*gen:SEED"):
        towns.resolve_town("nowhere")


def test_the_same_seed_gives_the_same_bytes_and_another_seed_another_town(fresh_cache, monkeypatch):
    first = towns.resolve_town("gen:5:small").net_path.read_bytes()
    monkeypatch.setenv("LBC_CACHE", str(fresh_cache / "other"))
    again = towns.resolve_town("gen:5:small")
    assert again.net_path.read_bytes() == first and again.name == "gen:5:small:carla" and not again.builtin
    assert towns.resolve_town("gen:6:small").net_path.read_bytes() != first


def test_a_town_passes_the_checks_and_has_junctions_off_right_angles_and_curves():
    skewed = curved = 0
    for seed in range(6):
        d = draw_definition(TownSpec(seed, "medium"))
        curved += bool(d["shapes"])
        for a, b in d["roads"]:
            (x0, y0), (x1, y1) = d["nodes"][a], d["nodes"][b]
            heading = math.degrees(math.atan2(y1 - y0, x1 - x0)) % 90
            skewed += min(heading, 90 - heading) > 5
        assert set(d["radii_m"].values()) <= {r / 2 for r in range(8, 15)}  # 4-7 m
    assert skewed and curved >= 3
    net = towns.resolve_town("gen:0").net_path
    assert net_problems(net) == []
    built = describe_net(net)
    assert built["skew_deg"] > 10 and built["curved_roads"] >= 1 and built["signals"] == built["junctions"] >= 4
    assert describe_net(towns.resolve_town("gen:3:medium:grid").net_path)["skew_deg"] == 0


def test_a_draw_that_fails_a_check_is_redrawn(fresh_cache, monkeypatch):
    real = towns.draw_definition
    spec = TownSpec(11, "small")

    def first_draw_too_short(s, attempt=0):
        d = real(s, attempt)
        if attempt == 0:  # a road of 20 m: shorter than a command's window
            d = {**d, "nodes": {**d["nodes"], "x0": (-20.0, 0.0)}, "roads": [*d["roads"], ("x0", "n00")]}
        return d

    monkeypatch.setattr(towns, "draw_definition", first_draw_too_short)
    built = towns.build_generated_town(spec)
    bad = towns.build_defined_town(spec.name, first_draw_too_short(spec, 0))
    assert any(f"shortest allowed {MIN_ROAD_M:.0f} m" in p for p in net_problems(bad))
    assert built == towns.build_defined_town(spec.name, real(spec, 1))  # the next draw


def test_no_two_roads_of_a_built_town_meet_at_a_sharp_angle():
    import sumolib

    for name in ("gen:0", "gen:1:large:random"):
        net = sumolib.net.readNet(str(towns.resolve_town(name).net_path))
        for node in net.getNodes():
            away = [math.atan2(s[-2][1] - s[-1][1], s[-2][0] - s[-1][0])
                    for s in (e.getShape() for e in node.getIncoming() if not e.getFunction())]
            away.sort()
            gaps = [q - p for p, q in zip(away, away[1:] + away[:1])]
            gaps[-1] += 2 * math.pi
            assert len(away) < 2 or math.degrees(min(gaps)) >= MIN_ANGLE_DEG - 10  # junction cuts bend the ends


def test_the_autopilot_drives_a_generated_town(tmp_path):
    cfg = BenchmarkConfig(suite="nocrash", town="gen:2:small", agent="autopilot", tasks="regular", seeds=1,
                          routes=2, weather_mode="cycle")
    summary = run_benchmark(cfg, tmp_path / "bench", progress=False)
    assert summary["episodes"] == 2 and summary["success"] == 2
