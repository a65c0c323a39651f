"""The camera stages' auxiliary segmentation: recorded classes, a head that learns them, carried from stage to
stage, and a driving net without it (smoke profile, real SUMO)."""

import dataclasses

import numpy as np
import pytest
import torch

from lbc.agents.checkpoints import build_net, load_checkpoint, load_init, net_from_checkpoint
from lbc.data.collect import collect
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.errors import LbcError
from lbc.profiles import get_profile
from lbc.sensors.camera_labels import SEG_CLASSES
from lbc.train.dagger import train_dagger
from lbc.train.distill import train_camera
from lbc.train.privileged import train_privileged
from lbc.train.segmentation import SEG_HEAD_KEY, WithSegmentation, segmentation_loss, with_segmentation

SMOKE = get_profile("smoke")
LABELLED = dataclasses.replace(SMOKE, collect=dataclasses.replace(SMOKE.collect, seg_labels=True),
                               distill=dataclasses.replace(SMOKE.distill, seg_weight=0.5))


@pytest.fixture(scope="module")
def seg_data(tmp_path_factory):
    root = tmp_path_factory.mktemp("seg")
    collect(root / "plain", SMOKE, episodes=1, progress=False)
    collect(root / "labelled", LABELLED, episodes=1, progress=False)
    train_privileged(SMOKE, root / "plain", root / "priv", workers=0, progress=False)
    return root


def test_collected_frames_carry_their_images_classes_and_are_the_same_frames(seg_data):
    (plain,), (labelled,) = load_episodes(seg_data / "plain", SMOKE), load_episodes(seg_data / "labelled", LABELLED)
    assert not plain.has_seg and labelled.has_seg
    assert (labelled.path / "rgb.bin").read_bytes() == (plain.path / "rgb.bin").read_bytes()
    np.testing.assert_array_equal(labelled["pose"], plain["pose"])
    seg, side = labelled.seg(3), labelled.seg(3, side=True)
    assert seg.shape == side.shape == (64, 96) and seg.max() < len(SEG_CLASSES)
    assert (seg != side).any()  # the side view is seen from elsewhere


def test_the_segmentation_head_learns_the_classes(seg_data):
    torch.manual_seed(0)
    ds = DrivingFrames(load_episodes(seg_data / "labelled", LABELLED), LABELLED, bev=False, rgb=True,
                       need_future=False, seg=True)
    batch = torch.utils.data.default_collate([ds[i] for i in range(0, len(ds), max(1, len(ds) // 16))])
    model = WithSegmentation(build_net("camera", SMOKE))
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(60):
        waypoints, logits = model(batch["rgb"], batch["speed"])
        loss = segmentation_loss(logits, batch["seg"]).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert waypoints.shape[1:] == (4, 5, 2) and logits.shape[1] == len(SEG_CLASSES)
    assert losses[-1] < 0.5 * losses[0]


def test_the_head_goes_from_distillation_to_dagger_and_the_driving_net_has_none(seg_data, tmp_path):
    teacher, data = seg_data / "priv" / "model.pt", seg_data / "labelled"
    train_camera(LABELLED, data, tmp_path / "distill", teacher_path=teacher, workers=0, progress=False)
    payload = load_checkpoint(tmp_path / "distill" / "model.pt", "camera")
    net, _ = net_from_checkpoint(payload)  # the driving net alone
    assert not any(k.startswith(("net.", "head.")) for k in payload["model"]) and SEG_HEAD_KEY in payload
    started = with_segmentation(net, 0.5, load_init(net, tmp_path / "distill" / "model.pt", "camera"))
    for k, v in payload[SEG_HEAD_KEY].items():
        torch.testing.assert_close(started.head.state_dict()[k], v)
    train_dagger(LABELLED, data, tmp_path / "dagger", teacher_path=teacher, init=tmp_path / "distill" / "model.pt",
                 town="town02", workers=0, progress=False)
    assert SEG_HEAD_KEY in load_checkpoint(tmp_path / "dagger" / "model.pt", "camera")
    assert all(ep.has_seg for ep in load_episodes(tmp_path / "dagger" / "buffer", LABELLED, need_future=False))


def test_segmentation_without_recorded_classes_is_one_clear_error(seg_data, tmp_path):
    with pytest.raises(LbcError, match="record no semantic classes.*collect.seg_labels=true"):
        train_camera(LABELLED, seg_data / "plain", tmp_path / "distill", teacher_path=seg_data / "priv" / "model.pt",
                     workers=0, progress=False)
    train_camera(SMOKE, seg_data / "plain", tmp_path / "plain", teacher_path=seg_data / "priv" / "model.pt",
                 workers=0, progress=False)
    with pytest.raises(LbcError, match="record no semantic classes"):  # before DAgger's first rollout
        train_dagger(LABELLED, seg_data / "plain", tmp_path / "dagger", teacher_path=seg_data / "priv" / "model.pt",
                     init=tmp_path / "plain" / "model.pt", town="town02", workers=0, progress=False)
    assert not (tmp_path / "dagger" / "buffer").exists()


def test_a_negative_segmentation_weight_is_refused():
    with pytest.raises(LbcError, match="seg_weight must be >= 0"):
        with_segmentation(build_net("camera", SMOKE), -0.1)
