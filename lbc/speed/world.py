"""World speed (``lbc speed world``): steps/s for traffic levels x sensor sets beside the raw libsumo step, one core."""

from __future__ import annotations

import time

import cv2
import libsumo
from tqdm import tqdm

from lbc.errors import choose
from lbc.sensors.bev import BevRenderer
from lbc.sensors.camera import CameraConfig, CameraRenderer
from lbc.sim.traffic import TrafficConfig
from lbc.sim.world import EGO_ID, World, WorldConfig

SENSOR_SETS: dict[str, tuple[str, ...]] = {"none": (), "bev": ("bev",), "camera": ("rgb",), "both": ("bev", "rgb")}
WARMUP_STEPS = 50


def run_world_benchmark(town: str = "town01", steps: int = 300, seed: int = 0,
                        traffic_levels: tuple[str, ...] = ("empty", "regular", "dense"),
                        sensor_sets: tuple[str, ...] = tuple(SENSOR_SETS), camera: CameraConfig = CameraConfig(),
                        progress: bool = True) -> list[dict]:
    """One record per (traffic, sensors): full-step rate and the raw ``simulationStep`` rate."""
    cv2.setNumThreads(1)
    records = []
    sensor_sets = tuple(choose("sensor set", s, tuple(SENSOR_SETS)) for s in sensor_sets)
    combos = [(t, s) for t in traffic_levels for s in sensor_sets]
    for traffic, sensors in tqdm(combos, disable=not progress, desc="speed world"):
        world = World(WorldConfig(town=town, traffic=TrafficConfig(traffic), ego_driver="autopilot"))
        bev = BevRenderer(world.roadmap) if "bev" in SENSOR_SETS[sensors] else None
        cam = CameraRenderer(world.roadmap, camera) if "rgb" in SENSOR_SETS[sensors] else None
        world.reset(seed=seed)
        for _ in range(WARMUP_STEPS):
            world.step()
        n_vehicles = sum(1 for v in libsumo.vehicle.getIDList() if v != EGO_ID)
        n_peds = libsumo.person.getIDCount()
        t0 = time.perf_counter()
        for _ in range(steps):
            world.step()
            snap = world.snapshot()
            if bev is not None:
                bev.render(snap)
            if cam is not None:
                cam.render(snap)
        full_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        for _ in range(steps):
            libsumo.simulationStep()
        sumo_s = time.perf_counter() - t0
        world.close()
        records.append({"town": world.town.name, "traffic": traffic, "sensors": sensors,
                        "vehicles": n_vehicles, "pedestrians": n_peds, "steps": steps,
                        "camera": f"{camera.width_px}x{camera.height_px}",
                        "steps_per_s": round(steps / full_s, 1), "sumo_only_steps_per_s": round(steps / sumo_s, 1)})
    return records
