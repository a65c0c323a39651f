"""Render speed of the sensors: milliseconds per frame of the BEV or the camera on a town, with actors placed on its
lanes and sidewalks (``lbc speed render --sensor bev|camera``).

BEV: ``ms_per_frame`` (with p50/p95) of ``BevRenderer.render`` over ego poses spread over the town's lanes;
``all_in_view_ms_per_frame``: the same actors all packed into the view.
Camera: ``ms_per_frame[threads][weather]`` (mean, p50, p95) of ``CameraRenderer.render`` over ego poses spread over
the town's lanes, per OpenCV thread count and weather.
Both: ``static_prerender_ms`` is building the renderer (static layers; the camera's ground texture, maps, scenery)
once; a thread count is ``cv2.setNumThreads``'s (0 = OpenCV's default).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import cv2
import numpy as np

from lbc.errors import LbcError, choose
from lbc.sensors.bev import BevConfig, BevRenderer, world_to_bev_pixel
from lbc.sensors.camera import CameraConfig, CameraRenderer
from lbc.sensors.camera_demo import demo_snapshot, lane_points, lane_shapes
from lbc.sensors.weather import WEATHERS
from lbc.sim.roadmap import RoadMap, load_roadmap
from lbc.sim.snapshot import EgoState, WorldSnapshot
from lbc.sim.towns import resolve_town

SENSORS: tuple[str, ...] = ("bev", "camera")
CAMERA_WEATHERS: tuple[str, ...] = ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset", "SoftRainSunset")
DEFAULT_FRAMES: dict[str, int] = {"bev": 2000, "camera": 300}
DEFAULT_THREADS: dict[str, tuple[int, ...]] = {"bev": (1,), "camera": (1, 0)}
WARMUP_FRAMES: dict[str, int] = {"bev": 50, "camera": 20}


def time_frames(renderer, snaps: Sequence[WorldSnapshot], warmup: int) -> dict[str, float]:
    """Mean / median / p95 milliseconds of ``renderer.render`` over ``snaps`` after ``warmup`` untimed frames."""
    for s in snaps[:warmup]:
        renderer.render(s)
    times = []
    for s in snaps:
        t0 = time.perf_counter()
        renderer.render(s)
        times.append(time.perf_counter() - t0)
    ms = np.array(times) * 1e3
    return {"mean": round(float(ms.mean()), 4), "p50": round(float(np.median(ms)), 4),
            "p95": round(float(np.percentile(ms, 95)), 4)}


def _timed_build(make):
    """``make()`` and the milliseconds it took."""
    t0 = time.perf_counter()
    built = make()
    return built, (time.perf_counter() - t0) * 1e3


def bev_snapshots(rm: RoadMap, town: str, n_veh: int, n_ped: int, frames: int, seed: int,
                  packed: bool) -> list[WorldSnapshot]:
    """``frames`` snapshots with the ego on a lane, its actors on the town's lanes and sidewalks or (``packed``) all
    within 25 m of the ego."""
    rng = np.random.default_rng(seed)
    car_lanes, walk_lanes = lane_shapes(rm)
    signals = np.array([[s.x_m, s.y_m, s.yaw_rad, i % 3] for i, s in enumerate(rm.stop_lines)]).reshape(-1, 4)
    snaps = []
    for _ in range(frames):
        ego = lane_points(car_lanes, 1, rng)[0]
        if packed:  # every actor inside the view, 5-45 m ahead of the ego
            veh = np.column_stack([ego[0] + rng.uniform(-25, 25, n_veh), ego[1] + rng.uniform(-25, 25, n_veh),
                                   rng.uniform(-math.pi, math.pi, n_veh)])
            ped = np.column_stack([ego[0] + rng.uniform(-25, 25, n_ped), ego[1] + rng.uniform(-25, 25, n_ped),
                                   rng.uniform(-math.pi, math.pi, n_ped)])
        else:
            veh = lane_points(car_lanes, n_veh, rng)
            ped = lane_points(walk_lanes or car_lanes, n_ped, rng)
            if not walk_lanes:  # no sidewalks: walk beside the road
                ped[:, :2] += 3.0 * np.column_stack([-np.sin(ped[:, 2]), np.cos(ped[:, 2])])
        vehicles = np.column_stack([veh, np.full(n_veh, 4.6), np.full(n_veh, 1.9), np.full(n_veh, 8.0)])
        pedestrians = np.column_stack([ped, np.full(n_ped, 0.3), np.full(n_ped, 0.5), np.full(n_ped, 1.2)])
        snaps.append(WorldSnapshot(
            town=town, weather="ClearNoon", time_s=0.0,
            ego=EgoState(x_m=ego[0], y_m=ego[1], yaw_rad=ego[2], speed_mps=5.0, length_m=4.6, width_m=1.9),
            vehicles=vehicles, pedestrians=pedestrians, signals=signals, route_xy=np.zeros((0, 2)), command=4))
    return snaps


def visible_counts(snaps: Sequence[WorldSnapshot], cfg: BevConfig) -> dict[str, float]:
    """The mean number of vehicles and pedestrians inside the BEV's view."""
    def count(rows, s):
        px = world_to_bev_pixel(rows[:, :2], s.ego.pose, cfg)
        return int(((px >= 0) & (px < cfg.size_px)).all(axis=1).sum())
    return {"vehicles": float(np.mean([count(s.vehicles, s) for s in snaps])),
            "pedestrians": float(np.mean([count(s.pedestrians, s) for s in snaps]))}


def camera_snapshots(rm: RoadMap, weather: str, n_veh: int, n_ped: int, frames: int, seed: int) -> list[WorldSnapshot]:
    """``frames`` demo snapshots in ``weather``, the ego on poses spread over the town's lanes."""
    rng = np.random.default_rng(seed)
    cars, _ = lane_shapes(rm)
    poses = lane_points(cars, frames, rng)
    return [demo_snapshot(rm, weather=weather, n_vehicles=n_veh, n_pedestrians=n_ped, seed=seed + i,
                          ego_pose=tuple(poses[i]), time_s=0.1 * i) for i in range(frames)]


def _set_threads(threads: int, default: int) -> None:
    cv2.setNumThreads(threads if threads > 0 else default)


def run_bev_render(town: str = "town01", vehicles: int = 100, pedestrians: int = 250,
                   frames: int = DEFAULT_FRAMES["bev"], seed: int = 0, threads: int = 1) -> dict:
    """The BEV's render time per frame on ``town`` (one OpenCV thread by default)."""
    rm = load_roadmap(resolve_town(town).net_path)
    cfg = BevConfig()
    town_snaps = bev_snapshots(rm, town, vehicles, pedestrians, frames, seed, packed=False)
    packed_snaps = bev_snapshots(rm, town, vehicles, pedestrians, frames, seed, packed=True)
    default_threads = cv2.getNumThreads()
    _set_threads(threads, default_threads)
    try:
        renderer, static_ms = _timed_build(lambda: BevRenderer(rm, cfg))
        spread = time_frames(renderer, town_snaps, WARMUP_FRAMES["bev"])
        packed = time_frames(renderer, packed_snaps, WARMUP_FRAMES["bev"])
    finally:
        cv2.setNumThreads(default_threads)
    return {
        "sensor": "bev", "ms_per_frame": spread["mean"], "p50_ms": spread["p50"], "p95_ms": spread["p95"],
        "all_in_view_ms_per_frame": packed["mean"], "all_in_view_p95_ms": packed["p95"],
        "static_prerender_ms": round(static_ms, 1), "static_image_hw": list(renderer.static_packed.shape),
        "mean_visible": visible_counts(town_snaps, cfg), "town": town, "vehicles": vehicles,
        "pedestrians": pedestrians, "signals": len(rm.stop_lines), "frames": frames, "size_px": cfg.size_px,
        "opencv_threads": threads,
    }


def run_camera_render(town: str = "town01", vehicles: int = 100, pedestrians: int = 250,
                      frames: int = DEFAULT_FRAMES["camera"], seed: int = 0,
                      weathers: Sequence[str] = CAMERA_WEATHERS, threads: Sequence[int] = DEFAULT_THREADS["camera"],
                      camera: CameraConfig = CameraConfig()) -> dict:
    """The camera's render time per frame on ``town``, per OpenCV thread count and weather."""
    rm = load_roadmap(resolve_town(town).net_path)
    renderer, static_ms = _timed_build(lambda: CameraRenderer(rm, camera))
    snaps = {w: camera_snapshots(rm, w, vehicles, pedestrians, frames, seed) for w in weathers}
    default_threads = cv2.getNumThreads()
    results: dict[str, dict[str, dict[str, float]]] = {}
    try:
        for n in threads:
            _set_threads(n, default_threads)
            results[str(n)] = {w: time_frames(renderer, snaps[w], WARMUP_FRAMES["camera"]) for w in weathers}
    finally:
        cv2.setNumThreads(default_threads)
    one = results.get("1", next(iter(results.values())))
    return {
        "sensor": "camera", "ms_per_frame": results, "worst_mean_ms_one_thread": max(r["mean"] for r in one.values()),
        "static_prerender_ms": round(static_ms, 1),
        "texture_hw_px_per_m": [list(renderer.texture.levels[0].shape[:2]), renderer.texture.px_per_m],
        "image_hw": [camera.height_px, camera.width_px], "town": town, "vehicles": vehicles,
        "pedestrians": pedestrians, "signals": len(rm.stop_lines), "buildings": len(rm.buildings),
        "frames": frames, "opencv_default_threads": default_threads,
    }


def run_render_benchmark(sensor: str, *, town: str = "town01", vehicles: int = 100, pedestrians: int = 250,
                         frames: int | None = None, seed: int = 0, threads: Sequence[int] | None = None,
                         weathers: Sequence[str] | None = None, camera: CameraConfig | None = None) -> dict:
    """``lbc speed render``: :func:`run_bev_render` or :func:`run_camera_render`; an option left None takes the
    sensor's default; one clear error for an option of the other sensor or a count out of range."""
    sensor = choose("sensor", sensor, SENSORS)
    frames = DEFAULT_FRAMES[sensor] if frames is None else frames
    threads = DEFAULT_THREADS[sensor] if threads is None else tuple(threads)
    if frames <= 0:
        raise LbcError(f"--frames must be positive, got {frames}")
    if min(vehicles, pedestrians) < 0:
        raise LbcError(f"--vehicles and --pedestrians must be >= 0, got {vehicles} and {pedestrians}")
    if not threads or min(threads) < 0:
        raise LbcError(f"--threads takes OpenCV thread counts >= 0 (0 = OpenCV's default), got {list(threads)}")
    if sensor == "bev":
        if weathers is not None or camera is not None:
            raise LbcError("--weathers and --camera are for --sensor camera; the BEV renders one weather-free map")
        if len(threads) != 1:
            raise LbcError(f"--sensor bev times one thread count, got {list(threads)}")
        return run_bev_render(town, vehicles, pedestrians, frames, seed, threads[0])
    weathers = CAMERA_WEATHERS if weathers is None else tuple(choose("weather", w, WEATHERS) for w in weathers)
    if not weathers:
        raise LbcError("--weathers needs at least one weather")
    return run_camera_render(town, vehicles, pedestrians, frames, seed, weathers, threads, camera or CameraConfig())
