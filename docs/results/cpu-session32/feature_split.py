"""Session 32: on the expert validation episodes (the camera stages' own split), a camera checkpoint's waypoint L1 to the
teacher (crop-normalised, all branches, own views) and, for a checkpoint with a feature head, its feature term (the mean
squared error to the feature target its stage's config.json names, over the targets' mean square on the same frames) and
the head's R^2:

    PYTHONPATH=. .venv/bin/python docs/results/cpu-session32/feature_split.py DATA TEACHER CKPT [CKPT ...]
"""
import dataclasses, json, sys
from pathlib import Path
import torch
from lbc.agents.projection import GroundProjection, ego_to_crop_norm
from lbc.data.dataset import DrivingFrames, load_episodes, split_by_episode
from lbc.train.common import load_checkpoint, make_loader, epoch_batches, net_from_checkpoint
from lbc.train.distill import load_teacher
from lbc.train.losses import waypoint_l1
from lbc.train.teacher_labels import feature_targets

data, teacher_path, ckpts = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3:]
out = {"command": " ".join(sys.argv), "checkpoints": {}}
for ckpt in ckpts:
    net, profile = net_from_checkpoint(load_checkpoint(Path(ckpt), "camera"))
    target_kind = json.loads((Path(ckpt).parent / "config.json").read_text())["profile"]["distill"].get(
        "feature_target", "teacher")
    profile = dataclasses.replace(profile, distill=dataclasses.replace(profile.distill, feature_target=target_kind))
    teacher = load_teacher(teacher_path, profile, torch.device("cpu")).to(memory_format=torch.contiguous_format)
    _, val_eps = split_by_episode(load_episodes(data, profile), profile.distill.val_fraction, 0)
    ds = DrivingFrames(val_eps, profile, bev=True, rgb=True, need_future=False, thin_waits=True)
    proj = GroundProjection.for_net(profile.camera, profile.camera_net)
    l1 = sq_err = sq_t = sum_t = 0.0
    n = 0
    feats_t = []
    with torch.no_grad():
        for batch in make_loader(ds, epoch_batches(len(ds), 64, 0, 0), 0):
            pred, f_s = net.forward_with_features(batch["rgb"], batch["speed"])
            target, f_t = teacher.forward_with_features(batch["bev"], batch["speed"])
            f_t = feature_targets(profile, batch["bev"], f_t)
            l1 += float(waypoint_l1(ego_to_crop_norm(proj.image_norm_to_ego(pred)), target).sum())
            if net.feature_head is not None:
                sq_err += float((f_s - f_t).pow(2).sum())
            sq_t += float(f_t.pow(2).sum())
            feats_t.append(f_t)
            n += len(pred)
    f_all = torch.cat(feats_t)
    var_total = float((f_all - f_all.mean(0)).pow(2).sum())
    row = {"frames": n, "waypoint_l1": round(l1 / n, 5)}
    if net.feature_head is not None:
        row.update(feature_target=target_kind, feature_term=round(sq_err / sq_t, 4), feature_r2=round(1 - sq_err / var_total, 4))
    out["checkpoints"][ckpt] = row
    print(ckpt, row, flush=True)
print(json.dumps(out, indent=1))
