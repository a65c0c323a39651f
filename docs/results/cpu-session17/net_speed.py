"""Training-step and forward rates of camera-net variants on random tensors (2 torch threads, batch 32); prints JSON
lines. The variants of session 17: the cpu profile's net, width 32, a 4th up-sampling stage.

    python docs/results/cpu-session17/net_speed.py
"""

from __future__ import annotations

import dataclasses
import json
import time

import torch

from lbc.agents.models import CameraNet
from lbc.profiles import get_profile


def rates(cfg, height_px: int, width_px: int, steps: int = 8, batch: int = 32) -> dict:
    net = CameraNet(cfg)
    opt = torch.optim.Adam(net.parameters(), 1e-4)
    x, speed = torch.rand(batch, 3, height_px, width_px), torch.rand(batch)
    for i in range(steps + 2):  # 2 warm-up steps
        if i == 2:
            start = time.perf_counter()
        loss = net(x, speed).abs().mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    train = batch * steps / (time.perf_counter() - start)
    net.eval()
    with torch.no_grad():
        start = time.perf_counter()
        for _ in range(steps):
            net(x, speed)
    forward = batch * steps / (time.perf_counter() - start)
    return {"train_samples_per_s": round(train, 1), "forward_samples_per_s": round(forward, 1),
            "parameters_m": round(sum(p.numel() for p in net.parameters()) / 1e6, 2)}


def main() -> None:
    torch.set_num_threads(2)
    profile = get_profile("cpu")
    h, w = profile.camera.height_px, profile.camera.width_px
    base = profile.camera_net
    for name, cfg in (("cpu profile (width 16, 3 up-sampling stages)", base),
                      ("width 32", dataclasses.replace(base, width=32)),
                      ("4 up-sampling stages (64, 64, 32, 16)", dataclasses.replace(base, up_channels=(64, 64, 32, 16)))):
        print(json.dumps({"net": name, "input": f"{w}x{h}", **rates(cfg, h, w)}), flush=True)


if __name__ == "__main__":
    main()
