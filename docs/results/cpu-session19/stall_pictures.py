"""Pictures of the shipped student's stall on seed 0 route 0 (camera | BEV at 40, 46, 48, 60 s, and the camera
image alone, 4x): the benchmark's episode replayed as failure_probe.py does, cut at 70 s.

    python docs/results/cpu-session19/stall_pictures.py   (writes runs/s19/route0_*.png)
"""
import sys, numpy as np, cv2
sys.argv=[sys.argv[0]]
sys.path.insert(0,"docs/results/cpu-session19")
import failure_probe as fp
from pathlib import Path
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town
from lbc.agents.learned import load_learned_agent
from lbc.env.overlay import compose_frame
S="docs/results/cpu-session14/dagger4/model.pt"; T="docs/results/cpu-session12/privileged/model.pt"
cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=S, tasks="regular", weathers="train", seeds=2, weather_mode="cycle", max_steps=700)
town = resolve_town(cfg.town, cfg.add_signals)
specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin, load_roadmap(town.net_path)))}
class W(fp.Watched):
    def act(self, obs):
        a = super().act(obs)
        t = round(self.env.snapshot.time_s,1)
        if t in (40.0, 46.0, 48.0, 60.0):
            img = compose_frame(self.env.snapshot, obs["rgb"], obs["bev"], self.env.config.bev)
            cv2.imwrite(f"runs/s19/route0_t{t}.png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
            cv2.imwrite(f"runs/s19/route0_rgb_t{t}.png", cv2.cvtColor(cv2.resize(obs["rgb"], None, fx=4, fy=4, interpolation=cv2.INTER_NEAREST), cv2.COLOR_RGB2BGR))
        return a
agent = W(load_learned_agent("camera", Path(S)), load_learned_agent("privileged", Path(T)))
runner = EpisodeRunner(cfg, agent=agent); agent.env = runner.env
print(runner.run(specs[(0,0)]).failure)
