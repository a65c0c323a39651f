"""A camera checkpoint whose weights (and batch-norm statistics) are the uniform average of several checkpoints of
one net trained from the same init (a "model soup"); the first checkpoint's other fields are kept. Usage:
python weight_soup.py OUT.pt CKPT.pt CKPT.pt [...]"""

from __future__ import annotations

import sys

import torch

out, paths = sys.argv[1], sys.argv[2:]
payloads = [torch.load(p, weights_only=False, map_location="cpu") for p in paths]
if len({str(p["net"]) for p in payloads}) != 1:
    sys.exit("weight_soup.py: the checkpoints hold different nets; average only one net's trainings")
soup = dict(payloads[0])
soup["model"] = {k: (torch.stack([p["model"][k].float() for p in payloads]).mean(0).to(v.dtype)
                     if v.is_floating_point() else v)  # integer buffers (batches tracked) kept from the first
                 for k, v in payloads[0]["model"].items()}
soup["soup_of"] = list(paths)
torch.save(soup, out)
print(f"{out}: the mean of {len(paths)} checkpoints")
