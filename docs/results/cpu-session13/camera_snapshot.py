"""The camera student's RGB input at time T_S of a benchmark episode, 4x enlarged, to /tmp/snap/rgb_SEED_ROUTE.png.

    python docs/results/cpu-session13/camera_snapshot.py CHECKPOINT SEED ROUTE_ID T_S
"""
import sys, cv2
from pathlib import Path
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan, prepare_folder
ckpt, seed, route_id, t_at = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=ckpt, tasks="regular",
                      weathers="train", seeds=seed + 1, weather_mode="cycle", max_steps=int(t_at * 10) + 2)
out = Path("/tmp/snap"); out.mkdir(exist_ok=True)
routes, _, _ = prepare_folder(cfg, out / "bench")
spec = [s for s in plan(cfg, routes) if s.seed == seed and s.route_id == route_id][0]
r = EpisodeRunner(cfg)
orig = r.agent.act
def act(obs):
    if abs(r.env.world.time_s - t_at) < 0.05:
        img = obs["rgb"]
        cv2.imwrite(f"/tmp/snap/rgb_{seed}_{route_id}.png", cv2.resize(img[..., ::-1], None, fx=4, fy=4, interpolation=cv2.INTER_NEAREST))
    return orig(obs)
r.agent.act = act
r.run(spec)
