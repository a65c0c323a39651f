"""Real SUMO: determinism, scripted crashes and red-light runs, the autopilot completing routes."""

import dataclasses

import libsumo
import numpy as np
import pytest
import sumolib

from lbc.sim.ego import Control
from lbc.sim.roadmap import CAR_CLASS
from lbc.sim.routes import shortest_route
from lbc.sim.traffic import PEDESTRIAN_WIDTH_M, TrafficConfig
from lbc.sim.world import World, WorldConfig
from tests.conftest import carla_net
from tests.sim.follow import follow


def _run(world, steps, speed=8.0):
    events = []
    for _ in range(steps):
        ev = world.step(follow(world, speed))
        events.append(ev)
        if ev.arrived:
            break
    return events


def test_same_seed_same_trajectories():
    tracks = []
    for _ in range(2):
        world = World(WorldConfig(town="town02", traffic=TrafficConfig("regular")))
        world.reset(seed=11)
        for _ in range(150):
            world.step(follow(world, 6.0))
        snap = world.snapshot()
        everyone = {a: libsumo.vehicle.getPosition(a) for a in libsumo.vehicle.getIDList()}
        everyone.update({a: libsumo.person.getPosition(a) for a in libsumo.person.getIDList()})
        tracks.append((snap.ego.pose, snap.vehicles.copy(), snap.pedestrians.copy(), world.route.edges, everyone))
        world.close()
    (p1, v1, w1, r1, a1), (p2, v2, w2, r2, a2) = tracks
    assert r1 == r2 and p1 == p2
    assert v1.shape == v2.shape and np.array_equal(v1, v2) and np.array_equal(w1, w2)
    assert a1 == a2 and len(a1) > 50  # every car and pedestrian of the town where it was the first time


def test_different_seed_different_traffic():
    routes = []
    for seed in (1, 2):
        world = World(WorldConfig(town="town02", traffic=TrafficConfig("empty")))
        world.reset(seed=seed)
        routes.append(world.route.edges)
    assert routes[0] != routes[1]


def test_crash_into_stopped_car_detected():
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    route = shortest_route(world.roadmap, "a0a1", "a1a2")
    world.reset(seed=0, route=route)
    libsumo.route.add("blocker_route", ["a0a1", "a1a2"])
    libsumo.vehicle.add("blocker", "blocker_route", departPos="60", departSpeed="0")
    libsumo.simulationStep()
    libsumo.vehicle.setSpeed("blocker", 0.0)
    events = _run(world, 200)
    hits = [c for e in events for c in e.collisions]
    assert hits and hits[0].kind == "vehicle" and hits[0].other == "blocker"
    assert hits[0].relative_speed_mps > 3.0
    assert len(hits) == 1  # onset only, not one event per overlapping step
    # the record says who moved into whom: the ego, moving, its front into a car that stood
    assert not hits[0].ego_standing and hits[0].other_speed_mps < 0.1 and hits[0].ego_side == "front"
    assert hits[0].contact_x_m > 2.0 and abs(hits[0].contact_y_m) < 1.0


def test_crash_into_pedestrian_detected():
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    world.reset(seed=0, route=shortest_route(world.roadmap, "a0a1", "a1a2"))
    libsumo.person.add("standing", ":a1_c2", 5.2)  # on the crossing, in the ego's lane
    libsumo.person.appendWaitingStage("standing", 1000)
    events = _run(world, 250)
    hits = [c for e in events for c in e.collisions if c.kind == "pedestrian"]
    assert hits and hits[0].other == "standing"


def test_pedestrians_wait_for_their_signal_on_the_kerb():
    """Clearance between a waiting pedestrian and a car on the centre of the nearest car lane (junction lanes
    included). Measured on this run: median 0.89 m, 3 of 45 below 0.5 m; without the crossing setback
    (lbc/sim/town_defs.py: CROSSING_SETBACK_M) 0.40 m and 25 of 46."""
    world = World(WorldConfig(town="town02", traffic=TrafficConfig("dense")))
    world.reset(seed=3)
    lanes = [lane.getShape() for e in world.roadmap.net.getEdges() for lane in e.getLanes() if lane.allows(CAR_CLASS)]
    half_car_m = world.cfg.vehicle.width_m / 2
    clearance_m: dict[str, float] = {}
    for step in range(600):
        world.step()
        for pid in libsumo.person.getIDList() if step % 10 == 0 else ():
            if libsumo.person.getSpeed(pid) < 0.05 and "_w" in libsumo.person.getRoadID(pid) and pid not in clearance_m:
                xy = libsumo.person.getPosition(pid)
                clearance_m[pid] = (min(sumolib.geomhelper.distancePointToPolygon(xy, shape) for shape in lanes)
                                    - half_car_m - PEDESTRIAN_WIDTH_M / 2)
    gaps = np.array(list(clearance_m.values()))
    assert len(gaps) >= 20
    assert np.median(gaps) > 0.7 and (gaps < 0.5).mean() < 0.15


def _wait_then_go(world, want_red: bool):
    """Stand near the first stop line until the signal is (not) red, then drive through."""
    j = world.route.junctions[0]
    go = False
    events = []
    for _ in range(900):
        state = libsumo.trafficlight.getRedYellowGreenState(j.tls_id)[j.link_index]
        near = world.tracker.s_m + world.cfg.vehicle.length_m >= j.s_entry_m - 8.0
        if not go and near:
            go = (state == "r") == want_red and state in "rGg"
        ev = world.step(follow(world, 9.0, brake=near and not go))
        events.append(ev)
        if world.tracker.s_m > j.s_exit_m + 5.0:
            break
    return events


def test_red_light_run_detected():
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    world.reset(seed=0, route=shortest_route(world.roadmap, "a0a1", "a1a2", start_pos_m=40.0))
    red = [r for e in _wait_then_go(world, want_red=True) for r in e.red_lights]
    assert len(red) == 1 and red[0].tls_id == "a1"


def test_green_light_is_not_a_violation():
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    world.reset(seed=0, route=shortest_route(world.roadmap, "a0a1", "a1a2", start_pos_m=40.0))
    assert not [r for e in _wait_then_go(world, want_red=False) for r in e.red_lights]


def _autopilot_completes(town, seed, traffic="regular"):
    world = World(WorldConfig(town=town, traffic=TrafficConfig(traffic), ego_driver="autopilot"))
    world.reset(seed=seed)
    for _ in range(3000):
        ev = world.step()
        if ev.arrived:
            return world, True
    return world, False


def test_autopilot_completes_route_on_town01():
    world, arrived = _autopilot_completes("town01", seed=3)
    assert arrived and world.distance_m > 150.0
    assert abs(world.applied.steer) <= 1.0


@pytest.mark.parametrize("curve_accel", [2.0, 0.0])
def test_autopilot_slows_for_a_corner_curve(curve_accel):
    from lbc.sim.routes import curve_speed_at, curve_speed_profile

    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty"), ego_driver="autopilot",
                              autopilot_curve_accel_mps2=curve_accel))
    route = shortest_route(world.roadmap, "a1a0", "a0b0")  # the corner at a0: a curve, no junction turn (FOLLOW)
    profile = curve_speed_profile(route, 2.0)
    curve_from_m = float(np.flatnonzero(np.isfinite(profile))[0])  # where the curve comes into sight
    world.reset(seed=0, route=route)
    in_curve = []
    for _ in range(600):
        ev = world.step()
        s = world.tracker.s_m
        if s > curve_from_m + 8.0 and np.isfinite(curve_speed_at(profile, s)):  # braked for it by then
            in_curve.append((world.speed_mps, curve_speed_at(profile, s)))
        if ev.arrived:
            break
    world.close()
    assert ev.arrived and in_curve
    speeds, limits = np.array(in_curve).T
    if curve_accel:  # the lane centre turns on R ~ 4 m: sqrt(2 m/s^2 * 4 m) < 15 km/h, so the turn speed
        turn = world.cfg.autopilot_turn_speed_mps
        assert (speeds <= np.maximum(limits, turn) + 0.05).all()
        assert speeds[limits < turn].max() <= turn + 0.05
    else:
        assert speeds.max() > 6.0  # SUMO's own: the 25 km/h cruise speed through the corner


def test_autopilot_completes_route_on_carla_town01():
    world, arrived = _autopilot_completes(str(carla_net("Town01")), seed=5)
    assert arrived


def test_pedestrians_skipped_without_sidewalks(tmp_path):
    import subprocess, os, sumo
    (tmp_path / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="200" y="0"/>'
                                        '<node id="c" x="200" y="200"/></nodes>')
    (tmp_path / "n.edg.xml").write_text('<edges><edge id="ab" from="a" to="b"/><edge id="ba" from="b" to="a"/>'
                                        '<edge id="bc" from="b" to="c"/><edge id="cb" from="c" to="b"/></edges>')
    subprocess.run([os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(tmp_path / "plain.net.xml")], check=True,
                   capture_output=True)
    with pytest.warns(UserWarning, match="no sidewalks"):
        world = World(WorldConfig(town=str(tmp_path / "plain.net.xml"), traffic=TrafficConfig("dense")))
        world.reset(seed=0)
    for _ in range(20):
        world.step(follow(world, 5.0))
    assert libsumo.person.getIDCount() == 0


def test_empty_traffic_is_empty_and_counts_are_kept():
    for level, expected in (("empty", 0), ("regular", 15)):
        world = World(WorldConfig(town="town02", traffic=TrafficConfig(level)))
        world.reset(seed=0)
        for _ in range(30):
            world.step(follow(world, 5.0))
        npcs = [v for v in libsumo.vehicle.getIDList() if v != "ego"] + \
               [v for v in libsumo.simulation.getPendingVehicles() if v != "ego"]
        assert len(npcs) == expected



def test_autopilot_red_light_crossings_are_seen_on_every_step():
    """The pedestrian guard runs every other step; a red-light crossing must be seen on any step."""
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty"), ego_driver="autopilot"))
    world.reset(seed=0, route=shortest_route(world.roadmap, "a0a1", "a1a2", start_pos_m=40.0))
    j = world.route.junctions[0]
    red, forced, released = [], False, False
    libsumo.vehicle.setSpeed("ego", 0.0)  # wait at the start for the red phase ...
    for _ in range(1500):
        state = libsumo.trafficlight.getRedYellowGreenState(j.tls_id)[j.link_index]
        if not released and state == "r":
            libsumo.vehicle.setSpeed("ego", -1.0)  # ... then let the autopilot drive up to the red light
            released = True
        front_s = world.tracker.s_m + 0.5 * world.cfg.vehicle.length_m
        if not forced and state == "r" and world.speed_mps < 0.1 and j.s_entry_m - front_s < 10.0:
            libsumo.vehicle.setSpeedMode("ego", 0)  # waiting at the red light: make it run the light
            libsumo.vehicle.setSpeed("ego", 8.0)
            forced = True
        red += world.step().red_lights
        if world.tracker.s_m > j.s_exit_m + 5.0:
            break
    assert forced and len(red) == 1 and red[0].tls_id == j.tls_id


def test_autopilot_takes_over_and_hands_back():
    """Mid-episode driver switch: SUMO continues from the agent's speed, puts the car back on the lane centre,
    and the bicycle model drives on from SUMO's state."""
    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    world.reset(seed=4)
    for _ in range(60):  # the agent drives off the centre line
        events = world.step(Control(steer=0.02, throttle=0.4))
    _, off_before = world.route.project_points(np.array([world._pose[:2]]), world.tracker.s_m - 5, world.tracker.s_m + 5)
    speed_before = world.speed_mps
    assert off_before[0] > 0.3 and speed_before > 3.0
    assert abs(events.off_route_m - off_before[0]) < 1e-6  # the step reports how far off its route the car is
    world.set_ego_driver("autopilot")
    world.step()
    assert world.ego_driver == "autopilot" and abs(world.speed_mps - speed_before) < 0.5
    for _ in range(20):
        world.step()
    _, off_after = world.route.project_points(np.array([world._pose[:2]]), world.tracker.s_m - 5, world.tracker.s_m + 5)
    assert off_after[0] < 0.2
    world.set_ego_driver("agent")
    speed, xy = world.speed_mps, world._pose[:2]
    world.step(Control(throttle=0.0))
    assert world.ego_driver == "agent" and 0.0 < speed - world.speed_mps < 0.3  # coasting from SUMO's speed
    assert 0.5 * speed * 0.1 < np.hypot(world._pose[0] - xy[0], world._pose[1] - xy[1]) < 1.5 * speed * 0.1
    world.close()


def test_agent_ego_remapped_off_its_route_keeps_driving():
    """Regression: following ideal waypoints through a town01 junction, SUMO's moveToXY once mapped the ego
    onto another road's route (('d1d0', 'd0c0')) while its road was still on ours; putting our route back
    raised TraCIException ("current edge not found in new route") and ended the run with a traceback."""
    from lbc.agents.control import PRIVILEGED_CONTROLLER, PIDGains, WaypointController
    from lbc.sim.routes import curve_speed_profile, random_route
    from tests.sim.follow import ideal_waypoints

    world = World(WorldConfig(town="town01", traffic=TrafficConfig("empty")))
    rng = np.random.default_rng(0)
    route = [random_route(world.roadmap, rng, 300.0, 800.0) for _ in range(6)][5]
    world.reset(seed=5, route=route)
    profile = curve_speed_profile(route)
    # the controller it was seen with (turn kp 1.5, lane kp 1.8, pursuit from the centre): independent of the defaults
    lateral = {c: PIDGains(1.5 if c in (1, 2) else 1.8, g.ki, g.kd) for c, g in PRIVILEGED_CONTROLLER.lateral.items()}
    controller = WaypointController(dataclasses.replace(PRIVILEGED_CONTROLLER, lateral=lateral, pursuit_origin_m=0.0))
    for _ in range(700):  # the remap happened at step 653
        snap = world.snapshot()
        wp = ideal_waypoints(route, world.tracker.s_m, snap.ego.pose, world.cfg.autopilot_max_speed_mps, profile)
        ev = world.step(controller.step(wp, snap.command, snap.ego.speed_mps))
        assert not ev.ego_lost
