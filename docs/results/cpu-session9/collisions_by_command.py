"""First collisions of benchmark episodes on the town01 NoCrash routes, counted by (kind, route command at the
collision point: 1 LEFT, 2 RIGHT, 3 STRAIGHT, 4 FOLLOW).

    python docs/results/cpu-session9/collisions_by_command.py EPISODES.jsonl [...]
"""

import collections
import json
import sys
from pathlib import Path

import numpy as np

from lbc.bench.suites import route_from_entry
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town

ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


def main() -> None:
    roadmap = load_roadmap(resolve_town("town01").net_path)
    entries = {e["id"]: e for e in json.loads(ROUTES.read_text())["routes"]["navigation"]}
    for path in sys.argv[1:]:
        counts: collections.Counter = collections.Counter()
        for line in open(path):
            record = json.loads(line)
            if not record["collisions"]:
                continue
            hit = record["collisions"][0]
            route = route_from_entry(roadmap, entries[record["route_id"]])
            s, _ = route.project_points(np.array([[hit["x_m"], hit["y_m"]]]), 0.0, route.length_m)
            counts[f'{hit["kind"]}:{route.command_at(float(s[0])).name}'] += 1
        print(json.dumps({"episodes": path, **dict(sorted(counts.items()))}))


if __name__ == "__main__":
    main()
