"""The world: one libsumo simulation with the ego car, NPC traffic, signals and per-step events.

``World.step`` reads as its parts: drive the ego, simulate, read the state, detect events,
replenish traffic. Everything visible is returned as an immutable :class:`WorldSnapshot`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import libsumo
import numpy as np

from lbc.errors import choose
from lbc.geometry import CONTROL_DT_S, sumo_angle_from_yaw, wrap_angle, yaw_from_sumo_angle
from lbc.sim.autopilot import Guard, standing_in_way, way_on_poses
from lbc.sim.ego import Control, VehicleModel, control_from_motion, step_bicycle
from lbc.sim.events import Collision, ContactTracker, RedLightViolation, find_contacts, static_contacts
from lbc.sim.netgraph import is_u_turn
from lbc.sim.roadmap import CAR_CLASS, RoadMap, load_roadmap
from lbc.sim.routes import (CURVE_LATERAL_ACCEL_MPS2, Command, Route, RouteTracker, curve_speed_at,
                             curve_speed_profile, random_route)
from lbc.sim.snapshot import SIGNAL_RED, SIGNAL_STATE_CODES, EgoState, WorldSnapshot
from lbc.sim.towns import Town, cache_dir, resolve_town
from lbc.sim.traffic import (PEDESTRIAN_LENGTH_M, PEDESTRIAN_WIDTH_M, Population, TrafficConfig, additional_file,
                              traffic_counts)
from lbc.sim.yielding import VEHICLE_CLEARANCE_M, Yielding

EGO_ID = "ego"
EGO_DRIVERS: tuple[str, ...] = ("agent", "autopilot")
CONTEXT_RADIUS_M = 80.0  # actors farther than this from the ego are not read (sensors see less)
ARRIVAL_RADIUS_M = 5.0
REPLENISH_EVERY_STEPS = 10
SIGNAL_SHIFT_RANGE_S = 3600.0  # an episode starts this far at most into the signals' cycles (lbc.sim.towns)
HELD_FOE_LOOKAHEAD_M = 12.0  # a held car standing on the ego's route within this (its centre's) is in its way
GUARD_EVERY_STEPS = 2  # the autopilot's guard decides at 5 Hz (its margins cover the 0.1 s)
_VEHICLE_VARS = [libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_SPEED, libsumo.VAR_LENGTH, libsumo.VAR_WIDTH]
_PERSON_VARS = [libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_SPEED, libsumo.VAR_ROAD_ID]
_EGO_VARS = [libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_SPEED, libsumo.VAR_ROAD_ID, libsumo.VAR_LANE_ID]

_CODE_OF_CHAR = np.full(256, SIGNAL_RED, np.float64)
for _char, _code in SIGNAL_STATE_CODES.items():
    _CODE_OF_CHAR[ord(_char)] = _code

AUTOPILOT_ACCEL_MPS2, AUTOPILOT_DECEL_MPS2 = 2.6, 4.5  # the ego's SUMO vehicle type
SUMO_DEFAULT_SPEED_MODE = 31  # all of SUMO's speed checks on (its default)
# The autopilot's lane-change mode: none of SUMO's own lane changes (its default, 1621, changes lane to pass, to keep
# right and where its own lane choice differs from the route's); it changes lane where its route does
# (World._keep_route_lane asks for it), keeping SUMO's gaps to other cars
AUTOPILOT_LANE_CHANGE_MODE = 0b10_0000_0000
LANE_REQUEST_S = 1.0  # how long one lane-change request holds (renewed every step until done)
_owner: "World | None" = None  # libsumo runs one simulation per process
_started = False


@dataclass(frozen=True)
class WorldConfig:
    """What world to build: town, weather name (for the sensors), traffic, who drives the ego."""

    town: str = "town01"
    weather: str = "ClearNoon"
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    ego_driver: str = "agent"  # "agent": our bicycle model; "autopilot": SUMO's driver model
    add_signals: bool = True  # signalise 3+-leg junctions of nets that have no signals
    vehicle: VehicleModel = field(default_factory=VehicleModel)
    # The autopilot's top speed: 25 km/h, near the 20 km/h of the CARLA roaming agent LBC's expert
    # was, instead of the 50 km/h road limit (slower expert -> waypoints well inside the BEV crop).
    autopilot_max_speed_mps: float = 25.0 / 3.6
    # ... and 15 km/h from the LEFT/RIGHT command on until the turn is done (SUMO's own turn speeds come
    # from a 5.5 m/s^2 lateral limit, ~7 m/s in town corners, faster than a careful driver)
    autopilot_turn_speed_mps: float = 15.0 / 3.6
    # ... and outside those turns no faster than sqrt(a * R) in a curve of radius R ahead, though never below the
    # turn speed (0 = off: SUMO's own). SUMO drove town01's corner curves (lane centre R ~ 4 m, no junction,
    # FOLLOW) at the 25 km/h cruise speed, where the teachers' departures from the road clustered
    autopilot_curve_accel_mps2: float = CURVE_LATERAL_ACCEL_MPS2

    def __post_init__(self) -> None:
        object.__setattr__(self, "ego_driver", choose("ego driver", self.ego_driver, EGO_DRIVERS))


@dataclass(frozen=True)
class StepEvents:
    """What happened during one step (the env copies it into ``info``)."""

    collisions: tuple[Collision, ...]
    red_lights: tuple[RedLightViolation, ...]
    arrived: bool
    distance_m: float  # driven during this step
    route_s_m: float
    route_completion: float
    distance_to_goal_m: float
    command: Command
    ego_lost: bool = False
    off_route_m: float = 0.0  # the ego's distance from its route (further than OFF_ROUTE_M: it took a wrong way)


class World:
    """A running town. ``reset`` (re)starts SUMO; ``step`` advances 0.1 s."""

    def __init__(self, cfg: WorldConfig = WorldConfig()):
        self.cfg = cfg
        self.town: Town = resolve_town(cfg.town, cfg.add_signals)
        self.roadmap: RoadMap = load_roadmap(self.town.net_path)
        self.n_vehicles, self.n_pedestrians = traffic_counts(cfg.traffic, self.town.name, self.roadmap)
        self.weather = cfg.weather
        self.route: Route | None = None
        self.ego_driver = cfg.ego_driver  # who drives now (``set_ego_driver`` changes it mid-episode)
        self._tls_ids: list[str] = []

    # ----------------------------------------------------------------- lifecycle
    def reset(self, seed: int, route: Route | None = None, weather: str | None = None) -> WorldSnapshot:
        """Start a fresh simulation seeded by ``seed`` with the ego at the start of ``route``
        (a random 200-800 m route when None)."""
        global _owner, _started
        self.rng = np.random.default_rng(seed)
        self.ego_driver = self.cfg.ego_driver
        self.weather = weather or self.cfg.weather
        self.route = route if route is not None else random_route(self.roadmap, self.rng)
        a = self.cfg.autopilot_curve_accel_mps2
        self._curve_speed = curve_speed_profile(self.route, a) if a > 0 else None
        args = ["-n", str(self.town.net_path), "-a", str(additional_file(cache_dir())),
                "--step-length", str(CONTROL_DT_S), "--seed", str(int(seed) % 2**31), "--time-to-teleport", "-1",
                "--no-warnings", "--no-step-log", "--collision.action", "warn", "--device.rerouting.probability", "0"]
        if _started:
            libsumo.load(args)
        else:
            libsumo.start(["sumo", *args])
            _started = True
        _owner = self
        self._tls_ids = list(libsumo.trafficlight.getIDList())
        self._index_signals()
        self._shift_signals(float(self.rng.uniform(0.0, SIGNAL_SHIFT_RANGE_S)))
        self._add_ego()
        self.population = Population(self.roadmap, self.n_vehicles, self.n_pedestrians,
                                     self.cfg.traffic.jaywalk_share, self.rng)
        self.population.replenish(self._pose[:2], EGO_ID)
        self.tracker = RouteTracker(self.route)
        self.guard = Guard(self.cfg.vehicle.length_m, self.cfg.vehicle.width_m)
        self.yielding = Yielding(CONTROL_DT_S)
        self._ignored_foes = ""
        self.contacts = ContactTracker()
        self.distance_m = 0.0
        self.step_count = 0
        self.applied = Control()
        libsumo.simulationStep()
        libsumo.vehicle.subscribe(EGO_ID, _EGO_VARS)
        libsumo.vehicle.subscribeContext(EGO_ID, libsumo.CMD_GET_VEHICLE_VARIABLE, CONTEXT_RADIUS_M, _VEHICLE_VARS)
        libsumo.vehicle.subscribeContext(EGO_ID, libsumo.CMD_GET_PERSON_VARIABLE, CONTEXT_RADIUS_M, _PERSON_VARS)
        self._read_state()
        return self.snapshot()

    def close(self) -> None:
        """Stop SUMO if this world owns it."""
        global _owner, _started
        if _owner is self and _started:
            libsumo.close()
            _started = False
            _owner = None

    def _check_owner(self) -> None:
        if _owner is not self:
            raise RuntimeError("another World took over libsumo in this process (one simulation per process); "
                               "reset this world before stepping it")

    # ----------------------------------------------------------------- ego
    def _add_ego(self) -> None:
        model, route = self.cfg.vehicle, self.route
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", "ego_type")
        libsumo.vehicletype.setLength("ego_type", model.length_m)
        libsumo.vehicletype.setWidth("ego_type", model.width_m)
        libsumo.vehicletype.setColor("ego_type", (220, 30, 30, 255))
        libsumo.vehicletype.setAccel("ego_type", AUTOPILOT_ACCEL_MPS2)
        libsumo.vehicletype.setDecel("ego_type", AUTOPILOT_DECEL_MPS2)
        libsumo.vehicletype.setImperfection("ego_type", 0.0)
        libsumo.vehicletype.setMaxSpeed("ego_type", self.cfg.autopilot_max_speed_mps)
        self._autopilot_limit_mps = self.cfg.autopilot_max_speed_mps
        libsumo.vehicletype.setSpeedDeviation("ego_type", 0.0)
        edges = list(route.edges)
        last = self.roadmap.net.getEdge(edges[-1])
        goal_lane = self.roadmap.net.getLane(route.lanes[-1])
        onward = [e for e in last.getOutgoing() if e.getFunction() == "" and e.allows(CAR_CLASS)
                  and not is_u_turn(last, e) and any(c.getTo() is e for c in goal_lane.getOutgoing())]
        if onward:  # drive on past the goal (from the goal's lane, no U-turn) so SUMO never removes the ego on arrival
            edges.append(sorted(onward, key=lambda e: e.getID())[0].getID())
        libsumo.route.add("ego_route", edges)
        self._sumo_route = tuple(edges)
        lane_index = int(route.lanes[0].rsplit("_", 1)[1])
        x, y, yaw = route.point_at(0.0)
        front_pos = route.start_pos_m + model.length_m
        libsumo.vehicle.add(EGO_ID, "ego_route", typeID="ego_type", departPos=str(front_pos),
                            departLane=str(lane_index), departSpeed="0")
        # the ego's centre starts half a length ahead of the route start (its rear at the start)
        self._pose = (x + 0.5 * model.length_m * math.cos(yaw), y + 0.5 * model.length_m * math.sin(yaw), yaw)
        self._speed = 0.0
        if self.ego_driver == "agent":
            libsumo.vehicle.setSpeedMode(EGO_ID, 0)
            libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        else:
            libsumo.vehicle.setLaneChangeMode(EGO_ID, AUTOPILOT_LANE_CHANGE_MODE)
        self._ego_lane = route.lanes[0]  # the last lane of an edge SUMO had the ego on (not a junction's)

    def set_ego_driver(self, driver: str) -> None:
        """Hand the ego to SUMO's autopilot or back to the bicycle model mid-episode (expert takeover for
        on-policy recovery data). SUMO continues from the ego's current position and speed; taking over
        puts the car back on its lane's centre line."""
        driver = choose("ego driver", driver, EGO_DRIVERS)
        if driver == self.ego_driver:
            return
        if driver == "autopilot":
            libsumo.vehicle.setSpeedMode(EGO_ID, SUMO_DEFAULT_SPEED_MODE)
            libsumo.vehicle.setLaneChangeMode(EGO_ID, AUTOPILOT_LANE_CHANGE_MODE)
            libsumo.vehicle.setSpeed(EGO_ID, -1.0)
            # SUMO would keep the agent's lateral offset from the lane: put the front bumper back on the route's
            # centre line where it gets to in this step (the distance moved keeps the speed)
            ahead_m = self.tracker.s_m + 0.5 * self.cfg.vehicle.length_m + self._speed * CONTROL_DT_S
            x, y, yaw = self.route.point_at(ahead_m)
            libsumo.vehicle.moveToXY(EGO_ID, "", -1, x, y, sumo_angle_from_yaw(yaw), 1)
            self._autopilot_limit_mps = -1.0  # not kept up while the agent drove: set it afresh
            self._limit_autopilot_speed(self.tracker.s_m)
            self.guard = Guard(self.cfg.vehicle.length_m, self.cfg.vehicle.width_m)
        else:
            libsumo.vehicle.setSpeedMode(EGO_ID, 0)
            libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        self.ego_driver = driver

    def _body_pose(self, front_xy: tuple[float, float], lane_yaw: float) -> tuple[float, float, float]:
        """Centre pose of the SUMO-driven ego: its body spans from the front bumper back along the route
        (SUMO's angle is the lane's at the bumper, which jumps at polyline corners inside junctions)."""
        length = self.cfg.vehicle.length_m
        s_front, dist = self.route.project_points(np.array([front_xy]), self.tracker.s_m - 5.0,
                                                  self.tracker.s_m + length + 15.0)
        if dist[0] < 3.0 and s_front[0] > length:
            rx, ry, _ = self.route.point_at(float(s_front[0]) - length)
            fx, fy = front_xy
            return (0.5 * (fx + rx), 0.5 * (fy + ry), math.atan2(fy - ry, fx - rx))
        half = 0.5 * length
        return (front_xy[0] - half * math.cos(lane_yaw), front_xy[1] - half * math.sin(lane_yaw), lane_yaw)

    def _drive_agent(self, control: Control) -> None:
        model = self.cfg.vehicle
        self._pose, self._speed = step_bicycle(self._pose, self._speed, control, model, CONTROL_DT_S)
        x, y, yaw = self._pose
        fx, fy = x + 0.5 * model.length_m * math.cos(yaw), y + 0.5 * model.length_m * math.sin(yaw)
        libsumo.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, sumo_angle_from_yaw(yaw), 2)
        self.applied = control

    def _restore_route(self, road_id: str) -> None:
        """moveToXY past the centre line remaps the ego and cuts its SUMO route: put ours back."""
        if road_id in self._sumo_route and not road_id.startswith(":"):
            rest = list(self._sumo_route[self._sumo_route.index(road_id):])
            if tuple(libsumo.vehicle.getRoute(EGO_ID)[-len(rest):]) != tuple(rest):
                try:
                    libsumo.vehicle.setRoute(EGO_ID, rest)
                except libsumo.TraCIException:
                    # moveToXY mapped the car onto another road's route (seen in a town01 junction): ours
                    # cannot be set from there; it is put back once SUMO has the car on one of our edges
                    pass

    # ----------------------------------------------------------------- step
    def step(self, control: Control | None = None) -> StepEvents:
        """Advance 0.1 s. ``control`` drives the ego when ego_driver == 'agent' (ignored otherwise)."""
        self._check_owner()
        prev_xy, prev_speed, prev_yaw = self._pose[:2], self._speed, self._pose[2]
        if self.ego_driver == "agent":
            self._drive_agent(control or Control())
        libsumo.simulationStep()
        self.step_count += 1
        lost = self._read_state()
        prev_s = self.tracker.s_m
        s_now, off_route_m = self.tracker.project(self._pose[:2], yaw_rad=self._pose[2])  # once per step: events, guard
        if self.ego_driver == "autopilot" and not lost:
            self._limit_autopilot_speed(s_now)
            self._keep_route_lane(s_now)
            if self.step_count % GUARD_EVERY_STEPS == 0:
                hold = self.guard.update(self.route, s_now, self._speed, self._pedestrians, self.roadmap,
                                         self._ped_waiting, self._vehicles)
                if hold is not None:
                    libsumo.vehicle.setSpeed(EGO_ID, 0.0 if hold else -1.0)
            yaw_rate = wrap_angle(self._pose[2] - prev_yaw) / CONTROL_DT_S
            self.applied = control_from_motion(prev_speed, self._speed, yaw_rate, self.cfg.vehicle, CONTROL_DT_S)
        step_m = math.dist(prev_xy, self._pose[:2])
        self.distance_m += step_m
        events = self._events(step_m, lost, prev_s, s_now, off_route_m)
        if not lost:
            ego_yaw_rate = wrap_angle(self._pose[2] - prev_yaw) / CONTROL_DT_S
            self.yielding.update(self._ego_row(), ego_yaw_rate, self._pedestrians, self._ped_ids, self._vehicles,
                                 self._vehicle_ids)
            if self.ego_driver == "autopilot":
                self._ignore_held_foes()
        if self.step_count % REPLENISH_EVERY_STEPS == 0:
            self.population.clear_jams(EGO_ID)
            self.population.replenish(self._pose[:2], EGO_ID)
        return events

    def _ignore_held_foes(self) -> None:
        """SUMO's driver gives way at junctions to foes that we hold for the ego (lbc.sim.yielding): it need not
        where they stand clear of its way on, they stand until it has passed (else each would wait for the other
        for good). One standing in its way it still gives way to."""
        ids = [vid for vid in sorted(self.yielding.vehicles.held) if vid in self._vehicle_ids]
        if ids:
            rows = self._vehicles[[self._vehicle_ids.index(vid) for vid in ids]]
            size = (self.cfg.vehicle.length_m, self.cfg.vehicle.width_m)
            in_way = standing_in_way(way_on_poses(self.route, self.tracker.s_m, HELD_FOE_LOOKAHEAD_M), size, rows,
                                     VEHICLE_CLEARANCE_M)
            ids = [vid for vid, blocks in zip(ids, in_way) if not blocks]
        held = " ".join(ids)
        if held != self._ignored_foes:
            libsumo.vehicle.setParameter(EGO_ID, "junctionModel.ignoreIDs", held)
            self._ignored_foes = held

    def _limit_autopilot_speed(self, s_m: float) -> None:
        """Cruise limit, lowered to the turn speed from a turn's command to the junction's end, else to the
        curve speed ahead."""
        turning = self.route.command_at(s_m, hold_m=0.0) in (Command.LEFT, Command.RIGHT)
        limit = self.cfg.autopilot_turn_speed_mps if turning else self.cfg.autopilot_max_speed_mps
        if not turning and self._curve_speed is not None:
            limit = min(limit, max(self.cfg.autopilot_turn_speed_mps, curve_speed_at(self._curve_speed, s_m)))
        if self._speed > limit:  # faster (the agent drove until now): brake at the vehicle type's rate, no jump
            limit = max(limit, self._speed - AUTOPILOT_DECEL_MPS2 * CONTROL_DT_S)
        if limit != self._autopilot_limit_mps:
            libsumo.vehicle.setMaxSpeed(EGO_ID, limit)
            self._autopilot_limit_mps = limit

    def _keep_route_lane(self, s_m: float) -> None:
        """Ask SUMO to change to the lane the route drives here (multi-lane edges) when the ego is on another."""
        edge_id, _, index = self._ego_lane.rpartition("_")
        target = self.route.lane_index_at(edge_id, s_m)
        if target is not None and index.isdigit() and int(index) != target:
            libsumo.vehicle.changeLane(EGO_ID, target, LANE_REQUEST_S)

    def _read_state(self) -> bool:
        """Read ego, nearby actors and signals from SUMO; returns True when the ego is gone."""
        ego = libsumo.vehicle.getSubscriptionResults(EGO_ID)
        if not ego:
            self._vehicles, self._vehicle_ids, self._pedestrians, self._ped_ids = np.zeros((0, 6)), (), np.zeros((0, 6)), []
            self._ped_waiting = np.zeros(0, dtype=bool)
            self._signal_states = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in self._tls_ids}
            return True
        if not ego[libsumo.VAR_LANE_ID].startswith(":"):
            self._ego_lane = ego[libsumo.VAR_LANE_ID]
        if self.ego_driver == "autopilot":
            self._pose = self._body_pose(ego[libsumo.VAR_POSITION], yaw_from_sumo_angle(ego[libsumo.VAR_ANGLE]))
            self._speed = ego[libsumo.VAR_SPEED]
        else:
            self._restore_route(ego[libsumo.VAR_ROAD_ID])
        ctx = libsumo.vehicle.getContextSubscriptionResults(EGO_ID)
        vehicles, vids, peds, ped_ids, waiting = [], [], [], [], []
        for aid, v in ctx.items():
            if aid == EGO_ID or libsumo.VAR_POSITION not in v:
                continue
            (fx, fy), yaw = v[libsumo.VAR_POSITION], math.radians(90.0 - v[libsumo.VAR_ANGLE])
            is_vehicle = libsumo.VAR_LENGTH in v  # person results carry no size but a road (see _PERSON_VARS)
            length = v[libsumo.VAR_LENGTH] if is_vehicle else PEDESTRIAN_LENGTH_M
            width = v[libsumo.VAR_WIDTH] if is_vehicle else PEDESTRIAN_WIDTH_M
            row = (fx - 0.5 * length * math.cos(yaw), fy - 0.5 * length * math.sin(yaw), yaw, length, width,
                   v[libsumo.VAR_SPEED])
            if is_vehicle:
                vehicles.append(row)
                vids.append(aid)
            else:
                peds.append(row)
                ped_ids.append(aid)
                waiting.append(v[libsumo.VAR_ROAD_ID].startswith(":") and "_w" in v[libsumo.VAR_ROAD_ID]
                               and v[libsumo.VAR_SPEED] < 0.2)
        self._vehicles = np.array(vehicles, dtype=np.float64).reshape(-1, 6)
        self._vehicle_ids = tuple(vids)
        self._pedestrians = np.array(peds, dtype=np.float64).reshape(-1, 6)
        self._ped_ids = ped_ids
        self._ped_waiting = np.array(waiting, dtype=bool)  # standing on a walking area (kerb corner)
        self._signal_states = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in self._tls_ids}
        return False

    def _ego_row(self) -> np.ndarray:
        m = self.cfg.vehicle
        return np.array([*self._pose, m.length_m, m.width_m, self._speed])

    def _events(self, step_m: float, lost: bool, prev_s: float, s: float, off_route_m: float) -> StepEvents:
        """Events of the step during which the ego's route position moved from ``prev_s`` to ``s``."""
        route, t = self.route, self.time_s
        ego_row = self._ego_row()
        contacts = {f"vehicle:{self._vehicle_ids[i]}": r for i, r in find_contacts(ego_row, self._vehicles).items()}
        contacts.update({f"pedestrian:{self._ped_ids[i]}": r for i, r in find_contacts(ego_row, self._pedestrians).items()})
        contacts.update(static_contacts(ego_row, self.roadmap))
        collisions = tuple(self.contacts.update(contacts, ego_row, t))
        red = []
        half = 0.5 * self.cfg.vehicle.length_m
        for j in route.junctions:  # the link of the lane the ego comes from (multi-lane approaches have one each)
            link_index, s_stop_m = j.link_for_lane(self._ego_lane) if j.tls_id else (-1, j.s_entry_m)
            if j.tls_id and prev_s + half < s_stop_m <= s + half:
                state = self._signal_states.get(j.tls_id, "")
                if link_index < len(state) and SIGNAL_STATE_CODES.get(state[link_index]) == SIGNAL_RED:
                    x, y, _ = route.point_at(s_stop_m)
                    red.append(RedLightViolation(j.tls_id, x, y, t))
        to_goal = math.dist(self._pose[:2], route.goal_xy)
        arrived = to_goal <= ARRIVAL_RADIUS_M and s >= route.length_m - 2 * ARRIVAL_RADIUS_M
        return StepEvents(collisions, tuple(red), arrived, step_m, s, min(s / max(route.length_m, 1e-6), 1.0),
                          to_goal, route.command_at(s + half), lost, off_route_m)

    # ----------------------------------------------------------------- views
    @property
    def time_s(self) -> float:
        return self.step_count * CONTROL_DT_S

    @property
    def speed_mps(self) -> float:
        return self._speed

    def _shift_signals(self, shift_s: float) -> None:
        """Run every signal program ``shift_s`` seconds on: the episode starts at a moment of the signals' cycles
        drawn from its seed, as a CARLA episode starts in a world whose lights have been cycling since it loaded
        (in step with each other, not with the episode)."""
        for tls in self._tls_ids:
            program = libsumo.trafficlight.getProgram(tls)
            logic = next(l for l in libsumo.trafficlight.getAllProgramLogics(tls) if l.programID == program)
            durations = [p.duration for p in logic.phases]
            if sum(durations) <= 0:  # a rail signal SUMO adds itself (OSM nets): no program to shift
                continue
            left = shift_s % sum(durations)
            phase = 0
            while left >= durations[phase]:
                left -= durations[phase]
                phase += 1
            libsumo.trafficlight.setPhase(tls, phase)
            libsumo.trafficlight.setPhaseDuration(tls, durations[phase] - left)

    def _index_signals(self) -> None:
        """Precompute where each stop line's links sit in the concatenated signal state strings."""
        lines = self.roadmap.stop_lines
        self._signal_xyz = np.array([(sl.x_m, sl.y_m, sl.yaw_rad) for sl in lines], np.float64).reshape(-1, 3)
        offsets, pos = {}, 0
        for tls in self._tls_ids:
            offsets[tls] = pos
            pos += len(libsumo.trafficlight.getRedYellowGreenState(tls))
        flat, starts = [], []
        for sl in lines:
            starts.append(len(flat))
            links = [offsets[sl.tls_id] + i for i in sl.link_indices] if sl.tls_id in offsets else []
            flat.extend(links or [-1])
        self._signal_links = np.array(flat, np.int64)
        self._signal_starts = np.array(starts, np.int64)

    def signal_rows(self) -> np.ndarray:
        """One row (x, y, yaw, state) per signalised stop line (its most permissive link's state)."""
        if len(self._signal_xyz) == 0:
            return np.zeros((0, 4))
        chars = np.frombuffer("".join(self._signal_states[t] for t in self._tls_ids).encode() + b"r", np.uint8)
        codes = _CODE_OF_CHAR[chars[self._signal_links]]  # index -1 is the appended "r"
        return np.column_stack([self._signal_xyz, np.maximum.reduceat(codes, self._signal_starts)])

    def snapshot(self) -> WorldSnapshot:
        """The immutable state every sensor renders from."""
        m, c = self.cfg.vehicle, self.applied
        ego = EgoState(*self._pose, self._speed, m.length_m, m.width_m, c.steer, c.throttle, c.brake)
        s = self.tracker.s_m + 0.5 * m.length_m
        return WorldSnapshot(self.town.name, self.weather, self.time_s, ego, self._vehicles, self._pedestrians,
                             self.signal_rows(), self.route.xy, int(self.route.command_at(s)), self._vehicle_ids)
