"""``UrbanDriveEnv``: the ego drives a route in a SUMO town; observations are the sensors the
agent asked for plus measurements; ``info`` carries every event of the step."""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from numbers import Real
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lbc.errors import LbcError, choose
from lbc.geometry import CONTROL_DT_S
from lbc.sensors.bev import BEV_CHANNELS, BevConfig, BevRenderer
from lbc.sensors.camera import CameraConfig, CameraRenderer
from lbc.sensors.weather import WEATHERS
from lbc.sim.ego import Control, VehicleModel
from lbc.sim.routes import Command, Route, build_route, shortest_route
from lbc.sim.traffic import TrafficConfig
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
        sensors = (self.sensors,) if isinstance(self.sensors, str) else tuple(self.sensors)
        object.__setattr__(self, "sensors", tuple(dict.fromkeys(choose("sensor", s, SENSORS) for s in sensors)))
        choose("weather", self.world.weather, WEATHERS)


# The keyword arguments of ``UrbanDriveEnv(...)`` / ``gymnasium.make("lbc/UrbanDrive-v0", ...)``: what each takes.
ENV_KWARGS: dict[str, str] = {
    "town": "a built-in town (town01, town02) or the path of a SUMO .net.xml",
    "weather": f"one of {', '.join(WEATHERS)}",
    "traffic": "a traffic level (empty, regular, dense) or a lbc.sim.traffic.TrafficConfig",
    "vehicles": "an NPC vehicle count >= 0 replacing the traffic level's (None: the level's)",
    "pedestrians": "a pedestrian count >= 0 replacing the traffic level's (None: the level's)",
    "jaywalk_share": "the share in [0, 1] of pedestrians crossing against the signal",
    "sensors": f"a tuple of sensor names from {', '.join(SENSORS)} (or one name; () for measurements only)",
    "ego_driver": "'agent' (the action drives the ego) or 'autopilot' (SUMO drives it, the action is ignored)",
    "max_steps": "a step limit per episode (an int > 0; None: route length at 5 km/h + 20 s)",
    "terminate_on_collision": "True / False: end the episode at the first collision",
    "camera": "a lbc.sensors.camera.CameraConfig, a 'WIDTHxHEIGHT' string or a (width, height) pair",
    "bev": "a lbc.sensors.bev.BevConfig",
    "add_signals": "True / False: signalise 3+-leg junctions of a net without traffic lights",
    "vehicle": "a lbc.sim.ego.VehicleModel",
    "autopilot_max_speed_mps": "a speed > 0 in m/s",
    "autopilot_turn_speed_mps": "a speed > 0 in m/s",
    "autopilot_curve_accel_mps2": "a lateral acceleration >= 0 in m/s^2 (0: SUMO's own curve speeds)",
}


def _bad(name: str, value: Any) -> LbcError:
    return LbcError(f"invalid {name}={value!r}; {name} must be {ENV_KWARGS[name]}")


def _check_kwargs(kwargs: dict[str, Any], valid: Iterable[str], what: str) -> None:
    valid = list(valid)
    unknown = [k for k in kwargs if k not in valid]
    if unknown:
        hints = [f"{k!r} (did you mean {close[0]!r}?)" if (close := difflib.get_close_matches(k, valid, 1)) else
                 repr(k) for k in unknown]
        raise LbcError(f"unknown keyword argument{'s' if len(unknown) > 1 else ''} {', '.join(hints)} for {what}; "
                       f"valid: {', '.join(valid)} (and config, render_mode; gymnasium.make also takes agent, "
                       "checkpoint, rl_ready)")


def _number(name: str, value: Any, minimum: float, strict: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, Real) or value < minimum or (strict and value == minimum):
        raise _bad(name, value)
    return float(value)


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise _bad(name, value)
    return bool(value)


def _count(name: str, value: Any, minimum: int) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise _bad(name, value)
    return int(value)


def _camera(value: Any) -> CameraConfig:
    if isinstance(value, CameraConfig):
        return value
    try:
        if isinstance(value, str):
            width, height = (int(v) for v in value.lower().split("x"))
        else:
            width, height = (_count("camera", v, 1) for v in value)
    except (TypeError, ValueError, LbcError):
        raise _bad("camera", value) from None
    return CameraConfig(width_px=width, height_px=height)


def env_config(**kwargs: Any) -> EnvConfig:
    """The :class:`EnvConfig` of natural keyword arguments (:data:`ENV_KWARGS`; every one optional, the
    defaults are :class:`EnvConfig`'s: town01, ClearNoon, regular traffic, BEV and camera). A wrong name or
    value raises one :class:`~lbc.errors.LbcError` saying what was wrong and what is valid."""
    _check_kwargs(kwargs, ENV_KWARGS, "lbc/UrbanDrive-v0")
    world: dict[str, Any] = {}
    for name in ("town", "weather", "ego_driver"):
        if name in kwargs:
            value = kwargs[name]
            if not isinstance(value, (str, Path)) or (name != "town" and isinstance(value, Path)):
                raise _bad(name, value)
            world[name] = str(value)
    if "weather" in world:
        world["weather"] = choose("weather", world["weather"], WEATHERS)
    traffic = kwargs.get("traffic", TrafficConfig())
    if isinstance(traffic, str):
        traffic = TrafficConfig(level=traffic)
    elif not isinstance(traffic, TrafficConfig):
        raise _bad("traffic", traffic)
    counts = {k: _count(k, kwargs[k], 0) for k in ("vehicles", "pedestrians") if k in kwargs}
    if "jaywalk_share" in kwargs:
        counts["jaywalk_share"] = _number("jaywalk_share", kwargs["jaywalk_share"], 0.0)
    world["traffic"] = dataclasses.replace(traffic, **counts) if counts else traffic
    if "add_signals" in kwargs:
        world["add_signals"] = _flag("add_signals", kwargs["add_signals"])
    if "vehicle" in kwargs:
        if not isinstance(kwargs["vehicle"], VehicleModel):
            raise _bad("vehicle", kwargs["vehicle"])
        world["vehicle"] = kwargs["vehicle"]
    for name in ("autopilot_max_speed_mps", "autopilot_turn_speed_mps"):
        if name in kwargs:
            world[name] = _number(name, kwargs[name], 0.0, strict=True)
    if "autopilot_curve_accel_mps2" in kwargs:
        world["autopilot_curve_accel_mps2"] = _number("autopilot_curve_accel_mps2",
                                                      kwargs["autopilot_curve_accel_mps2"], 0.0)
    env: dict[str, Any] = {"world": WorldConfig(**world)}
    if "sensors" in kwargs:
        sensors = kwargs["sensors"]
        if sensors is None:
            sensors = ()
        if isinstance(sensors, str):
            sensors = (sensors,)
        sensors = tuple(sensors) if isinstance(sensors, Iterable) else None
        if sensors is None or not all(isinstance(s, str) for s in sensors):
            raise _bad("sensors", kwargs["sensors"])
        env["sensors"] = sensors
    if "max_steps" in kwargs:
        env["max_steps"] = _count("max_steps", kwargs["max_steps"], 1)
    if "terminate_on_collision" in kwargs:
        env["terminate_on_collision"] = _flag("terminate_on_collision", kwargs["terminate_on_collision"])
    if "camera" in kwargs:
        env["camera"] = _camera(kwargs["camera"])
    if "bev" in kwargs:
        if not isinstance(kwargs["bev"], BevConfig):
            raise _bad("bev", kwargs["bev"])
        env["bev"] = kwargs["bev"]
    return EnvConfig(**env)


class UrbanDriveEnv(gym.Env):
    """Action: ``[steer, throttle, brake]`` (ignored while the autopilot drives the ego).

    Observation (a dict; the image keys only for the sensors asked for): ``speed_mps`` (1,) float32,
    ``command`` int 1..4 (LEFT, RIGHT, STRAIGHT, FOLLOW: the official LBC ids), ``pose`` (x, y, yaw) float64,
    ``applied_control`` (3,) float32, ``bev`` (7, N, N) uint8 0/1 (N = 320), ``rgb`` (H, W, 3) uint8. The learned
    agents and the data paths read it as it is; :class:`lbc.env.wrappers.RLReady` gives RL libraries' spaces.

    Reward: metres of route progress this step, minus ``COLLISION_PENALTY`` (10) per collision and
    ``RED_LIGHT_PENALTY`` (5) per red light run, all read from the step's events (LBC itself learns by
    imitation and ignores it). Terminated on arrival (or collision when configured), truncated at the time
    limit or if SUMO loses the ego.

    ``UrbanDriveEnv(config)`` takes an :class:`EnvConfig`; ``UrbanDriveEnv(town="town02", sensors=("bev",),
    traffic="regular", ...)`` takes the keyword arguments of :func:`env_config` instead. libsumo runs one
    simulation per process: one env per process (vectorise with subprocesses).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": int(round(1 / CONTROL_DT_S))}

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None, **kwargs: Any):
        if config is None:
            config = env_config(**kwargs)
        elif kwargs:
            raise LbcError(f"pass either config= or keyword arguments ({', '.join(kwargs)}), not both")
        elif not isinstance(config, EnvConfig):
            raise LbcError(f"config must be a lbc.env.urban.EnvConfig, got {type(config).__name__}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise LbcError(f"unknown render_mode {render_mode!r}; valid choices: "
                           f"{', '.join(self.metadata['render_modes'])} or None")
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
        if action is None:
            raise LbcError("step() needs an action [steer, throttle, brake] (None only where an AgentDriver drives)")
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
        return self._required_camera().render(snapshot)

    def render_seg(self, snapshot) -> np.ndarray:
        """The semantic classes (H, W) uint8 of the camera image of any snapshot (``lbc.sensors.camera_labels``)."""
        return self._required_camera().render_labels(snapshot)

    def _required_camera(self):
        if self._camera is None:
            raise LbcError("this env has no camera; add 'rgb' to its sensors")
        return self._camera

    def render(self):
        """Camera | colour BEV side by side (the sensors that are enabled)."""
        if self.render_mode != "rgb_array" or self._snapshot is None:
            return None
        from lbc.env.overlay import compose_frame

        return compose_frame(self._snapshot, self._last_obs.get("rgb"), self._last_obs.get("bev"), self.config.bev)

    def close(self):
        self.world.close()
