"""How often the expert data (and optionally a DAgger buffer) drove each junction passage of town01, and, for the 25
NoCrash navigation routes of a benchmark folder, how many of each route's passages the expert never drove, beside
the route's episodes' outcomes.

    python docs/results/cpu-session15/passage_counts.py DATA BENCHMARK_FOLDER [BUFFER]
"""
import json
import sys
from pathlib import Path

import numpy as np

from lbc.bench.suites import route_from_entry
from lbc.data.coverage import PassageCounts, route_passages
from lbc.data.dataset import episode_dirs
from lbc.sim.roadmap import RoadMap
from lbc.sim.towns import resolve_town

data, bench = Path(sys.argv[1]), Path(sys.argv[2])
roadmap = RoadMap(resolve_town("town01").net_path)
metas = lambda folder: [json.loads((d / "meta.json").read_text()) for d in episode_dirs(folder)]
expert = PassageCounts(roadmap, metas(data))
v = np.array(list(expert.counts.values()))
print(f"expert data {data}: {len(v)} passages, driven 0 / 1 / 2 / 3+ times: {(v == 0).sum()} / {(v == 1).sum()} / "
      f"{(v == 2).sum()} / {(v >= 3).sum()}")
for corner in (("b0a0", "a0a1"), ("a1a0", "a0b0")):
    print(f"  corner a0 {corner[0]} -> {corner[1]}: {expert.counts[corner]}")
if len(sys.argv) > 3:
    both = PassageCounts(roadmap, metas(data) + metas(Path(sys.argv[3])))
    w = np.array(list(both.counts.values()))
    print(f"with buffer {sys.argv[3]}: never driven {(w == 0).sum()}; b0a0 -> a0a1: {both.counts[('b0a0', 'a0a1')]}")
routes = json.loads((bench / "routes.json").read_text())["routes"]["navigation"]
records = [json.loads(line) for line in (bench / "episodes.jsonl").read_text().splitlines()]
for entry in routes:
    passages = route_passages(route_from_entry(roadmap, entry))
    outcome = [f"seed {r['seed']}: {'success' if r['success'] else r['failure']} at {r['route_completion']:.2f}"
               for r in sorted(records, key=lambda r: r["seed"]) if r["route_id"] == entry["id"]]
    unseen = sum(expert.counts[p] == 0 for p in passages)
    print(f"route {entry['id']:2d}: {len(passages)} passages, {unseen} never driven by the expert; "
          f"b0a0 -> a0a1: {('b0a0', 'a0a1') in passages}; {'; '.join(outcome)}")
