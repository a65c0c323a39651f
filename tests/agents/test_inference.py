import numpy as np
import pytest
import torch

from lbc.agents.inference import WAYPOINT_TOLERANCE, compile_forward
from lbc.agents.learned import CameraAgent, PrivilegedAgent
from lbc.agents.models import CameraNet, PrivilegedNet
from lbc.errors import LbcError
from lbc.profiles import PROFILES


def _trained_like(net: torch.nn.Module, seed: int = 0) -> torch.nn.Module:
    """A net with BatchNorm statistics away from their defaults (what folding them into the convolutions changes)."""
    torch.manual_seed(seed)
    for m in net.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-0.5, 0.5)
            m.running_var.uniform_(0.5, 2.0)
            m.weight.data.uniform_(0.5, 1.5)
            m.bias.data.uniform_(-0.2, 0.2)
    for head in net.heads:  # peaked heatmaps: waypoints away from the image centre
        head[-1].weight.data *= 30
    return net.eval()


@pytest.mark.parametrize("kind", ["camera", "privileged"])
def test_openvino_gives_eager_pytorchs_waypoints(kind):
    profile = PROFILES["cpu"]  # the shipped nets' architecture
    if kind == "camera":
        net, shape = CameraNet(profile.camera_net), (3, profile.camera.height_px, profile.camera.width_px)
    else:
        net, shape = PrivilegedNet(profile.privileged_net), (7, profile.bev_crop_px, profile.bev_crop_px)
    net = _trained_like(net)
    rng = np.random.default_rng(0)
    x = rng.random((3, *shape), dtype=np.float32)
    speeds = np.array([0.0, 3.0, 8.0], np.float32)
    eager = compile_forward(net, shape, "eager")(x, speeds)
    fast = compile_forward(net, shape, "openvino", threads=1)(x, speeds)
    assert fast.shape == eager.shape == (3, net.cfg.n_commands, net.cfg.n_waypoints, 2)
    assert np.abs(fast - eager).max() <= WAYPOINT_TOLERANCE
    assert np.abs(eager).max() > 0.05  # the waypoints compared are not all at the centre


def test_an_agent_drives_with_new_weights_after_refresh():
    profile = PROFILES["smoke"]
    net = _trained_like(PrivilegedNet(profile.privileged_net))
    agent = PrivilegedAgent(net, profile)
    bev = np.random.default_rng(2).random(agent.input_shape, dtype=np.float32)
    before = agent.predict_all(bev, 2.0)
    with torch.no_grad():
        for p in net.parameters():
            p.add_(0.05)
    np.testing.assert_array_equal(agent.predict_all(bev, 2.0), before)  # compiled: the old weights
    agent.refresh_net()
    after = agent.predict_all(bev, 2.0)
    assert not torch.equal(after, before)
    expected = compile_forward(net, agent.input_shape, "eager")(bev[None], np.array([2.0], np.float32))[0]
    assert np.abs(after.numpy() - expected).max() <= WAYPOINT_TOLERANCE


def test_an_unknown_backend_is_one_clear_error():
    profile = PROFILES["smoke"]
    agent = CameraAgent(CameraNet(profile.camera_net), profile, inference="tensorrt")
    with pytest.raises(LbcError, match="inference backend"):
        agent.inference_backend
