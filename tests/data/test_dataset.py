import numpy as np
import pytest

from lbc.data.dataset import (FUTURE_FRAMES, STANDSTILL_KEEP_EVERY, DrivingFrames, FrameIndex, flagged_frame_weights,
                              junction_frames)
from lbc.data.episodes import Episode, EpisodeWriter
from lbc.errors import LbcError
from lbc.profiles import PROFILES


def _episode(tmp_path, speeds_mps, commands=None):
    """An episode driving along x with the given speed profile (0.1 s steps) and commands (default FOLLOW), its
    BEVs empty."""
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert", "rgb_shape": [8, 8, 3]})
    x = 0.0
    for t, v in enumerate(speeds_mps):
        w.add(pose=(x, 0.0, 0.0), speed_mps=v, command=4 if commands is None else commands[t], control=(0.0, 0.0, 0.0), time_s=t * 0.1,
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
    # distillation: no targets needed, the waits thinned alike
    assert FrameIndex([ep], need_future=False, thin_waits=True).pairs[:, 1].tolist() == sorted(kept)


def test_junction_frames_are_moving_frames_with_a_junction_command(tmp_path):
    from lbc.profiles import PROFILES

    speeds = [5.0] * 40 + [0.0] * 40 + [4.0] * 60  # approach, wait at the line, turn
    commands = [4] * 30 + [1] * 90 + [4] * 20  # LEFT from 3 s before the wait to 2 s before the end
    ep = _episode(tmp_path, speeds, commands)
    ds = DrivingFrames([ep], PROFILES["smoke"], bev=False, rgb=False, need_future=True)
    flags = junction_frames(ds)
    frames = ds.index.pairs[:, 1]
    expect = np.array([commands[t] != 4 and speeds[t] > 0.5 for t in frames])
    assert np.array_equal(flags, expect)
    assert flags.any() and not flags.all()


def test_flagged_frame_weights_weight_the_junction_frames_and_are_uniform_by_default(tmp_path):
    import dataclasses

    import pytest

    from lbc.errors import LbcError
    from lbc.profiles import PROFILES, TrainConfig

    speeds = [5.0] * 40 + [0.0] * 30 + [5.0] * 40 + [4.0] * 50
    commands = [4] * 30 + [3] * 70 + [4] * 20 + [2] * 40
    ds = DrivingFrames([_episode(tmp_path, speeds, commands)], PROFILES["smoke"], bev=False, rgb=False,
                       need_future=True)
    assert flagged_frame_weights(ds, TrainConfig()) is None  # the paper's uniform draws
    weights = flagged_frame_weights(ds, TrainConfig(junction_weight=2.0))
    np.testing.assert_array_equal(weights, np.where(junction_frames(ds), 2.0, 1.0))
    assert {1.0, 2.0} == set(weights.tolist())
    with pytest.raises(LbcError, match="junction_weight must be positive"):
        flagged_frame_weights(ds, dataclasses.replace(TrainConfig(), junction_weight=0.0))


def test_the_bev_augmentation_moves_the_targets_within_its_range_and_refuses_a_negative_one(tmp_path):
    ep = _episode(tmp_path, [5.0] * 40)
    profile = PROFILES["smoke"]
    plain = DrivingFrames([ep], profile, bev=True, rgb=False, need_future=True)[0]["target_ego"].numpy()
    for rotation_deg, shift_m in ((5.0, 1.0), (10.0, 2.0)):
        ds = DrivingFrames([ep], profile, bev=True, rgb=False, need_future=True, augment_bev=True,
                           bev_augment_range=(rotation_deg, shift_m))
        moved = np.array([ds[i]["target_ego"].numpy() for i in range(len(ds))])
        # the first waypoint of a car driving straight along x moves by the draw's shift and rotation alone
        gap_m = np.abs(moved[:, 0, 1] - plain[0, 1])
        assert gap_m.max() <= shift_m + plain[0, 0] * np.sin(np.radians(rotation_deg)) + 1e-4
        assert gap_m.max() > 0.5 * shift_m
    with pytest.raises(LbcError, match="augment_rotation_deg"):
        DrivingFrames([ep], profile, bev=True, rgb=False, need_future=True, augment_bev=True,
                      bev_augment_range=(-1.0, 1.0))
