"""Benchmark results for the report: load and check result folders, then the numbers of the tables.

Every number here is computed from the ``episodes.jsonl`` records of the folders given; nothing
is read from anywhere else. A success rate is taken per seed over that seed's episodes, then
the mean and sample std (ddof=1) are taken over seeds, as in the paper.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import numpy as np

from lbc.benchmark.records import CONFIG_FILE, EPISODES_FILE, FAILURE_REASONS, EpisodeRecord, read_records
from lbc.benchmark.suites import SUITES
from lbc.errors import LbcError
from lbc.sim.events import COLLISION_KINDS, EGO_STANDING_MPS
from lbc.sim.towns import TRAIN_TOWN

REQUIRED_KEYS: tuple[str, ...] = ("suite", "town", "label")
# Keys that must agree when two folders hold the same suite + town + label (weathers and seeds may
# differ: one run per weather split or per seed range is fine). The net is compared by file name.
IDENTITY_KEYS: tuple[str, ...] = ("agent", "checkpoint", "profile", "net_path", "town_builtin")
SPLIT_ORDER: tuple[str, ...] = ("train", "test")
ABLATION_LABELS: tuple[str, ...] = ("direct", "two-stage", "+on-policy", "+white-box", "+both")
ABLATION_TASK = ("corl2017", "navigation")
INFRACTION_KINDS: tuple[str, ...] = ("red_lights", *COLLISION_KINDS)

Condition = tuple[str, str]  # (town, weather split)


@dataclass(frozen=True)
class Result:
    """One benchmark output folder: its config and its episodes (one record per episode key)."""

    path: Path
    config: dict
    records: tuple[EpisodeRecord, ...]
    duplicates: int  # lines whose episode key appeared again later (the later line is kept)

    @property
    def suite(self) -> str:
        return self.config["suite"]

    @property
    def town(self) -> str:
        return str(self.config["town"])

    @property
    def label(self) -> str:
        return str(self.config["label"])


@dataclass(frozen=True)
class Stat:
    """Success in percent: mean and sample std over seeds (std None with a single seed)."""

    n_seeds: int
    n_episodes: int
    mean_pct: float
    std_pct: float | None


# ----------------------------------------------------------------------------- loading
def _read_config(path: Path) -> dict:
    cfg_path = path / CONFIG_FILE
    if not cfg_path.is_file():
        raise LbcError(f"result folder {str(path)!r} has no {CONFIG_FILE}; is it a benchmark output folder?")
    try:
        config = json.loads(cfg_path.read_text())
    except json.JSONDecodeError as exc:
        raise LbcError(f"{str(cfg_path)!r} is not valid JSON ({exc.msg}, line {exc.lineno})") from None
    if not isinstance(config, dict):
        raise LbcError(f"{str(cfg_path)!r} must hold a JSON object")
    missing = [k for k in REQUIRED_KEYS if k not in config]
    if missing:
        raise LbcError(f"{str(cfg_path)!r} lacks key(s) {', '.join(missing)}")
    if config["suite"] not in SUITES:
        raise LbcError(f"{str(cfg_path)!r} has unknown suite {config['suite']!r}; valid choices: {', '.join(SUITES)}")
    return config


def _check_record(path: Path, config: dict, rec: EpisodeRecord) -> None:
    """A record must belong to its folder's config and name a task of the suite."""
    for key in REQUIRED_KEYS:
        if str(getattr(rec, key)) != str(config[key]):
            raise LbcError(f"{str(path / EPISODES_FILE)!r}: an episode has {key} {getattr(rec, key)!r} "
                           f"but {CONFIG_FILE} says {config[key]!r}")
    if rec.task not in SUITES[rec.suite]:
        raise LbcError(f"{str(path / EPISODES_FILE)!r}: unknown {rec.suite} task {rec.task!r}; "
                       f"valid choices: {', '.join(SUITES[rec.suite])}")


def load_result(path: Path) -> Result:
    """Read and check one result folder; raise LbcError saying what is wrong with it."""
    path = Path(path)
    if not path.is_dir():
        raise LbcError(f"result folder {str(path)!r} does not exist")
    config = _read_config(path)
    records = read_records(path / EPISODES_FILE)
    if not records:
        raise LbcError(f"result folder {str(path)!r} has no episodes (no complete line in {EPISODES_FILE})")
    by_key: dict[tuple, EpisodeRecord] = {}
    for rec in records:
        _check_record(path, config, rec)
        by_key[rec.key] = rec
    return Result(path, config, tuple(by_key.values()), len(records) - len(by_key))


def _identity(config: dict, key: str) -> object:
    value = config.get(key)
    return Path(value).name if key == "net_path" and value is not None else value


def _check_same_run(a: Result, b: Result) -> None:
    """Two folders of the same suite + town + label must be parts of one run, not two runs."""
    for key in IDENTITY_KEYS:
        if _identity(a.config, key) != _identity(b.config, key):
            raise LbcError(f"{str(a.path)!r} and {str(b.path)!r} are both {a.suite} / {a.town} / {a.label!r} but their "
                           f"{CONFIG_FILE} disagree on {key!r} ({a.config.get(key)!r} vs {b.config.get(key)!r}); "
                           f"give them different labels or leave one out")
    shared = {r.key for r in a.records} & {r.key for r in b.records}
    if shared:
        task, weather, seed, route = sorted(shared)[0]
        raise LbcError(f"{str(a.path)!r} and {str(b.path)!r} are both {a.suite} / {a.town} / {a.label!r} and both hold "
                       f"{len(shared)} same episode(s) (e.g. {task}, {weather}, seed {seed}, route {route}); "
                       f"leave one out")


def load_results(paths: Iterable[Path]) -> list[Result]:
    """Load every folder (the same folder twice counts once) and check that they fit together."""
    results: list[Result] = []
    seen: set[Path] = set()
    for path in paths:
        resolved = Path(path).resolve()
        if resolved in seen:
            continue
        seen.add(resolved)
        results.append(load_result(Path(path)))
    if not results:
        raise LbcError("no result folders given; pass one or more benchmark output folders")
    for i, a in enumerate(results):
        for b in results[i + 1:]:
            if (a.suite, a.town, a.label) == (b.suite, b.town, b.label):
                _check_same_run(a, b)
    return results


# ----------------------------------------------------------------------------- ordering
def all_records(results: list[Result], suite: str | None = None) -> list[EpisodeRecord]:
    return [r for res in results for r in res.records if suite is None or r.suite == suite]


def suites(results: list[Result]) -> list[str]:
    """Suites present, in the order of SUITES."""
    present = {res.suite for res in results}
    return [s for s in SUITES if s in present]


def labels(records: list[EpisodeRecord]) -> list[str]:
    """Agent labels in order of first appearance (the order the folders were given)."""
    return list(dict.fromkeys(r.label for r in records))


def town_order(town: str) -> tuple:
    return (town != TRAIN_TOWN, town)


def split_order(split: str) -> tuple:
    return (SPLIT_ORDER.index(split) if split in SPLIT_ORDER else len(SPLIT_ORDER), split)


def conditions(records: list[EpisodeRecord]) -> list[Condition]:
    """(town, weather split) present: the training town first, then train before test weather."""
    found = {(r.town, r.weather_split) for r in records}
    return sorted(found, key=lambda c: (town_order(c[0]), split_order(c[1])))


def towns(records: list[EpisodeRecord]) -> list[str]:
    return sorted({r.town for r in records}, key=town_order)


def select(records: list[EpisodeRecord], **fields: str) -> list[EpisodeRecord]:
    """The records whose attributes equal every given field."""
    return [r for r in records if all(getattr(r, k) == v for k, v in fields.items())]


# ----------------------------------------------------------------------------- numbers
def success_stat(records: list[EpisodeRecord]) -> Stat | None:
    """Per-seed success rate (percent) over the seed's episodes; mean ± sample std over seeds."""
    if not records:
        return None
    per_seed: dict[int, list[bool]] = {}
    for r in records:
        per_seed.setdefault(r.seed, []).append(bool(r.success))
    rates = np.array([100.0 * np.mean(v) for _, v in sorted(per_seed.items())])
    std = float(np.std(rates, ddof=1)) if len(rates) > 1 else None
    return Stat(len(rates), len(records), float(np.mean(rates)), std)


@dataclass(frozen=True)
class Infractions:
    """Infraction counts of a group of episodes and the distance they drove."""

    distance_m: float
    # red_lights, vehicle, pedestrian, static, collisions (all kinds), and the collisions split by the ego's speed:
    # ego_standing (another party moved into the standing ego) and ego_moving
    counts: dict[str, int]

    @property
    def km(self) -> float:
        return self.distance_m / 1000.0

    def per_10km(self, kind: str) -> float | None:
        """``kind`` count per 10 km driven; None when nothing was driven."""
        if self.distance_m <= 0:
            return None
        return self.counts[kind] / self.distance_m * 10_000.0


def infractions(records: list[EpisodeRecord]) -> Infractions:
    counts = Counter({k: 0 for k in (*INFRACTION_KINDS, "collisions", "ego_standing", "ego_moving")})
    for r in records:
        counts["red_lights"] += len(r.red_lights)
        counts["collisions"] += len(r.collisions)
        for c in r.collisions:
            if c.get("kind") in COLLISION_KINDS:
                counts[c["kind"]] += 1
            counts["ego_standing" if c.get("ego_speed_mps", 0.0) < EGO_STANDING_MPS else "ego_moving"] += 1
    return Infractions(float(sum(r.distance_m for r in records)), dict(counts))


def outcomes(records: list[EpisodeRecord]) -> dict[str, float]:
    """Episodes, successes, mean route completion (percent) and counts per failure reason."""
    failures = Counter(r.failure for r in records if r.failure is not None)
    out: dict[str, float] = {"episodes": len(records), "successes": sum(bool(r.success) for r in records),
                             "completion_pct": 100.0 * float(np.mean([r.route_completion for r in records]))}
    out.update({reason: failures.get(reason, 0) for reason in FAILURE_REASONS})
    out["other"] = sum(n for reason, n in failures.items() if reason not in FAILURE_REASONS)
    return out


def infraction_points(records: list[EpisodeRecord]) -> dict[str, list[tuple[float, float, str]]]:
    """(x_m, y_m, label) of every infraction with a location, by kind (red_lights + collision kinds)."""
    points: dict[str, list[tuple[float, float, str]]] = {k: [] for k in INFRACTION_KINDS}
    for r in records:
        events = [("red_lights", e) for e in r.red_lights] + [(c.get("kind"), c) for c in r.collisions]
        for kind, e in events:
            if kind in points and e.get("x_m") is not None and e.get("y_m") is not None:
                points[kind].append((float(e["x_m"]), float(e["y_m"]), r.label))
    return points


def ablation_conditions(records: list[EpisodeRecord]) -> list[Condition]:
    """The test-town + test-weather conditions: town is not the training town, split is test."""
    return [c for c in conditions(records) if c[0] != TRAIN_TOWN and c[1] == "test"]


def ablation_labels(records: list[EpisodeRecord]) -> list[str]:
    present = set(labels(records))
    return [label for label in ABLATION_LABELS if label in present]
