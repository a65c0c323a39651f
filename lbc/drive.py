"""``lbc drive``: one agent drives one episode; optional video and a metrics JSON."""

from __future__ import annotations

import time
from pathlib import Path

from tqdm import tqdm

from lbc.agents.base import Agent
from lbc.env.episode import env_config_for, run_episode
from lbc.env.urban import SENSORS, EnvConfig, UrbanDriveEnv
from lbc.env.wrappers import VideoRecorder


def drive(agent: Agent, env_cfg: EnvConfig, seed: int, steps: int | None, video: Path | None = None,
          route=None, progress: bool = True) -> dict:
    """Run ``agent`` for one episode (at most ``steps`` steps); returns the metrics dict."""
    env = UrbanDriveEnv(env_config_for(agent, config=env_cfg, sensors=SENSORS if video is not None else ()))
    if video is not None:
        env = VideoRecorder(env, video, agent=agent)  # it overlays the agent's predicted waypoints
    options = {"route": route} if route is not None else {}
    if steps is not None:
        options["max_steps"] = steps
    bar = None

    def show(step) -> None:
        nonlocal bar
        episode = step.episode
        if bar is None:
            bar = tqdm(total=episode.reset_info["max_steps"], disable=not progress, unit="step",
                       desc=f"drive {agent.name}")
        bar.update(1)
        bar.set_postfix(km_h=f"{step.next_obs['speed_mps'][0] * 3.6:.0f}",
                        done=f"{step.info['route_completion']:.0%}", coll=len(episode.collisions),
                        red=len(episode.red_lights))

    start = time.perf_counter()
    try:
        episode = run_episode(env, agent, seed=seed, options=options, on_step=show)
        wall = time.perf_counter() - start
    finally:
        if bar is not None:
            bar.close()
        env.close()
    reset_info, info, n = episode.reset_info, episode.info, episode.steps
    return {
        "agent": agent.name, "town": reset_info["town"], "weather": reset_info["weather"], "seed": seed,
        "route_edges": list(reset_info["route_edges"]), "route_length_m": reset_info["route_length_m"],
        "steps": n, "distance_m": round(info["distance_m"], 3), "collisions": episode.collisions,
        "red_lights": episode.red_lights, "arrived": bool(info["arrived"]),
        "route_completion": round(info["route_completion"], 4), "wall_s": round(wall, 3),
        "steps_per_s": round(n / wall, 2) if wall > 0 else None,
    }
