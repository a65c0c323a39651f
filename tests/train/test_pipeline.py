"""collect -> train privileged -> recover -> distill -> dagger (and direct) end to end, smoke profile, real SUMO."""

import dataclasses
import json
import shutil
import subprocess
import sys

import numpy as np
import pytest
import torch

from lbc.agents.checkpoints import load_checkpoint
from lbc.data.collect import collect
from lbc.errors import LbcError
from lbc.profiles import get_profile
from lbc.train.dagger import student_share, train_dagger
from lbc.train.distill import train_camera
from lbc.train.privileged import train_privileged
from lbc.train.recover import draw_weights, train_recover

SMOKE = get_profile("smoke")


@pytest.fixture(scope="module")
def chain(tmp_path_factory):
    root = tmp_path_factory.mktemp("chain")
    collect(root / "data", SMOKE, episodes=2, progress=False)
    out = {"root": root, "data": root / "data"}
    out["privileged"] = train_privileged(SMOKE, root / "data", root / "priv", workers=0, progress=False)
    out["recover"] = train_recover(SMOKE, root / "data", root / "recover", init=root / "priv" / "model.pt",
                                   workers=0, rollout_workers=2, progress=False)
    out["distill"] = train_camera(SMOKE, root / "data", root / "distill", teacher_path=root / "priv" / "model.pt",
                                  workers=0, progress=False)
    out["dagger"] = train_dagger(SMOKE, root / "data", root / "dagger", teacher_path=root / "priv" / "model.pt",
                                 init=root / "distill" / "model.pt", town="town02", workers=0, progress=False)
    out["direct"] = train_camera(SMOKE, root / "data", root / "direct", teacher_path=None, workers=0, progress=False)
    return out


def test_every_stage_writes_model_and_config(chain):
    root = chain["root"]
    for stage, kind in (("priv", "privileged"), ("recover", "privileged"), ("distill", "camera"), ("dagger", "camera"),
                        ("direct", "camera")):
        payload = load_checkpoint(root / stage / "model.pt", kind)
        assert payload["profile"] == "smoke"
        cfg = json.loads((root / stage / "config.json").read_text())
        assert cfg["profile"]["name"] == "smoke"
        assert (root / stage / "tb").is_dir()
    hist = chain["dagger"]["history"]
    assert hist[0]["frames"] > 0 and hist[0]["student_share"] == 0.5
    assert list((root / "dagger" / "buffer" / "episodes").glob("ep_000_*"))


def test_dagger_on_the_taken_branch_trains_another_student_from_the_same_rollouts(chain, tmp_path):
    root = chain["root"]
    train_dagger(SMOKE, root / "data", tmp_path / "taken", teacher_path=root / "priv" / "model.pt",
                 init=root / "distill" / "model.pt", town="town02", branches="taken", workers=0, progress=False)
    assert json.loads((tmp_path / "taken" / "config.json").read_text())["branches"] == "taken"
    assert json.loads((root / "dagger" / "config.json").read_text())["branches"] == "all"
    taken = load_checkpoint(tmp_path / "taken" / "model.pt", "camera")["model"]
    white_box = load_checkpoint(root / "dagger" / "model.pt", "camera")["model"]
    assert any(not torch.equal(taken[k], white_box[k]) for k in taken)  # the loss saw other targets


def test_dagger_reuses_the_teacher_labels_of_its_distillation(chain):
    from lbc.train.teacher_labels import LABELS_FILE, labels_key, load_labels

    root = chain["root"]
    key = labels_key(root / "priv" / "model.pt", root / "data", SMOKE)
    distilled, dagger = load_labels(root / "distill" / LABELS_FILE, key), load_labels(root / "dagger" / LABELS_FILE, key)
    assert distilled and set(dagger) == set(distilled)  # the expert's training episodes, no buffer episodes
    for name, arr in distilled.items():
        np.testing.assert_array_equal(dagger[name], arr)


def test_stages_train_channels_last_and_the_train_benchmark_times_them(chain):
    """Training holds nets and image batches channels-last (TRAIN_MEMORY_FORMAT); ``lbc speed train`` times the same."""
    from lbc.speed.train import run_train_benchmark

    for stage, kind in (("priv", "privileged"), ("distill", "camera"), ("dagger", "camera")):
        state = load_checkpoint(chain["root"] / stage / "model.pt", kind)["model"]
        convs = [t for t in state.values() if t.dim() == 4 and t.shape[1] > 1 and t.shape[2] > 1]
        assert convs and all(t.is_contiguous(memory_format=torch.channels_last) for t in convs)
    records = run_train_benchmark(SMOKE, chain["data"], batches=2, workers=0)
    assert [r["stage"] for r in records] == ["privileged", "distill", "direct"]
    assert all(r["samples_per_s"] > 0 and r["loader_frames_per_s"] > 0 and r["memory_format"] == "channels_last"
               for r in records)
    assert records[1]["teacher_label_views_per_s"] > 0 and records[1]["side_view_share"] == SMOKE.distill.side_view_share
    assert [r["precision"] for r in records] == ["fp32"] * 3  # the profile's


def test_the_train_benchmark_times_every_stage_at_the_precision_asked(chain, capsys):
    from lbc.cli import main

    assert main(["speed", "train", "--profile", "smoke", "--data", str(chain["data"]), "--batches", "2",
                 "--precision", "bf16", "--json"]) == 0
    records = json.loads(capsys.readouterr().out)
    assert [r["precision"] for r in records] == ["bf16"] * 3 and all(r["samples_per_s"] > 0 for r in records)


def test_training_moves_the_weights(chain):
    root = chain["root"]
    for before, after in (("distill", "dagger"), ("priv", "recover")):
        a = load_checkpoint(root / before / "model.pt")["model"]
        b = load_checkpoint(root / after / "model.pt")["model"]
        assert any(not torch.equal(a[k], b[k]) for k in a if a[k].is_floating_point())


def test_recover_labels_expert_futures_and_agent_frames_near_the_route(chain):
    from lbc.data.dataset import FUTURE_FRAMES, FrameIndex, load_episodes

    hist = chain["recover"]["history"]
    assert hist[0]["takeovers"] > 0 and hist[0]["labelled_frames"] >= SMOKE.recover.labelled_frames_per_iteration
    eps = load_episodes(chain["root"] / "recover" / "buffer", SMOKE)
    assert all(ep.meta["kind"] == "recover" and len(ep["expert"]) == len(ep) == len(ep["labels"]) for ep in eps)
    assert any(ep["expert"].any() and not ep["expert"].all() for ep in eps)  # both drivers took turns
    kinds = set()
    for e, t in FrameIndex(eps, need_future=True).pairs:
        ep = eps[e]
        by_expert = bool(ep["expert"][t:t + FUTURE_FRAMES].all())
        labelled = bool(np.isfinite(ep["labels"][t]).all())
        assert by_expert != labelled  # an agent-driven frame has a route label, an expert-driven one its future
        assert not (labelled and ep["expert"][t])
        kinds.add(by_expert)
    assert kinds == {True, False}
    model = chain["root"] / "recover" / "model.pt"
    stamp = model.stat().st_mtime_ns
    again = train_recover(SMOKE, chain["data"], chain["root"] / "recover", init=chain["root"] / "priv" / "model.pt",
                          workers=0, progress=False)
    assert again["history"] == hist and model.stat().st_mtime_ns == stamp  # finished: resumes to nothing


def test_recover_draw_weights_give_the_share():
    w = draw_weights(300, 100, 0.5)
    assert abs(w[300:].sum() / w.sum() - 0.5) < 1e-12 and len(w) == 400
    assert (draw_weights(5, 0, 0.5) == 1).all()


def test_rerun_resumes_instead_of_restarting(chain):
    root = chain["root"]
    again = train_privileged(SMOKE, root / "data", root / "priv", workers=0, progress=False)
    assert again["steps"] == chain["privileged"]["steps"]  # already finished: no new steps


def test_a_finished_stage_rerun_publishes_its_model_again(chain, tmp_path):
    """Killed after its last resume state but before its model (here: the model deleted), a rerun writes it."""
    import shutil

    out = tmp_path / "distill"
    shutil.copytree(chain["root"] / "distill", out)
    before = load_checkpoint(out / "model.pt", "camera")["model"]
    (out / "model.pt").unlink()
    again = train_camera(SMOKE, chain["data"], out, teacher_path=chain["root"] / "priv" / "model.pt", workers=0,
                         progress=False)
    assert again["steps"] == chain["distill"]["steps"] and np.isfinite(again["val_loss"])
    after = load_checkpoint(out / "model.pt", "camera")["model"]
    assert all(torch.equal(before[k], after[k]) for k in before)


def test_privileged_stage_trains_with_the_junction_weight(chain, tmp_path):
    profile = dataclasses.replace(SMOKE, privileged=dataclasses.replace(SMOKE.privileged, junction_weight=2.0))
    result = train_privileged(profile, chain["data"], tmp_path / "weighted", workers=0, progress=False)
    assert result["steps"] > 0 and (tmp_path / "weighted" / "model.pt").exists()
    config = json.loads((tmp_path / "weighted" / "config.json").read_text())
    assert config["profile"]["privileged"]["junction_weight"] == 2.0


def test_camera_stages_draw_with_the_frame_weights(chain, tmp_path, monkeypatch):
    """Distillation and DAgger hand ``fit`` their profile's frame weights (here junction frames x 4); DAgger's
    first iteration, whose loss weights are all equal, exactly them."""
    import lbc.data.dataset as dataset_module
    import lbc.train.dagger as dagger_module
    import lbc.train.distill as distill_module

    def junction_frames(ds):  # the smoke episodes pass no junction: every other sample counts as one
        return np.arange(len(ds)) % 2 == 0

    monkeypatch.setattr(dataset_module, "junction_frames", junction_frames)
    drawn = []
    for module in (distill_module, dagger_module):
        real_fit = module.fit

        def spy(net, opt, ds, cfg, *args, _fit=real_fit, **kwargs):
            drawn.append((ds, kwargs.get("weights")))
            return _fit(net, opt, ds, cfg, *args, **kwargs)

        monkeypatch.setattr(module, "fit", spy)
    profile = dataclasses.replace(SMOKE, distill=dataclasses.replace(SMOKE.distill, junction_weight=4.0))
    teacher = chain["root"] / "priv" / "model.pt"
    seed = 3
    train_camera(profile, chain["data"], tmp_path / "distill", teacher_path=teacher, seed=seed, workers=0,
                 progress=False)
    train_dagger(profile, chain["data"], tmp_path / "dagger", teacher_path=teacher,
                 init=chain["root"] / "distill" / "model.pt", town="town02", seed=seed, workers=0, progress=False)
    assert len(drawn) == 2
    for ds, weights in drawn:
        np.testing.assert_array_equal(weights, np.where(junction_frames(ds), 4.0, 1.0))
    assert all((weights == 4.0).any() for _, weights in drawn)  # there were junction frames to weight
    config = json.loads((tmp_path / "dagger" / "config.json").read_text())
    assert config["profile"]["distill"]["junction_weight"] == 4.0


def test_a_train_command_writes_its_result_with_the_machine_it_ran_on(chain, tmp_path):
    out = tmp_path / "priv"
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "train", "privileged", "--profile", "smoke", "--data",
                        str(chain["data"]), "--out", str(out), "--workers", "0", "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    printed = json.loads(r.stdout)
    assert json.loads((out / "result.json").read_text()) == printed
    assert printed["steps"] == chain["privileged"]["steps"] and printed["wall_s"] > 0
    env = printed["environment"]
    assert env["cpus"] >= 1 and env["cpu_model"] and env["torch_cpu_capability"]


def test_learned_agents_drive(chain):
    root = chain["root"]
    for agent, ckpt in (("privileged", root / "priv" / "model.pt"), ("camera", root / "dagger" / "model.pt")):
        r = subprocess.run([sys.executable, "-m", "lbc.cli", "drive", "--agent", agent, "--checkpoint", str(ckpt),
                            "--town", "town02", "--steps", "15", "--quiet", "--video", str(root / f"{agent}.mp4")],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["steps"] == 15 and (root / f"{agent}.mp4").stat().st_size > 0


def test_bad_inputs_are_clear(chain, tmp_path):
    root = chain["root"]
    (tmp_path / "empty").mkdir()
    with pytest.raises(LbcError, match="holds no episodes"):
        train_privileged(SMOKE, tmp_path / "empty", tmp_path / "o1", workers=0, progress=False)
    with pytest.raises(LbcError, match="collected with profile 'smoke', not 'cpu'"):
        train_privileged(get_profile("cpu"), root / "data", tmp_path / "o2", workers=0, progress=False)
    with pytest.raises(LbcError, match="holds a camera model, but a privileged model is needed"):
        train_camera(SMOKE, root / "data", tmp_path / "o3", teacher_path=root / "distill" / "model.pt",
                     workers=0, progress=False)
    with pytest.raises(LbcError, match="not found"):
        load_checkpoint(tmp_path / "missing.pt")
    # a dataset and a teacher checkpoint that record no BEV, or another one
    old_data = tmp_path / "old_data"
    old_data.mkdir()
    (old_data / "episodes").symlink_to(root / "data" / "episodes")
    manifest = json.loads((root / "data" / "dataset.json").read_text())
    del manifest["bev"]
    (old_data / "dataset.json").write_text(json.dumps(manifest))
    with pytest.raises(LbcError, match=r"records no BEV; collect it again"):
        train_privileged(SMOKE, old_data, tmp_path / "o4", workers=0, progress=False)
    swept = {**json.loads((root / "data" / "dataset.json").read_text())["bev"], "pedestrian_sweep_s": 0.0}
    (old_data / "dataset.json").write_text(json.dumps({**manifest, "bev": swept}))
    with pytest.raises(LbcError, match=r"was made with another BEV \(pedestrian_sweep_s: 0.0 there, 2.0 now\); collect"):
        train_privileged(SMOKE, old_data, tmp_path / "o4b", workers=0, progress=False)
    (old_data / "dataset.json").write_text(json.dumps({**manifest, "bev": "junk"}))
    with pytest.raises(LbcError, match=r"holds an unreadable BEV record \('junk'\); collect"):
        train_privileged(SMOKE, old_data, tmp_path / "o5", workers=0, progress=False)
    payload = load_checkpoint(root / "priv" / "model.pt")
    del payload["bev"]
    torch.save(payload, tmp_path / "old_teacher.pt")
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "drive", "--agent", "privileged", "--checkpoint",
                        str(tmp_path / "old_teacher.pt"), "--quiet"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "records no BEV" in r.stderr and "lbc train privileged" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "drive", "--agent", "camera", "--checkpoint", str(junk),
                        "--quiet"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.startswith("lbc: error: cannot read checkpoint")
    assert len(r.stderr.strip().splitlines()) == 1


def test_a_dataset_of_another_camera_is_one_clear_error(chain, tmp_path):
    from lbc.data.dataset import load_episodes

    pitched = dataclasses.replace(SMOKE, camera=dataclasses.replace(SMOKE.camera, pitch_deg=-10.0))
    with pytest.raises(LbcError, match=r"recorded by another camera than profile 'smoke''s: pitch_deg 0.0 "
                                       r"\(this profile: -10.0\); collect it again"):
        load_episodes(chain["data"], pitched)
    junk = tmp_path / "junk_camera"
    shutil.copytree(chain["data"] / "episodes" / "ep_00000", junk / "episodes" / "ep_00000")
    meta_path = junk / "episodes" / "ep_00000" / "meta.json"
    meta_path.write_text(json.dumps({**json.loads(meta_path.read_text()), "camera": "level"}))
    with pytest.raises(LbcError, match=r"ep_00000 holds an unreadable CameraConfig record \('level'\); collect it again"):
        load_episodes(junk, SMOKE)
    with pytest.raises(LbcError, match="trained on the images of another camera"):
        train_dagger(pitched, chain["data"], tmp_path / "dagger", teacher_path=chain["root"] / "priv" / "model.pt",
                     init=chain["root"] / "distill" / "model.pt", workers=0, progress=False)


def test_student_share_schedule():
    assert student_share(0) == 0.5
    assert abs(student_share(19) - (0.5 + 0.5 * (1 - 0.95 ** 19))) < 1e-12
    assert all(student_share(i) < student_share(i + 1) < 1.0 for i in range(20))


def test_dagger_rollout_ends_an_episode_where_the_car_leaves_its_route(chain, tmp_path):
    """A student that drifts left leaves its route within seconds; past OFF_ROUTE_M the route's commands no longer
    say where to go, so the teacher's labels would be for a command that does not apply: the episode ends."""
    import dataclasses

    from lbc.agents.registry import make_agent
    from lbc.train.dagger import rollout

    class DriftLeft:
        def reset(self) -> None:
            pass

        def act(self, obs) -> list[float]:
            return [0.15, 0.4, 0.0]  # steer, throttle, brake

    profile = dataclasses.replace(SMOKE, dagger=dataclasses.replace(SMOKE.dagger, frames_per_iteration=120))
    teacher = make_agent("privileged", chain["root"] / "priv" / "model.pt")
    stats = rollout(DriftLeft(), teacher, profile, tmp_path, 60, "town01", 0, False)  # the student drives 98 %
    metas = [json.loads((e / "meta.json").read_text()) for e in sorted((tmp_path / "episodes").glob("ep_060_*"))]
    assert stats["off_route"] >= 1 and stats["off_route"] == sum(m["end"] == "off_route" for m in metas)
    assert all(m["end"] == "off_route" for m in metas[:-1])  # the last one may be cut by the frame budget
    assert all(m["n_frames"] < 100 for m in metas)  # OFF_ROUTE_M off within 10 s


def test_a_benchmark_drives_with_the_controller_it_was_told_and_records_it(chain, tmp_path):
    from lbc.agents.control import CAMERA_CONTROLLER
    from lbc.benchmark.runner import BenchmarkConfig, EpisodeRunner, run_benchmark

    ckpt = str(chain["root"] / "dagger" / "model.pt")
    cfg = BenchmarkConfig(suite="nocrash", town="town02", agent="camera", checkpoint=ckpt, tasks="empty", seeds=1,
                          routes=1, weathers="train", weather_mode="cycle", max_steps=20,
                          controller_overrides={"brake_below_mps": 0.25, "max_throttle": 0.5})
    assert run_benchmark(cfg, tmp_path, progress=False)["episodes"] == 1
    recorded = json.loads((tmp_path / "config.json").read_text())
    assert recorded["controller_overrides"] == {"brake_below_mps": 0.25, "max_throttle": 0.5}
    assert recorded["controller"]["brake_below_mps"] == 0.25 and recorded["controller"]["max_throttle"] == 0.5
    assert recorded["controller"]["speed_window"] == CAMERA_CONTROLLER.speed_window
    assert recorded["environment"]["torch_cpu_capability"] and recorded["environment"]["eclipse-sumo"]
    driven = EpisodeRunner(cfg).agent.controller.cfg
    assert (driven.brake_below_mps, driven.max_throttle, driven.lateral) == (0.25, 0.5, CAMERA_CONTROLLER.lateral)
    plain = dataclasses.replace(cfg, controller_overrides={})
    with pytest.raises(LbcError, match="controller_overrides"):  # a resume must drive the same controller
        run_benchmark(plain, tmp_path, progress=False)


def test_a_benchmark_records_when_the_controller_creeps(chain, tmp_path):
    """A student braked at every step (threshold 50 m/s) still sets off when its creep is due; the record says when."""
    from lbc.benchmark.records import EPISODES_FILE, read_records
    from lbc.benchmark.runner import BenchmarkConfig, run_benchmark

    ckpt = str(chain["root"] / "dagger" / "model.pt")
    cfg = BenchmarkConfig(suite="nocrash", town="town02", agent="camera", checkpoint=ckpt, tasks="empty", seeds=1,
                          routes=1, weathers="train", weather_mode="cycle", max_steps=30,
                          controller_overrides={"brake_below_mps": 50.0, "creep_after_s": 0.5, "creep_mps": 60.0})
    run_benchmark(cfg, tmp_path / "creep", progress=False)
    plain = {"brake_below_mps": 50.0, "creep_after_s": 0.0}
    run_benchmark(dataclasses.replace(cfg, controller_overrides=plain), tmp_path / "plain", progress=False)
    (creep,), (plain,) = (read_records(tmp_path / name / EPISODES_FILE) for name in ("creep", "plain"))
    assert creep.creep_times_s and creep.creep_times_s[0] == 0.4  # standing from the first step: 5 steps = 0.5 s
    assert creep.distance_m > 1.0 and plain.distance_m < 0.1 and plain.creep_times_s is None


def test_dagger_rollouts_take_the_towns_of_a_list_in_turn(chain, tmp_path):
    from lbc.agents.checkpoints import net_from_checkpoint
    from lbc.agents.learned import CameraAgent, PrivilegedAgent
    from lbc.train.dagger import rollout

    # routes of 20-40 m end within their time limit (at most 49 s): 1,200 frames hold two episodes or more
    profile = dataclasses.replace(SMOKE, collect=dataclasses.replace(SMOKE.collect, min_route_m=20.0, max_route_m=40.0),
                                  dagger=dataclasses.replace(SMOKE.dagger, frames_per_iteration=1200))
    student = CameraAgent(net_from_checkpoint(load_checkpoint(chain["root"] / "dagger" / "model.pt", "camera"))[0],
                          profile)
    teacher = PrivilegedAgent(net_from_checkpoint(load_checkpoint(chain["root"] / "priv" / "model.pt"))[0], profile)
    stats = rollout(student, teacher, profile, tmp_path, 0, "town02,gen:1:small", seed=0, progress=False)
    metas = sorted((tmp_path / "episodes").glob("ep_000_*/meta.json"))
    towns = [json.loads(m.read_text())["town"] for m in metas]
    assert stats["episodes"] >= 2 and towns[:2] == ["town02", "gen:1:small:carla"]
