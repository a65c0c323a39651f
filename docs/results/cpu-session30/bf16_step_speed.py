"""One optimisation step of the cpu profile's camera net (batch 32, random input, no loader), float32 against
bfloat16 autocast, at 192x96 and 256x128; prints samples/s. Usage: python bf16_step_speed.py"""
import time

import torch
from lbc.profiles import get_profile
from lbc.train.common import build_net, to_train_layout
p = get_profile("cpu")
torch.set_num_threads(2)
res = {}
for (w, h) in [(192, 96), (256, 128)]:
    for mode in ["fp32", "bf16"]:
        net = to_train_layout(build_net("camera", p))
        opt = torch.optim.Adam(net.parameters(), 1e-4)
        x = torch.randn(32, 3, h, w).contiguous(memory_format=torch.channels_last)
        s = torch.rand(32)
        cmd = torch.randint(0, 4, (32,))
        def step():
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=(mode == "bf16")):
                out = net(x, s)
                out = out[0] if isinstance(out, tuple) else out
                loss = out.float().abs().mean()
            opt.zero_grad(); loss.backward(); opt.step()
        for _ in range(3): step()
        t = time.perf_counter(); n = 10
        for _ in range(n): step()
        res[f"{w}x{h}_{mode}"] = round(32 * n / (time.perf_counter() - t), 1)
print(res)
