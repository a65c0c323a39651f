"""`lbc report`: exact numbers from hand-made result folders, figures, and clear errors on bad input."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import cv2
import pytest

from lbc.benchmark.records import EpisodeRecord
from lbc.benchmark.report import write_report
from lbc.errors import LbcError

DIST_M = 500.0


def _rec(suite, task, town, weather, split, seed, route, label, success=True, failure=None,
         collisions=(), red_lights=(), completion=None) -> EpisodeRecord:
    return EpisodeRecord(
        suite=suite, task=task, town=town, weather=weather, weather_split=split, seed=seed, route_id=route,
        agent={"AT": "autopilot", "PV": "privileged", "LBC": "camera"}.get(label, "direct"), label=label,
        success=success, failure=None if success else (failure or "timeout"), time_s=60.0, time_limit_s=120.0,
        distance_m=DIST_M, route_length_m=DIST_M, route_completion=1.0 if completion is None else completion,
        steps=600, wall_s=1.0, collisions=list(collisions), red_lights=list(red_lights))


def _collision(kind, x, y, ego_speed_mps=4.0):
    return {"kind": kind, "other": "x", "relative_speed_mps": 3.0, "x_m": x, "y_m": y, "time_s": 5.0,
            "ego_speed_mps": ego_speed_mps, "other_speed_mps": 3.0 if ego_speed_mps == 0.0 else 0.0,
            "ego_side": "front", "contact_x_m": 2.3, "contact_y_m": 0.0}


def _red(x, y):
    return {"tls_id": "j1", "x_m": x, "y_m": y, "time_s": 7.0}


def _write(root: Path, name: str, records: list[EpisodeRecord], net_path, **config) -> Path:
    folder = root / name
    folder.mkdir(parents=True)
    r0 = records[0] if records else None
    cfg = {"suite": r0.suite, "town": r0.town, "town_builtin": True, "net_path": str(net_path), "agent": r0.agent,
           "label": r0.label, "weathers": sorted({r.weather for r in records}), "seeds": 2, "profile": "tiny"}
    cfg.update(config)
    (folder / "config.json").write_text(json.dumps(cfg))
    (folder / "episodes.jsonl").write_text("".join(r.to_json() + "\n" for r in records))
    return folder


@pytest.fixture(scope="module")
def town02_net() -> Path:
    from lbc.sim.towns import resolve_town

    return resolve_town("town02").net_path


def _nocrash_at() -> list[EpisodeRecord]:
    return [_rec("nocrash", task, "town02", "WetSunset", "test", seed, route, "AT")
            for seed in (0, 1) for task in ("empty", "regular") for route in (0, 1)]


def _nocrash_lbc() -> list[EpisodeRecord]:
    """regular: seed 0 has 3 of 4 successes, seed 1 4 of 4; empty: seed 0 2 of 4, seed 1 0 of 4."""
    out = []
    for seed in (0, 1):
        for weather in ("WetSunset", "SoftRainSunset"):
            for route in (0, 1):
                fail = seed == 0 and weather == "WetSunset" and route == 1
                out.append(_rec("nocrash", "regular", "town02", weather, "test", seed, route, "LBC",
                                success=not fail, failure="collision",
                                collisions=[_collision("vehicle", 60.0, 100.0)] if fail else [],
                                red_lights=[_red(100.0, 100.0)] if route == 0 and seed == 1 else []))
                ok = seed == 0 and weather == "WetSunset"
                hit = (seed, weather, route) == (1, "WetSunset", 0)
                out.append(_rec("nocrash", "empty", "town02", weather, "test", seed, route, "LBC", success=ok,
                                failure="collision" if route == 0 and not ok else "stuck", completion=0.5,
                                collisions=[_collision("pedestrian", 140.0, 60.0, ego_speed_mps=0.0)] if hit else []))
    return out


def _corl_town01() -> list[EpisodeRecord]:
    return [_rec("corl2017", task, "town01", "ClearNoon", "train", 0, route, "LBC", success=route == 0,
                 collisions=[_collision("static", 10.0, 10.0)] if route == 1 else [])
            for task in ("straight", "navigation") for route in (0, 1)]


def _ablation(label: str, wins: dict[int, int]) -> list[EpisodeRecord]:
    """CoRL2017 navigation in town02 / test weather; ``wins[seed]`` of 2 routes succeed."""
    return [_rec("corl2017", "navigation", "town02", "SoftRainSunset", "test", seed, route, label,
                 success=route < wins[seed]) for seed in wins for route in (0, 1)]


@pytest.fixture(scope="module")
def report(tmp_path_factory, town02_net):
    root = tmp_path_factory.mktemp("results")
    dirs = [_write(root, "at", _nocrash_at(), town02_net),
            _write(root, "lbc", _nocrash_lbc(), town02_net, controller={"creep_after_s": 45.0},
                   controller_overrides={"brake_below_mps": 0.5}),
            _write(root, "corl01", _corl_town01(), "/no/such/town01.net.xml", controller={"creep_after_s": 0.0}),
            _write(root, "both", _ablation("+both", {0: 2, 1: 2}), town02_net),
            _write(root, "direct", _ablation("direct", {0: 1, 1: 0}), town02_net),
            _write(root, "two", _ablation("two-stage", {0: 1, 1: 2}), town02_net)]
    out = root / "report"
    path = write_report(dirs, out)
    return path, out, dirs


def _csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _row(rows, **match) -> dict:
    found = [r for r in rows if all(r[k] == v for k, v in match.items())]
    assert len(found) == 1, (match, rows)
    return found[0]


def test_success_csv_numbers(report):
    path, out, _ = report
    assert path == out / "report.md"
    rows = _csv(out / "success.csv")
    reg = _row(rows, suite="nocrash", task="regular", label="LBC", town="town02", weather_split="test")
    assert (reg["n_seeds"], reg["n_episodes"]) == ("2", "8")
    assert float(reg["success_mean_pct"]) == pytest.approx(87.5)
    assert float(reg["success_std_pct"]) == pytest.approx(17.678, abs=1e-3)
    empty = _row(rows, suite="nocrash", task="empty", label="LBC")
    assert float(empty["success_mean_pct"]) == pytest.approx(25.0)
    assert float(empty["success_std_pct"]) == pytest.approx(35.355, abs=1e-3)
    at = _row(rows, suite="nocrash", task="empty", label="AT")
    assert (float(at["success_mean_pct"]), float(at["success_std_pct"])) == (100.0, 0.0)
    one_seed = _row(rows, suite="corl2017", task="straight", label="LBC", town="town01", weather_split="train")
    assert (one_seed["n_seeds"], one_seed["success_mean_pct"], one_seed["success_std_pct"]) == ("1", "50.000", "")
    assert not [r for r in rows if r["task"] == "dense"]


def test_infractions_csv_per_10km(report):
    _, out, _ = report
    rows = _csv(out / "infractions.csv")
    lbc = _row(rows, suite="nocrash", town="town02", weather_split="test", label="LBC")
    km = 16 * DIST_M / 1000
    assert float(lbc["km"]) == pytest.approx(km)
    assert float(lbc["vehicle_per_10km"]) == pytest.approx(1 / km * 10)
    assert float(lbc["pedestrian_per_10km"]) == pytest.approx(1 / km * 10)
    assert float(lbc["static_per_10km"]) == 0.0
    assert float(lbc["collisions_per_10km"]) == pytest.approx(2 / km * 10)
    assert float(lbc["red_lights_per_10km"]) == pytest.approx(2 / km * 10)
    # the pedestrian walked into the standing ego, the ego drove into the vehicle: the world's share apart
    assert float(lbc["ego_standing_per_10km"]) == pytest.approx(1 / km * 10)
    assert float(lbc["ego_moving_per_10km"]) == pytest.approx(1 / km * 10)
    corl = _row(rows, suite="corl2017", town="town01", label="LBC")
    assert float(corl["static_per_10km"]) == pytest.approx(2 / 2.0 * 10)
    at = _row(rows, suite="nocrash", label="AT")
    assert float(at["collisions_per_10km"]) == 0.0 and float(at["km"]) == pytest.approx(4.0)


def test_report_tables_and_images(report):
    path, out, dirs = report
    text = path.read_text()
    for d in dirs:
        assert f"`{d}`" in text
    assert "episodes.jsonl" in text
    assert "## CoRL2017" in text and "## NoCrash" in text
    assert "| condition | agent | town02 / test |" in text
    assert "| regular | LBC | 87.5 ± 17.7 |" in text
    assert "| empty | AT | 100.0 ± 0.0 |" in text
    assert "| task | agent | town01 / train | town02 / test |" in text
    assert "| straight | LBC | 50.0 | – |" in text
    assert "| navigation | +both | – | 100.0 ± 0.0 |" in text
    assert "| town02 / test | LBC | 8.00 | 2.50 | 1.25 | 1.25 | 0.00 | 2.50 |" in text
    assert "| empty | LBC | 8 | 2 | 50.0 | 0 | 3 | 3 | 0 |" in text
    assert "![Infractions per 10 km](infractions.png)" in text
    assert "![Infraction locations in town02](map_town02.png)" in text
    assert "Map of town01 skipped: net file `/no/such/town01.net.xml` no longer exists" in text
    assert text.count("| paper |") == 1 and "| creep after 45 s, brake_below_mps=0.5 |" in text
    for name in ("infractions.png", "map_town02.png"):
        img = cv2.imread(str(out / name))
        assert img is not None and img.shape[0] > 200 and img.shape[1] > 300
    assert not (out / "map_town01.png").exists()
    assert not list(out.glob(".*tmp"))


def test_ablation_rows_in_order(report):
    path, out, _ = report
    text = path.read_text()
    section = text[text.index("## Ablation"):]
    assert "| variant | navigation, town02 / test |" in section
    lines = [line for line in section.splitlines() if line.startswith("| ") and "variant" not in line]
    assert lines == ["| direct | 25.0 ± 35.4 |", "| two-stage | 75.0 ± 35.4 |", "| +both | 100.0 ± 0.0 |"]
    rows = _csv(out / "ablation.csv")
    assert [r["label"] for r in rows] == ["direct", "two-stage", "+both"]
    assert float(rows[1]["success_mean_pct"]) == 75.0 and rows[1]["town"] == "town02"


def test_no_ablation_labels_is_a_note(tmp_path, town02_net):
    d = _write(tmp_path, "at", _nocrash_at(), town02_net)
    text = write_report([d, d], tmp_path / "out").read_text()
    assert "No ablation runs" in text and "| variant |" not in text
    assert "## CoRL2017" not in text
    assert _csv(tmp_path / "out" / "ablation.csv") == []
    assert len(_csv(tmp_path / "out" / "success.csv")) == 2  # the same folder twice counts once


def test_one_run_split_over_two_folders_is_merged(tmp_path, town02_net):
    recs = _nocrash_lbc()
    a = _write(tmp_path, "a", [r for r in recs if r.weather == "WetSunset"], town02_net)
    b = _write(tmp_path, "b", [r for r in recs if r.weather != "WetSunset"], town02_net)
    write_report([a, b], tmp_path / "out")
    reg = _row(_csv(tmp_path / "out" / "success.csv"), task="regular")
    assert float(reg["success_mean_pct"]) == pytest.approx(87.5) and reg["n_episodes"] == "8"


def test_output_that_is_a_file_raises(tmp_path, town02_net):
    (tmp_path / "out").write_text("x")
    with pytest.raises(LbcError, match="is a file, not a folder"):
        write_report([_write(tmp_path, "at", _nocrash_at(), town02_net)], tmp_path / "out")


def _bad_dirs(tmp_path: Path, case: str, net) -> list[Path]:
    if case == "missing":
        return [tmp_path / "nope"]
    if case == "no_config":
        (tmp_path / "x").mkdir()
        return [tmp_path / "x"]
    if case == "no_episodes":
        d = _write(tmp_path, "x", _nocrash_at(), net)
        (d / "episodes.jsonl").write_text("")
        return [d]
    if case == "bad_suite":
        return [_write(tmp_path, "x", _nocrash_at(), net, suite="carla100")]
    if case == "conflict":
        return [_write(tmp_path, "x", _nocrash_at(), net),
                _write(tmp_path, "y", _nocrash_at()[:1], net, agent="privileged", weathers=["WetSunset"])]
    if case == "overlap":
        return [_write(tmp_path, "x", _nocrash_at(), net), _write(tmp_path, "y", _nocrash_at()[:2], net)]
    if case == "label_mismatch":
        return [_write(tmp_path, "x", _nocrash_at(), net, label="PV")]
    if case == "bad_json":
        d = _write(tmp_path, "x", _nocrash_at(), net)
        (d / "config.json").write_text("{not json")
        return [d]
    return []


@pytest.mark.parametrize("case, expected", [
    ("missing", "does not exist"),
    ("no_config", "has no config.json"),
    ("no_episodes", "has no episodes"),
    ("bad_suite", "unknown suite 'carla100'; valid choices: corl2017, nocrash"),
    ("conflict", "disagree on 'agent'"),
    ("overlap", "both hold 2 same episode(s)"),
    ("label_mismatch", "an episode has label 'AT' but config.json says 'PV'"),
    ("bad_json", "is not valid JSON"),
    ("none", "no result folders given"),
])
def test_bad_input_raises_clear_error(tmp_path, town02_net, case, expected):
    dirs = _bad_dirs(tmp_path, case, town02_net)
    with pytest.raises(LbcError) as err:
        write_report(dirs, tmp_path / "out")
    assert expected in str(err.value)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "out" / "report.md").exists()
