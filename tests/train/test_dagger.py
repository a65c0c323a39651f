"""DAgger's rollout mixing (who drives, frame by frame or in turns) and its stop labels."""

import numpy as np
import pytest
import torch

from lbc.train.dagger import ControlMixer


def _drives(mode: str, p: float, steps: int, seed: int = 0, segment_s: float = 8.0) -> np.ndarray:
    mixer = ControlMixer(mode, p, segment_s, np.random.default_rng(seed))
    return np.array([mixer.student_drives() for _ in range(steps)])


def _runs(drives: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lengths of the student's and of the teacher's turns (the last, cut, turn left out)."""
    edges = np.flatnonzero(np.diff(drives.astype(int))) + 1
    bounds = np.concatenate([[0], edges])
    lengths = np.diff(np.concatenate([bounds, [len(drives)]]))[:-1]
    who = drives[bounds][:-1]
    return lengths[who], lengths[~who]


def test_frame_mixing_draws_as_the_paper_did():
    """Per-frame mixing is the rollout's old coin flip, draw for draw (the same episodes as before)."""
    rng = np.random.default_rng(7)
    expected = [rng.random() < 0.55 for _ in range(500)]
    assert _drives("frame", 0.55, 500, seed=7).tolist() == expected


@pytest.mark.parametrize("p", [0.5, 0.6])
def test_segment_mixing_takes_turns_with_the_same_share(p):
    drives = _drives("segment", p, 200_000)
    assert abs(drives.mean() - p) < 0.02
    student, teacher = _runs(drives)
    assert abs(student.mean() - 80) < 5  # 8 s at 10 Hz
    assert abs(teacher.mean() - 80 * (1 - p) / p) < 5
    assert _runs(_drives("frame", p, 200_000))[0].mean() < 3  # per frame: turns of a step or two


def test_segment_mixing_with_a_sure_share_never_hands_over():
    assert _drives("segment", 1.0, 1000).all()
    assert not _drives("segment", 0.0, 1000).any()


def test_each_episode_starts_a_fresh_turn():
    firsts = []
    for seed in range(200):
        mixer = ControlMixer("segment", 0.5, 1e7, np.random.default_rng(seed))  # turns far longer than episodes
        firsts.append(mixer.student_drives())
        assert all(mixer.student_drives() == firsts[-1] for _ in range(50))
    assert 0.35 < np.mean(firsts) < 0.65


def test_stop_labels_replace_the_commanded_branch_of_labelled_hazard_frames():
    from lbc.agents.models import select_branch
    from lbc.agents.projection import crop_norm_to_ego
    from lbc.sim.routes import Command
    from lbc.train.dagger import stop_label_crop, stop_on_hazards

    labels = np.random.default_rng(0).uniform(-1, 1, (6, 2, 4, 5, 2)).astype(np.float32)
    labels[4] = np.nan  # a frame the teacher did not label (thinned out of the draws)
    before = labels.copy()
    commands = np.array([Command.LEFT, Command.LEFT, Command.RIGHT, Command.FOLLOW, Command.RIGHT, Command.STRAIGHT],
                        np.uint8)  # the official ids 1..4, as episodes store them
    assert stop_on_hazards(labels, commands, [1, 3, 4]) == 2
    stop = stop_label_crop(5)
    np.testing.assert_allclose(crop_norm_to_ego(torch.from_numpy(stop)).numpy(), 0.0, atol=1e-6)  # at the car
    commanded = select_branch(torch.from_numpy(labels[:, 0]), torch.from_numpy(commands)).numpy()
    np.testing.assert_array_equal(commanded[[1, 3]], [stop, stop])
    changed = np.zeros(labels.shape[:3], bool)
    changed[1, 0, 0] = changed[3, 0, 3] = True  # LEFT is branch 0, FOLLOW branch 3
    np.testing.assert_array_equal(labels[~changed], before[~changed])  # other branches, views, frames: the teacher's
    assert np.isnan(labels[4]).all()
    assert stop_on_hazards(labels, commands, []) == 0
