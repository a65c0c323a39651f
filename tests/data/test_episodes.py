import numpy as np
import pytest

from lbc.data.episodes import Episode, EpisodeWriter, pack_bev, unpack_bev
from lbc.errors import LbcError
from tests.data.damage import damage_frame


def _frame(rng, t):
    bev = (rng.random((7, 320, 320)) < 0.05).astype(np.uint8)
    yy, xx = np.mgrid[0:64, 0:96]
    rgb = np.stack([xx * 2, yy * 3, (xx + yy + 40 * t) % 255], axis=-1).astype(np.uint8)
    return dict(pose=(t, 2 * t, 0.1), speed_mps=1.5, command=4, control=(0.1, 0.5, 0.0), time_s=t * 0.1, bev=bev,
                rgb=rgb)


def test_bev_packing_is_lossless():
    bev = (np.random.default_rng(0).random((7, 320, 320)) < 0.1).astype(np.uint8)
    assert np.array_equal(unpack_bev(pack_bev(bev), bev.shape), bev)


def test_write_read_round_trip_and_drop_last(tmp_path):
    rng = np.random.default_rng(1)
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert"})
    frames = [_frame(rng, t) for t in range(6)]
    for f in frames:
        w.add(**f)
    w.drop_last(2)
    path = w.finish({"end": "arrived"})
    ep = Episode(path)
    assert len(ep) == 4 and ep.meta["end"] == "arrived"
    assert np.array_equal(ep.bev(3), frames[3]["bev"])
    assert np.abs(ep.rgb(2).astype(int) - frames[2]["rgb"]).mean() < 3  # JPEG, lossy
    assert np.allclose(ep["pose"][3], frames[3]["pose"])
    assert not list(tmp_path.glob(".tmp-*"))


def _three_frame_episode(root, name: str, seed: int):
    rng = np.random.default_rng(seed)
    w = EpisodeWriter(root, name, {})
    for t in range(3):
        w.add(**_frame(rng, t))
    return w.finish()


def test_corrupt_episode_is_one_clear_error(tmp_path):
    path = _three_frame_episode(tmp_path, "ep_00001", 2)
    with open(path / "bev.bin", "r+b") as f:
        f.truncate(10)
    with pytest.raises(LbcError, match="corrupt episode"):
        Episode(path)
    (path / "meta.json").write_text("{not json")
    with pytest.raises(LbcError, match="corrupt episode"):
        Episode(path)


def test_a_damaged_frame_is_one_clear_error_naming_it(tmp_path):
    path = _three_frame_episode(tmp_path, "ep_00002", 3)
    damage_frame(path, "bev.bin", "bev_offsets", 1)
    damage_frame(path, "rgb.bin", "rgb_offsets", 2)
    ep = Episode(path)  # the sizes match: loading succeeds, decoding the damaged frames does not
    assert ep.bev(0).shape == (7, 320, 320) and ep.rgb(1).shape == (64, 96, 3)
    with pytest.raises(LbcError, match="damaged BEV of frame 1 in episode .*ep_00002.*rerun the collection"):
        ep.bev(1)
    with pytest.raises(LbcError, match="damaged BEV of frame 1"):
        ep.bev_channel(1, 0)
    with pytest.raises(LbcError, match="damaged image of frame 2 in episode"):
        ep.rgb(2)


def test_semantic_classes_round_trip_through_drop_and_cut(tmp_path):
    from lbc.data.episodes import cut_episode_files, episode_files, publish_episode_files

    rng = np.random.default_rng(4)
    w = EpisodeWriter(tmp_path, "ep_00003", {})
    segs = [rng.integers(0, 8, (64, 96), dtype=np.uint8) for _ in range(5)]
    for t, seg in enumerate(segs):
        w.add(**_frame(rng, t), seg=seg)
    w.drop_last(1)
    ep = Episode(w.finish())
    assert ep.has_seg and len(ep) == 4
    np.testing.assert_array_equal(ep.seg(3), segs[3])
    cut = cut_episode_files(episode_files(tmp_path, ep.path.name), ep.path.name, 2, {})
    publish_episode_files(tmp_path / "cut", ep.path.name, cut)
    short = Episode(tmp_path / "cut" / ep.path.name)
    assert len(short) == 2 and short.has_seg
    np.testing.assert_array_equal(short.seg(1), segs[1])
    assert not Episode(_three_frame_episode(tmp_path, "ep_00004", 5)).has_seg
