"""Does an acceptance-benchmark episode drive the same every time?  Runs chosen episodes with the shipped
camera student through the benchmark's own ``EpisodeRunner``, each in a fresh runner, and then all of them in
one runner one after the other (as a benchmark worker does), and prints each one's end.

    python docs/results/cpu-session20/repro_probe.py CHECKPOINT SEED:ROUTE [SEED:ROUTE ...]
"""

from __future__ import annotations

import sys

from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town


def main(checkpoint: str, *wanted: str) -> None:
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=checkpoint, tasks="regular",
                          weathers="train", seeds=2, weather_mode="cycle")
    town = resolve_town(cfg.town, cfg.add_signals)
    specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin,
                                                                      load_roadmap(town.net_path)))}
    keys = [tuple(int(v) for v in key.split(":")) for key in wanted]

    def show(how: str, record) -> None:
        print(f"{how:14s} seed {record.seed} route {record.route_id:2d}: {record.failure or 'success':9s} "
              f"steps {record.steps} completion {record.route_completion} "
              f"collisions {[(c['kind'], c['time_s']) for c in record.collisions]}", flush=True)

    for key in keys:
        show("fresh runner", EpisodeRunner(cfg).run(specs[key]))
    shared = EpisodeRunner(cfg)
    for key in keys:
        show("shared runner", shared.run(specs[key]))


if __name__ == "__main__":
    main(*sys.argv[1:])
