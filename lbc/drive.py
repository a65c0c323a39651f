"""``lbc drive``: one agent drives one episode; optional video and a metrics JSON."""

from __future__ import annotations

import time
from pathlib import Path

from tqdm import tqdm

from lbc.agents.base import Agent
from lbc.env.urban import SENSORS, EnvConfig, UrbanDriveEnv
from lbc.env.wrappers import VideoRecorder


def drive(agent: Agent, env_cfg: EnvConfig, seed: int, steps: int | None, video: Path | None = None,
          route=None, progress: bool = True) -> dict:
    """Run ``agent`` for one episode (at most ``steps`` steps); returns the metrics dict."""
    import dataclasses

    sensors = SENSORS if video is not None else agent.sensors
    camera = getattr(agent, "camera_config", None) or env_cfg.camera
    env_cfg = dataclasses.replace(env_cfg, sensors=tuple(sensors), camera=camera,
                                  world=dataclasses.replace(env_cfg.world, ego_driver=agent.ego_driver))
    env = UrbanDriveEnv(env_cfg)
    if video is not None:
        env = VideoRecorder(env, video)
    options = {"route": route} if route is not None else {}
    if steps is not None:
        options["max_steps"] = steps
    collisions, red_lights = [], []
    start = time.perf_counter()
    try:
        obs, reset_info = env.reset(seed=seed, options=options)
        agent.reset()
        n = 0
        info: dict = {"distance_m": 0.0, "arrived": False, "route_completion": 0.0}
        total = reset_info["max_steps"]
        with tqdm(total=total, disable=not progress, unit="step", desc=f"drive {agent.name}") as bar:
            terminated = truncated = False
            while not (terminated or truncated):
                action = agent.act(obs)
                if video is not None:
                    env.waypoints_bev_px = getattr(agent, "waypoints_bev_px", None)
                    env.waypoints_rgb_px = getattr(agent, "waypoints_rgb_px", None)
                obs, _reward, terminated, truncated, info = env.step(action)
                collisions += info["collisions"]
                red_lights += info["red_lights"]
                n += 1
                bar.update(1)
                bar.set_postfix(km_h=f"{obs['speed_mps'][0] * 3.6:.0f}", done=f"{info['route_completion']:.0%}",
                                coll=len(collisions), red=len(red_lights))
        wall = time.perf_counter() - start
    finally:
        env.close()
    return {
        "agent": agent.name, "town": reset_info["town"], "weather": reset_info["weather"], "seed": seed,
        "route_edges": list(reset_info["route_edges"]), "route_length_m": reset_info["route_length_m"],
        "steps": n, "distance_m": round(info["distance_m"], 3), "collisions": collisions,
        "red_lights": red_lights, "arrived": bool(info["arrived"]),
        "route_completion": round(info["route_completion"], 4), "wall_s": round(wall, 3),
        "steps_per_s": round(n / wall, 2) if wall > 0 else None,
    }
