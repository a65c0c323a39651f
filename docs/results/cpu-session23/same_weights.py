"""Whether two checkpoints hold the same weights: per tensor, bit for bit, else the largest absolute difference.
Usage: python same_weights.py A.pt B.pt"""
import sys

import torch

a, b = (torch.load(p, map_location="cpu", weights_only=False)["model"] for p in sys.argv[1:3])
diff = {k: float((a[k].double() - b[k].double()).abs().max()) for k in a if not torch.equal(a[k], b[k])}
print(f"{len(a) - len(diff)} of {len(a)} tensors bit-identical" + (f"; largest difference {max(diff.values()):.3g} "
      f"({max(diff, key=diff.get)})" if diff else ""))
