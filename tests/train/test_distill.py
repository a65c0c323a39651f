"""The camera stages' loss: speed dropout (the student's speed input, not the teacher's)."""

import pytest
import torch

from lbc.errors import LbcError
from lbc.profiles import get_profile
from lbc.train.distill import CameraLoss

SMOKE = get_profile("smoke")


def test_speed_dropout_zeroes_a_share_of_the_training_speeds_only():
    torch.manual_seed(0)
    loss = CameraLoss(SMOKE, None, "taken", speed_dropout=0.25)
    speed = torch.rand(20_000) * 8.0 + 0.5
    assert torch.equal(loss.student_speed(speed, train=False), speed)  # validation and driving: true speed
    given = loss.student_speed(speed, train=True)
    dropped = given == 0.0
    assert 0.23 < dropped.float().mean().item() < 0.27
    assert torch.equal(given[~dropped], speed[~dropped])
    assert torch.equal(CameraLoss(SMOKE, None, "taken").student_speed(speed, train=True), speed)


def test_speed_dropout_is_checked():
    with pytest.raises(LbcError, match="speed_dropout"):
        CameraLoss(SMOKE, None, "taken", speed_dropout=1.0)

