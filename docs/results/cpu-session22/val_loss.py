"""Validation L1 of a privileged checkpoint on the held-out episodes of a training seed (as `lbc train privileged`
splits them). Usage: python val_loss.py DATA SEED CHECKPOINT..."""

import sys
from pathlib import Path

from lbc.data.dataset import DrivingFrames, load_episodes, split_by_episode
from lbc.profiles import get_profile
from lbc.train.common import load_checkpoint, net_from_checkpoint
from lbc.train.privileged import mean_loss, privileged_loss

profile = get_profile("cpu")
data, seed = Path(sys.argv[1]), int(sys.argv[2])
_, val_eps = split_by_episode(load_episodes(data, profile), profile.privileged.val_fraction, seed)
val_ds = DrivingFrames(val_eps, profile, bev=True, rgb=False, need_future=True)
for path in sys.argv[3:]:
    net, _ = net_from_checkpoint(load_checkpoint(Path(path), "privileged"))
    print(path, round(mean_loss(net, lambda b: privileged_loss(net, b), val_ds, 32), 5))
