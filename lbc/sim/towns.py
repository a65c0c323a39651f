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
from lbc.sim.town_defs import (CAR_CLASS, CROSSING_SETBACK_M, LANE_WIDTH_M, ROAD_SPEED_MPS, SIDEWALK_WIDTH_M,
                               TOWN_DEFS)
from lbc.sim.town_checks import net_problems
from lbc.sim.town_gen import TownSpec, draw_definition, is_generated_name, parse_generated_name

BUILTIN_TOWNS: tuple[str, ...] = tuple(TOWN_DEFS)
TRAIN_TOWN = "town01"
TEST_TOWN = "town02"

# The signal programs netconvert writes where a net has none: fixed time, one incoming road green at a time
# ("incoming" layout), each road 10 s green, 3 s yellow, then 2 s all-red, as CARLA's junction groups cycle their
# poles (the paper's towns): a T-junction's cycle is 45 s, a four-leg junction's 60 s. The last 4 s of a green
# close the road's crossings, so a pedestrian still on one clears it before the next road's green. SUMO's default
# ("opposites") gives opposite roads green together and their left turns a yielding minor green: a left turn then
# waits for a gap in oncoming traffic, which neither agent can judge (the BEV and the camera show no velocities).
SIGNAL_PROGRAMS: dict[str, str | int] = {"layout": "incoming", "green_s": 10, "yellow_s": 3, "all_red_s": 2,
                                         "crossing_clearance_s": 4}  # datasets record it
SIGNAL_PROGRAM_OPTIONS: tuple[str, ...] = (
    "--tls.default-type", "static", "--tls.layout", str(SIGNAL_PROGRAMS["layout"]),
    "--tls.green.time", str(SIGNAL_PROGRAMS["green_s"]), "--tls.yellow.time", str(SIGNAL_PROGRAMS["yellow_s"]),
    "--tls.allred.time", str(SIGNAL_PROGRAMS["all_red_s"]),
    "--tls.crossing-clearance.time", str(SIGNAL_PROGRAMS["crossing_clearance_s"]),
    "--tls.crossing-min.time", str(SIGNAL_PROGRAMS["crossing_clearance_s"]),
)
LONGEST_RED_S = 47.0  # of the programs above at four legs: its own all-red, then three other roads' 15 s each
NETCONVERT_BUILTIN_OPTIONS: tuple[str, ...] = (
    "--sidewalks.guess", "--crossings.guess", "--walkingareas",
    "--default.sidewalk-width", str(SIDEWALK_WIDTH_M), "--default.lanewidth", str(LANE_WIDTH_M),
    "--junctions.corner-detail", "5", "--default.junctions.radius", "7", "--no-turnarounds.except-deadend",
    *SIGNAL_PROGRAM_OPTIONS, "--no-warnings",
)
NETCONVERT_SIGNAL_OPTIONS: tuple[str, ...] = (*SIGNAL_PROGRAM_OPTIONS, "--no-warnings")
MAX_DRAWS = 50  # draws of a generated town tried before its seed is given up
GREEN_OR_OFF_STATES = "GgsoO"  # signal state characters that let a car go (o, O: the signal is off; it yields)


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
    return build_defined_town(name, TOWN_DEFS[name])


def build_defined_town(name: str, spec: dict) -> Path:
    """Build (once, cached) the net of a town definition: ``nodes`` {id: (x, y)} and two-way ``roads`` [(a, b)]
    as in :data:`TOWN_DEFS`, optionally ``shapes`` {"a b": [(x, y), ...]} (a road's course from a to b, both
    ends included) and ``radii_m`` {node: junction radius}. A signal at every node with three or more roads."""
    legs: dict[str, int] = {n: 0 for n in spec["nodes"]}
    for a, b in spec["roads"]:
        legs[a] += 1
        legs[b] += 1
    key = _hash(json.dumps(spec, sort_keys=True), repr(NETCONVERT_BUILTIN_OPTIONS), repr(ROAD_SPEED_MPS),
                repr(CROSSING_SETBACK_M))
    out = cache_dir() / f"{name.replace(':', '-')}-{key}.net.xml"
    if out.exists():
        return out
    shapes, radii = spec.get("shapes", {}), spec.get("radii_m", {})
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp, "t.nod.xml"), Path(tmp, "t.edg.xml")
        nodes = ET.Element("nodes")
        for nid, (x, y) in spec["nodes"].items():
            kind = "traffic_light" if legs[nid] >= 3 else "priority"
            extra = {"radius": str(radii[nid])} if nid in radii else {}
            ET.SubElement(nodes, "node", id=nid, x=str(x), y=str(y), type=kind, **extra)
        ET.ElementTree(nodes).write(nod)
        edges = ET.Element("edges")
        for a, b in spec["roads"]:
            course = shapes.get(f"{a} {b}")
            for u, v in ((a, b), (b, a)):
                extra = {}
                if course is not None:
                    points = course if u == a else course[::-1]
                    extra["shape"] = " ".join(f"{x:.2f},{y:.2f}" for x, y in points)
                ET.SubElement(edges, "edge", id=f"{u}{v}", attrib={"from": u, "to": v, **extra},
                              numLanes="1", speed=str(ROAD_SPEED_MPS))
        ET.ElementTree(edges).write(edg)
        built = Path(tmp, "t.net.xml")
        _netconvert(["-n", str(nod), "-e", str(edg), *NETCONVERT_BUILTIN_OPTIONS], built)
        _write_finished(ET.parse(built).getroot(), out)
    return out


def build_generated_town(spec: TownSpec) -> Path:
    """The net of a generated town (built once, cached): the first of its draws whose net passes the checks
    (:mod:`lbc.sim.town_checks`); a draw that fails is never handed out."""
    for attempt in range(MAX_DRAWS):
        path = build_defined_town(spec.name, draw_definition(spec, attempt))
        checked = path.with_name(path.name + ".checked")
        if checked.exists():
            return path
        if not net_problems(path):
            checked.touch()
            return path
        path.unlink()
    raise LbcError(f"no draw of town {spec.name} passed the checks in {MAX_DRAWS} tries; try another seed")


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
    return _lane_allows(lane, CAR_CLASS)


def _lane_allows(lane: ET.Element, vclass: str) -> bool:
    allow, disallow = lane.get("allow"), lane.get("disallow", "")
    if allow is not None:
        return vclass in allow.split() or allow == "all"
    return vclass not in disallow.split() and disallow != "all"


def _keep_pedestrians_off(lane: ET.Element) -> bool:
    """Make a lane open to cars and pedestrians car-only (in place); whether it was open to both."""
    if not (_lane_allows_cars(lane) and _lane_allows(lane, "pedestrian")):
        return False
    allow = lane.get("allow")
    if allow is not None and allow != "all":
        lane.set("allow", " ".join(c for c in allow.split() if c != "pedestrian"))
    else:
        lane.attrib.pop("allow", None)
        lane.set("disallow", " ".join([*lane.get("disallow", "").split(), "pedestrian"]))
    return True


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
    # Pedestrians walk where cars cannot (sidewalks, footpaths, crossings), as CARLA's do: in a net with sidewalks
    # (else it has no pedestrians: lbc.sim.traffic), a lane open to both (OSM roads without a sidewalk) is made
    # car-only, else SUMO's pedestrians walk along it in front of the cars; netconvert then rebuilds the walking areas.
    lanes = [lane for e in root.iter("edge") if not e.get("function") for lane in e.findall("lane")]
    rebuild = False
    if any(_lane_allows(lane, "pedestrian") and not _lane_allows_cars(lane) for lane in lanes):
        rebuild = sum(_keep_pedestrians_off(lane) for lane in lanes) > 0
    # a net without signals gets them at every junction with 3+ legs; one whose program never gives some movement a
    # green (a game's net: one 1000 s phase) gets it rewritten at the junctions that signal controlled
    junctions = ((_junctions_needing_signals(root) if root.find("tlLogic") is None else _unset_signals(
        root, _signals_never_green(root))) if add_signals else [])
    has_crossings = any(e.get("function") == "crossing" for e in root.iter("edge"))
    key = _hash(raw, repr(add_signals), repr(NETCONVERT_SIGNAL_OPTIONS), repr(CROSSING_SETBACK_M), "v4")
    out = cache_dir() / f"{path.name.removesuffix('.net.xml').removesuffix('.xml')}-{key}.net.xml"
    if out.exists():
        return out
    if not changed and not rebuild and not junctions and not has_crossings:
        return path
    if not rebuild and not junctions:
        _write_finished(root, out)
        return out
    with tempfile.TemporaryDirectory() as tmp:
        fixed, built = Path(tmp, "in.net.xml"), Path(tmp, "out.net.xml")
        ET.ElementTree(root).write(fixed, encoding="utf-8", xml_declaration=True)
        signals = ["--tls.set", ",".join(junctions), *NETCONVERT_SIGNAL_OPTIONS] if junctions else ["--no-warnings"]
        _netconvert(["-s", str(fixed), *signals], built)
        _write_finished(ET.parse(built).getroot(), out)
    return out


def _signals_never_green(root: ET.Element) -> list[str]:
    """Ids of signals whose program (SUMO runs the last one a net defines for a signal) never gives some link a green
    (or switches it off)."""
    programs = {tl.get("id"): tl for tl in root.iter("tlLogic")}
    out = []
    for tls_id, program in programs.items():
        states = [phase.get("state", "") for phase in program.findall("phase")]
        links = max(map(len, states), default=0)
        if any(not any(i < len(s) and s[i] in GREEN_OR_OFF_STATES for s in states) for i in range(links)):
            out.append(tls_id)
    return sorted(out)


def _unset_signals(root: ET.Element, tls_ids: list[str]) -> list[str]:
    """Remove the signals ``tls_ids`` from a net (in place): their programs, their links, their junctions' type.
    Returns the ids of the junctions they controlled (to be signalised afresh)."""
    if not tls_ids:
        return []
    unset = set(tls_ids)
    for program in [tl for tl in root.findall("tlLogic") if tl.get("id") in unset]:
        root.remove(program)
    edge_to = {e.get("id"): e.get("to") for e in root.iter("edge") if e.get("to")}
    junctions = set()
    for conn in root.iter("connection"):
        if conn.get("tl") in unset:
            source = conn.get("from", "")
            junctions.add(edge_to.get(source) or source[1:].rsplit("_", 1)[0])  # internal ids: ":<junction>_<n>"
            for attr in ("tl", "linkIndex", "linkIndex2"):
                conn.attrib.pop(attr, None)
    for junction in root.iter("junction"):
        if junction.get("id") in junctions and junction.get("type", "").startswith("traffic_light"):
            junction.set("type", "priority")
    return sorted(j for j in junctions if j)


def town_list(towns: str) -> tuple[str, ...]:
    """The towns of a comma list (``town01,gen:1,gen:2``), each checked (built) now: one clear error for a bad one."""
    names = tuple(t.strip() for t in towns.split(",") if t.strip())
    if not names:
        raise LbcError(f"no town in {towns!r}; give a town or a comma list of towns")
    for name in names:
        resolve_town(name)
    return names


def resolve_town(town: str, add_signals: bool = True) -> Town:
    """Turn a built-in town name or a path to a SUMO ``.net.xml`` into a loadable :class:`Town`.

    ``add_signals``: for a net without any traffic light, signalise every junction with 3+ legs; rewrite a net's
    signal whose program never gives some movement a green (both with :data:`SIGNAL_PROGRAM_OPTIONS`).
    """
    if town.lower() in TOWN_DEFS:
        return Town(town.lower(), _build_builtin(town.lower()), True)
    if is_generated_name(town):
        spec = parse_generated_name(town)
        return Town(spec.name, build_generated_town(spec), False)
    path = Path(town)
    if not (town.endswith(".xml") or path.exists()):
        raise LbcError(f"unknown town {town!r}; valid choices: {', '.join(BUILTIN_TOWNS)}, a generated town "
                       "(gen:SEED) or a path to a SUMO .net.xml")
    if not path.is_file():
        raise LbcError(f"net file {town!r} does not exist; give a built-in town ({', '.join(BUILTIN_TOWNS)}) or an existing .net.xml")
    name = path.name.removesuffix(".net.xml").removesuffix(".xml")
    return Town(name, _prepare_external(path, add_signals), False)
