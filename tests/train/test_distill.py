"""The camera stages' loss: speed dropout (the student's speed input, not the teacher's)."""

import pytest
import torch

from lbc.errors import LbcError
from lbc.profiles import get_profile
from lbc.train.distill import CameraLoss, brake_loss, feature_loss, mean_square, stop_labels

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


class _FixedStudent(torch.nn.Module):
    """Predicts the given image-frame waypoints for every branch."""

    def __init__(self, image_norm: torch.Tensor):
        super().__init__()
        self.image_norm = image_norm

    def forward(self, rgb, speed):
        return self.image_norm[None, None].expand(len(rgb), 4, -1, -1)

    def forward_heads(self, rgb, speed):
        return self.forward(rgb, speed), torch.zeros(len(rgb), 3), self.brake_logits.expand(len(rgb), 4)

    brake_logits = torch.zeros(1, 4)  # stop probability 0.5 on every branch


def test_lateral_weight_scales_the_cross_track_error_only():
    from lbc.agents.projection import GroundProjection

    proj = GroundProjection.for_net(SMOKE.camera, SMOKE.camera_net)  # the loss's own
    truth_ego = torch.tensor([[4.0, 0.0], [6.0, 0.0], [8.0, 0.0], [10.0, 0.0], [12.0, 0.0]])
    batch = {"rgb": torch.zeros(1, 3, 2, 2), "speed": torch.ones(1), "command": torch.tensor([4]),
             "target_ego": truth_ego[None]}
    losses = {}
    for name, shift in (("across", torch.tensor([0.0, 0.5])), ("along", torch.tensor([0.5, 0.0]))):
        student = _FixedStudent(proj.ego_to_image_norm(truth_ego + shift))
        losses[name] = [CameraLoss(SMOKE, None, "taken", lateral_weight=w)(student, batch, image_space=False).item()
                        for w in (1.0, 3.0)]
    assert losses["across"][1] == pytest.approx(3 * losses["across"][0], rel=1e-3)
    assert losses["along"][1] == pytest.approx(losses["along"][0], rel=1e-3)
    with pytest.raises(LbcError, match="lateral_weight"):
        CameraLoss(SMOKE, None, "taken", lateral_weight=0.0)


def test_the_feature_loss_is_relative_to_the_teachers_mean_square_and_skips_unlabelled_rows():
    import numpy as np

    arr = np.full((4, 2, 3), np.nan, np.float16)
    arr[0, 0], arr[2, 1] = (1.0, 2.0, 2.0), (0.0, 0.0, 3.0)  # two labelled views, the rest never labelled
    scale = mean_square([arr])
    assert scale == pytest.approx((1 + 4 + 4 + 9) / 6)
    target = torch.tensor([[1.0, 2.0, 2.0], [0.0, 0.0, 3.0]])
    assert torch.equal(feature_loss(target, target, scale), torch.zeros(2))
    assert feature_loss(torch.zeros(2, 3), target, scale).mean().item() == pytest.approx(1.0)  # zeros: 1 on average
    with pytest.raises(LbcError, match="features"):
        mean_square([np.full((2, 2, 3), np.nan, np.float16)])


def test_the_feature_term_adds_to_the_training_loss_only_where_the_draws_carry_features():
    from lbc.agents.projection import GroundProjection

    proj = GroundProjection.for_net(SMOKE.camera, SMOKE.camera_net)
    truth_ego = torch.tensor([[4.0, 0.0], [6.0, 0.0], [8.0, 0.0], [10.0, 0.0], [12.0, 0.0]])
    student = _FixedStudent(proj.ego_to_image_norm(truth_ego))  # features all zero
    batch = {"rgb": torch.zeros(1, 3, 2, 2), "speed": torch.ones(1), "command": torch.tensor([4]),
             "target_ego": truth_ego[None]}
    with_features = {**batch, "teacher_features": torch.full((1, 3), 2.0)}
    plain = CameraLoss(SMOKE, None, "taken")(student, with_features, image_space=False).item()
    weighted = CameraLoss(SMOKE, None, "taken", feature_weight=0.5, feature_scale=2.0)
    assert weighted(student, with_features, image_space=False).item() == pytest.approx(plain + 0.5 * 4.0 / 2.0)
    assert weighted(student, batch, image_space=False).item() == pytest.approx(plain)  # validation: none carried


def test_stop_labels_mark_the_branches_whose_waypoints_ask_to_brake():
    from lbc.agents.projection import ego_to_crop_norm

    standing = torch.tensor([[0.2 * k, 0.0] for k in range(1, 6)])  # 0.4 m/s: below the 1 m/s brake threshold
    going = torch.tensor([[2.0 * k, 0.0] for k in range(1, 6)])  # 4 m/s
    targets = ego_to_crop_norm(torch.stack([torch.stack([standing, going, going, standing])]))  # (1, 4, 5, 2)
    assert torch.equal(stop_labels(targets), torch.tensor([[1.0, 0.0, 0.0, 1.0]]))
    confident = torch.tensor([[9.0, -9.0, -9.0, 9.0]])
    assert brake_loss(confident, targets).item() < 1e-3
    assert brake_loss(-confident, targets).item() == pytest.approx(9.0, abs=1e-3)
    assert brake_loss(confident[:, 1], targets[:, 1]).shape == (1,)  # the taken branch alone


def test_the_brake_term_adds_to_the_training_loss_only():
    from lbc.agents.projection import GroundProjection

    proj = GroundProjection.for_net(SMOKE.camera, SMOKE.camera_net)
    truth_ego = torch.tensor([[4.0, 0.0], [6.0, 0.0], [8.0, 0.0], [10.0, 0.0], [12.0, 0.0]])
    student = _FixedStudent(proj.ego_to_image_norm(truth_ego))  # stop logits 0: a loss of ln 2 on every label
    batch = {"rgb": torch.zeros(1, 3, 2, 2), "speed": torch.ones(1), "command": torch.tensor([4]),
             "target_ego": truth_ego[None]}
    plain = CameraLoss(SMOKE, None, "taken")(student, batch, image_space=False, train=True).item()
    weighted = CameraLoss(SMOKE, None, "taken", brake_weight=0.5)
    assert weighted(student, batch, image_space=False, train=True).item() == pytest.approx(plain + 0.5 * 0.6931, 1e-3)
    assert weighted(student, batch, image_space=False).item() == pytest.approx(plain)  # validation: the L1 alone
