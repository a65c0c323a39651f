"""Town nets: build the built-in towns with netconvert, prepare any SUMO net, cache both.

A built net lives in the cache folder under a name that carries the hash of everything it was
built from (definition, options, source bytes), so a changed definition rebuilds itself.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumo

from lbc.errors import LbcError
from lbc.geometry import extend_polyline_ends
from lbc.sim.town_defs import CROSSING_SETBACK_M, LANE_WIDTH_M, ROAD_SPEED_MPS, SIDEWALK_WIDTH_M, TOWN_DEFS

BUILTIN_TOWNS: tuple[str, ...] = tuple(TOWN_DEFS)
TRAIN_TOWN = "town01"
TEST_TOWN = "town02"

# The signal programs netconvert writes where a net has none: fixed time, one incoming road green at a time
# ("incoming" layout), as CARLA's junction groups cycle their lights (the paper's towns). SUMO's default
# ("opposites") gives opposite roads green together and their left turns a yielding minor green: a left turn then
# waits for a gap in oncoming traffic, which neither agent can judge (the BEV and the camera show no velocities);
# such turns end in collisions at junctions. With a 60 s
# cycle an approach has 7 s green, 5 s green with its crossings closed and 3 s yellow at four legs (red 45 s), 12, 5
# and 3 s at three (red 40 s); shorter cycles do not fit a four-leg junction's crossings (netconvert then falls back
# to its 31 s greens).
SIGNAL_PROGRAMS: dict[str, str | int] = {"layout": "incoming", "cycle_s": 60, "yellow_s": 3}  # datasets record it
SIGNAL_PROGRAM_OPTIONS: tuple[str, ...] = (
    "--tls.default-type", "static", "--tls.layout", str(SIGNAL_PROGRAMS["layout"]),
    "--tls.cycle.time", str(SIGNAL_PROGRAMS["cycle_s"]), "--tls.yellow.time", str(SIGNAL_PROGRAMS["yellow_s"]),
)
LONGEST_RED_S = 45.0  # of the programs above, in the built-in towns (tests/sim/test_towns.py)
NETCONVERT_BUILTIN_OPTIONS: tuple[str, ...] = (
    "--sidewalks.guess", "--crossings.guess", "--walkingareas",
    "--default.sidewalk-width", str(SIDEWALK_WIDTH_M), "--default.lanewidth", str(LANE_WIDTH_M),
    "--junctions.corner-detail", "5", "--default.junctions.radius", "7", "--no-turnarounds.except-deadend",
    *SIGNAL_PROGRAM_OPTIONS, "--no-warnings",
)
NETCONVERT_SIGNAL_OPTIONS: tuple[str, ...] = (*SIGNAL_PROGRAM_OPTIONS, "--no-warnings")


@dataclass(frozen=True)
class Town:
    """A ready-to-load net: ``name`` for reports, ``net_path`` for SUMO."""

    name: str
    net_path: Path
    builtin: bool


def cache_dir() -> Path:
    """Folder for built nets (``$LBC_CACHE`` or ``~/.cache/lbc``)."""
    root = Path(os.environ.get("LBC_CACHE", Path.home() / ".cache" / "lbc"))
    path = root / "towns"
    path.mkdir(parents=True, exist_ok=True)
    return path


def _netconvert(args: list[str], out_path: Path) -> None:
    """Run netconvert writing ``out_path`` atomically; raise LbcError with its message on failure."""
    tmp = out_path.with_name(out_path.name + f".{os.getpid()}.tmp.net.xml")
    exe = os.path.join(sumo.SUMO_HOME, "bin", "netconvert")
    proc = subprocess.run([exe, *args, "-o", str(tmp)], capture_output=True, text=True)
    if proc.returncode != 0 or not tmp.exists():
        tmp.unlink(missing_ok=True)
        msg = (proc.stderr or proc.stdout).strip().splitlines()
        raise LbcError(f"netconvert failed: {msg[-1] if msg else 'no output'}")
    os.replace(tmp, out_path)


def _set_crossings_back(root: ET.Element) -> None:
    """Lengthen every crossing lane of a net by :data:`CROSSING_SETBACK_M` at both ends (in place)."""
    for edge in root.iter("edge"):
        if edge.get("function") != "crossing":
            continue
        for lane in edge.findall("lane"):
            shape = [tuple(map(float, p.split(",")[:2])) for p in lane.get("shape", "").split()]
            if len(shape) < 2:
                continue
            pts = extend_polyline_ends(np.asarray(shape), CROSSING_SETBACK_M)
            lane.set("shape", " ".join(f"{x:.2f},{y:.2f}" for x, y in pts))
            lane.set("length", f"{np.hypot(*np.diff(pts, axis=0).T).sum():.2f}")


def _write_finished(root: ET.Element, out_path: Path) -> None:
    """The last step of preparing any net: its crossings set back from the kerb (:data:`CROSSING_SETBACK_M`),
    then written to ``out_path`` atomically (a cached net is always a finished one)."""
    _set_crossings_back(root)
    tmp = out_path.with_name(out_path.name + f".{os.getpid()}.tmp.net.xml")
    ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
    os.replace(tmp, out_path)


def _hash(*parts: bytes | str) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(part.encode() if isinstance(part, str) else part)
        h.update(b"\0")
    return h.hexdigest()[:12]


def _build_builtin(name: str) -> Path:
    spec = TOWN_DEFS[name]
    legs: dict[str, int] = {n: 0 for n in spec["nodes"]}
    for a, b in spec["roads"]:
        legs[a] += 1
        legs[b] += 1
    key = _hash(json.dumps(spec, sort_keys=True), repr(NETCONVERT_BUILTIN_OPTIONS), repr(ROAD_SPEED_MPS),
                repr(CROSSING_SETBACK_M))
    out = cache_dir() / f"{name}-{key}.net.xml"
    if out.exists():
        return out
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp, "t.nod.xml"), Path(tmp, "t.edg.xml")
        nodes = ET.Element("nodes")
        for nid, (x, y) in spec["nodes"].items():
            kind = "traffic_light" if legs[nid] >= 3 else "priority"
            ET.SubElement(nodes, "node", id=nid, x=str(x), y=str(y), type=kind)
        ET.ElementTree(nodes).write(nod)
        edges = ET.Element("edges")
        for a, b in spec["roads"]:
            for u, v in ((a, b), (b, a)):
                ET.SubElement(edges, "edge", id=f"{u}{v}", attrib={"from": u, "to": v},
                              numLanes="1", speed=str(ROAD_SPEED_MPS))
        ET.ElementTree(edges).write(edg)
        built = Path(tmp, "t.net.xml")
        _netconvert(["-n", str(nod), "-e", str(edg), *NETCONVERT_BUILTIN_OPTIONS], built)
        _write_finished(ET.parse(built).getroot(), out)
    return out


def _junctions_needing_signals(root: ET.Element) -> list[str]:
    """Ids of non-internal junctions with three or more drivable legs (distinct neighbours)."""
    neighbours: dict[str, set[str]] = {}
    for edge in root.iter("edge"):
        if edge.get("function") or "from" not in edge.attrib:
            continue
        lanes = edge.findall("lane")
        if not any(_lane_allows_cars(lane) for lane in lanes):
            continue
        a, b = edge.get("from"), edge.get("to")
        neighbours.setdefault(a, set()).add(b)
        neighbours.setdefault(b, set()).add(a)
    return sorted(j for j, n in neighbours.items() if len(n) >= 3)


def _lane_allows_cars(lane: ET.Element) -> bool:
    allow, disallow = lane.get("allow"), lane.get("disallow", "")
    if allow is not None:
        return "passenger" in allow.split() or allow == "all"
    return "passenger" not in disallow.split() and disallow != "all"


def _prepare_external(path: Path, add_signals: bool) -> Path:
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise LbcError(f"cannot read net file {str(path)!r}: {exc.strerror}") from None
    try:
        root = ET.fromstring(raw)
    except ET.ParseError as exc:
        raise LbcError(f"{str(path)!r} is not a SUMO net (XML error: {exc}); give a .net.xml made by netconvert") from None
    if root.tag != "net":
        raise LbcError(f"{str(path)!r} is not a SUMO net (root element <{root.tag}>, expected <net>)")
    # Lanes typed "sidewalk" without an allow list would let cars drive on them: make them pedestrian-only.
    changed = False
    for lane in root.iter("lane"):
        if lane.get("type") == "sidewalk" and lane.get("allow") is None:
            lane.set("allow", "pedestrian")
            lane.attrib.pop("disallow", None)
            changed = True
    if not any(_lane_allows_cars(l) for e in root.iter("edge") if not e.get("function") for l in e.findall("lane")):
        raise LbcError(f"{str(path)!r} has no drivable lanes (no lane allows passenger cars)")
    needs_signals = add_signals and root.find("tlLogic") is None
    has_crossings = any(e.get("function") == "crossing" for e in root.iter("edge"))
    key = _hash(raw, repr(add_signals), repr(NETCONVERT_SIGNAL_OPTIONS), repr(CROSSING_SETBACK_M), "v1")
    out = cache_dir() / f"{path.name.removesuffix('.net.xml').removesuffix('.xml')}-{key}.net.xml"
    if out.exists():
        return out
    if not changed and not needs_signals and not has_crossings:
        return path
    if not needs_signals:
        _write_finished(root, out)
        return out
    with tempfile.TemporaryDirectory() as tmp:
        fixed, signalised = Path(tmp, "in.net.xml"), Path(tmp, "out.net.xml")
        ET.ElementTree(root).write(fixed, encoding="utf-8", xml_declaration=True)
        junctions = _junctions_needing_signals(root)
        signals = ["--tls.set", ",".join(junctions), *NETCONVERT_SIGNAL_OPTIONS] if junctions else ["--no-warnings"]
        _netconvert(["-s", str(fixed), *signals], signalised)
        _write_finished(ET.parse(signalised).getroot(), out)
    return out


def resolve_town(town: str, add_signals: bool = True) -> Town:
    """Turn a built-in town name or a path to a SUMO ``.net.xml`` into a loadable :class:`Town`.

    ``add_signals``: for a net without any traffic light, signalise every junction with 3+ legs.
    """
    if town.lower() in TOWN_DEFS:
        return Town(town.lower(), _build_builtin(town.lower()), True)
    path = Path(town)
    if not (town.endswith(".xml") or path.exists()):
        raise LbcError(f"unknown town {town!r}; valid choices: {', '.join(BUILTIN_TOWNS)} or a path to a SUMO .net.xml")
    if not path.is_file():
        raise LbcError(f"net file {town!r} does not exist; give a built-in town ({', '.join(BUILTIN_TOWNS)}) or an existing .net.xml")
    name = path.name.removesuffix(".net.xml").removesuffix(".xml")
    return Town(name, _prepare_external(path, add_signals), False)
