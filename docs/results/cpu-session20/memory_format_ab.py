"""Training throughput with PyTorch's default layout against channels-last, in one run: ``lbc bench train``'s own
function, the layout switched between calls, twice each, alternating.

    python docs/results/cpu-session20/memory_format_ab.py DATA [BATCHES]
"""

import json
import sys
from pathlib import Path

import torch

from lbc.bench.train_speed import run_train_benchmark
from lbc.profiles import get_profile
from lbc.train import common

data, batches = Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 12
for rep in range(2):
    for fmt in (torch.contiguous_format, torch.channels_last):
        common.TRAIN_MEMORY_FORMAT = fmt
        for record in run_train_benchmark(get_profile("cpu"), data, batches=batches):
            print(json.dumps({"rep": rep, **record}), flush=True)
