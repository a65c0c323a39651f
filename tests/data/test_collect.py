"""Expert collection on real SUMO (smoke profile): validity, resume after a kill, settings guard."""

import json
import math
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from lbc.data.collect import collect
from lbc.data.dataset import load_episodes
from lbc.errors import LbcError
from lbc.overrides import apply_overrides, parse_set_items
from lbc.profiles import get_profile

SMOKE = get_profile("smoke")


def test_collect_writes_valid_episodes(tmp_path):
    stats = collect(tmp_path, SMOKE, episodes=2, progress=False)
    assert stats["episodes"] == 2 and stats["frames"] >= 2 * SMOKE.collect.min_frames
    eps = load_episodes(tmp_path, SMOKE)
    for ep in eps:
        assert ep.bev(0).shape == (7, 320, 320) and ep.rgb(0).shape == (64, 96, 3)
        assert ep.meta["kind"] == "expert" and ep.meta["route_edges"]
        assert set(ep["command"]) <= {1, 2, 3, 4}
        assert ep.has_side_views and ep.side_rgb(0).shape == (64, 96, 3)  # lbc.data.side_views
        assert np.abs(ep["side_view"]).max(axis=0).tolist() <= [math.radians(5.0), 1.0]
        assert not np.array_equal(ep.side_rgb(10), ep.rgb(10))
    again = collect(tmp_path, SMOKE, episodes=2, progress=False)  # nothing left to do
    assert again["new_frames"] == 0 and again["episodes"] == 2


def test_kill_then_resume_leaves_a_valid_dataset(tmp_path):
    cmd = [sys.executable, "-m", "lbc.cli", "collect", "--profile", "smoke", "--episodes", "4", "--out",
           str(tmp_path), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not list((tmp_path / "episodes").glob("ep_*/meta.json")):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done_before = {p.parent.name for p in (tmp_path / "episodes").glob("ep_*/meta.json")}
    assert 1 <= len(done_before) < 4
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in (tmp_path / "episodes").iterdir() if p.is_dir())
    assert len(names) == 4 and len(set(names)) == 4 and done_before <= set(names)
    assert not list((tmp_path / "episodes").glob(".tmp-*"))
    assert len(load_episodes(tmp_path, SMOKE)) == 4
    assert json.loads(r.stdout.strip().splitlines()[-1])["episodes"] == 4


def test_parallel_workers_leave_no_partial_episode(tmp_path):
    """The pool stops the workers still recording once enough episodes are kept: their folders go with them."""
    stats = collect(tmp_path, SMOKE, episodes=1, workers=2, progress=False)
    assert stats["episodes"] >= 1
    assert not list((tmp_path / "episodes").glob(".tmp-*"))
    assert len(load_episodes(tmp_path, SMOKE)) == stats["episodes"]


def test_refuses_to_mix_settings(tmp_path):
    collect(tmp_path, SMOKE, episodes=1, progress=False)
    with pytest.raises(LbcError, match="collected with other settings"):
        collect(tmp_path, SMOKE, episodes=1, traffic="dense", progress=False)


def test_side_views_are_drawn_from_the_profiles_range_and_it_is_recorded(tmp_path):
    """CollectConfig's side-view range: every view within it (and beyond the default +-5 deg, +-1 m somewhere),
    recorded in dataset.json; a folder of another range, or one that records none, is not resumed."""
    wide = apply_overrides(SMOKE, parse_set_items(["collect.side_view_rotation_deg=20",
                                                   "collect.side_view_shift_m=3"]))  # as `--set` gives it
    collect(tmp_path / "wide", wide, episodes=1, progress=False)
    views = np.concatenate([ep["side_view"] for ep in load_episodes(tmp_path / "wide", wide)])
    assert np.abs(views[:, 0]).max() <= math.radians(20.0) and np.abs(views[:, 1]).max() <= 3.0
    assert np.abs(views[:, 0]).max() > math.radians(5.0) and np.abs(views[:, 1]).max() > 1.0
    manifest = json.loads((tmp_path / "wide" / "dataset.json").read_text())
    assert (manifest["collect"]["side_view_rotation_deg"], manifest["collect"]["side_view_shift_m"]) == (20.0, 3.0)
    with pytest.raises(LbcError, match="collect:"):
        collect(tmp_path / "wide", SMOKE, episodes=2, progress=False)
    collect(tmp_path / "plain", SMOKE, episodes=1, progress=False)
    manifest = json.loads((tmp_path / "plain" / "dataset.json").read_text())
    assert (manifest["collect"]["side_view_rotation_deg"], manifest["collect"]["side_view_shift_m"]) == (5.0, 1.0)
    del manifest["collect"]
    (tmp_path / "plain" / "dataset.json").write_text(json.dumps(manifest))
    with pytest.raises(LbcError, match=r"collect: not recorded there, \{'max_frames': 60"):
        collect(tmp_path / "plain", SMOKE, episodes=2, progress=False)


def test_a_refused_folder_is_left_as_it_was(tmp_path):
    collect(tmp_path / "a", SMOKE, episodes=1, progress=False)
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "dataset.json").write_text((tmp_path / "a" / "dataset.json").read_text())
    with pytest.raises(LbcError, match="collected with other settings"):
        collect(tmp_path / "b", SMOKE, episodes=1, traffic="dense", progress=False)
    assert [p.name for p in (tmp_path / "b").iterdir()] == ["dataset.json"]  # no episodes/ made before the refusal


def test_a_dataset_without_the_signal_record_is_not_resumed(tmp_path):
    collect(tmp_path, SMOKE, episodes=1, progress=False)
    manifest = json.loads((tmp_path / "dataset.json").read_text())
    del manifest["signals"]
    (tmp_path / "dataset.json").write_text(json.dumps(manifest))
    with pytest.raises(LbcError, match="signals: not recorded there, {'layout': 'incoming'"):
        collect(tmp_path, SMOKE, episodes=2, progress=False)


def test_a_dataset_recording_a_setting_this_lbc_does_not_know_is_not_resumed(tmp_path):
    collect(tmp_path, SMOKE, episodes=1, progress=False)
    manifest = json.loads((tmp_path / "dataset.json").read_text())
    (tmp_path / "dataset.json").write_text(json.dumps({**manifest, "pedestrians_yield": True}))
    with pytest.raises(LbcError, match="pedestrians_yield: True there, not recorded now"):
        collect(tmp_path, SMOKE, episodes=2, progress=False)


def test_episodes_take_the_towns_of_a_list_in_turn(tmp_path):
    profile = apply_overrides(SMOKE, parse_set_items(["collect.town=town02,gen:1:small"]))
    collect(tmp_path, profile, episodes=3, progress=False)
    towns = [json.loads((tmp_path / "episodes" / f"ep_{i:05d}" / "meta.json").read_text())["town"] for i in range(3)]
    assert towns == ["town02", "gen:1:small:carla", "town02"]
    with pytest.raises(LbcError, match="unknown town size 'tiny'"):
        collect(tmp_path / "bad", SMOKE, town="town02,gen:1:tiny", episodes=1, progress=False)
