"""A brake head for a trained camera student whose weights stay as they are (an analysis of the head's effect on the
closed loop, not a recipe stage): the head (lbc.agents.models.BrakeHead) alone is fitted, on the student's frozen
backbone features (batch norm in eval mode), to the teacher's stop labels of all four branches (lbc.train.distill:
brake_loss) on the expert frames of the stage's training split, with the camera stages' side views (share 0.5),
image augmentation and speed dropout (0.25). Writes a camera checkpoint with the student's own weights plus the head.
Usage: python fit_brake_head.py STUDENT_CKPT DATA TEACHER_CKPT LABELS_NPZ OUT_CKPT [--epochs N]"""
import argparse
import dataclasses
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader

from lbc.agents.models import CameraNet
from lbc.data.dataset import DrivingFrames, load_episodes, split_by_episode
from lbc.train.common import load_checkpoint, net_from_checkpoint, save_checkpoint, seed_everything
from lbc.train.distill import CameraLoss, brake_loss, load_teacher
from lbc.train.teacher_labels import label_frames, labels_key, load_labels


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("student", "data", "teacher", "labels", "out"):
        ap.add_argument(name, type=Path)
    ap.add_argument("--epochs", type=int, default=2)
    args = ap.parse_args()
    seed_everything(0)
    torch.set_num_threads(2)
    payload = load_checkpoint(args.student, "camera")
    plain, profile = net_from_checkpoint(payload)
    profile = dataclasses.replace(profile, camera_net=dataclasses.replace(plain.cfg, brake_head=True))
    net = CameraNet(profile.camera_net)
    missing, unexpected = net.load_state_dict(payload["model"], strict=False)
    assert all(k.startswith("brake_head.") for k in missing) and not unexpected
    net.eval()
    for name, p in net.named_parameters():
        p.requires_grad_(name.startswith("brake_head."))
    train, _ = split_by_episode(load_episodes(args.data, profile), profile.distill.val_fraction, 0)
    ds = DrivingFrames(train, profile, bev=False, rgb=True, need_future=False, augment_rgb=True, seed=0,
                       thin_waits=True, side_view_share=profile.distill.side_view_share)
    teacher = load_teacher(args.teacher, profile, torch.device("cpu"))
    known = load_labels(args.labels, labels_key(args.teacher, args.data, profile))
    ds.teacher_labels, computed = label_frames(teacher, train, ds.index.pairs, profile, side_views=True, known=known,
                                               workers=0, progress=False)
    print(f"{len(ds)} samples, {computed} views labelled afresh")
    dropout = CameraLoss(profile, None, "all", profile.distill.speed_dropout)
    opt = torch.optim.Adam(net.brake_head.parameters(), lr=1e-3)
    loader = DataLoader(ds, batch_size=64, shuffle=True, num_workers=1, generator=torch.Generator().manual_seed(0))
    for epoch in range(args.epochs):
        losses = []
        for batch in loader:
            with torch.no_grad():
                features = net.backbone(net.prepare(batch["rgb"]))
            logits = net.brake_head(features, net.net_speed(dropout.student_speed(batch["speed"], train=True)))
            loss = brake_loss(logits, batch["teacher"]).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(loss.item())
        print(f"epoch {epoch + 1}: mean BCE {np.mean(losses):.4f}")
    out = {**payload, "net": dataclasses.asdict(net.cfg),
           "model": {k: v.detach().cpu() for k, v in net.state_dict().items()},
           "brake_head_fit": {"student": str(args.student), "epochs": args.epochs, "samples": len(ds)}}
    save_checkpoint(args.out, out)


if __name__ == "__main__":
    main()
