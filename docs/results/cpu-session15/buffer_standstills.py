"""Whether a DAgger buffer holds the student's stalls: at up to N sampled standstill frames per episode (the car stands
and has not moved 2.5 s later), does the teacher (privileged net on the frame's BEV, speed 0) send the car on (its
last waypoint more than 4 m ahead) or keep it standing, and what does the student (camera net, speed 0) say.

    python docs/results/cpu-session15/buffer_standstills.py BUFFER N TEACHER STUDENT
"""
import sys, numpy as np, torch
from pathlib import Path
from lbc.profiles import get_profile
from lbc.data.dataset import load_episodes, standing_still, bev_input, rgb_input, FUTURE_FRAMES
from lbc.agents.learned import load_learned_agent
torch.set_num_threads(1)
profile = get_profile("cpu")
eps = load_episodes(Path(sys.argv[1]), profile, need_future=False)
teacher = load_learned_agent("privileged", Path(sys.argv[3]))
student = load_learned_agent("camera", Path(sys.argv[4]))
from lbc.agents.projection import crop_norm_to_ego
rng = np.random.default_rng(0)
rows = []
for ep in eps:
    frames = np.arange(max(len(ep) - FUTURE_FRAMES, 0))
    still = frames[standing_still(ep, frames)]
    for t in rng.choice(still, min(len(still), int(sys.argv[2])), replace=False) if len(still) else []:
        cmd = int(ep["command"][t])
        tw = crop_norm_to_ego(teacher.predict_all(bev_input(ep.bev(t), profile), 0.0)[cmd - 1]).numpy()
        sb = student.predict_all(rgb_input(ep.rgb(t)), 0.0)[cmd - 1]
        sw = student.projection.image_norm_to_ego(sb).numpy()
        rows.append((ep.path.name, len(still), tw[-1, 0], sw[-1, 0]))
import collections
by = collections.defaultdict(list)
for r in rows: by[r[0]].append(r)
tg = sg = n = 0
for name, rs in by.items():
    t_go = np.mean([r[2] > 4 for r in rs]); s_go = np.mean([r[3] > 4 for r in rs])
    print(f"{name} still={rs[0][1]} sampled={len(rs)} teacher_go={t_go:.2f} student_go={s_go:.2f}")
    tg += sum(r[2] > 4 for r in rs); sg += sum(r[3] > 4 for r in rs); n += len(rs)
print(f"all: sampled {n}, teacher says go {tg/n:.2f}, student says go {sg/n:.2f}, both stop {np.mean([(r[2]<=4)&(r[3]<=4) for r in rows]):.2f}, teacher go & student stop {np.mean([(r[2]>4)&(r[3]<=4) for r in rows]):.2f}")
