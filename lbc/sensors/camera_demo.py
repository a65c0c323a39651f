"""Synthetic snapshots for camera tests and benchmarks: actors placed on a map's lanes, no SUMO."""

from __future__ import annotations

import math

import numpy as np

from lbc.sim.roadmap import CAR_CLASS, RoadMap
from lbc.sim.snapshot import EgoState, WorldSnapshot

CAR_LENGTH_M, CAR_WIDTH_M = 4.6, 1.9
PEDESTRIAN_SIZE_M = 0.5


def lane_points(shapes: list[np.ndarray], n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` rows (x, y, yaw) uniformly by length along polylines."""
    segs = [(a, b) for s in shapes for a, b in zip(s[:-1], s[1:]) if np.linalg.norm(b - a) > 1e-6]
    starts = np.array([a for a, _ in segs]).reshape(-1, 2)
    deltas = np.array([b - a for a, b in segs]).reshape(-1, 2)
    if n == 0 or len(segs) == 0:
        return np.zeros((0, 3))
    lengths = np.linalg.norm(deltas, axis=1)
    pick = rng.choice(len(segs), size=n, p=lengths / lengths.sum())
    xy = starts[pick] + rng.uniform(0, 1, n)[:, None] * deltas[pick]
    return np.column_stack([xy, np.arctan2(deltas[pick, 1], deltas[pick, 0])])


def lane_shapes(rm: RoadMap) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Centre lines of (car lanes, walkable non-car lanes) of ordinary edges."""
    cars, walks = [], []
    for edge in rm.net.getEdges():
        if edge.getFunction() != "":
            continue
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=np.float64)
            if lane.allows(CAR_CLASS):
                cars.append(shape)
            elif lane.allows("pedestrian"):
                walks.append(shape)
    return cars, walks


def pose_before_stop_line(rm: RoadMap, index: int, distance_m: float) -> tuple[float, float, float]:
    """Ego centre pose ``distance_m`` before stop line ``index``, heading along its approach."""
    sl = rm.stop_lines[index]
    return (sl.x_m - distance_m * math.cos(sl.yaw_rad), sl.y_m - distance_m * math.sin(sl.yaw_rad), sl.yaw_rad)


def demo_snapshot(rm: RoadMap, *, weather: str = "ClearNoon", n_vehicles: int = 100, n_pedestrians: int = 250,
                  seed: int = 0, ego_pose: tuple[float, float, float] | None = None, time_s: float = 0.0,
                  signal_states: np.ndarray | int | None = None, vehicles: np.ndarray | None = None,
                  town: str = "demo") -> WorldSnapshot:
    """A snapshot with random actors on lanes/sidewalks (or explicit ``vehicles`` rows).

    ``signal_states``: one code for all signals, one per stop line, or None (cycling r/y/g).
    """
    rng = np.random.default_rng(seed)
    cars, walks = lane_shapes(rm)
    if ego_pose is None:
        ego_pose = tuple(lane_points(cars, 1, rng)[0])
    if vehicles is None:
        veh = lane_points(cars, n_vehicles, rng)
        vehicles = np.column_stack([veh, np.full(len(veh), CAR_LENGTH_M), np.full(len(veh), CAR_WIDTH_M),
                                    np.full(len(veh), 8.0)])
        near_ego = np.hypot(vehicles[:, 0] - ego_pose[0], vehicles[:, 1] - ego_pose[1]) < 6.0
        vehicles = vehicles[~near_ego]
    ped = lane_points(walks or cars, n_pedestrians, rng)
    if not walks:  # no sidewalks: walk beside the road
        ped[:, :2] += 3.0 * np.column_stack([-np.sin(ped[:, 2]), np.cos(ped[:, 2])])
    pedestrians = np.column_stack([ped, np.full(len(ped), PEDESTRIAN_SIZE_M), np.full(len(ped), PEDESTRIAN_SIZE_M),
                                   np.full(len(ped), 1.2)])
    n_sig = len(rm.stop_lines)
    if signal_states is None:
        states = np.arange(n_sig) % 3
    else:
        states = np.broadcast_to(np.asarray(signal_states), (n_sig,))
    signals = np.array([[s.x_m, s.y_m, s.yaw_rad, st] for s, st in zip(rm.stop_lines, states)]).reshape(-1, 4)
    ego = EgoState(x_m=ego_pose[0], y_m=ego_pose[1], yaw_rad=ego_pose[2], speed_mps=5.0,
                   length_m=CAR_LENGTH_M, width_m=CAR_WIDTH_M)
    return WorldSnapshot(town=town, weather=weather, time_s=time_s, ego=ego, vehicles=vehicles,
                         pedestrians=pedestrians, signals=signals, route_xy=np.zeros((0, 2)), command=4)
