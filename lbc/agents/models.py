"""The two LBC networks (``nn.Module`` only): ResNet backbone, speed fused before three
up-convolutions, one K-heatmap head per command, spatial soft-argmax.

Outputs are normalised coordinates in [-1, 1] of the network's own input image: x along
columns, y along rows (pixel centres at ``(i + 0.5) / n * 2 - 1``).
"""

from __future__ import annotations

from pathlib import Path

import torch
import torch.nn as nn
import torchvision
from torchvision.models.resnet import BasicBlock

from lbc.errors import LbcError
from lbc.profiles import NetConfig

_BLOCKS = {"resnet18": (2, 2, 2, 2), "resnet34": (3, 4, 6, 3)}


class ResNetBackbone(nn.Module):
    """A ResNet-18/34 (torchvision's BasicBlock) with a configurable base width and input channels;
    width 64 is exactly torchvision's network (so ImageNet weights load)."""

    def __init__(self, name: str, width: int, in_channels: int):
        super().__init__()
        if name not in _BLOCKS:
            raise LbcError(f"unknown backbone {name!r}; valid choices: {', '.join(_BLOCKS)}")
        if width == 64:
            net = getattr(torchvision.models, name)(weights=None)
            if in_channels != 3:
                net.conv1 = nn.Conv2d(in_channels, 64, 7, 2, 3, bias=False)
            self.body = nn.Sequential(net.conv1, net.bn1, net.relu, net.maxpool, net.layer1, net.layer2, net.layer3,
                                      net.layer4)
        else:
            layers: list[nn.Module] = [nn.Conv2d(in_channels, width, 7, 2, 3, bias=False), nn.BatchNorm2d(width),
                                       nn.ReLU(inplace=True), nn.MaxPool2d(3, 2, 1)]
            c_in = width
            for stage, n_blocks in enumerate(_BLOCKS[name]):
                c_out = width * 2 ** stage
                for b in range(n_blocks):
                    stride = 2 if (stage > 0 and b == 0) else 1
                    down = None
                    if stride != 1 or c_in != c_out:
                        down = nn.Sequential(nn.Conv2d(c_in, c_out, 1, stride, bias=False), nn.BatchNorm2d(c_out))
                    layers.append(BasicBlock(c_in, c_out, stride, down))
                    c_in = c_out
            self.body = nn.Sequential(*layers)
        self.out_channels = width * 8

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.body(x)


def _upsample_x2(kind: str, c_in: int, c_out: int) -> list[nn.Module]:
    """Doubling of the feature map: the paper's transposed convolution, or resize + convolution."""
    if kind == "transpose":
        return [nn.ConvTranspose2d(c_in, c_out, 3, 2, 1, 1)]
    if kind == "resize":
        return [nn.Upsample(scale_factor=2, mode="bilinear", align_corners=False), nn.Conv2d(c_in, c_out, 3, 1, 1)]
    raise ValueError(f"unknown up-sampling {kind!r} (transpose | resize)")


def spatial_softargmax(heatmaps: torch.Tensor) -> torch.Tensor:
    """(B, K, H, W) logits -> (B, K, 2) expected (x, y) in [-1, 1] (softmax over each map, beta = 1), in float32
    also when the net runs under bfloat16 autocast (``TrainConfig.precision``)."""
    heatmaps = heatmaps.float()
    b, k, h, w = heatmaps.shape
    prob = torch.softmax(heatmaps.reshape(b, k, h * w), dim=-1).reshape(b, k, h, w)
    xs = (torch.arange(w, device=heatmaps.device, dtype=heatmaps.dtype) + 0.5) / w * 2 - 1
    ys = (torch.arange(h, device=heatmaps.device, dtype=heatmaps.dtype) + 0.5) / h * 2 - 1
    x = (prob.sum(2) * xs).sum(-1)
    y = (prob.sum(3) * ys).sum(-1)
    return torch.stack([x, y], dim=-1)


class WaypointNet(nn.Module):
    """Backbone -> concat(speed) -> 3 x (BN, ConvTranspose s2, ReLU) -> per command: BN, 1x1 conv to K
    heatmaps -> soft-argmax. ``forward`` returns all branches (B, C, K, 2)."""

    def __init__(self, cfg: NetConfig):
        super().__init__()
        self.cfg = cfg
        self.backbone = ResNetBackbone(cfg.backbone, cfg.width, cfg.in_channels)
        c = self.backbone.out_channels + cfg.speed_channels
        ups_out = tuple(cfg.up_channels) or (c * 2 // 5, c // 5, c // 10)  # 640 -> 256 -> 128 -> 64 at the paper's size
        if not 3 <= len(ups_out) <= 5:  # the backbone's stride is 32: at most 5 doublings, back to the input's size
            raise LbcError(f"up_channels needs 3 to 5 widths (one per x2 up-sampling stage; the paper has 3), "
                           f"got {tuple(cfg.up_channels)}")
        widths = [c, *ups_out]
        ups: list[nn.Module] = []
        for a, b in zip(widths[:-1], widths[1:]):
            ups += [nn.BatchNorm2d(a), *_upsample_x2(cfg.upsample, a, b), nn.ReLU(inplace=True)]
        self.up = nn.Sequential(*ups)
        self.heads = nn.ModuleList(
            nn.Sequential(nn.BatchNorm2d(widths[-1]), nn.Conv2d(widths[-1], cfg.n_waypoints, 1))
            for _ in range(cfg.n_commands))

    def prepare(self, x: torch.Tensor) -> torch.Tensor:
        """The input as the backbone reads it (as given; the camera net normalises its images)."""
        return x

    @property
    def decoder_channels(self) -> int:
        """Channels of the up-sampled features the heads read (:meth:`decode`)."""
        return self.heads[0][0].num_features

    def decode(self, x: torch.Tensor, speed_mps: torch.Tensor) -> torch.Tensor:
        """The up-sampled features (B, D, H / 4, W / 4 at 3 stages) the command heads read."""
        features = self.backbone(self.prepare(x))
        s = speed_mps.reshape(-1, 1, 1, 1).to(features.dtype)
        s = s.expand(-1, self.cfg.speed_channels, features.shape[2], features.shape[3])
        return self.up(torch.cat([features, s], dim=1))

    def branches(self, decoded: torch.Tensor) -> torch.Tensor:
        """All branches' waypoints (B, C, K, 2) from the features of :meth:`decode`."""
        return torch.stack([spatial_softargmax(head(decoded)) for head in self.heads], dim=1)

    def forward(self, x: torch.Tensor, speed_mps: torch.Tensor) -> torch.Tensor:
        return self.branches(self.decode(x, speed_mps))


def select_branch(all_branches: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
    """(B, C, ...) + commands 1..C -> (B, ...), the commanded branch (e.g. waypoints (B, C, K, 2) -> (B, K, 2))."""
    idx = (command.long() - 1).clamp(0, all_branches.shape[1] - 1)
    return all_branches[torch.arange(len(idx), device=all_branches.device), idx]


class PrivilegedNet(WaypointNet):
    """BEV crop (7 channels) + speed -> waypoints in the crop's normalised pixel frame."""


class CameraNet(WaypointNet):
    """RGB image + speed -> waypoints in the image's normalised pixel frame."""

    IMAGENET_MEAN = (0.485, 0.456, 0.406)
    IMAGENET_STD = (0.229, 0.224, 0.225)

    def __init__(self, cfg: NetConfig, imagenet_weights: Path | None = None):
        super().__init__(cfg)
        mean, std = torch.tensor(self.IMAGENET_MEAN), torch.tensor(self.IMAGENET_STD)
        self.register_buffer("mean", mean.reshape(1, -1, 1, 1), persistent=False)
        self.register_buffer("std", std.reshape(1, -1, 1, 1), persistent=False)
        if imagenet_weights is not None:
            self.load_imagenet(Path(imagenet_weights))

    def load_imagenet(self, path: Path) -> None:
        """Load torchvision ImageNet weights of the same ResNet from a local file (no downloads here)."""
        if not path.is_file():
            raise LbcError(f"ImageNet weights file {str(path)!r} not found; nothing can be downloaded here, "
                           "copy torchvision's resnet .pth file there or train without --imagenet-weights")
        if self.cfg.width != 64:
            raise LbcError(f"ImageNet weights need width 64, this profile's camera net has width {self.cfg.width}")
        try:
            state = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:
            raise LbcError(f"cannot read ImageNet weights {str(path)!r}: {exc}") from None
        names = ["conv1", "bn1", "relu", "maxpool", "layer1", "layer2", "layer3", "layer4"]
        mapped = {}
        for key, value in state.items():
            head = key.split(".", 1)[0]
            if head in names:
                mapped[f"{names.index(head)}.{key.split('.', 1)[1]}"] = value
        missing, unexpected = self.backbone.body.load_state_dict(mapped, strict=False)
        if missing:
            raise LbcError(f"{str(path)!r} is not a torchvision {self.cfg.backbone} state dict "
                           f"({len(missing)} backbone tensors missing)")

    def prepare(self, image: torch.Tensor) -> torch.Tensor:
        """``image``: (B, 3, H, W) float in [0, 1]; normalised as ImageNet's."""
        return (image - self.mean) / self.std
