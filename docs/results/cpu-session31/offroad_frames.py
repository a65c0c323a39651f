"""Session 31: the camera images of one benchmark episode of the camera agent in its last 6 s before a given time, every
0.5 s, in a grid (the benchmark's own runner, spec and seed; no controller overrides), each labelled with time, speed,
route command and position. Made for trial W's departures from the road in a left turn; the runner renders the
checkpoint's own camera (110 deg here), so main's code redraws the grid pixel for pixel:

    PYTHONPATH=. .venv/bin/python docs/results/cpu-session31/offroad_frames.py \
        docs/results/cpu-session31/daggerW/model.pt 0 10 53.3 offroad_W_s0_r10.png
"""
import json, sys, numpy as np, cv2
from pathlib import Path
from lbc.agents.registry import make_agent
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan
from lbc.bench.suites import load_routes
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town
ckpt, seed, route, t_hit = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=ckpt, tasks="regular", weathers="train",
                      seeds=seed + 1, weather_mode="cycle")
town = resolve_town(cfg.town, cfg.add_signals)
specs = {(s.seed, s.route_id): s for s in plan(cfg, load_routes(town.name, town.builtin, load_roadmap(town.net_path)))}
runner = EpisodeRunner(cfg, agent=make_agent("camera", Path(ckpt), {}))
env_step = runner.env.step
frames = []
def step(action):
    out = env_step(action)
    t = float(out[4]["time_s"]); w = runner.env.world; ego = w.snapshot().ego
    if t_hit - 6 <= t <= t_hit and round(t * 10) % 5 == 0:
        obs = out[0]
        frames.append((t, ego.speed_mps, w.route.command_at(w.tracker.s_m).name, obs["rgb"] if "rgb" in obs else None, tuple(np.round(ego.pose[:2],1))))
    return out
runner.env.step = step
rec = runner.run(specs[(seed, route)])
print(rec.collisions[:1])
rows = []
for t, v, c, img, p in frames:
    im = cv2.resize(img[:, :, ::-1], None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST)
    cv2.putText(im, f"t{t:.1f} v{v:.1f} {c} {p}", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 255, 255), 1)
    rows.append(im)
grid = [np.concatenate(rows[i:i+3] + [np.zeros_like(rows[0])] * (3 - len(rows[i:i+3])), 1) for i in range(0, len(rows), 3)]
cv2.imwrite(sys.argv[5], np.concatenate(grid, 0))
