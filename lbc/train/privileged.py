"""Stage 1, ``lbc train privileged``: behaviour cloning of the expert from the BEV.

L1 between the taken command's branch and the expert's future positions (BEV-crop frame),
with a random rotation and lateral shift (``TrainConfig.augment_rotation_deg`` / ``augment_shift_m``; the paper's
+-5 deg and +-5 px by default) applied to map and targets alike.
"""

from __future__ import annotations

from pathlib import Path

import torch

from lbc.agents.checkpoints import build_net, model_payload
from lbc.agents.models import select_branch
from lbc.agents.projection import ego_to_crop_norm
from lbc.data.dataset import DrivingFrames, flagged_frame_weights, load_episodes, split_by_episode
from lbc.profiles import Profile
from lbc.train.common import (epoch_batches, fit, make_loader, pick_device, prepare_out, save_on_main, seed_everything,
                              tensorboard, to_device)
from lbc.train.losses import waypoint_l1


def privileged_loss(net: torch.nn.Module, batch: dict) -> torch.Tensor:
    """Per-sample L1 of the taken branch against the expert's future positions."""
    pred = select_branch(net(batch["bev"], batch["speed"]), batch["command"])
    return waypoint_l1(pred, ego_to_crop_norm(batch["target_ego"]))


@torch.no_grad()
def mean_loss(net: torch.nn.Module, loss_fn, ds, batch_size: int) -> float:
    """Mean per-sample loss over a dataset (eval mode)."""
    net.eval()
    device = next(net.parameters()).device
    total, n = 0.0, 0
    for batch in make_loader(ds, epoch_batches(len(ds), batch_size, 0, 0), 0):
        loss = loss_fn(to_device(batch, device))
        total += float(loss.sum())
        n += len(loss)
    net.train()
    return total / max(n, 1)


def train_privileged(profile: Profile, data: Path, out: Path, seed: int = 0, workers: int = 1,
                     progress: bool = True) -> dict:
    """Train (or resume) the privileged agent; writes ``out/model.pt`` and ``out/config.json``."""
    cfg = profile.privileged
    config = {"stage": "privileged", "profile": profile.to_dict(), "data": str(data), "seed": seed}
    resume = prepare_out(out, config)
    seed_everything(seed)
    episodes = load_episodes(data, profile)
    train_eps, val_eps = split_by_episode(episodes, cfg.val_fraction, seed)
    train_ds = DrivingFrames(train_eps, profile, bev=True, rgb=False, need_future=True, augment_bev=True, seed=seed,
                            bev_augment_range=cfg.bev_augment_range)
    val_ds = DrivingFrames(val_eps, profile, bev=True, rgb=False, need_future=True)
    net = build_net("privileged", profile).to(pick_device())
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr)
    log = tensorboard(out)

    def publish(val_loss: float, step: int) -> None:
        save_on_main(Path(out) / "model.pt", model_payload("privileged", profile, net, "privileged",
                                                           {"val_loss": val_loss, "step": step}))

    result = fit(net, opt, train_ds, cfg, weights=flagged_frame_weights(train_ds, cfg), seed=seed, workers=workers,
                 progress=progress, desc="privileged",
                 sample_loss=lambda model, batch, step: privileged_loss(model, batch),
                 validate=lambda: mean_loss(net, lambda b: privileged_loss(net, b), val_ds, cfg.batch_size),
                 publish=publish, log=log, state_path=Path(out) / "last.pt", resume=resume)
    log.close()
    return {"stage": "privileged", **result, "checkpoint": str(Path(out) / "model.pt")}
