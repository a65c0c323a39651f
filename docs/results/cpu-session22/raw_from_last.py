"""A stage's own last weights as a checkpoint: model.pt's payload with last.pt's "model" (with
`TrainConfig.average_last_epochs` the published model.pt holds the weights' average, last.pt the net's own).
Usage: python raw_from_last.py STAGE_DIR OUT_MODEL_PT"""

import sys
from pathlib import Path

import torch

from lbc.train.common import save_checkpoint

stage, out = Path(sys.argv[1]), Path(sys.argv[2])
payload = torch.load(stage / "model.pt", map_location="cpu", weights_only=False)
last = torch.load(stage / "last.pt", map_location="cpu", weights_only=False)
payload["model"] = last["model"]
payload["stage"] = payload["stage"] + " (own last weights, from last.pt)"
save_checkpoint(out, payload)
print(out)
