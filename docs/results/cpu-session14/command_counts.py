"""Moving frames and junction passages per command in expert datasets (a passage = a run of LEFT, RIGHT or
STRAIGHT frames; moving = faster than lbc.data.dataset.MOVING_MPS).

    python docs/results/cpu-session14/command_counts.py DATA_DIR [DATA_DIR ...]
"""
import sys
from collections import Counter

import numpy as np

from lbc.data.dataset import MOVING_MPS, load_episodes
from lbc.profiles import get_profile
from lbc.sim.routes import Command

for folder in sys.argv[1:]:
    moving, passages = Counter(), Counter()
    episodes = load_episodes(folder, get_profile("cpu"), need_future=False)
    for ep in episodes:
        command, speed = np.asarray(ep["command"]).ravel(), np.asarray(ep["speed_mps"]).ravel()
        for c in Command:
            moving[c.name] += int(((command == int(c)) & (speed > MOVING_MPS)).sum())
        starts = np.flatnonzero(np.diff(command, prepend=-1) != 0)
        passages.update(Command(int(c)).name for c in command[starts] if c != int(Command.FOLLOW))
    print(f"{folder}: {len(episodes)} episodes, {sum(len(e) for e in episodes)} frames; moving frames {dict(moving)}; "
          f"passages {dict(passages)}")
