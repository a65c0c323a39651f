"""Training throughput per stage and loader frames/s on a collected dataset; prints JSON.

    python bench/train_speed.py --profile cpu --data runs/cpu/data

The same as ``lbc bench train --json``.
"""

import sys

from lbc.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", "train", "--json", *sys.argv[1:]]))
