import numpy as np
import pytest

from lbc.data.dataset import (FUTURE_FRAMES, PATH_AHEAD_M, PATH_HALF_WIDTH_M, STANDSTILL_KEEP_EVERY, DrivingFrames,
                              FrameIndex, flagged_frame_weights, junction_frames, path_ahead, pedestrian_frames,
                              pedestrian_on_path, slowing_frames, straight_frames)
from lbc.data.episodes import Episode, EpisodeWriter
from lbc.errors import LbcError
from lbc.profiles import PROFILES
from lbc.sensors.bev import BEV_CHANNELS, ego_to_bev_pixel


def _episode(tmp_path, speeds_mps, commands=None, bev_at=None):
    """An episode driving along x with the given speed profile (0.1 s steps) and commands (default FOLLOW);
    ``bev_at(t, x)`` gives frame t's BEV (default: empty)."""
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert", "rgb_shape": [8, 8, 3]})
    x = 0.0
    for t, v in enumerate(speeds_mps):
        w.add(pose=(x, 0.0, 0.0), speed_mps=v, command=4 if commands is None else commands[t], control=(0.0, 0.0, 0.0), time_s=t * 0.1,
              bev=np.zeros((7, 320, 320), np.uint8) if bev_at is None else bev_at(t, x), rgb=np.zeros((8, 8, 3), np.uint8))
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


def test_straight_frames_are_moving_frames_with_the_straight_command(tmp_path):
    from lbc.profiles import PROFILES

    speeds = [5.0] * 40 + [0.0] * 30 + [5.0] * 40 + [4.0] * 50  # wait at a light, go straight, then turn
    commands = [4] * 30 + [3] * 70 + [4] * 20 + [2] * 40
    ep = _episode(tmp_path, speeds, commands)
    ds = DrivingFrames([ep], PROFILES["smoke"], bev=False, rgb=False, need_future=True)
    flags = straight_frames(ds)
    frames = ds.index.pairs[:, 1]
    assert np.array_equal(flags, np.array([commands[t] == 3 and speeds[t] > 0.5 for t in frames]))
    assert flags.any() and not flags[frames >= 110].any()  # the RIGHT turn is a junction frame, not a straight one
    assert junction_frames(ds)[frames >= 120].all()


def test_flagged_frame_weights_multiply_per_flag_and_are_uniform_by_default(tmp_path):
    import dataclasses

    import pytest

    from lbc.errors import LbcError
    from lbc.profiles import PROFILES, TrainConfig

    speeds = [5.0] * 40 + [0.0] * 30 + [5.0] * 40 + [4.0] * 50
    commands = [4] * 30 + [3] * 70 + [4] * 20 + [2] * 40
    ds = DrivingFrames([_episode(tmp_path, speeds, commands)], PROFILES["smoke"], bev=False, rgb=False,
                       need_future=True)
    assert flagged_frame_weights(ds, TrainConfig()) is None  # the paper's uniform draws
    weights = flagged_frame_weights(ds, TrainConfig(junction_weight=2.0, straight_weight=3.0))
    expect = np.where(straight_frames(ds), 6.0, np.where(junction_frames(ds), 2.0, 1.0))  # STRAIGHT is a junction too
    np.testing.assert_array_equal(weights, expect)
    assert {1.0, 2.0, 6.0} == set(weights.tolist())
    with pytest.raises(LbcError, match="frame weights must be positive"):
        flagged_frame_weights(ds, dataclasses.replace(TrainConfig(), pedestrian_weight=0.0))


def test_slowing_frames_are_the_expert_braking_from_speed(tmp_path):
    from lbc.profiles import PROFILES

    speeds = [6.0] * 50 + list(np.linspace(6.0, 0.0, 30)) + [0.0] * 40 + [3.0] * 60  # brake to a stop, set off
    ep = _episode(tmp_path, speeds)
    ds = DrivingFrames([ep], PROFILES["smoke"], bev=False, rgb=False, need_future=True)
    flags = slowing_frames(ds)
    frames = ds.index.pairs[:, 1]
    expect = np.array([speeds[t] > 1.0 and speeds[t + FUTURE_FRAMES] < 0.5 * speeds[t] for t in frames])
    assert np.array_equal(flags, expect)
    assert flags[frames < 50].any()  # cruising, with the stop within 2.5 s
    assert not flags[frames < 20].any() and not flags[frames >= 120].any()  # cruising far from it; setting off


def _pedestrian_bev(ego_xy_m):
    """An empty BEV with a 2 x 2-pixel pedestrian at ego-frame point ``ego_xy_m``."""
    bev = np.zeros((7, 320, 320), np.uint8)
    col, row = ego_to_bev_pixel(np.array([ego_xy_m]))[0].round().astype(int)
    bev[BEV_CHANNELS.index("pedestrian"), row:row + 2, col:col + 2] = 1
    return bev


def test_path_ahead_is_the_ground_driven_next_however_long_the_wait(tmp_path):
    speeds = [5.0] * 10 + [0.0] * 50 + [5.0] * 60  # 5 m, a 5 s wait, then on
    ep = _episode(tmp_path, speeds)
    path = path_ahead(ep, 5)
    assert np.allclose(path[:, 1], 0.0) and path[0, 0] == 0.0
    assert abs(path[-1, 0] - PATH_AHEAD_M) < 1e-6  # past the wait, to the full length
    assert np.allclose(np.diff(path[:, 0]), 0.5)


def test_pedestrian_on_path_sees_one_ahead_on_the_path_only(tmp_path):
    where = {10: (8.0, 0.5), 20: (8.0, -6.0), 30: (-4.0, 0.0), 40: (PATH_AHEAD_M + 3.0, 0.0),
             50: (6.0, PATH_HALF_WIDTH_M - 0.4)}
    ep = _episode(tmp_path, [4.0] * 120, bev_at=lambda t, x: _pedestrian_bev(where.get(t, (100.0, 100.0))))
    assert np.array_equal(ep.bev_channel(10, BEV_CHANNELS.index("pedestrian")),
                          ep.bev(10)[BEV_CHANNELS.index("pedestrian")])
    seen = {t: pedestrian_on_path(ep, t) for t in where}
    assert seen == {10: True, 20: False, 30: False, 40: False, 50: True}
    assert not pedestrian_on_path(ep, 11)  # nothing drawn


def test_pedestrian_frames_are_moving_frames_with_a_pedestrian_on_the_path(tmp_path):
    from lbc.profiles import PROFILES

    speeds = [4.0] * 40 + [0.0] * 40 + [4.0] * 60
    on_path = set(range(20, 60))  # a pedestrian 6 m ahead from 2 s on, also while the expert waits
    ep = _episode(tmp_path, speeds, bev_at=lambda t, x: _pedestrian_bev((6.0, 0.0) if t in on_path else (100.0, 0.0)))
    ds = DrivingFrames([ep], PROFILES["smoke"], bev=False, rgb=False, need_future=True)
    flags = pedestrian_frames(ds)
    frames = ds.index.pairs[:, 1]
    assert np.array_equal(flags, np.array([t in on_path and speeds[t] > 0.5 for t in frames]))
    assert flags.any() and not flags.all()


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
