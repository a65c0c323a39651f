"""One line per benchmark folder: successes, by seed, first failures (collision kind, else the failure reason as
`EpisodeRecord.failure_reason` reads it: a no-progress episode that ended > 20 m off its route is `off_route`), red
lights, km, mean completion, summed episode wall time. Usage: python summarise.py FOLDER..."""

from __future__ import annotations

import collections
import sys
from pathlib import Path

from lbc.bench.records import EPISODES_FILE, read_records

for folder in sys.argv[1:]:
    rs = read_records(Path(folder) / EPISODES_FILE)
    fails, by_seed = collections.Counter(), collections.Counter()
    for r in rs:
        by_seed[r.seed] += r.success
        if not r.success:
            fails[r.collisions[0]["kind"] if r.failure == "collision" and r.collisions else r.failure_reason] += 1
    km = sum(r.distance_m for r in rs) / 1000
    red = sum(len(r.red_lights) for r in rs)
    print(Path(folder).name, f"{sum(r.success for r in rs)}/{len(rs)}", dict(sorted(by_seed.items())), dict(fails),
          f"red {red}", f"km {km:.2f}", f"red/10km {10 * red / km:.1f}",
          f"completion {sum(r.route_completion for r in rs) / len(rs):.3f}", f"wall {sum(r.wall_s for r in rs):.0f}")
