"""``UrbanDriveEnv``: the ego drives a route in a SUMO town; observations are the sensors the
agent asked for plus measurements; ``info`` carries every event of the step."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lbc.errors import LbcError, choose
from lbc.geometry import CONTROL_DT_S
from lbc.sensors.bev import BEV_CHANNELS, BevConfig, BevRenderer
from lbc.sensors.camera import CameraConfig, CameraRenderer
from lbc.sensors.weather import WEATHERS
from lbc.sim.ego import Control
from lbc.sim.routes import Command, Route, build_route, shortest_route
from lbc.sim.world import World, WorldConfig

SENSORS: tuple[str, ...] = ("bev", "rgb")
RESET_OPTIONS: tuple[str, ...] = ("town", "weather", "traffic", "route", "max_steps")
COLLISION_PENALTY = 10.0
RED_LIGHT_PENALTY = 5.0
MAX_EPISODE_STEPS = 10_000


def default_time_limit_steps(route_length_m: float) -> int:
    """Route length at 5 km/h + 20 s (the NoCrash limit), capped at 10,000 steps."""
    seconds = route_length_m / (5.0 / 3.6) + 20.0
    return int(min(math.ceil(seconds / CONTROL_DT_S), MAX_EPISODE_STEPS))


@dataclass(frozen=True)
class EnvConfig:
    """World, sensors and episode rules of one env."""

    world: WorldConfig = field(default_factory=WorldConfig)
    sensors: tuple[str, ...] = SENSORS
    bev: BevConfig = field(default_factory=BevConfig)
    camera: CameraConfig = field(default_factory=CameraConfig)
    max_steps: int | None = None  # None: default_time_limit_steps(route length)
    terminate_on_collision: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "sensors", tuple(choose("sensor", s, SENSORS) for s in self.sensors))
        choose("weather", self.world.weather, WEATHERS)


class UrbanDriveEnv(gym.Env):
    """Action: ``[steer, throttle, brake]`` (ignored while the autopilot drives the ego).

    Reward: metres of route progress, minus penalties for collisions and red lights (LBC itself
    learns by imitation and ignores it). Terminated on arrival (or collision when configured),
    truncated at the time limit or if SUMO loses the ego.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": int(round(1 / CONTROL_DT_S))}

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None, **world_kwargs: Any):
        if config is None:
            config = EnvConfig(world=WorldConfig(**world_kwargs))
        elif world_kwargs:
            raise TypeError("pass either config or world keyword arguments, not both")
        self.config = config
        self.render_mode = render_mode
        self.world = World(config.world)
        self._make_renderers()
        self.action_space = spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32), np.array([1.0, 1.0, 1.0], np.float32))
        obs: dict[str, spaces.Space] = {
            "speed_mps": spaces.Box(0.0, 100.0, (1,), np.float32),
            "command": spaces.Discrete(len(Command), start=int(min(Command))),
            "pose": spaces.Box(-np.inf, np.inf, (3,), np.float64),
            "applied_control": spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32), np.array([1.0, 1.0, 1.0], np.float32)),
        }
        if "bev" in config.sensors:
            n = config.bev.size_px
            obs["bev"] = spaces.Box(0, 1, (len(BEV_CHANNELS), n, n), np.uint8)
        if "rgb" in config.sensors:
            obs["rgb"] = spaces.Box(0, 255, (config.camera.height_px, config.camera.width_px, 3), np.uint8)
        self.observation_space = spaces.Dict(obs)
        self._snapshot = None

    def _make_renderers(self) -> None:
        roadmap = self.world.roadmap
        self._bev = BevRenderer(roadmap, self.config.bev) if "bev" in self.config.sensors else None
        self._camera = CameraRenderer(roadmap, self.config.camera) if "rgb" in self.config.sensors else None

    # ------------------------------------------------------------------ helpers
    def _route_from_option(self, value: Any) -> Route:
        roadmap = self.world.roadmap
        if isinstance(value, Route):
            return value
        if isinstance(value, dict):
            unknown = set(value) - {"edges", "start_pos_m", "goal_pos_m"}
            if unknown:
                raise LbcError(f"unknown route keys {sorted(unknown)}; valid: edges, start_pos_m, goal_pos_m")
            return build_route(roadmap, list(value["edges"]), value.get("start_pos_m"), value.get("goal_pos_m"))
        edges = list(value)
        if len(edges) == 2:
            return shortest_route(roadmap, edges[0], edges[1])
        return build_route(roadmap, edges)

    def _observe(self) -> dict[str, Any]:
        snap = self._snapshot = self.world.snapshot()
        ego = snap.ego
        obs: dict[str, Any] = {
            "speed_mps": np.array([ego.speed_mps], np.float32),
            "command": int(snap.command),
            "pose": np.array(ego.pose, np.float64),
            "applied_control": np.array([ego.steer, ego.throttle, ego.brake], np.float32),
        }
        if self._bev is not None:
            obs["bev"] = self._bev.render(snap)
        if self._camera is not None:
            obs["rgb"] = self._camera.render(snap)
        self._last_obs = obs
        return obs

    # ------------------------------------------------------------------ gym API
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise LbcError(f"unknown reset options {sorted(unknown)}; valid: {', '.join(RESET_OPTIONS)}")
        wcfg = self.world.cfg
        traffic = options.get("traffic", wcfg.traffic)
        if isinstance(traffic, str):
            traffic = dataclasses.replace(wcfg.traffic, level=traffic, vehicles=None, pedestrians=None)
        town = options.get("town", wcfg.town)
        if town != wcfg.town or traffic != wcfg.traffic:
            wcfg = dataclasses.replace(wcfg, town=town, traffic=traffic)
            old_map = self.world.roadmap
            self.world.close()
            self.world = World(wcfg)
            if self.world.roadmap is not old_map:  # same town: keep the (costly) sensor set-up
                self._make_renderers()
        weather = choose("weather", options.get("weather", wcfg.weather), WEATHERS)
        sim_seed = int(self.np_random.integers(0, 2**31 - 1))
        route = self._route_from_option(options["route"]) if "route" in options else None
        self.world.reset(seed=sim_seed, route=route, weather=weather)
        self._max_steps = options.get("max_steps") or self.config.max_steps or default_time_limit_steps(
            self.world.route.length_m)
        self._steps = 0
        self._route_s_m = 0.0
        obs = self._observe()
        info = {"route_edges": self.world.route.edges, "route_length_m": self.world.route.length_m,
                "town": self.world.town.name, "weather": weather, "max_steps": self._max_steps,
                "sim_seed": sim_seed}
        return obs, info

    def step(self, action):
        a = np.asarray(action, dtype=np.float64).reshape(3)
        events = self.world.step(Control(*a))
        self._steps += 1
        obs = self._observe()
        reward = (events.route_s_m - self._route_s_m) - COLLISION_PENALTY * len(events.collisions) \
            - RED_LIGHT_PENALTY * len(events.red_lights)
        self._route_s_m = events.route_s_m
        terminated = events.arrived or (self.config.terminate_on_collision and bool(events.collisions))
        truncated = (self._steps >= self._max_steps or events.ego_lost) and not terminated
        info = {
            "step": self._steps,
            "time_s": self.world.time_s,
            "collisions": [c.to_dict() for c in events.collisions],
            "red_lights": [r.to_dict() for r in events.red_lights],
            "arrived": events.arrived,
            "ego_lost": events.ego_lost,
            "distance_m": self.world.distance_m,
            "route_completion": events.route_completion,
            "distance_to_goal_m": events.distance_to_goal_m,
            "off_route_m": events.off_route_m,
            "command": int(events.command),
            "applied_control": obs["applied_control"].tolist(),
        }
        return obs, float(reward), bool(terminated), bool(truncated), info

    @property
    def snapshot(self):
        """The world snapshot the last observation was rendered from."""
        return self._snapshot

    def render_rgb(self, snapshot) -> np.ndarray:
        """The camera image of any snapshot (e.g. one with the ego moved: ``lbc.data.side_views``)."""
        if self._camera is None:
            raise LbcError("this env has no camera; add 'rgb' to its sensors")
        return self._camera.render(snapshot)

    def render(self):
        """Camera | colour BEV side by side (the sensors that are enabled)."""
        if self.render_mode != "rgb_array" or self._snapshot is None:
            return None
        from lbc.env.overlay import compose_frame

        return compose_frame(self._snapshot, self._last_obs.get("rgb"), self._last_obs.get("bev"), self.config.bev)

    def close(self):
        self.world.close()
