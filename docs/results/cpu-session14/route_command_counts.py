"""Commands asked in the first 300 m of the 80 expert routes of `lbc collect --profile cpu` (seed 0), for plain
routes and for a straight-route share, as `lbc.data.collect` draws them; and over the 25 town01 NoCrash routes.

    python docs/results/cpu-session14/route_command_counts.py [SHARE ...]    (default: 0 0.3)
"""
import json
import sys
from collections import Counter

import numpy as np

from lbc.bench.suites import BUILTIN_ROUTES_DIR, route_from_entry
from lbc.data.collect import episode_seed, wants_straight_route
from lbc.profiles import get_profile
from lbc.sim.roadmap import load_roadmap
from lbc.sim.routes import Command, passes_straight_within, random_route
from lbc.sim.towns import resolve_town

collect = get_profile("cpu").collect
roadmap = load_roadmap(resolve_town("town01").net_path)
for share in map(float, sys.argv[1:] or ["0", "0.3"]):
    counts, n_straight = Counter(), 0
    for i in range(collect.episodes):
        s = episode_seed(0, i)
        wanted = wants_straight_route(s, share)
        n_straight += wanted
        route = random_route(roadmap, np.random.default_rng(s), collect.min_route_m, collect.max_route_m,
                             accept=(lambda r: passes_straight_within(r, collect.straight_within_m)) if wanted else None)
        counts.update(Command(j.command).name for j in route.junctions if j.s_entry_m < 300.0)
    print(f"share {share}: {n_straight} of {collect.episodes} routes asked to pass straight; "
          f"commands in the first 300 m {dict(counts)}")
nav = json.loads((BUILTIN_ROUTES_DIR / "town01.json").read_text())["routes"]["navigation"]
counts = Counter(Command(j.command).name for e in nav for j in route_from_entry(roadmap, e).junctions)
print(f"the {len(nav)} town01 NoCrash routes, whole length: {dict(counts)}")
