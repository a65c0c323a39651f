"""Other road users yield to the ego car: none of them ever moves into it.

SUMO's pedestrians know SUMO's vehicles only through the junction rules, and SUMO's cars know the ego only as a
leader on their lane or a foe at a junction link, so both would move on into the ego where it stands, or where our
bicycle model puts its body across their way. CARLA's walkers treat every vehicle as an obstacle (its box grown by
1 m on each side, LibCarla ``Navigation::AddOrUpdateVehicle``) and its autopilot cars brake for any vehicle in
their path; the paper's benchmarks ran on those.

Ours, for the road users near the ego, once per world step: each one is predicted for ``HORIZON_S`` seconds moving
on at its speed along its heading (vehicles also at their yaw rate), the ego likewise at its own speed and yaw
rate. One is held (stands still) where moving on would bring it against the ego's body no later than standing would
(standing never makes it worse), or, neither meeting the body, inside the ego's box grown by a clearance sooner
or, as soon, deeper (pedestrians: CARLA's 1 m from a moving
ego, ``STANDING_CLEARANCE_M`` from a standing one, so they pass a car that stopped for them; vehicles
``VEHICLE_CLEARANCE_M``). It moves on as soon as that no longer holds. A held pedestrian stops at once (SUMO speed
0); a held vehicle stops at once too (SUMO's deceleration limit off), since a crash is the only alternative.

Nobody waits for good: one held ``PEDESTRIAN_PATIENCE_S`` (a pedestrian) or ``VEHICLE_PATIENCE_S`` (a vehicle) in
all, its holds less than ``RESET_AFTER_S`` apart, is removed from the town, which replaces it out of the ego's
sight (``lbc.sim.traffic.Population``): a car and a pedestrian that wait for each other (the expert's pedestrian
guard holds the car for one standing at its bumper) are not stuck, and the town never deadlocks around the ego.
Standing cannot save a road user the ego drives into: that collision counts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import libsumo
import numpy as np

from lbc.geometry import boxes_corners, wrap_angle
from lbc.sim.events import EGO_STANDING_MPS
from lbc.sim.traffic import JAM_TIMEOUT_S, NPC_ACCEL_MPS2

HORIZON_S = 2.0
SAMPLE_S = 0.25
PEDESTRIAN_NEAR_M = 20.0  # road users farther than this from the ego's centre are never held
VEHICLE_NEAR_M = 40.0  # a car at 14 m/s covers 28 m in HORIZON_S
YIELD_MARGIN_M = 1.0  # CARLA's vehicle obstacle for walkers: the moving ego's box grown this much on each side
STANDING_CLEARANCE_M = 0.3  # ... and a standing ego's: pedestrians pass it closer, never into it
VEHICLE_CLEARANCE_M = 0.5  # NPC vehicles keep at least this from the ego's box
PEDESTRIAN_PATIENCE_S = 10.0
VEHICLE_PATIENCE_S = JAM_TIMEOUT_S  # as long as a car in a jam waits before it is removed
RESET_AFTER_S = 5.0  # free this long on end: the patience clock starts afresh
RELEASE_AFTER_S = 0.3  # a held one moves on once it has been free to this long on end (no stop-and-go each step)
WALKING_MPS = 0.2  # a pedestrian faster than this walks: its heading is the way it goes (SUMO turns a standing one)
SUMO_SPEED_MODE_DEFAULT = 31
SUMO_SPEED_MODE_NO_DECEL_LIMIT = 27  # all checks but the deceleration limit: a set speed of 0 stops the car at once
TIMES_S = np.arange(0.0, HORIZON_S + 1e-9, SAMPLE_S)


def predict_poses(rows: np.ndarray, yaw_rates_rps: np.ndarray, times_s: np.ndarray = TIMES_S) -> np.ndarray:
    """Poses (N, T, 3) of rows ``(x, y, yaw, length, width, speed)`` going on at their speed and yaw rate."""
    x, y, yaw, v = (rows[:, i:i + 1] for i in (0, 1, 2, 5))
    w = yaw_rates_rps[:, None]
    t = times_s[None, :]
    yaw_t = yaw + w * t
    turning = np.abs(w) > 1e-3
    safe_w = np.where(turning, w, 1.0)
    dx = np.where(turning, v / safe_w * (np.sin(yaw_t) - np.sin(yaw)), v * np.cos(yaw) * t)
    dy = np.where(turning, v / safe_w * (np.cos(yaw) - np.cos(yaw_t)), v * np.sin(yaw) * t)
    return np.stack([x + dx, y + dy, np.broadcast_to(yaw_t, dx.shape)], axis=2)


def _overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis test of quads ``a`` and ``b`` (..., 4, 2), broadcast over the leading axes."""
    separated = np.zeros(np.broadcast_shapes(a.shape, b.shape)[:-2], dtype=bool)
    for quad in (a, b):
        edges = np.roll(quad, -1, axis=-2) - quad
        normals = np.stack([-edges[..., 1], edges[..., 0]], axis=-1)  # (..., 4, 2)
        pa = np.einsum("...ck,...nk->...cn", a, normals)
        pb = np.einsum("...ck,...nk->...cn", b, normals)
        separated |= ((pa.max(-2) < pb.min(-2)) | (pb.max(-2) < pa.min(-2))).any(-1)
    return ~separated


def first_contact_s(ego_poses: np.ndarray, ego_size_m: tuple[float, float], poses: np.ndarray,
                    sizes_m: np.ndarray, margin_m: float) -> np.ndarray:
    """Per road user, the first sampled time (s) its box at ``poses`` (N, T, 3) overlaps the ego's at
    ``ego_poses`` (T, 3) grown by ``margin_m`` on each side; inf where it never does."""
    n, t = poses.shape[:2]
    if n == 0:
        return np.zeros(0)
    length, width = ego_size_m
    ego = boxes_corners(np.column_stack([ego_poses, np.full(t, length + 2 * margin_m),
                                         np.full(t, width + 2 * margin_m)]))  # (T, 4, 2)
    rows = np.concatenate([poses.reshape(n * t, 3), np.repeat(sizes_m, t, axis=0)], axis=1)
    others = boxes_corners(rows).reshape(n, t, 4, 2)
    inside = _overlap(ego[None], others)  # (N, T)
    return np.where(inside.any(axis=1), TIMES_S[:t][np.argmax(inside, axis=1)], np.inf)


def _depth(ego_poses: np.ndarray, ego_size_m: tuple[float, float], poses: np.ndarray) -> np.ndarray:
    """Per road user, how deep its centre gets into the ego's box over the horizon: the least of
    max(|ahead| / half length, |left| / half width) in the ego's frame (below 1: inside)."""
    dx, dy = poses[..., 0] - ego_poses[None, :, 0], poses[..., 1] - ego_poses[None, :, 1]
    c, s = np.cos(ego_poses[None, :, 2]), np.sin(ego_poses[None, :, 2])
    ahead, left = c * dx + s * dy, -s * dx + c * dy
    return np.maximum(np.abs(ahead) / (0.5 * ego_size_m[0]), np.abs(left) / (0.5 * ego_size_m[1])).min(axis=1)


def should_hold(ego_row: np.ndarray, ego_yaw_rate_rps: float, rows: np.ndarray, moving_poses: np.ndarray,
                clearance_m: float) -> np.ndarray:
    """Which road users (``rows``: x, y, yaw, length, width, speed; ``moving_poses``: (N, T, 3) their poses moving
    on) are better off standing: moving on meets the ego's body no later than standing would, or neither meets it
    and moving on enters its box grown by ``clearance_m`` sooner, or as soon (inside it already, say) and gets
    closer to the ego than standing would."""
    hold = np.zeros(len(rows), dtype=bool)
    # only those that could reach the ego's grown box within the horizon are tested
    reach_m = (0.5 * (np.hypot(ego_row[3], ego_row[4]) + np.hypot(rows[:, 3], rows[:, 4])) + clearance_m
               + HORIZON_S * abs(ego_row[5]) + np.linalg.norm(np.diff(moving_poses[:, :, :2], axis=1), axis=2).sum(1))
    near = np.flatnonzero(np.hypot(rows[:, 0] - ego_row[0], rows[:, 1] - ego_row[1]) <= reach_m)
    if len(near) == 0:
        return hold
    ego_poses = predict_poses(ego_row[None], np.array([ego_yaw_rate_rps]))[0]
    size = (float(ego_row[3]), float(ego_row[4]))
    # one that moving on never brings into the grown box is never held (its body cannot meet the ego either)
    reaching = np.isfinite(first_contact_s(ego_poses, size, moving_poses[near], rows[near, 3:5], clearance_m))
    near = near[reaching]
    if len(near) == 0:
        return hold
    rows, moving_poses = rows[near], moving_poses[near]
    standing_poses = np.repeat(rows[:, None, :3], len(TIMES_S), axis=1)
    sizes = rows[:, 3:5]
    move_body, stand_body = (first_contact_s(ego_poses, size, p, sizes, 0.0) for p in (moving_poses, standing_poses))
    move_clear, stand_clear = (first_contact_s(ego_poses, size, p, sizes, clearance_m)
                               for p in (moving_poses, standing_poses))
    meets = np.isfinite(move_body) & (move_body <= stand_body)
    deeper = _depth(ego_poses, size, moving_poses) < _depth(ego_poses, size, standing_poses)
    nears = (np.isinf(move_body) & np.isinf(stand_body) & np.isfinite(move_clear)
             & ((move_clear < stand_clear) | ((move_clear == stand_clear) & deeper)))
    hold[near] = meets | nears
    return hold


@dataclass
class _Holds:
    """Who of one kind of road user is held now, and each one's patience clock."""

    patience_s: float
    held: set[str] = field(default_factory=set)
    held_s: dict[str, float] = field(default_factory=dict)  # held time in all, holds less than RESET_AFTER_S apart
    free_s: dict[str, float] = field(default_factory=dict)  # time since the last hold

    def tick(self, want: set[str], step_s: float) -> tuple[set[str], set[str], set[str]]:
        """Advance the clocks one step given who should stand now; one held stays held until it has been free
        RELEASE_AFTER_S on end. Returns (newly held, released, out of patience)."""
        for rid in want:
            self.free_s[rid] = 0.0
        for rid in set(self.free_s) - want:
            self.free_s[rid] += step_s
        keep = want | {rid for rid in self.held if self.free_s[rid] < RELEASE_AFTER_S - 1e-9}
        for rid in keep:
            self.held_s[rid] = self.held_s.get(rid, 0.0) + step_s
        for rid in [r for r, free in self.free_s.items() if r not in keep and free >= RESET_AFTER_S]:
            del self.free_s[rid]
            self.held_s.pop(rid, None)
        done = {rid for rid in keep if self.held_s[rid] >= self.patience_s}
        for rid in done:
            del self.held_s[rid], self.free_s[rid]
        keep -= done
        new, released = keep - self.held, self.held - keep
        self.held = keep
        return new, released, done


class Yielding:
    """Holds, releases and, out of patience, removes the road users near the ego, once per world step."""

    def __init__(self, step_s: float) -> None:
        self.step_s = step_s
        self.walk_speed_mps: dict[str, float] = {}  # each pedestrian's own speed, read before it is ever held
        self.walk_heading_rad: dict[str, float] = {}  # and the way it last walked
        self.pedestrians = _Holds(PEDESTRIAN_PATIENCE_S)
        self.vehicles = _Holds(VEHICLE_PATIENCE_S)
        self._vehicle_yaw: dict[str, float] = {}  # last step's heading, for the yaw rate
        self.removed = 0  # road users taken out of patience so far

    @property
    def held(self) -> set[str]:
        return self.pedestrians.held | self.vehicles.held

    def update(self, ego_row: np.ndarray, ego_yaw_rate_rps: float, pedestrians: np.ndarray, pedestrian_ids: list[str],
               vehicles: np.ndarray, vehicle_ids: tuple[str, ...]) -> None:
        """Hold or release every road user near the ego (rows of lbc.sim.snapshot.ACTOR_COLUMNS and their ids)."""
        self._update_pedestrians(ego_row, ego_yaw_rate_rps, pedestrians, pedestrian_ids)
        self._update_vehicles(ego_row, ego_yaw_rate_rps, vehicles, vehicle_ids)

    def _near(self, ego_row: np.ndarray, rows: np.ndarray, radius_m: float) -> np.ndarray:
        return np.flatnonzero(np.hypot(rows[:, 0] - ego_row[0], rows[:, 1] - ego_row[1]) < radius_m)

    def _update_pedestrians(self, ego_row, ego_yaw_rate_rps, rows, ids) -> None:
        near = self._near(ego_row, rows, PEDESTRIAN_NEAR_M)
        if len(near) == 0 and not self.pedestrians.held and not self.pedestrians.held_s:
            return
        near_ids = [ids[i] for i in near]
        for pid in near_ids:
            if pid not in self.walk_speed_mps:
                self.walk_speed_mps[pid] = libsumo.person.getMaxSpeed(pid)
        walking = rows[near].copy()
        walking[:, 5] = [self.walk_speed_mps[pid] for pid in near_ids]  # a held one would walk on at its own speed
        for k, pid in enumerate(near_ids):  # ... the way it last walked
            if rows[near[k], 5] > WALKING_MPS:
                self.walk_heading_rad[pid] = float(rows[near[k], 2])
            walking[k, 2] = self.walk_heading_rad.get(pid, walking[k, 2])
        moving = predict_poses(walking, np.zeros(len(near)))
        clearance = YIELD_MARGIN_M if ego_row[5] >= EGO_STANDING_MPS else STANDING_CLEARANCE_M
        hold = {pid for pid, h in zip(near_ids, should_hold(ego_row, ego_yaw_rate_rps, rows[near], moving, clearance))
                if h}
        self._carry_out(*self.pedestrians.tick(hold, self.step_s),
                        stop=lambda pid: libsumo.person.setSpeed(pid, 0.0),
                        go=lambda pid: libsumo.person.setSpeed(pid, self.walk_speed_mps[pid]),
                        remove=libsumo.person.remove)

    def _update_vehicles(self, ego_row, ego_yaw_rate_rps, rows, ids) -> None:
        near = self._near(ego_row, rows, VEHICLE_NEAR_M)
        near_ids = [ids[i] for i in near]
        yaw = rows[near, 2]
        prev = np.array([self._vehicle_yaw.get(vid, y) for vid, y in zip(near_ids, yaw)])
        yaw_rates = wrap_angle(yaw - prev) / self.step_s
        self._vehicle_yaw = dict(zip(near_ids, yaw.tolist()))
        if len(near) == 0 and not self.vehicles.held and not self.vehicles.held_s:
            return
        moving = rows[near].copy()
        # a held car would set off again: predict it at no less than one step of its acceleration
        moving[:, 5] = np.maximum(moving[:, 5], NPC_ACCEL_MPS2 * self.step_s)
        poses = predict_poses(moving, np.where(rows[near, 5] > 0.5, yaw_rates, 0.0))
        hold = {vid for vid, h in zip(near_ids, should_hold(ego_row, ego_yaw_rate_rps, rows[near], poses,
                                                             VEHICLE_CLEARANCE_M)) if h}
        self._carry_out(*self.vehicles.tick(hold, self.step_s), stop=_stop_vehicle, go=_release_vehicle,
                        remove=libsumo.vehicle.remove)

    def _carry_out(self, new: set[str], released: set[str], done: set[str], stop, go, remove) -> None:
        """Stop the newly held, let the released go on and remove those out of patience (``stop``, ``go``,
        ``remove``: what each takes in SUMO, given an id)."""
        for rid in new:
            stop(rid)
        for rid in released:
            try:
                go(rid)
            except libsumo.TraCIException:
                pass  # it arrived and left the simulation
        for rid in done:
            try:
                remove(rid)
                self.removed += 1
            except libsumo.TraCIException:
                pass  # it arrived and left the simulation


def _stop_vehicle(vid: str) -> None:
    libsumo.vehicle.setSpeedMode(vid, SUMO_SPEED_MODE_NO_DECEL_LIMIT)
    libsumo.vehicle.setSpeed(vid, 0.0)


def _release_vehicle(vid: str) -> None:
    libsumo.vehicle.setSpeed(vid, -1.0)
    libsumo.vehicle.setSpeedMode(vid, SUMO_SPEED_MODE_DEFAULT)
