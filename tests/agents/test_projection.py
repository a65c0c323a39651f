import numpy as np
import pytest
import torch

from lbc.agents.projection import GroundProjection, crop_norm_to_ego, ego_to_crop_norm
from lbc.sensors.bev import crop_pixel_to_ego
from lbc.sensors.camera import CameraConfig, camera_intrinsics, ego_to_pixel, pixel_to_ground

GROUND = torch.tensor([[6.0, 0.0], [10.0, 2.0], [25.0, -3.5], [40.0, 6.0]], dtype=torch.float64)


def test_projection_agrees_with_the_renderers_camera():
    for cam in (CameraConfig(), CameraConfig(width_px=192, height_px=96)):
        proj = GroundProjection(cam, offset_m=0.0)
        xyz = np.column_stack([GROUND.numpy(), np.zeros(len(GROUND))])
        assert np.allclose(proj.ego_to_image(GROUND).numpy(), ego_to_pixel(xyz, cam), atol=1e-6)


@pytest.mark.parametrize("pitch_deg", [-12.0, -5.0, 4.0])
def test_pitched_projection_agrees_with_the_renderers_camera(pitch_deg):
    cam = CameraConfig(width_px=192, height_px=96, pitch_deg=pitch_deg)
    proj = GroundProjection(cam, offset_m=0.0)
    xyz = np.column_stack([GROUND.numpy(), np.zeros(len(GROUND))])
    uv = ego_to_pixel(xyz, cam)
    assert np.allclose(proj.ego_to_image(GROUND).numpy(), uv, atol=1e-6)
    assert np.allclose(proj.image_to_ego(torch.from_numpy(uv)).numpy(), pixel_to_ground(uv, cam), atol=1e-6)


def test_pitched_projection_round_trip_with_offset():
    proj = GroundProjection(CameraConfig(width_px=192, height_px=96, pitch_deg=-10.0))
    back = proj.image_norm_to_ego(proj.ego_to_image_norm(GROUND))
    assert torch.allclose(back, GROUND, atol=1e-6)


def test_projection_round_trip_with_offset():
    proj = GroundProjection(CameraConfig())
    back = proj.image_norm_to_ego(proj.ego_to_image_norm(GROUND))
    assert torch.allclose(back, GROUND, atol=1e-6)
    near = torch.tensor([[2.5, 0.0]], dtype=torch.float64)  # at the bumper: in view thanks to the 4 m offset
    uv = proj.ego_to_image(near)[0]
    assert 0 <= uv[1] <= proj.camera.height_px


def test_projection_is_differentiable():
    proj = GroundProjection(CameraConfig())
    n = torch.tensor([[0.1, 0.5]], requires_grad=True)
    proj.image_norm_to_ego(n).sum().backward()
    assert n.grad is not None and torch.isfinite(n.grad).all()


def test_crop_frame_round_trip_and_matches_bev_sensor():
    n = ego_to_crop_norm(GROUND)
    assert torch.allclose(crop_norm_to_ego(n), GROUND, atol=1e-9)
    colrow = (n.numpy() + 1) / 2 * 192 - 0.5
    assert np.allclose(crop_pixel_to_ego(colrow), GROUND.numpy(), atol=1e-9)


def test_the_virtual_camera_stands_4_m_behind_the_camera_mount():
    cam = CameraConfig(width_px=192, height_px=96)
    proj = GroundProjection(cam)
    f_px, _, c_y = camera_intrinsics(cam)
    uv = torch.tensor([[96.0, 60.0], [30.0, 80.0], [150.0, 95.0]], dtype=torch.float64)
    depth_m = f_px * cam.mount_z_m / (uv[:, 1] - c_y)
    assert torch.allclose(proj.image_to_ego(uv)[:, 0], depth_m + cam.mount_x_m - 4.0, atol=1e-9)
