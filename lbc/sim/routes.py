"""Routes on the lane graph, the high-level command at each point, and progress along a route."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from lbc.errors import LbcError
from lbc.geometry import wrap_angle
from lbc.sim.netgraph import car_connections, is_u_turn, plan_connections, shortest_path_without_u_turns
from lbc.sim.roadmap import CAR_CLASS, RoadMap


class Command(IntEnum):
    """High-level commands, with the official LBC ids 1..4."""

    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    FOLLOW = 4


COMMAND_LOOKAHEAD_M = 15.0  # a junction's command is given from this far before its stop line
# ... and kept this far past the junction's end: a car leaving a turn is not yet aligned with its new lane, and a
# FOLLOW branch asked there (mid-turn) steers it into the oncoming lane
COMMAND_HOLD_M = 8.0
OFF_ROUTE_M = 4.0  # further than this from its route, a car took a wrong way: its route's commands no longer apply
REJOIN_HEADING_RAD = math.radians(45.0)  # a car back on its route heads along it within this (RouteTracker)
# On a multi-lane edge whose next junction leaves from another lane than the last one arrived on, the route changes
# lane: beginning this far into the edge (right after the junction it came through) ...
LANE_CHANGE_START_M = 5.0
LANE_CHANGE_PER_LANE_M = 15.0  # ... over this much road per lane crossed (squeezed into a shorter edge)
_DIRECTION_COMMANDS = {"s": Command.STRAIGHT, "l": Command.LEFT, "L": Command.LEFT, "t": Command.LEFT,
                       "r": Command.RIGHT, "R": Command.RIGHT}


@dataclass(frozen=True)
class RouteJunction:
    """One junction passage on a route: where it starts/ends along the route and what it asks."""

    node_id: str
    s_entry_m: float  # the stop line (end of the incoming lane)
    s_exit_m: float
    command: Command
    tls_id: str  # "" when unsignalised
    link_index: int  # index into the signal's state string, -1 when unsignalised
    # every lane of the incoming edge that turns onto the route's next edge: (lane id, link index, arc length of
    # that lane's stop line on the route); a car in another lane than the route's crosses the junction on its own link
    lane_links: tuple[tuple[str, int, float], ...] = ()

    def link_for_lane(self, lane_id: str) -> tuple[int, float]:
        """(link index, stop-line arc length) of the passage from ``lane_id``; the route's own for other lanes."""
        for lane, link_index, s_stop_m in self.lane_links:
            if lane == lane_id:
                return link_index, s_stop_m
        return self.link_index, self.s_entry_m


@dataclass(frozen=True)
class LaneSpan:
    """The lane a route drives on one of its edges from arc length ``s_from_m`` on."""

    edge_id: str
    lane_index: int
    s_from_m: float


@dataclass(frozen=True)
class Route:
    """A drivable path: its edges and lanes, centre-line polyline with arc lengths, junctions."""

    edges: tuple[str, ...]
    lanes: tuple[str, ...]
    xy: np.ndarray  # (P, 2) world metres
    s_m: np.ndarray  # (P,) arc length at each point
    junctions: tuple[RouteJunction, ...]
    start_pos_m: float  # position on the first edge's lane
    goal_pos_m: float  # position on the last edge's lane
    lane_spans: tuple[LaneSpan, ...] = ()  # per edge, two where the route changes lane on it

    def lane_index_at(self, edge_id: str, s_m: float) -> int | None:
        """The index of the lane the route drives on edge ``edge_id`` at arc length ``s_m``; None off its edges."""
        spans = [span for span in self.lane_spans if span.edge_id == edge_id]
        if not spans:
            return None
        return next((span for span in reversed(spans) if span.s_from_m <= s_m), spans[0]).lane_index

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    @property
    def goal_xy(self) -> np.ndarray:
        return self.xy[-1]

    def command_at(self, s_m: float, hold_m: float = COMMAND_HOLD_M) -> Command:
        """The command at arc length ``s_m``: a junction's from ``COMMAND_LOOKAHEAD_M`` before its stop line to
        ``hold_m`` past its end (at most until the next junction's command begins), else FOLLOW."""
        for j, after in zip(self.junctions, self.junctions[1:] + (None,)):
            held_until = j.s_exit_m + hold_m
            if after is not None:
                held_until = max(j.s_exit_m, min(held_until, after.s_entry_m - COMMAND_LOOKAHEAD_M))
            if s_m <= held_until:
                return j.command if s_m >= j.s_entry_m - COMMAND_LOOKAHEAD_M else Command.FOLLOW
        return Command.FOLLOW

    def project_points(self, points_xy: np.ndarray, s_lo_m: float, s_hi_m: float) -> tuple[np.ndarray, np.ndarray]:
        """(arc length, distance) of each point's closest point on the route between s_lo and s_hi."""
        lo = max(int(np.searchsorted(self.s_m, s_lo_m)) - 1, 0)
        hi = min(int(np.searchsorted(self.s_m, s_hi_m)) + 1, len(self.s_m) - 1)
        a, d = self.xy[lo:hi], self.xy[lo + 1:hi + 1] - self.xy[lo:hi]
        pts = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
        if len(a) == 0 or len(pts) == 0:
            return np.full(len(pts), np.inf), np.full(len(pts), np.inf)
        seg_len2 = np.maximum((d * d).sum(1), 1e-12)
        t = np.clip(((pts[:, None, :] - a[None]) * d[None]).sum(2) / seg_len2, 0.0, 1.0)  # (N, S)
        dist = np.linalg.norm(a[None] + t[..., None] * d[None] - pts[:, None, :], axis=2)
        k = dist.argmin(1)
        rows = np.arange(len(pts))
        return self.s_m[lo + k] + t[rows, k] * np.sqrt(seg_len2[k]), dist[rows, k]

    def points_at(self, s_m: np.ndarray) -> np.ndarray:
        """(N, 2) positions on the route at arc lengths ``s_m`` (clamped to the route)."""
        return np.stack([np.interp(s_m, self.s_m, self.xy[:, 0]), np.interp(s_m, self.s_m, self.xy[:, 1])], axis=-1)

    def point_at(self, s_m: float) -> tuple[float, float, float]:
        """(x, y, yaw) on the route at arc length ``s_m``."""
        s = min(max(float(s_m), 0.0), self.length_m)
        i = min(max(int(np.searchsorted(self.s_m, s, side="right")) - 1, 0), len(self.s_m) - 2)
        seg = self.xy[i + 1] - self.xy[i]
        t = (s - self.s_m[i]) / max(self.s_m[i + 1] - self.s_m[i], 1e-9)
        p = self.xy[i] + t * seg
        return float(p[0]), float(p[1]), math.atan2(seg[1], seg[0])


# A careful driver's curve speed: sqrt(a * R) for the sharpest curve within CURVE_LOOKAHEAD_M ahead, its
# curvature measured as the heading change over CURVATURE_WINDOW_M of route
CURVE_LATERAL_ACCEL_MPS2 = 2.0
CURVE_LOOKAHEAD_M = 10.0
CURVATURE_WINDOW_M = 4.0


def curve_speed_profile(route: Route, lateral_accel_mps2: float = CURVE_LATERAL_ACCEL_MPS2) -> np.ndarray:
    """Speed limits (m/s) at every metre of ``route`` (index = floor of the arc length; inf on straights)."""
    seg_yaw = np.arctan2(*np.diff(route.xy, axis=0).T[::-1])
    at = np.arange(0.0, route.length_m + CURVE_LOOKAHEAD_M + CURVATURE_WINDOW_M + 1.0)
    seg = np.clip(np.searchsorted(route.s_m, np.minimum(at, route.length_m), side="right") - 1, 0, len(seg_yaw) - 1)
    yaw = seg_yaw[seg]
    w = int(CURVATURE_WINDOW_M)
    curvature = np.abs(wrap_angle(yaw[w:] - yaw[:-w])) / CURVATURE_WINDOW_M
    ahead = np.lib.stride_tricks.sliding_window_view(curvature, int(CURVE_LOOKAHEAD_M)).max(axis=1)
    n = int(math.floor(route.length_m)) + 1
    with np.errstate(divide="ignore"):
        return np.sqrt(lateral_accel_mps2 / ahead[:n])


def curve_speed_at(profile: np.ndarray, s_m: float) -> float:
    """The limit of a :func:`curve_speed_profile` at arc length ``s_m`` (clamped to the route)."""
    return float(profile[min(max(int(s_m), 0), len(profile) - 1)])


def junction_legs(roadmap: RoadMap, node_id: str) -> int:
    """Number of distinct neighbouring nodes reached by drivable edges (sidewalk-only edges ignored)."""
    node = roadmap.net.getNode(node_id)
    others = {e.getToNode().getID() for e in node.getOutgoing() if e.getFunction() == "" and e.allows(CAR_CLASS)}
    others |= {e.getFromNode().getID() for e in node.getIncoming() if e.getFunction() == "" and e.allows(CAR_CLASS)}
    return len(others)


def _append(points: list, shape, start_from: int = 0) -> None:
    for p in shape[start_from:]:
        if not points or math.dist(points[-1], p) > 1e-3:
            points.append(tuple(p))


def _cut(shape: np.ndarray, start_m: float, end_m: float) -> np.ndarray:
    """Part of a polyline between arc lengths start_m and end_m."""
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    start_m, end_m = np.clip([start_m, end_m], 0.0, s[-1])
    inner = shape[(s > start_m) & (s < end_m)]
    at = lambda d: np.array([np.interp(d, s, shape[:, 0]), np.interp(d, s, shape[:, 1])])
    return np.vstack([at(start_m), inner, at(end_m)])


def build_route(roadmap: RoadMap, edges: list[str], start_pos_m: float | None = None,
                goal_pos_m: float | None = None) -> Route:
    """The :class:`Route` along ``edges`` (consecutive, connected), from ``start_pos_m`` on the first
    edge (default 10% in) to ``goal_pos_m`` on the last (default its middle). On multi-lane edges it drives the
    lanes :func:`lbc.sim.netgraph.plan_connections` chooses, changing lane right after a junction where needed."""
    net = roadmap.net
    try:
        edge_objs = [net.getEdge(e) for e in edges]
    except KeyError as exc:
        raise LbcError(f"route edge {exc.args[0]!r} is not in the net") from None
    conns = plan_connections(edge_objs)
    if conns is None:
        a, b = next((a, b) for a, b in zip(edge_objs[:-1], edge_objs[1:]) if not car_connections(a, b))
        raise LbcError(f"route edges {a.getID()!r} -> {b.getID()!r} are not connected for cars")
    first_lane = conns[0].getFromLane() if conns else next(l for l in edge_objs[0].getLanes() if l.allows(CAR_CLASS))
    arrive = [first_lane] + [conn.getToLane() for conn in conns]  # the lane each edge is entered on ...
    leave = [conn.getFromLane() for conn in conns] + [arrive[-1]]  # ... and left from
    start = first_lane.getLength() * 0.1 if start_pos_m is None else float(start_pos_m)
    goal = arrive[-1].getLength() * 0.5 if goal_pos_m is None else float(goal_pos_m)
    if len(arrive) == 1 and goal <= start + 1.0:
        raise LbcError("goal lies behind the start on the same edge; choose a goal further along")
    points: list = []
    lane_ids: list[str] = []
    spans: list[LaneSpan] = []
    junctions: list[RouteJunction] = []
    for i, (lane, exit_lane) in enumerate(zip(arrive, leave)):
        lo = start if i == 0 else 0.0
        hi = goal if i == len(arrive) - 1 else lane.getLength() * 10
        spans.append(LaneSpan(edges[i], lane.getIndex(), _polyline_length(points)))
        lane_ids.append(lane.getID())
        if exit_lane is lane:
            shape = np.asarray(lane.getShape(), dtype=np.float64)
            _append(points, _cut(shape, lo * _geometry_factor(lane, shape), hi * _geometry_factor(lane, shape)))
        else:
            s0 = _polyline_length(points)
            shape, change_m = _lane_change_shape(lane, exit_lane)
            _append(points, shape)
            spans.append(LaneSpan(edges[i], exit_lane.getIndex(), s0 + change_m))
            lane_ids.append(exit_lane.getID())
        if i == len(arrive) - 1:
            break
        conn = conns[i]
        s_entry = _polyline_length(points)
        via = conn.getViaLaneID()
        while via:  # a junction passage may chain several internal lanes (internal junctions)
            via_lane = net.getLane(via)
            _append(points, np.asarray(via_lane.getShape()))
            lane_ids.append(via)
            via = next((c.getViaLaneID() for c in via_lane.getOutgoing() if c.getTo() is edge_objs[i + 1]), "")
        node_id = edge_objs[i].getToNode().getID()
        command = _DIRECTION_COMMANDS.get(conn.getDirection(), Command.FOLLOW)
        if junction_legs(roadmap, node_id) < 3:
            command = Command.FOLLOW
        tls = conn.getTLSID() or ""
        junctions.append(RouteJunction(node_id, s_entry, _polyline_length(points), command, tls,
                                       conn.getTLLinkIndex() if tls else -1,
                                       _lane_links(edge_objs[i], edge_objs[i + 1], conn, s_entry) if tls else ()))
    xy = np.asarray(points, dtype=np.float64)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    xy.flags.writeable = False
    s.flags.writeable = False
    return Route(tuple(edges), tuple(lane_ids), xy, s, tuple(junctions), start, goal, tuple(spans))


def _lane_change_shape(entry_lane, exit_lane) -> tuple[np.ndarray, float]:
    """The path along a whole edge from ``entry_lane`` to ``exit_lane`` (a smooth change of lane that begins
    :data:`LANE_CHANGE_START_M` in, squeezed into short edges), and the arc length where the change begins."""
    a, b = np.asarray(entry_lane.getShape(), np.float64), np.asarray(exit_lane.getShape(), np.float64)
    length_m = min(_polyline_length(list(a)), _polyline_length(list(b)))
    begin_m = min(LANE_CHANGE_START_M, 0.25 * length_m)
    end_m = min(begin_m + LANE_CHANGE_PER_LANE_M * abs(exit_lane.getIndex() - entry_lane.getIndex()),
                0.9 * length_m)
    u = np.unique(np.concatenate([np.arange(0.0, length_m, 1.0), [begin_m, end_m, length_m]]))
    t = np.clip((u - begin_m) / max(end_m - begin_m, 1e-6), 0.0, 1.0)
    w = (t * t * (3.0 - 2.0 * t))[:, None]  # smoothstep: the change starts and ends parallel to the lanes
    shape = (1.0 - w) * _resample(a, u / max(length_m, 1e-9)) + w * _resample(b, u / max(length_m, 1e-9))
    return shape, begin_m


def _resample(shape: np.ndarray, fractions: np.ndarray) -> np.ndarray:
    """Points at the given fractions (0..1) of a polyline's length."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape, axis=0), axis=1))])
    at = fractions * s[-1]
    return np.stack([np.interp(at, s, shape[:, 0]), np.interp(at, s, shape[:, 1])], axis=1)


def _lane_links(edge, next_edge, route_conn, s_entry_m: float) -> tuple[tuple[str, int, float], ...]:
    """(lane id, link index, stop-line arc length) of every signalised passage from ``edge`` onto ``next_edge``;
    a lane's stop line is its end, placed along the route's approach (multi-lane stop lines may be staggered)."""
    lane_shape = np.asarray(route_conn.getFromLane().getShape(), np.float64)
    end, heading = lane_shape[-1], lane_shape[-1] - lane_shape[-2]
    heading = heading / max(float(np.linalg.norm(heading)), 1e-9)
    out = []
    for conn in car_connections(edge, next_edge):
        if conn.getTLSID() != route_conn.getTLSID():
            continue
        stop = np.asarray(conn.getFromLane().getShape()[-1], np.float64)
        out.append((conn.getFromLane().getID(), conn.getTLLinkIndex(), s_entry_m + float((stop - end) @ heading)))
    return tuple(out)


def _geometry_factor(lane, shape: np.ndarray) -> float:
    """SUMO lane positions are in lane-length units; convert them to shape arc length."""
    geo = float(np.linalg.norm(np.diff(shape, axis=0), axis=1).sum())
    return geo / lane.getLength() if lane.getLength() > 0 else 1.0


def _polyline_length(points: list) -> float:
    p = np.asarray(points)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def shortest_route(roadmap: RoadMap, start_edge: str, goal_edge: str, start_pos_m: float | None = None,
                   goal_pos_m: float | None = None) -> Route:
    """Shortest drivable route between two edges that never turns back (no U-turn, as CARLA's routes); LbcError
    when the goal cannot be reached so."""
    net = roadmap.net
    for e in (start_edge, goal_edge):
        if not net.hasEdge(e) or not net.getEdge(e).allows(CAR_CLASS) or net.getEdge(e).getFunction():
            raise LbcError(f"edge {e!r} is not a drivable edge of {roadmap.net_path.name}")
    start, goal = net.getEdge(start_edge), net.getEdge(goal_edge)
    path, _ = net.getShortestPath(start, goal, vClass=CAR_CLASS)
    if path and any(is_u_turn(a, b) for a, b in zip(path[:-1], path[1:])):
        path = shortest_path_without_u_turns(net, start, goal)
    if not path:
        raise LbcError(f"goal edge {goal_edge!r} cannot be reached from {start_edge!r} by car without a U-turn")
    return build_route(roadmap, [e.getID() for e in path], start_pos_m, goal_pos_m)


def random_route(roadmap: RoadMap, rng: np.random.Generator, min_length_m: float = 200.0,
                 max_length_m: float = 800.0, tries: int = 200) -> Route:
    """A random route whose length lies in [min_length_m, max_length_m] (seeded by ``rng``; after ``tries``, the
    nearest in length)."""
    edges = [e.getID() for e in roadmap.car_edges if e.getLength() > 12.0]
    best, best_key = None, None
    for _ in range(tries):
        a, b = rng.choice(len(edges), size=2, replace=False)
        try:
            route = shortest_route(roadmap, edges[a], edges[b])
        except LbcError:
            continue
        if min_length_m <= route.length_m <= max_length_m:
            return route
        key = abs(route.length_m - min_length_m)
        if best_key is None or key < best_key:
            best, best_key = route, key
    if best is None:
        raise LbcError(f"no drivable route found in {roadmap.net_path.name}")
    return best


class RouteTracker:
    """Projects positions onto a route, searching near the last match (routes may cross themselves).

    A car further than :data:`OFF_ROUTE_M` from the route near its last match took a wrong way: its route position
    stays where it left (no progress, no red lights or commands of junctions it never entered) until it is back on
    the route, near where it left or further on (a detour that rejoins it), heading along it
    (within :data:`REJOIN_HEADING_RAD`, so crossing the route at a later junction is no rejoin)."""

    def __init__(self, route: Route, window_m: float = 30.0):
        self.route = route
        self.window_m = window_m
        self.s_m = 0.0

    def _closest(self, xy: np.ndarray, s_lo_m: float, s_hi_m: float) -> tuple[float, float, int]:
        """(arc length, distance, segment index) of the closest route point between s_lo and s_hi."""
        r = self.route
        lo = max(int(np.searchsorted(r.s_m, s_lo_m)) - 1, 0)
        hi = min(int(np.searchsorted(r.s_m, s_hi_m)) + 1, len(r.s_m) - 1)
        a, b = r.xy[lo:hi], r.xy[lo + 1:hi + 1]
        if len(a) == 0:
            return self.s_m, 0.0, -1
        d = b - a
        L2 = np.maximum((d * d).sum(1), 1e-12)
        t = np.clip(((xy - a) * d).sum(1) / L2, 0.0, 1.0)
        dist = np.linalg.norm(a + t[:, None] * d - xy, axis=1)
        k = int(np.argmin(dist))
        return float(r.s_m[lo + k] + t[k] * math.sqrt(L2[k])), float(dist[k]), lo + k

    def project(self, xy: tuple[float, float], yaw_rad: float | None = None) -> tuple[float, float]:
        """(arc length s, lateral distance) of the closest route point within the search window; off the route,
        the position where the car left it and its distance from the route there (see the class)."""
        p = np.asarray(xy, dtype=np.float64)
        s, dist, _ = self._closest(p, self.s_m - 5.0, self.s_m + self.window_m)
        if dist > OFF_ROUTE_M:
            s_back, dist_back, k = self._closest(p, self.s_m - 5.0, self.route.length_m)
            if dist_back > OFF_ROUTE_M or (yaw_rad is not None and k >= 0 and abs(wrap_angle(
                    yaw_rad - math.atan2(*(self.route.xy[k + 1] - self.route.xy[k])[::-1]))) > REJOIN_HEADING_RAD):
                return self.s_m, dist
            s, dist = s_back, dist_back
        self.s_m = max(self.s_m, s) if s >= self.s_m - 5.0 else s
        return s, dist
