import numpy as np
import pytest

from lbc.errors import LbcError
from lbc.sim.roadmap import CAR_CLASS, load_roadmap
from lbc.sim.town_defs import CROSSING_SETBACK_M
from lbc.sim.routes import junction_legs
from lbc.sim.towns import LONGEST_RED_S, resolve_town
from tests.conftest import carla_net


@pytest.mark.parametrize("name, min_junctions", [("town01", 12), ("town02", 6)])
def test_builtin_towns_have_signals_sidewalks_crossings(name, min_junctions):
    town = resolve_town(name)
    rm = load_roadmap(town.net_path)
    tls = {sl.tls_id for sl in rm.stop_lines}
    legs = [n.getID() for n in rm.net.getNodes() if not n.getID().startswith(":") and junction_legs(rm, n.getID()) >= 3]
    assert len(legs) >= min_junctions
    assert set(legs) == tls  # every 3+-leg junction is signalised, bends are not
    assert rm.has_sidewalks and rm.crossings
    assert len(rm.buildings) > 50


def _signal_programs(net_path):
    """Per signal: its phases (duration s, state) and, per link index, the incoming car lane it leads from."""
    import xml.etree.ElementTree as ET
    root = ET.parse(net_path).getroot()
    car_lanes = {lane.get("id") for edge in root.iter("edge") if not edge.get("function") for lane in edge.iter("lane")
                 if "pedestrian" not in (lane.get("allow") or "")}
    links: dict[str, dict[int, str]] = {}
    for c in root.iter("connection"):
        if c.get("tl") and f"{c.get('from')}_{c.get('fromLane')}" in car_lanes:
            links.setdefault(c.get("tl"), {})[int(c.get("linkIndex"))] = c.get("from")
    return {tl.get("id"): ([(float(p.get("duration")), p.get("state")) for p in tl.iter("phase")], links[tl.get("id")])
            for tl in root.iter("tlLogic")}


@pytest.mark.parametrize("town", ["town01", "town02", "carla:Town01"])
def test_signals_give_one_road_green_at_a_time_as_carla_does(town):
    """No left turn meets oncoming traffic on green (CARLA's junction groups cycle their lights one by one), and no
    approach stands longer at red than LONGEST_RED_S, which the camera controller's creep waits out."""
    net = resolve_town(str(carla_net("Town01")) if town.startswith("carla:") else town).net_path
    programs = _signal_programs(net)
    assert programs
    for tls_id, (phases, links) in programs.items():
        for _, state in phases:
            green_roads = {road for i, road in links.items() if state[i] in "Gg"}
            assert len(green_roads) <= 1, (tls_id, state)
        for road in set(links.values()):
            per_phase = [any(state[i] != "r" for i, r in links.items() if r == road) for _, state in phases]
            red_s, longest = 0.0, 0.0
            for (duration, _), go in zip(phases * 2, per_phase * 2):  # twice round: a red across the cycle's end
                red_s = 0.0 if go else red_s + duration
                longest = max(longest, red_s)
            assert any(per_phase) and longest <= LONGEST_RED_S, (tls_id, road, longest)


@pytest.mark.parametrize("town", ["town01", "town02"])
def test_signals_cycle_each_road_as_carla_does(town):
    """Each road of a signal: 10 s green, 3 s yellow, then 2 s with every light red, once per cycle."""
    for tls_id, (phases, links) in _signal_programs(resolve_town(town).net_path).items():
        for road in set(links.values()):
            mine = [i for i, r in links.items() if r == road]
            green = sum(d for d, state in phases if any(state[i] in "Gg" for i in mine))
            yellow = sum(d for d, state in phases if any(state[i] == "y" for i in mine))
            assert (green, yellow) == (10.0, 3.0), (tls_id, road, green, yellow)
        all_red = [d for d, state in phases if set(state) == {"r"}]
        assert all_red == [2.0] * (len(phases) // 4), (tls_id, phases)


def test_crossings_start_behind_the_kerb_and_are_painted_up_to_it():
    rm = load_roadmap(resolve_town("town02").net_path)
    crossings = [e for e in rm.net.getEdges() if e.getFunction() == "crossing"]
    assert len(crossings) == len(rm.crossings) > 5
    for edge, painted in zip(crossings, rm.crossings):
        road_m = sum(lane.getWidth() for e in edge.getCrossingEdges() for lane in e.getLanes() if lane.allows(CAR_CLASS))
        # SUMO's pedestrians wait for their signal at the walk's ends: the setback behind each kerb
        assert edge.getLanes()[0].getLength() == pytest.approx(road_m + 2 * CROSSING_SETBACK_M, abs=0.02)
        assert np.hypot(*(painted[1] - painted[0])) == pytest.approx(road_m, abs=0.02)  # the zebra: kerb to kerb


def test_build_is_cached():
    assert resolve_town("town02").net_path == resolve_town("town02").net_path


def test_carla_town01_gets_signals_unless_kept():
    path = carla_net("Town01")
    signalised = load_roadmap(resolve_town(str(path)).net_path)
    assert len({sl.tls_id for sl in signalised.stop_lines}) >= 10
    kept = load_roadmap(resolve_town(str(path), add_signals=False).net_path)
    assert not kept.stop_lines


def test_carla_town02_sidewalk_lanes_are_not_drivable():
    rm = load_roadmap(resolve_town(str(carla_net("Town02"))).net_path)
    for edge in rm.car_edges:
        assert not edge.getLanes()[0].allows("passenger")  # lane 0 is typed sidewalk


@pytest.mark.parametrize("bad, message", [
    ("town99", "valid choices: town01, town02"),
    ("/nonexistent/x.net.xml", "does not exist"),
])
def test_bad_town_names(bad, message):
    with pytest.raises(LbcError, match=message):
        resolve_town(bad)


def test_not_a_net(tmp_path):
    junk = tmp_path / "junk.net.xml"
    junk.write_text("this is not xml")
    with pytest.raises(LbcError, match="not a SUMO net"):
        resolve_town(str(junk))
    other = tmp_path / "routes.xml"
    other.write_text("<routes/>")
    with pytest.raises(LbcError, match="not a SUMO net"):
        resolve_town(str(other))


def test_net_without_drivable_lanes(tmp_path):
    net = tmp_path / "walk.net.xml"
    net.write_text('<net version="1.20"><location netOffset="0,0" convBoundary="0,0,10,0" origBoundary="0,0,10,0" '
                   'projParameter="!"/><edge id="e" from="a" to="b"><lane id="e_0" index="0" allow="pedestrian" '
                   'speed="1" length="10" shape="0,0 10,0"/></edge><junction id="a" type="dead_end" x="0" y="0" '
                   'incLanes="" intLanes="" shape="0,0"/><junction id="b" type="dead_end" x="10" y="0" incLanes="e_0" '
                   'intLanes="" shape="10,0"/></net>')
    with pytest.raises(LbcError, match="no drivable lanes"):
        resolve_town(str(net))
