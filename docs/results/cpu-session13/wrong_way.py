"""Failed episodes of benchmark folders that ended more than OFF_ROUTE_M (4 m) from their route: the agent took
a wrong way somewhere before its collision or timeout (the benchmark, like the official LBC one, does not re-plan).

    python docs/results/cpu-session13/wrong_way.py FOLDER [FOLDER ...]
"""
import collections
import json
import sys

from lbc.sim.routes import OFF_ROUTE_M

for folder in sys.argv[1:]:
    failed, wrong = 0, []
    for line in open(f"{folder}/episodes.jsonl"):
        e = json.loads(line)
        if e["success"]:
            continue
        failed += 1
        if (e.get("end_off_route_m") or 0.0) > OFF_ROUTE_M:
            first = e["collisions"][0]["kind"] if e["collisions"] else e["failure"]
            wrong.append((e["seed"], e["route_id"], first))
    kinds = dict(collections.Counter(k for _, _, k in wrong))
    print(f"{folder}: {failed} failed, {len(wrong)} of them ended off their route {kinds}: "
          + ", ".join(f"seed {s} route {r}" for s, r, _ in wrong))
