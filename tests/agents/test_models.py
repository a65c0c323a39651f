import dataclasses

import pytest
import torch

from lbc.agents.models import CameraNet, PrivilegedNet, select_branch, spatial_softargmax
from lbc.errors import LbcError
from lbc.profiles import PROFILES


@pytest.mark.parametrize("profile", ["smoke", "cpu"])
def test_output_shapes(profile):
    p = PROFILES[profile]
    priv, cam = PrivilegedNet(p.privileged_net), CameraNet(p.camera_net)
    bev = torch.rand(3, 7, p.bev_crop_px, p.bev_crop_px)
    rgb = torch.rand(3, 3, p.camera.height_px, p.camera.width_px)
    speed = torch.tensor([0.0, 3.0, 8.0])
    for out in (priv(bev, speed), cam(rgb, speed)):
        assert out.shape == (3, 4, 5, 2)
        assert out.abs().max() <= 1.0
    assert select_branch(priv(bev, speed), torch.tensor([1, 4, 2])).shape == (3, 5, 2)


def test_paper_profile_uses_torchvision_sizes():
    p = PROFILES["paper"]
    net = PrivilegedNet(p.privileged_net)
    assert net(torch.rand(1, 7, 192, 192), torch.zeros(1)).shape == (1, 4, 5, 2)
    assert net.backbone.out_channels == 512


def test_softargmax_on_known_heatmap():
    h = torch.full((1, 2, 8, 16), -30.0)
    h[0, 0, 1, 12] = 30.0  # row 1, col 12
    h[0, 1, :, :] = 0.0  # uniform -> centre
    xy = spatial_softargmax(h)[0]
    assert torch.allclose(xy[0], torch.tensor([(12.5 / 16) * 2 - 1, (1.5 / 8) * 2 - 1]), atol=1e-4)
    assert torch.allclose(xy[1], torch.zeros(2), atol=1e-6)


def test_softargmax_is_float32_under_bfloat16_autocast():
    net = CameraNet(PROFILES["smoke"].camera_net)
    with torch.autocast("cpu", dtype=torch.bfloat16):
        out = net(torch.rand(2, 3, 64, 96), torch.zeros(2))
    assert out.dtype == torch.float32 and out.abs().max() <= 1.0


def test_select_branch_picks_command():
    allb = torch.arange(2 * 4 * 5 * 2, dtype=torch.float32).reshape(2, 4, 5, 2)
    out = select_branch(allb, torch.tensor([3, 1]))
    assert torch.equal(out[0], allb[0, 2]) and torch.equal(out[1], allb[1, 0])


def test_missing_imagenet_weights_is_clear(tmp_path):
    from lbc.errors import LbcError

    with pytest.raises(LbcError, match="not found; nothing can be downloaded"):
        CameraNet(PROFILES["paper"].camera_net, imagenet_weights=tmp_path / "resnet34.pth")


@pytest.mark.parametrize("upsample", ["transpose", "resize"])
def test_upsampling_keeps_the_heatmap_size(upsample):
    cfg = dataclasses.replace(PROFILES["smoke"].privileged_net, upsample=upsample)
    net = PrivilegedNet(cfg)
    assert net(torch.rand(2, 7, 64, 64), torch.zeros(2)).shape == (2, 4, 5, 2)
    feats = net.up(torch.cat([net.backbone(torch.rand(2, 7, 64, 64)), torch.zeros(2, cfg.speed_channels, 2, 2)], 1))
    assert feats.shape[-2:] == (16, 16)  # stride 4, either way


def test_resize_upsampling_has_no_checkerboard():
    """An impulse up-sampled by resize + conv spreads over neighbouring rows, not every other one."""
    from lbc.agents.models import _upsample_x2

    up, conv = _upsample_x2("resize", 1, 1)
    torch.nn.init.constant_(conv.weight, 1.0)
    torch.nn.init.zeros_(conv.bias)
    x = torch.zeros(1, 1, 4, 4)
    x[0, 0, 1, 1] = 1.0
    rows = conv(up(x))[0, 0].sum(1)
    assert (rows[1:5] > 0).all()


def test_unknown_upsampling_is_refused():
    cfg = dataclasses.replace(PROFILES["smoke"].privileged_net, upsample="pixelshuffle")
    with pytest.raises(ValueError, match="up-sampling"):
        PrivilegedNet(cfg)


def test_the_net_reads_the_speed():
    net = PrivilegedNet(PROFILES["smoke"].privileged_net).eval()
    bev = torch.rand(2, 7, 64, 64)
    assert not torch.equal(net(bev, torch.tensor([0.0, 0.0])), net(bev, torch.tensor([3.0, 9.0])))


def test_up_channels_set_the_head_width():
    cfg = dataclasses.replace(PROFILES["smoke"].privileged_net, up_channels=(24, 16, 12))
    net = PrivilegedNet(cfg)
    assert net.heads[0][1].in_channels == 12
    assert net(torch.rand(2, 7, 48, 48), torch.zeros(2)).shape == (2, 4, 5, 2)
    with pytest.raises(LbcError, match="3 to 5 widths"):
        PrivilegedNet(dataclasses.replace(cfg, up_channels=(16, 8)))


def test_a_fourth_up_sampling_stage_doubles_the_heatmap_resolution():
    cfg = dataclasses.replace(PROFILES["smoke"].camera_net, up_channels=(24, 16, 12, 8))
    net = CameraNet(cfg)
    sizes = []
    net.heads[0].register_forward_hook(lambda _m, _i, out: sizes.append(tuple(out.shape[2:])))
    out = net(torch.rand(2, 3, 64, 96), torch.zeros(2))
    assert sizes == [(32, 48)] and out.shape == (2, 4, 5, 2)  # 1/2 of the input (3 stages: 1/4)
    assert net.heads[0][1].in_channels == 8 and out.abs().max() <= 1


def test_imagenet_filters_load_into_the_camera_backbone(tmp_path):
    import torchvision

    path = tmp_path / "resnet18.pth"
    torch.save(torchvision.models.resnet18(weights=None).state_dict(), path)
    cfg = dataclasses.replace(PROFILES["paper"].camera_net, backbone="resnet18")
    net = CameraNet(cfg, imagenet_weights=path)
    assert torch.equal(net.backbone.body[0].weight, torch.load(path, weights_only=True)["conv1.weight"])
