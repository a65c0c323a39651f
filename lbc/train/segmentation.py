"""The camera stages' auxiliary segmentation (``TrainConfig.seg_weight``): a training-only head on the camera net's
decoder features predicts each image's semantic classes (``lbc.sensors.camera_labels``, recorded by ``lbc collect``
with ``collect.seg_labels``). The driving net and its forward pass stay as they are; the head's weights ride along
in the stage's checkpoint (``SEG_HEAD_KEY``) for the next stage to start from."""

from __future__ import annotations

from typing import Any

import torch
import torch.nn as nn
import torch.nn.functional as F

from lbc.agents.models import WaypointNet
from lbc.errors import LbcError
from lbc.sensors.camera_labels import SEG_CLASSES

SEG_HEAD_KEY = "seg_head"


class WithSegmentation(nn.Module):
    """A camera net and a segmentation head (batch norm, 1x1 convolution) on its decoder's features: ``forward``
    returns (all branches' waypoints (B, C, K, 2), class logits (B, N, H / 4, W / 4))."""

    def __init__(self, net: WaypointNet, classes: int = len(SEG_CLASSES)):
        super().__init__()
        self.net = net
        self.head = nn.Sequential(nn.BatchNorm2d(net.decoder_channels), nn.Conv2d(net.decoder_channels, classes, 1))

    def forward(self, x: torch.Tensor, speed_mps: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        decoded = self.net.decode(x, speed_mps)
        return self.net.branches(decoded), self.head(decoded)


def with_segmentation(net: WaypointNet, seg_weight: float, init: dict[str, Any] | None = None) -> nn.Module:
    """What a camera stage trains: ``net`` itself when ``seg_weight`` is 0, else ``net`` with a segmentation head,
    the head started from that of ``init`` (the previous stage's checkpoint, as ``load_init`` returns it) when it
    has one."""
    if seg_weight < 0.0:
        raise LbcError(f"seg_weight must be >= 0 (0: no segmentation loss), got {seg_weight}")
    if seg_weight == 0.0:
        return net
    trained = WithSegmentation(net).to(next(net.parameters()).device)
    if init is not None and (state := init.get(SEG_HEAD_KEY)) is not None:
        trained.head.load_state_dict(state)
    return trained


def seg_head_state(trained: nn.Module) -> dict:
    """The checkpoint entry of a trained module's segmentation head (empty without one)."""
    if not isinstance(trained, WithSegmentation):
        return {}
    return {SEG_HEAD_KEY: {k: v.detach().cpu() for k, v in trained.head.state_dict().items()}}


def segmentation_loss(logits: torch.Tensor, classes: torch.Tensor) -> torch.Tensor:
    """Cross-entropy per sample (B,) of class logits (B, N, h, w) against the images' classes (B, H, W), taken at
    the logits' resolution (nearest pixel)."""
    target = F.interpolate(classes[:, None].float(), size=logits.shape[-2:], mode="nearest")[:, 0].long()
    return F.cross_entropy(logits.float(), target, reduction="none").mean(dim=(1, 2))
