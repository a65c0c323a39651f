"""Probe: does the camera student go where its teacher goes? On the held-out expert episodes (long waits
thinned), the commanded branch of teacher (BEV) and student (camera), "go" = controller target speed > 2 m/s,
split by standing (< 0.3 m/s) / moving and by command.
Usage: python docs/results/cpu-session4/student_stop_go.py CAMERA_CKPT PRIVILEGED_CKPT DATA_DIR
"""
import sys, numpy as np, torch
from pathlib import Path
from lbc.data.dataset import DrivingFrames, load_episodes, split_by_episode
from lbc.train.common import load_checkpoint, net_from_checkpoint
from lbc.agents.projection import crop_norm_to_ego, GroundProjection
from lbc.agents.models import select_branch
from lbc.agents.control import target_speed_mps
torch.set_num_threads(1)
cam, prof = net_from_checkpoint(load_checkpoint(Path(sys.argv[1]), "camera")); cam.eval()
pv, _ = net_from_checkpoint(load_checkpoint(Path(sys.argv[2]), "privileged")); pv.eval()
proj = GroundProjection(prof.camera)
eps = load_episodes(Path(sys.argv[3]), prof, need_future=False)
tr, va = split_by_episode(eps, prof.distill.val_fraction, 0)
ds = DrivingFrames(va, prof, bev=True, rgb=True, need_future=False, thin_waits=True)
rows = []
with torch.no_grad():
    for a in range(0, len(ds), 64):
        items = [ds[i] for i in range(a, min(a + 64, len(ds)))]
        b = {k: torch.stack([it[k] for it in items]) for k in items[0]}
        t = crop_norm_to_ego(select_branch(pv(b["bev"], b["speed"]), b["command"])).numpy()
        s = proj.image_norm_to_ego(select_branch(cam(b["rgb"], b["speed"]), b["command"])).numpy()
        for j in range(len(items)):
            rows.append((int(b["command"][j]), float(b["speed"][j]), target_speed_mps(t[j]), target_speed_mps(s[j])))
r = np.array(rows)
for name, m in [("standing", r[:, 1] < 0.3), ("moving", r[:, 1] >= 0.3)]:
    for cmd in (1, 2, 3, 4):
        mm = m & (r[:, 0] == cmd)
        if mm.sum() < 5: continue
        tgo, sgo = r[mm, 2] > 2.0, r[mm, 3] > 2.0
        print(name, "cmd", cmd, "n", int(mm.sum()), "teacher go %.2f" % tgo.mean(), "student go %.2f" % sgo.mean(),
              "agree %.2f" % (tgo == sgo).mean(), "student go | teacher go %.2f" % (sgo[tgo].mean() if tgo.any() else float('nan')))
