import dataclasses

import numpy as np
import torch

from lbc.agents.learned import CameraAgent
from lbc.agents.models import CameraNet
from lbc.data.dataset import DrivingFrames
from lbc.data.episodes import Episode, EpisodeWriter
from lbc.profiles import PROFILES


def _stacking_profile(frames: int, gap: int):
    p = PROFILES["smoke"]
    return dataclasses.replace(p, camera_net=dataclasses.replace(p.camera_net, frames=frames, frame_gap=gap))


def _numbered_episode(tmp_path, n: int, shape: tuple[int, int, int], side_views: bool = False) -> Episode:
    """An episode whose frame t's image is filled with the value t (its side view's, with ``side_views``,
    with 100 + t)."""
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert", "rgb_shape": list(shape)})
    for t in range(n):
        side = dict(side_rgb=np.full(shape, 100 + t, np.uint8), side_view=(0.05, 0.5)) if side_views else {}
        w.add(pose=(float(t), 0.0, 0.0), speed_mps=1.0, command=4, control=(0.0, 0.0, 0.0), time_s=t * 0.1,
              bev=np.zeros((7, 320, 320), np.uint8), rgb=np.full(shape, t, np.uint8), **side)
    return Episode(w.finish({"end": "timeout"}))


def test_the_driving_agent_stacks_the_images_training_stacked(tmp_path):
    profile = _stacking_profile(frames=3, gap=2)
    shape = (profile.camera.height_px, profile.camera.width_px, 3)
    ep = _numbered_episode(tmp_path, 12, shape)
    ds = DrivingFrames([ep], profile, bev=False, rgb=True, need_future=False)
    agent = CameraAgent(CameraNet(profile.camera_net), profile)
    for episode in range(2):  # a reset starts the history again
        agent.reset()
        for t in range(len(ep)):
            stacked = agent.stacked_input(ep.rgb(t))
            assert stacked.shape == (9, *shape[:2])
            np.testing.assert_array_equal(stacked, ds[t]["rgb"].numpy())
            firsts = stacked[::3, 0, 0] * 255
            np.testing.assert_allclose(firsts, [t, max(t - 2, 0), max(t - 4, 0)], atol=1e-3)


def test_a_stacking_camera_agent_drives_from_its_image_history(tmp_path):
    profile = _stacking_profile(frames=2, gap=3)
    agent = CameraAgent(CameraNet(profile.camera_net), profile)
    agent.reset()
    rgb = np.random.default_rng(0).integers(0, 256, (profile.camera.height_px, profile.camera.width_px, 3), np.uint8)
    for _ in range(5):
        action = agent.act({"rgb": rgb, "speed_mps": np.array([2.0]), "command": 4})
        assert action.shape == (3,) and np.isfinite(action).all()
    assert len(agent.images) == 4  # (frames - 1) * gap + 1 kept


def test_side_views_stack_themselves(tmp_path):
    profile = _stacking_profile(frames=2, gap=1)
    ep = _numbered_episode(tmp_path, 6, (profile.camera.height_px, profile.camera.width_px, 3), side_views=True)
    ds = DrivingFrames([ep], profile, bev=False, rgb=True, need_future=False, side_view_share=1.0)
    x = ds[4]["rgb"]
    assert torch.equal(x[:3], x[3:]) and abs(float(x[0, 0, 0]) * 255 - 104) < 1e-3


def test_a_camera_agent_brakes_where_its_brake_head_says_stop():
    p = PROFILES["smoke"]
    profile = dataclasses.replace(p, camera_net=dataclasses.replace(p.camera_net, brake_head=True))
    net = CameraNet(profile.camera_net).eval()
    rgb = np.random.default_rng(0).integers(0, 256, (profile.camera.height_px, profile.camera.width_px, 3), np.uint8)
    obs = {"rgb": rgb, "speed_mps": np.array([3.0]), "command": 2}
    with torch.no_grad():
        net.brake_head.mlp[-1].bias.copy_(torch.tensor([-9.0, 9.0, -9.0, -9.0]))  # stop under RIGHT only
        net.brake_head.mlp[-1].weight.zero_()
    agent = CameraAgent(net, profile)
    agent.reset()
    steer, throttle, brake = agent.act(obs)
    assert agent.stop_prob > 0.99 and brake == 1.0 and throttle == 0.0
    agent.act({**obs, "command": 4})
    assert agent.stop_prob < 0.01
