import numpy as np
import torch

from lbc.agents.learned import CameraAgent
from lbc.agents.models import CameraNet
from lbc.agents.net_inputs import rgb_input
from lbc.data.dataset import DrivingFrames
from lbc.data.episodes import Episode, EpisodeWriter
from lbc.profiles import PROFILES


def _numbered_episode(tmp_path, n: int, shape: tuple[int, int, int], side_views: bool = False) -> Episode:
    """An episode whose frame t's image is filled with the value t (its side view's, with ``side_views``,
    with 100 + t)."""
    w = EpisodeWriter(tmp_path, "ep_00000", {"kind": "expert", "rgb_shape": list(shape)})
    for t in range(n):
        side = dict(side_rgb=np.full(shape, 100 + t, np.uint8), side_view=(0.05, 0.5)) if side_views else {}
        w.add(pose=(float(t), 0.0, 0.0), speed_mps=1.0, command=4, control=(0.0, 0.0, 0.0), time_s=t * 0.1,
              bev=np.zeros((7, 320, 320), np.uint8), rgb=np.full(shape, t, np.uint8), **side)
    return Episode(w.finish({"end": "timeout"}))


def test_a_camera_agent_drives_from_the_image_training_reads(tmp_path):
    profile = PROFILES["smoke"]
    shape = (profile.camera.height_px, profile.camera.width_px, 3)
    ep = _numbered_episode(tmp_path, 6, shape)
    ds = DrivingFrames([ep], profile, bev=False, rgb=True, need_future=False)
    agent = CameraAgent(CameraNet(profile.camera_net), profile)
    agent.reset()
    for t in range(len(ep)):
        np.testing.assert_array_equal(rgb_input(ep.rgb(t)), ds[t]["rgb"].numpy())
        action = agent.act({"rgb": ep.rgb(t), "speed_mps": np.array([2.0]), "command": 4})
        assert action.shape == (3,) and np.isfinite(action).all()


def test_a_side_view_draw_takes_the_side_image(tmp_path):
    profile = PROFILES["smoke"]
    ep = _numbered_episode(tmp_path, 6, (profile.camera.height_px, profile.camera.width_px, 3), side_views=True)
    ds = DrivingFrames([ep], profile, bev=False, rgb=True, need_future=False, side_view_share=1.0)
    x = ds[4]["rgb"]
    assert x.shape[0] == 3 and torch.all(torch.abs(x * 255 - 104) < 1e-3)
