"""Camera render speed on a town with actors placed on its lanes and sidewalks; prints JSON.

    python bench/camera_speed.py [--town town01] [--vehicles 100] [--pedestrians 250] [--frames 300]
                                 [--weathers ClearNoon,WetNoon,...] [--threads 1,0] [--size 384x160]

``ms_per_frame[threads][weather]``: mean of ``CameraRenderer.render`` (with p50/p95) over ego
poses spread over the town's lanes; ``threads`` is ``cv2.setNumThreads`` (0 = OpenCV's default).
``static_prerender_ms``: building the renderer (ground texture, maps, scenery) once.
"""

from __future__ import annotations

import argparse
import json
import time

import cv2
import numpy as np

from lbc.sensors.camera import CameraConfig, CameraRenderer
from lbc.sensors.camera_demo import demo_snapshot, lane_points, lane_shapes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town
from timing import time_frames  # bench/timing.py (scripts run from the repo root)


def make_snapshots(rm, weather: str, n_veh: int, n_ped: int, frames: int, seed: int) -> list:
    rng = np.random.default_rng(seed)
    cars, _ = lane_shapes(rm)
    poses = lane_points(cars, frames, rng)
    return [demo_snapshot(rm, weather=weather, n_vehicles=n_veh, n_pedestrians=n_ped, seed=seed + i,
                          ego_pose=tuple(poses[i]), time_s=0.1 * i) for i in range(frames)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="town01")
    ap.add_argument("--vehicles", type=int, default=100)
    ap.add_argument("--pedestrians", type=int, default=250)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--weathers", default="ClearNoon,WetNoon,HardRainNoon,ClearSunset,SoftRainSunset")
    ap.add_argument("--threads", default="1,0", help="comma-separated cv2.setNumThreads values (0 = default)")
    ap.add_argument("--size", default="384x160", help="image WIDTHxHEIGHT in pixels")
    args = ap.parse_args()
    rm = load_roadmap(resolve_town(args.town).net_path)
    width, height = (int(v) for v in args.size.lower().split("x"))
    cfg = CameraConfig(width_px=width, height_px=height)
    t0 = time.perf_counter()
    renderer = CameraRenderer(rm, cfg)
    static_ms = (time.perf_counter() - t0) * 1e3
    weathers = args.weathers.split(",")
    snaps = {w: make_snapshots(rm, w, args.vehicles, args.pedestrians, args.frames, args.seed) for w in weathers}
    default_threads = cv2.getNumThreads()
    results = {}
    for threads in (int(t) for t in args.threads.split(",")):
        cv2.setNumThreads(threads if threads > 0 else default_threads)
        results[str(threads)] = {w: time_frames(renderer, snaps[w], 20) for w in weathers}
    cv2.setNumThreads(default_threads)
    one = results.get("1", next(iter(results.values())))
    print(json.dumps({
        "ms_per_frame": results, "worst_mean_ms_one_thread": max(r["mean"] for r in one.values()),
        "static_prerender_ms": round(static_ms, 1), "texture_hw_px_per_m": [list(renderer.texture.levels[0].shape[:2]),
                                                                            renderer.texture.px_per_m],
        "image_hw": [cfg.height_px, cfg.width_px], "town": args.town, "vehicles": args.vehicles,
        "pedestrians": args.pedestrians, "signals": len(rm.stop_lines), "buildings": len(rm.buildings),
        "frames": args.frames, "opencv_default_threads": default_threads,
    }))


if __name__ == "__main__":
    main()
