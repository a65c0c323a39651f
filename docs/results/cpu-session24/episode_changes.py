"""Session 24: the episodes of two benchmark folders of the same plan whose record moved — outcome, route
completion (by more than 0.01), distance from the route at the end (by more than 1 m) or red lights — one line each
with both records' figures, then the totals of both (completion, red lights, km driven).

    python docs/results/cpu-session24/episode_changes.py BASE_FOLDER OTHER_FOLDER
"""
import json
import sys
from pathlib import Path


def records(folder: str) -> dict:
    rows = (json.loads(line) for line in (Path(folder) / "episodes.jsonl").read_text().splitlines())
    return {(r["seed"], r["route_id"]): r for r in rows}


def outcome(r: dict) -> str:
    return "success" if r["success"] else r["failure"] + (":" + r["collisions"][0]["kind"] if r["collisions"] else "")


def figures(r: dict) -> str:
    return (f"{outcome(r)} completion {r['route_completion']:.4f} off {r['end_off_route_m']:.2f} m "
            f"red {len(r['red_lights'])} drove {r['distance_m']:.0f} m in {r['time_s']:.1f} s")


base, other = records(sys.argv[1]), records(sys.argv[2])
keys = sorted(set(base) & set(other))
for key in keys:
    a, b = base[key], other[key]
    if (outcome(a) != outcome(b) or abs(a["route_completion"] - b["route_completion"]) > 0.01
            or abs(a["end_off_route_m"] - b["end_off_route_m"]) > 1.0 or len(a["red_lights"]) != len(b["red_lights"])):
        print(f"seed {key[0]} route {key[1]:2d}: {figures(a)}\n{'':16s}-> {figures(b)}")
for name, recs in (("base ", base), ("other", other)):
    rs = [recs[k] for k in keys]
    print(f"{name} {len(rs)} episodes, {sum(r['success'] for r in rs)} completed, mean completion "
          f"{sum(r['route_completion'] for r in rs) / len(rs):.3f}, {sum(len(r['red_lights']) for r in rs)} red lights, "
          f"{sum(r['distance_m'] for r in rs) / 1000:.2f} km")
