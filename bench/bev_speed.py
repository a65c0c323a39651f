"""BEV render speed on a town with actors placed on its lanes and sidewalks; prints JSON.

    python bench/bev_speed.py [--town town01] [--vehicles 100] [--pedestrians 250] [--frames 2000]

``ms_per_frame``: mean of ``BevRenderer.render`` over ego poses spread over the town's lanes
(one OpenCV thread). ``all_in_view_ms_per_frame``: the same actors all packed into the view.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import cv2
import numpy as np

from lbc.sensors.bev import BevConfig, BevRenderer, world_to_bev_pixel
from lbc.sensors.camera_demo import lane_points, lane_shapes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.snapshot import EgoState, WorldSnapshot
from lbc.sim.towns import resolve_town
from timing import time_frames  # bench/timing.py (scripts run from the repo root)


def make_snapshots(town: str, n_veh: int, n_ped: int, frames: int, seed: int, packed: bool):
    rm = load_roadmap(resolve_town(town).net_path)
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
    return rm, snaps


def visible_counts(snaps, cfg: BevConfig) -> dict:
    def count(rows, s):
        px = world_to_bev_pixel(rows[:, :2], s.ego.pose, cfg)
        return int(((px >= 0) & (px < cfg.size_px)).all(axis=1).sum())
    return {"vehicles": float(np.mean([count(s.vehicles, s) for s in snaps])),
            "pedestrians": float(np.mean([count(s.pedestrians, s) for s in snaps]))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="town01")
    ap.add_argument("--vehicles", type=int, default=100)
    ap.add_argument("--pedestrians", type=int, default=250)
    ap.add_argument("--frames", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=1, help="OpenCV threads (1 = the one-core budget)")
    args = ap.parse_args()
    cv2.setNumThreads(args.threads)
    cfg = BevConfig()
    rm, town_snaps = make_snapshots(args.town, args.vehicles, args.pedestrians, args.frames, args.seed, packed=False)
    _, packed_snaps = make_snapshots(args.town, args.vehicles, args.pedestrians, args.frames, args.seed, packed=True)
    t0 = time.perf_counter()
    renderer = BevRenderer(rm, cfg)
    static_ms = (time.perf_counter() - t0) * 1e3
    town = time_frames(renderer, town_snaps, 50)
    packed = time_frames(renderer, packed_snaps, 50)
    print(json.dumps({
        "ms_per_frame": round(town["mean"], 4), "p50_ms": round(town["p50"], 4), "p95_ms": round(town["p95"], 4),
        "all_in_view_ms_per_frame": round(packed["mean"], 4), "all_in_view_p95_ms": round(packed["p95"], 4),
        "static_prerender_ms": round(static_ms, 1), "static_image_hw": list(renderer.static_packed.shape),
        "mean_visible": visible_counts(town_snaps, cfg), "town": args.town, "vehicles": args.vehicles,
        "pedestrians": args.pedestrians, "signals": len(rm.stop_lines), "frames": args.frames,
        "size_px": cfg.size_px, "opencv_threads": args.threads,
    }))


if __name__ == "__main__":
    main()
