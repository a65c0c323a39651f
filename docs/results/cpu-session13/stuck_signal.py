"""Probe of the camera student's stuck episodes: every 2 s from T_FROM, the ego's next junction on its route, the
signal state of its link there and the distance from the car's front to its stop line (negative: past it).

    python docs/results/cpu-session13/stuck_signal.py CHECKPOINT SEED ROUTE_ID T_FROM
"""
import sys
from pathlib import Path
from lbc.bench.runner import BenchmarkConfig, EpisodeRunner, plan, prepare_folder
ckpt, seed, route_id, t_from = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
cfg = BenchmarkConfig(suite="nocrash", town="town01", agent="camera", checkpoint=ckpt, tasks="regular",
                      weathers="train", seeds=seed + 1, weather_mode="cycle", max_steps=int((t_from + 12) * 10))
out = Path(f"/tmp/stk_{seed}_{route_id}"); out.mkdir(exist_ok=True)
routes, _, _ = prepare_folder(cfg, out / "bench")
spec = [s for s in plan(cfg, routes) if s.seed == seed and s.route_id == route_id][0]
r = EpisodeRunner(cfg)
orig = r.agent.act
def act(obs):
    w = r.env.world
    t = w.time_s
    if t >= t_from and int(round(t * 10)) % 20 == 0:
        s = w.tracker.s_m
        nxt = [j for j in w.route.junctions if j.s_exit_m > s]
        j = nxt[0] if nxt else None
        st = w._signal_states.get(j.tls_id, "") if j and j.tls_id else ""
        light = st[j.link_index] if j and 0 <= j.link_index < len(st) else "-"
        print(f"t={t:.1f} speed={w.speed_mps:.2f} cmd={int(obs['command'])} next_junction={j.node_id if j else None} "
              f"front_to_stop_line={j.s_entry_m - s - 0.5 * w.cfg.vehicle.length_m if j else float('nan'):.1f} m tls={j.tls_id if j else ''} light={light}")
    return orig(obs)
r.agent.act = act
rec = r.run(spec)
print(rec.failure, rec.time_s)
