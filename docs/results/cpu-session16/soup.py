"""Average the weights of camera checkpoints of one DAgger run (a 'model soup' / SWA-style mean).

python docs/results/cpu-session16/soup.py OUT.pt CKPT [CKPT ...]
Float tensors are averaged; integer ones (BatchNorm's batch counters) are taken from the first checkpoint. The
other fields (net config, BEV config, history) are the first checkpoint's; ``soup_of`` lists the inputs.
"""
import sys
from pathlib import Path

import torch

from lbc.train.common import load_checkpoint, save_checkpoint


def main() -> None:
    out, paths = Path(sys.argv[1]), [Path(p) for p in sys.argv[2:]]
    ckpts = [load_checkpoint(p, kind="camera") for p in paths]
    soup = dict(ckpts[0])
    soup["model"] = {
        key: (torch.stack([c["model"][key] for c in ckpts]).mean(0) if value.is_floating_point() else value)
        for key, value in ckpts[0]["model"].items()
    }
    soup["soup_of"] = [str(p) for p in paths]
    save_checkpoint(out, soup)
    print(f"{out}: mean of {len(paths)} checkpoints")


if __name__ == "__main__":
    main()
