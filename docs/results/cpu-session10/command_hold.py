"""Probe (session 10, before the route held commands itself): the privileged agent keeps a junction's command for
HOLD_M metres after the route gives FOLLOW again, on the 25 town01 NoCrash-regular routes (weathers cycled), as
``lbc benchmark --agent privileged ... --seeds SEEDS --workers 2`` drives them.

    python docs/results/cpu-session10/command_hold.py CHECKPOINT HOLD_M SEEDS > summary.json

Run at 7f5ba9b (commands switched to FOLLOW at the junction's end) on that session's first teacher with HOLD_M 8
and SEEDS 1; episode records: ``command_hold_<HOLD_M>m.jsonl`` in the working directory.
"""
import dataclasses, json, multiprocessing as mp, sys
from collections import Counter
from pathlib import Path
import numpy as np
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan

ROUTES = Path(__file__).resolve().parents[3] / "lbc" / "bench" / "routes" / "town01.json"


class Hold:
    def __init__(self, agent, hold_m):
        self.agent, self.hold_m = agent, hold_m
        self.reset_state()

    def reset_state(self):
        self.last_turn, self.left_m, self.prev = None, 0.0, 4

    def reset(self):
        self.reset_state(); self.agent.reset()

    def act(self, obs):
        c = int(obs["command"]); v = float(obs["speed_mps"][0])
        if c != 4:
            self.last_turn, self.left_m = c, self.hold_m
        elif self.last_turn is not None and self.left_m > 0:
            self.left_m -= v * 0.1
            obs = dict(obs); obs["command"] = np.asarray(self.last_turn)
        return self.agent.act(obs)


def drive(args):
    ckpt, hold, seeds, idx = args
    cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="privileged", checkpoint=ckpt, tasks="regular",
                          weathers="train", seeds=seeds, weather_mode="cycle")
    runner = EpisodeRunner(cfg)
    runner.agent = Hold(runner.agent, hold)
    specs = plan(cfg, json.loads(ROUTES.read_text()))
    return [dataclasses.asdict(runner.run(specs[i])) for i in idx]


if __name__ == "__main__":
    ckpt, hold, seeds = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
    n = 25 * seeds
    with mp.get_context("spawn").Pool(2) as pool:
        parts = pool.map(drive, [(ckpt, hold, seeds, list(range(k, n, 2))) for k in range(2)])
    rs = sorted((r for p in parts for r in p), key=lambda r: (r["seed"], r["route_id"]))
    ends = Counter((r["failure"] or "success") + (":" + r["collisions"][0]["kind"] if r["collisions"] else "") for r in rs)
    print(json.dumps({"hold_m": hold, "success": sum(r["success"] for r in rs), "episodes": n, "ends": dict(ends)}))
    Path(f"command_hold_{hold:g}m.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rs))
