import numpy as np

from lbc.data.dataset import FUTURE_FRAMES, STANDSTILL_KEEP_EVERY, FrameIndex
from lbc.data.episodes import Episode, EpisodeWriter


def _episode(tmp_path, speeds_mps):
    """An episode driving along x with the given speed profile (0.1 s steps)."""
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert", "rgb_shape": [8, 8, 3]})
    x = 0.0
    for t, v in enumerate(speeds_mps):
        w.add(pose=(x, 0.0, 0.0), speed_mps=v, command=4, control=(0.0, 0.0, 0.0), time_s=t * 0.1,
              bev=np.zeros((7, 320, 320), np.uint8), rgb=np.zeros((8, 8, 3), np.uint8))
        x += v * 0.1
    return Episode(w.finish({"end": "timeout"}))


def test_long_waits_are_thinned_and_departures_kept(tmp_path):
    speeds = [5.0] * 60 + [0.0] * 100 + [2.0] * 60  # drive, wait 10 s, drive on
    ep = _episode(tmp_path, speeds)
    all_frames = FrameIndex([ep], need_future=False).pairs[:, 1]
    assert len(all_frames) == len(speeds)  # nothing thinned without targets (DAgger, benchmarks)
    kept = set(FrameIndex([ep], need_future=True).pairs[:, 1].tolist())
    assert set(range(60)) <= kept  # driving
    waiting = [t for t in range(60, 160 - FUTURE_FRAMES)]  # still standing 2.5 s later
    assert {t for t in waiting if t in kept} == {t for t in waiting if t % STANDSTILL_KEEP_EVERY == 0}
    assert set(range(160 - FUTURE_FRAMES + 1, 160)) <= kept  # about to set off: every frame
    assert max(kept) == len(speeds) - FUTURE_FRAMES - 1
