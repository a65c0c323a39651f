"""World speed (steps/s per traffic level x sensor set, beside raw libsumo); prints JSON.

    python bench/world_speed.py [--traffic dense] [--sensors none both] [--camera 192x96]

The same as ``lbc bench world --json``.
"""

import sys

from lbc.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", "world", "--json", *sys.argv[1:]]))
