"""A net no one here wrote (a piece of Braunschweig, tests/nets/SOURCE.md) and one SUMO ships (kuehne): the drivable
area, routes without U-turns, signals that give every movement a green, lanes on multi-lane approaches."""

import xml.etree.ElementTree as ET
from pathlib import Path

import cv2
import libsumo
import numpy as np
import pytest
import sumo

from lbc.benchmark.suites import generate_routes
from lbc.errors import LbcError
from lbc.sim.netgraph import is_u_turn
from lbc.sim.roadmap import CAR_CLASS, load_roadmap
from lbc.sim.routes import random_route, shortest_route
from lbc.sim.towns import GREEN_OR_OFF_STATES, resolve_town
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import World, WorldConfig

BRAUNSCHWEIG = Path(__file__).resolve().parents[1] / "nets" / "braunschweig_cut.net.xml"
KUEHNE = Path(sumo.SUMO_HOME) / "tools" / "game" / "kuehne" / "kuehne.net.xml"
CLUSTER = "cluster_104171179_28142770_28298581_28298587"  # a joined junction: its signal's program never cycles


@pytest.fixture(scope="module")
def braunschweig():
    return load_roadmap(resolve_town(str(BRAUNSCHWEIG)).net_path)


def _interior_points(polygon: np.ndarray, step_m: float = 0.5, inset_m: float = 0.3) -> np.ndarray:
    """Grid points at least ``inset_m`` inside a polygon."""
    (x0, y0), (x1, y1) = polygon.min(0), polygon.max(0)
    grid = np.stack(np.meshgrid(np.arange(x0, x1, step_m), np.arange(y0, y1, step_m)), -1).reshape(-1, 2)
    contour = polygon.astype(np.float32).reshape(-1, 1, 2)
    inside = [cv2.pointPolygonTest(contour, (float(x), float(y)), True) >= inset_m for x, y in grid]
    return grid[np.asarray(inside, bool)] if len(grid) else grid


def test_drivable_area_covers_every_junction_shape_and_car_lane(braunschweig):
    junctions = [np.asarray(n.getShape()) for n in braunschweig.net.getNodes() if len(n.getShape()) >= 3]
    assert any(n.getType() == "dead_end" for n in braunschweig.net.getNodes())
    for shape in junctions:
        points = _interior_points(shape)
        assert braunschweig.is_drivable(points).all()
    lanes = [l for e in braunschweig.net.getEdges() for l in e.getLanes()
             if l.allows(CAR_CLASS) and e.getFunction() in ("", "internal")]
    assert any(len(e.getLanes()) > 1 for e in braunschweig.car_edges)
    for lane in lanes:
        assert braunschweig.is_drivable(np.asarray(lane.getShape())).all()


def test_built_in_town_still_has_its_kerbs(town01_map):
    """Off the road is off the road in the built-in towns: a sidewalk midway along an edge is not drivable."""
    edge = town01_map.net.getEdge("a0a1")
    sidewalk = next(l for l in edge.getLanes() if not l.allows(CAR_CLASS))
    x, y = np.asarray(sidewalk.getShape()).mean(0)
    assert not town01_map.is_drivable(np.array([[x, y]]))[0]


def _turns_back(route, net) -> bool:
    edges = [net.getEdge(e) for e in route.edges]
    return any(is_u_turn(a, b) for a, b in zip(edges[:-1], edges[1:]))


@pytest.mark.parametrize("net", [BRAUNSCHWEIG, KUEHNE], ids=["braunschweig", "kuehne"])
def test_no_route_turns_back(net):
    town = resolve_town(str(net))
    roadmap = load_roadmap(town.net_path)
    rng = np.random.default_rng(0)
    routes = [random_route(roadmap, rng, 100.0, 600.0) for _ in range(30)]
    assert not any(_turns_back(r, roadmap.net) for r in routes)
    suite = generate_routes(roadmap, town.name, n=10)
    for entries in suite["routes"].values():
        for entry in entries:
            edges = [roadmap.net.getEdge(e) for e in entry["edges"]]
            assert not any(is_u_turn(a, b) for a, b in zip(edges[:-1], edges[1:]))


def test_the_way_back_is_around_a_block_not_a_u_turn():
    roadmap = load_roadmap(resolve_town(str(KUEHNE)).net_path)
    route = shortest_route(roadmap, "A0A1", "A0bottom0")  # SUMO's own shortest path turns round at A1 (A1A0)
    assert route.edges == ("A0A1", "A1B1", "B1B0", "B0A0", "A0bottom0")
    with pytest.raises(LbcError, match="without a U-turn"):  # the ring's other direction: only by turning round
        shortest_route(roadmap, "A0A1", "A1A0")


def test_a_signal_that_never_gives_a_movement_green_is_rewritten():
    def never_green(path):
        programs = {tl.get("id"): tl for tl in ET.parse(path).getroot().iter("tlLogic")}  # SUMO runs the last
        out = set()
        for tls, program in programs.items():
            states = [p.get("state") for p in program.findall("phase")]
            if any(not any(s[i] in GREEN_OR_OFF_STATES for s in states) for i in range(len(states[0]))):
                out.add(tls)
        return out

    assert CLUSTER in never_green(BRAUNSCHWEIG)
    prepared = resolve_town(str(BRAUNSCHWEIG)).net_path
    assert never_green(prepared) == set() and ET.parse(prepared).getroot().find("tlLogic") is not None
    assert CLUSTER in never_green(resolve_town(str(BRAUNSCHWEIG), add_signals=False).net_path)  # --keep-net


def test_autopilot_changes_lane_for_a_left_turn_at_the_joined_signal_and_stays_on_the_road():
    world = World(WorldConfig(town=str(BRAUNSCHWEIG), traffic=TrafficConfig("empty"), ego_driver="autopilot"))
    route = shortest_route(world.roadmap, "166445405", "-8034799#6")
    changes = [s for s in route.lane_spans if s.edge_id == "30425847#0"]
    assert [s.lane_index for s in changes] == [1, 0]  # arrives on the left lane, turns right from the right one
    assert route.junctions[0].tls_id == CLUSTER and route.junctions[0].command.name == "LEFT"
    world.reset(seed=0, route=route)
    lanes, events = [], []
    for _ in range(900):
        ev = world.step()
        events.append(ev)
        lanes.append(libsumo.vehicle.getLaneID("ego") if not ev.ego_lost else "")
        if ev.arrived or ev.ego_lost:
            break
    assert events[-1].arrived
    assert not [c for ev in events for c in ev.collisions] and not [r for ev in events for r in ev.red_lights]
    assert "30425847#0_1" in lanes and "30425847#0_0" in lanes
    assert max(ev.off_route_m for ev in events) < 2.0
    world.close()


def test_a_lane_links_its_own_signal_link():
    roadmap = load_roadmap(resolve_town(str(BRAUNSCHWEIG)).net_path)
    junction = shortest_route(roadmap, "166445405", "-8034799#6").junctions[0]
    conn = next(c for c in roadmap.net.getLane("166445405_1").getOutgoing() if c.getTo().getID() == "30425847#0")
    assert junction.link_for_lane("166445405_1") == (conn.getTLLinkIndex(), junction.s_entry_m)
    assert junction.link_for_lane("elsewhere_0") == (junction.link_index, junction.s_entry_m)


def test_an_ego_sumo_removes_ends_the_step_as_lost_without_an_error():
    world = World(WorldConfig(town=str(BRAUNSCHWEIG), traffic=TrafficConfig("empty"), ego_driver="autopilot"))
    world.reset(seed=0, route=shortest_route(world.roadmap, "166445405", "-8034799#6"))
    libsumo.vehicle.setRoute("ego", ["166445405"])  # SUMO's route now ends before the junction: it removes the car
    events = [world.step() for _ in range(150)]
    lost = [ev.ego_lost for ev in events]
    assert any(lost) and all(lost[lost.index(True):])
    world.close()


def test_pedestrians_walk_where_cars_cannot(braunschweig):
    """OSM roads without a sidewalk are open to pedestrians: prepared, they are car-only, and pedestrians walk."""
    source = load_roadmap(BRAUNSCHWEIG)
    assert any(l.allows(CAR_CLASS) and l.allows("pedestrian") for e in source.car_edges for l in e.getLanes())
    assert not any(l.allows(CAR_CLASS) and l.allows("pedestrian") for e in braunschweig.car_edges for l in e.getLanes())
    world = World(WorldConfig(town=str(BRAUNSCHWEIG), traffic=TrafficConfig("regular"), ego_driver="autopilot"))
    world.reset(seed=0, route=shortest_route(world.roadmap, "166445405", "-8034799#6"))
    for _ in range(50):
        world.step()
    assert libsumo.person.getIDCount() > 0
    assert all(not libsumo.person.getRoadID(p) or libsumo.person.getRoadID(p).startswith(":")
               or not world.roadmap.net.getEdge(libsumo.person.getRoadID(p)).allows(CAR_CLASS)
               for p in libsumo.person.getIDList())
    world.close()
