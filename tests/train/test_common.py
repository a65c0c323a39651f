import dataclasses
import json
import re

import numpy as np
import pytest
import torch

from lbc.errors import LbcError
from lbc.profiles import TrainConfig, get_profile
from lbc.train import common
from lbc.train.common import fit, group_share_weights, lr_factor, prepare_out


def test_constant_schedule_keeps_the_base_rate():
    cfg = TrainConfig()
    assert [lr_factor(cfg, s, 100) for s in (0, 50, 99)] == [1.0, 1.0, 1.0]


def test_cosine_schedule_decays_from_one_to_the_floor():
    cfg = TrainConfig(lr_schedule="cosine", final_lr_fraction=0.02)
    factors = [lr_factor(cfg, s, 101) for s in range(101)]
    assert factors[0] == pytest.approx(1.0)
    assert factors[50] == pytest.approx(0.51)
    assert factors[-1] == pytest.approx(0.02)
    assert all(a >= b for a, b in zip(factors, factors[1:]))
    assert lr_factor(cfg, 500, 101) == pytest.approx(0.02)  # past the end (resumed longer run)


def test_group_share_weights_give_the_second_group_its_share_and_keep_relative_weights():
    w = np.array([1.0, 3.0, 2.0, 2.0, 4.0])
    second = np.array([False, False, True, True, True])
    out = group_share_weights(w, second, 0.25)
    assert abs(out[second].sum() - 0.25) < 1e-12 and abs(out[~second].sum() - 0.75) < 1e-12
    assert abs(out[1] / out[0] - 3.0) < 1e-12 and abs(out[4] / out[2] - 2.0) < 1e-12
    alone = group_share_weights(w, np.zeros(5, bool), 0.5)  # no second group: the first keeps its weights
    assert np.allclose(alone / alone.sum(), w / w.sum())


def _config(profile) -> dict:
    return {"stage": "dagger", "profile": profile.to_dict(), "seed": 0}


def test_prepare_out_refuses_a_run_whose_config_lacks_a_profile_field(tmp_path):
    profile = get_profile("cpu")
    written = json.loads(json.dumps(_config(profile)))
    del written["profile"]["collect"]["side_views"]  # written by another lbc
    (tmp_path / "config.json").write_text(json.dumps(written))
    (tmp_path / "model.pt").write_bytes(b"")  # that run trained something
    with pytest.raises(LbcError, match=r"profile\.collect\.side_views differ"):
        prepare_out(tmp_path, _config(profile))


def test_prepare_out_names_the_profile_field_that_differs(tmp_path):
    profile = get_profile("cpu")
    prepare_out(tmp_path, _config(profile))
    (tmp_path / "buffer").mkdir()  # the run got as far as its first rollout
    other = dataclasses.replace(profile, dagger=dataclasses.replace(profile.dagger, iterations=9))
    with pytest.raises(LbcError, match=r"profile\.dagger\.iterations differ"):
        prepare_out(tmp_path, _config(other))


def test_prepare_out_starts_afresh_where_a_run_wrote_only_its_config(tmp_path):
    profile = get_profile("cpu")
    prepare_out(tmp_path, {**_config(profile), "init": "wrong.pt"})  # stopped at once, e.g. by a wrong --init
    (tmp_path / "tb").mkdir()
    assert prepare_out(tmp_path, {**_config(profile), "init": "right.pt"}) is None
    assert json.loads((tmp_path / "config.json").read_text())["init"] == "right.pt"


def test_an_init_checkpoint_of_another_net_is_one_clear_error(tmp_path):
    from lbc.profiles import PROFILES
    from lbc.agents.checkpoints import build_net, load_init, model_payload, save_checkpoint

    smoke = PROFILES["smoke"]
    wider = dataclasses.replace(smoke, camera_net=dataclasses.replace(smoke.camera_net, width=16))
    path = tmp_path / "wider.pt"
    save_checkpoint(path, model_payload("camera", wider, build_net("camera", wider), "distill"))
    with pytest.raises(LbcError, match=r"width 16 \(this profile: 8\)"):
        load_init(build_net("camera", smoke), path, "camera")
    net = build_net("camera", wider)
    load_init(net, path, "camera")  # the same net loads
    same = torch.load(path, weights_only=False)["model"]
    assert all(torch.equal(v, same[k]) for k, v in net.state_dict().items())


class _Points(torch.utils.data.Dataset):
    """32 fixed (x, y) pairs of a noisy linear map."""

    def __init__(self):
        g = torch.Generator().manual_seed(0)
        self.x = torch.randn(32, 3, generator=g)
        self.y = self.x @ torch.tensor([[1.0], [-2.0], [0.5]]) + 0.1 * torch.randn(32, 1, generator=g)
        self.epoch = 0

    def __len__(self) -> int:
        return len(self.x)

    def __getitem__(self, i: int) -> dict:
        return {"x": self.x[i], "y": self.y[i]}


class _NoLog:
    def add_scalar(self, *args) -> None:
        pass


def test_a_camera_checkpoint_keeps_the_camera_it_was_trained_with(tmp_path):
    from lbc.agents.learned import load_learned_agent
    from lbc.profiles import PROFILES
    from lbc.agents.checkpoints import build_net, load_init, model_payload, save_checkpoint

    smoke = PROFILES["smoke"]
    pitched = dataclasses.replace(smoke, camera=dataclasses.replace(smoke.camera, pitch_deg=-10.0))
    payload = model_payload("camera", pitched, build_net("camera", pitched), "distill")
    assert payload["camera"]["pitch_deg"] == -10.0 and "camera" not in model_payload(
        "privileged", smoke, build_net("privileged", smoke), "privileged")
    save_checkpoint(tmp_path / "pitched.pt", payload)
    agent = load_learned_agent("camera", tmp_path / "pitched.pt")  # the smoke profile's camera is level
    assert agent.camera_config == pitched.camera and agent.projection.camera == pitched.camera
    with pytest.raises(LbcError, match=r"trained on the images of another camera: pitch_deg -10.0 \(this profile: 0.0\)"):
        load_init(build_net("camera", smoke), tmp_path / "pitched.pt", "camera", smoke.camera)
    load_init(build_net("camera", pitched), tmp_path / "pitched.pt", "camera", pitched.camera)


@pytest.mark.parametrize("record, change, message", [
    ("camera", lambda r: {**r, "lens": 3}, "holds a CameraConfig record that has unknown fields lens; train it again"),
    ("camera", lambda r: None, r"holds an unreadable CameraConfig record \(None\); train it again"),
    ("net", lambda r: {**r, "frames": 1}, "holds a NetConfig record that has unknown fields frames; train it again"),
    ("net", lambda r: {k: v for k, v in r.items() if k != "upsample"}, "holds a NetConfig record that lacks upsample"),
])
def test_a_checkpoint_whose_records_this_lbc_does_not_build_is_one_clear_error(tmp_path, record, change, message):
    from lbc.profiles import PROFILES
    from lbc.agents.checkpoints import build_net, load_checkpoint, model_payload, save_checkpoint

    smoke = PROFILES["smoke"]
    payload = model_payload("camera", smoke, build_net("camera", smoke), "distill")
    save_checkpoint(tmp_path / "model.pt", {**payload, record: change(payload[record])})
    with pytest.raises(LbcError, match=re.escape(f"checkpoint '{tmp_path / 'model.pt'}' ") + message):
        load_checkpoint(tmp_path / "model.pt")


def test_bf16_precision_runs_the_forward_in_bfloat16_and_keeps_float32_weights():
    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(3, 8), torch.nn.ReLU(), torch.nn.Linear(8, 1))
    before = [p.detach().clone() for p in net.parameters()]
    opt = torch.optim.Adam(net.parameters(), lr=1e-2)
    dtypes = []

    def sample_loss(model, batch, step):
        out = model(batch["x"])
        dtypes.append(out.dtype)
        return (out - batch["y"]).abs().mean(dim=1)

    cfg = TrainConfig(epochs=1, batch_size=8, precision="bf16", log_every=1000)
    fit(net, opt, _Points(), cfg, seed=0, workers=0, progress=False, desc="points", sample_loss=sample_loss,
        validate=lambda: 0.0, publish=lambda loss, step: None, log=_NoLog(), state_path=None)
    assert dtypes and set(dtypes) == {torch.bfloat16}
    assert all(p.dtype == torch.float32 for p in net.parameters())
    assert any(not torch.equal(a, b) for a, b in zip(before, net.parameters()))  # it trained


def test_an_unknown_training_precision_is_one_clear_error():
    with pytest.raises(LbcError, match="training precision must be one of fp32, bf16; got 'fp16'"):
        common.training_autocast(TrainConfig(precision="fp16"), torch.device("cpu"))
