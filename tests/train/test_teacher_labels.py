"""The teacher's labels computed once per frame and view equal what it says on each draw's own BEV."""

import numpy as np
import pytest
import torch

from lbc.agents.checkpoints import build_net
from lbc.data.collect import collect
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.profiles import get_profile
from lbc.train.common import to_train_layout
from lbc.train.teacher_labels import (LABELS_FILE, OWN_VIEW, SIDE_VIEW, label_frames, labels_key, load_labels,
                                      save_labels)

SMOKE = get_profile("smoke")


@pytest.fixture(scope="module")
def frames(tmp_path_factory):
    root = tmp_path_factory.mktemp("labels")
    collect(root / "data", SMOKE, episodes=1, progress=False)
    torch.manual_seed(0)
    teacher = to_train_layout(build_net("privileged", SMOKE)).eval()  # any fixed net will do
    return load_episodes(root / "data", SMOKE, need_future=False), teacher


def _datasets(episodes, teacher_labels=None):
    common = dict(rgb=True, need_future=False, augment_rgb=True, seed=3, thin_waits=True, side_view_share=0.5)
    labelled = DrivingFrames(episodes, SMOKE, bev=False, **common)
    labelled.teacher_labels = teacher_labels
    return DrivingFrames(episodes, SMOKE, bev=True, **common), labelled


def test_labels_are_the_teachers_waypoints_of_the_view_each_draw_takes(frames):
    episodes, teacher = frames
    with_bev, _ = _datasets(episodes)
    labels, computed = label_frames(teacher, episodes, with_bev.index.pairs, SMOKE, side_views=True, workers=0,
                                    progress=False)
    _, labelled = _datasets(episodes, teacher_labels=labels)
    assert episodes[0].has_side_views and len(labels) == 1
    assert labels[0].shape == (len(episodes[0]), 2, 4, 5, 2)
    rows = with_bev.index.pairs[:, 1]
    assert np.isfinite(labels[0][rows]).all() and computed == 2 * len(rows)
    assert not np.allclose(labels[0][rows, OWN_VIEW], labels[0][rows, SIDE_VIEW])  # the side view moves the map
    for epoch in (0, 1):
        with_bev.epoch = labelled.epoch = epoch
        for i in range(0, len(with_bev), 7):
            a, b = with_bev[i], labelled[i]
            assert "bev" not in b
            torch.testing.assert_close(a["rgb"], b["rgb"])  # the same draw: view and jitter
            with torch.no_grad():
                expected = teacher(a["bev"][None].contiguous(memory_format=torch.channels_last), a["speed"][None])[0]
            torch.testing.assert_close(b["teacher"], expected, atol=1e-5, rtol=1e-4)


def test_known_labels_are_kept_and_only_the_missing_computed(frames):
    episodes, teacher = frames
    pairs = DrivingFrames(episodes, SMOKE, bev=False, rgb=True, need_future=False, thin_waits=True).index.pairs
    known = {}
    first, computed = label_frames(teacher, episodes, pairs[:5], SMOKE, side_views=False, known=known, workers=0,
                                   progress=False)
    assert computed == 5
    assert set(known) == {episodes[0].path.name} and known[episodes[0].path.name] is first[0]
    assert np.isfinite(first[0][pairs[:5, 1], OWN_VIEW]).all() and np.isnan(first[0][:, SIDE_VIEW]).all()
    before = first[0][pairs[:5, 1]].copy()
    first[0][pairs[0, 1], OWN_VIEW] = 7.0  # a label already known is not computed again
    again, computed = label_frames(teacher, episodes, pairs, SMOKE, side_views=False, known=known, workers=0,
                                   progress=False)
    assert computed == len(pairs) - 5 and again[0] is first[0] and (again[0][pairs[0, 1], OWN_VIEW] == 7.0).all()
    np.testing.assert_array_equal(again[0][pairs[1:5, 1]], before[1:])
    assert np.isfinite(again[0][pairs[:, 1], OWN_VIEW]).all()
    known["ep_gone"] = np.zeros(1)
    label_frames(teacher, episodes, pairs, SMOKE, side_views=False, known=known, workers=0, progress=False)
    assert "ep_gone" not in known


def test_saved_labels_are_reused_only_under_their_key(frames, tmp_path):
    episodes, teacher = frames
    pairs = DrivingFrames(episodes, SMOKE, bev=False, rgb=True, need_future=False, thin_waits=True).index.pairs
    teacher_file, other_teacher = tmp_path / "teacher.pt", tmp_path / "other.pt"
    teacher_file.write_bytes(b"weights one")
    other_teacher.write_bytes(b"weights two")
    key = labels_key(teacher_file, episodes[0].path.parent.parent, SMOKE)
    known = {}
    label_frames(teacher, episodes, pairs, SMOKE, side_views=True, known=known, workers=0, progress=False)
    path = tmp_path / LABELS_FILE
    save_labels(path, known, key)
    assert not list(tmp_path.glob(".*tmp"))
    loaded = load_labels(path, key)
    np.testing.assert_array_equal(loaded[episodes[0].path.name], known[episodes[0].path.name])
    _, computed = label_frames(teacher, episodes, pairs, SMOKE, side_views=True, known=loaded, workers=0,
                               progress=False)
    assert computed == 0
    assert load_labels(path, labels_key(other_teacher, episodes[0].path.parent.parent, SMOKE)) == {}
    assert load_labels(path, labels_key(teacher_file, tmp_path, SMOKE)) == {}  # another data folder
    assert load_labels(tmp_path / "missing.npz", key) == {}
    path.write_bytes(path.read_bytes()[:100])  # a file cut short by a kill
    assert load_labels(path, key) == {}


def test_labelling_leaves_the_global_random_stream_alone(frames):
    episodes, teacher = frames
    pairs = DrivingFrames(episodes, SMOKE, bev=False, rgb=True, need_future=False, thin_waits=True).index.pairs
    torch.manual_seed(5)
    expected = torch.rand(3)
    torch.manual_seed(5)
    label_frames(teacher, episodes, pairs, SMOKE, side_views=True, workers=1, progress=False)
    torch.testing.assert_close(torch.rand(3), expected)
