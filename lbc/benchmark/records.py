"""The benchmark's data: one JSON line per episode, and the folder layout around it.

A benchmark output folder holds::

    config.json      the run: suite, town, agent, label, checkpoint, weathers, seeds, profile
    routes.json      the routes the suite used (copied from the suite's route file)
    episodes.jsonl   one EpisodeRecord per line, appended as episodes finish (resumable)
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from lbc.errors import LbcError

# "ego_lost": SUMO removed or teleported the ego (it left the net, or its route ended); "error": the episode raised
FAILURE_REASONS: tuple[str, ...] = ("timeout", "collision", "stuck", "off_route", "ego_lost", "error")
# an episode that made no route progress for ``lbc.benchmark.suites.STUCK_S`` ends "off_route" where the ego is farther
# than this from its route or drove farther than this since its last progress (it took a wrong turn and drives
# elsewhere: on its route, driving is progress); one that stands or crawls goes on, and its timeout is "stuck"
OFF_ROUTE_FAILURE_M = 20.0
EPISODES_FILE = "episodes.jsonl"
CONFIG_FILE = "config.json"


@dataclass(frozen=True)
class EpisodeRecord:
    """One benchmark episode. ``failure`` is None on success, else one of FAILURE_REASONS.

    ``collisions``: dicts of :class:`lbc.sim.events.Collision` (kind, other, relative_speed_mps, x_m, y_m, time_s,
    ego_speed_mps, other_speed_mps, ego_side, contact_x_m, contact_y_m); ``red_lights``: dicts with tls_id, x_m, y_m,
    time_s.
    """

    suite: str  # corl2017 | nocrash
    task: str  # straight | one_turn | navigation | navigation_dynamic | empty | regular | dense
    town: str
    weather: str
    weather_split: str  # train | test
    seed: int
    route_id: int
    agent: str  # autopilot | privileged | camera | direct
    label: str  # what the report calls it, e.g. "LBC", "PV", "AT", "direct", or an ablation variant
    success: bool
    failure: str | None
    time_s: float
    time_limit_s: float
    distance_m: float
    route_length_m: float
    route_completion: float
    steps: int
    wall_s: float
    collisions: list[dict[str, Any]] = field(default_factory=list)
    red_lights: list[dict[str, Any]] = field(default_factory=list)
    error: str | None = None
    end_off_route_m: float | None = None  # distance of the ego from its route when the episode ended
    no_progress_driven_m: float | None = None  # distance the ego drove after its last route progress
    # when a learned agent's controller began a creep (ControllerConfig.creep_after_s; None when creeping is off)
    creep_times_s: list[float] | None = None

    @property
    def key(self) -> tuple:
        return episode_key(self.task, self.weather, self.seed, self.route_id)

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)


def no_progress_failure(end_off_route_m: float, no_progress_driven_m: float) -> str:
    """The failure of an episode without route progress: "off_route" where it ended beyond ``OFF_ROUTE_FAILURE_M``
    from its route or drove farther than that without progress, else "stuck"."""
    return "off_route" if max(end_off_route_m, no_progress_driven_m) > OFF_ROUTE_FAILURE_M else "stuck"


def episode_key(task: str, weather: str, seed: int, route_id: int) -> tuple:
    """What identifies an episode inside one benchmark folder (suite, town, agent are per folder)."""
    return (task, weather, int(seed), int(route_id))


def append_record(path: Path, record: EpisodeRecord) -> None:
    """Append one line and flush it to disk (a kill loses at most the episode in flight)."""
    with open(path, "a") as f:
        f.write(record.to_json() + "\n")
        f.flush()
        os.fsync(f.fileno())


def read_records(path: Path) -> list[EpisodeRecord]:
    """The records of an episodes file's complete lines; a torn last line (no newline: a kill while it was written)
    is not read. A complete line that is no record is one clear error."""
    path = Path(path)
    if not path.exists():
        return []
    text = path.read_bytes().decode("utf-8", errors="replace")
    records = []
    for number, line in enumerate(text.split("\n")[:-1], start=1):
        try:
            records.append(EpisodeRecord(**json.loads(line)))
        except (json.JSONDecodeError, TypeError) as exc:
            raise LbcError(f"{path}, line {number}, is no episode record ({type(exc).__name__}: {exc}); delete that "
                           "line and rerun the benchmark to drive its episode again") from None
    return records


def resume_records(path: Path) -> list[EpisodeRecord]:
    """The finished records of an episodes file about to be appended to: a torn last line is cut off first, so that
    the next record starts on a line of its own (its episode is driven again)."""
    path = Path(path)
    if path.exists():
        data = path.read_bytes()
        if data and not data.endswith(b"\n"):
            with open(path, "r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)
                f.flush()
                os.fsync(f.fileno())
    return read_records(path)
