"""Training on 2 ranks (a real gloo process group on this machine): 2 ranks of batch B step as 1 rank of 2B, a
smoke stage trains on 2 ranks (spawned, or by torchrun), resumes, and its checkpoint drives."""

import json
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from torch.utils.data import Dataset

from lbc.agents.checkpoints import load_checkpoint
from lbc.data.collect import collect
from lbc.errors import LbcError
from lbc.profiles import get_profile
from lbc.train.common import fit
from lbc.train.distributed import launch, rank, world_size

SMOKE = get_profile("smoke")


class Pairs(Dataset):
    """64 fixed (x, y) pairs of a noisy linear map."""

    def __init__(self):
        rng = np.random.default_rng(0)
        self.x = torch.tensor(rng.normal(size=(64, 4)), dtype=torch.float32)
        self.y = self.x @ torch.tensor([1.0, -2.0, 0.5, 3.0]) + 0.1 * torch.tensor(rng.normal(size=64))
        self.epoch = 0

    def __len__(self) -> int:
        return len(self.x)

    def __getitem__(self, i: int) -> dict:
        return {"index": torch.tensor(i), "x": self.x[i], "y": self.y[i]}


class NullLog:
    def add_scalar(self, *args) -> None:
        pass


def fit_line(batch_size: int) -> dict:
    """A linear net fitted for 2 epochs (Adam) by :func:`lbc.train.common.fit`; its weights and every sample's
    last loss, as rank 0 sees them."""
    torch.manual_seed(0)
    net = torch.nn.Linear(4, 1)
    opt = torch.optim.Adam(net.parameters(), lr=0.05)
    cfg = SimpleNamespace(batch_size=batch_size, epochs=2, max_iters=None, log_every=1)
    losses = {}
    result = fit(net, opt, Pairs(), cfg, seed=3, workers=0, progress=False, desc="line",
                 sample_loss=lambda model, batch, step: (model(batch["x"]).squeeze(1) - batch["y"]) ** 2,
                 validate=lambda: 0.0, publish=lambda v, s: None, log=NullLog(), state_path=None,
                 record_losses=lambda idx, l: losses.update(zip(idx.tolist(), l.tolist())))
    return {"weight": net.weight.detach().clone(), "bias": net.bias.detach().clone(), "steps": result["steps"],
            "losses": losses, "ranks": world_size(), "rank": rank()}


def test_two_ranks_of_batch_b_step_as_one_rank_of_batch_2b():
    one = fit_line(16)
    two = launch(2, fit_line, 8)
    assert one["ranks"] == 1 and two["ranks"] == 2 and two["rank"] == 0
    assert two["steps"] == one["steps"] == 8  # 64 samples, global batch 16, 2 epochs
    torch.testing.assert_close(two["weight"], one["weight"], rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(two["bias"], one["bias"], rtol=1e-5, atol=1e-6)
    assert sorted(two["losses"]) == sorted(one["losses"]) == list(range(64))  # every rank's samples recorded
    np.testing.assert_allclose([two["losses"][i] for i in range(64)], [one["losses"][i] for i in range(64)],
                               rtol=1e-4, atol=1e-6)


def fail_on_rank_one() -> None:
    """Rank 1 fails while rank 0 waits in a collective for it."""
    if rank() == 1:
        raise LbcError("rank 1 found no frames")
    torch.distributed.all_reduce(torch.zeros(1))


def test_an_error_on_one_rank_ends_every_rank_with_its_line():
    with pytest.raises(LbcError, match="^rank 1 found no frames$"):
        launch(2, fail_on_rank_one)


def train_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lbc.cli", "train", *args, "--profile", "smoke", "--workers", "0",
                           "--quiet"], capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    root = tmp_path_factory.mktemp("ddp")
    collect(root / "data", SMOKE, episodes=2, progress=False)
    return root / "data"


def test_a_stage_trains_on_two_ranks_resumes_and_its_checkpoint_drives(data, tmp_path):
    from lbc.benchmark.runner import BenchmarkConfig, run_benchmark

    out = tmp_path / "priv"
    r = train_cli("privileged", "--data", str(data), "--out", str(out), "--nproc", "2")
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout.strip().splitlines()[-1])  # printed once, by rank 0
    assert len(r.stdout.strip().splitlines()) == 1 and 1 <= result["steps"] <= SMOKE.privileged.max_iters
    before = load_checkpoint(out / "model.pt", "privileged")["model"]
    again = train_cli("privileged", "--data", str(data), "--out", str(out), "--nproc", "2")
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout.strip().splitlines()[-1])["steps"] == result["steps"]  # finished: no new step
    after = load_checkpoint(out / "model.pt", "privileged")["model"]
    assert all(torch.equal(before[k], after[k]) for k in before)
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="privileged", checkpoint=str(out / "model.pt"),
                          tasks="straight", seeds=1, max_steps=20)
    summary = run_benchmark(cfg, tmp_path / "bench", episodes=1, progress=False)
    record = json.loads((tmp_path / "bench" / "episodes.jsonl").read_text().splitlines()[0])
    assert summary["episodes"] == 1 and record["error"] is None and record["steps"] > 0


def test_torchrun_ranks_train_as_nproc_ranks(data, tmp_path):
    """Ranks started by torchrun join its process group: the checkpoint of ``--nproc 2``, printed once."""
    spawned = train_cli("privileged", "--data", str(data), "--out", str(tmp_path / "spawned"), "--nproc", "2")
    assert spawned.returncode == 0, spawned.stderr
    r = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2", "-m",
                        "lbc.cli", "train", "privileged", "--profile", "smoke", "--workers", "0", "--quiet", "--data",
                        str(data), "--out", str(tmp_path / "torchrun")], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    (line,) = r.stdout.strip().splitlines()
    assert json.loads(line)["steps"] == json.loads(spawned.stdout)["steps"]
    one = load_checkpoint(tmp_path / "spawned" / "model.pt", "privileged")["model"]
    two = load_checkpoint(tmp_path / "torchrun" / "model.pt", "privileged")["model"]
    assert all(torch.allclose(one[k].float(), two[k].float(), rtol=1e-5, atol=1e-6) for k in one)


def test_the_camera_stages_distil_and_drive_dagger_on_two_ranks(data, tmp_path):
    """Rank 0 drives DAgger's rollouts; both ranks train on the buffer it wrote."""
    teacher = str(tmp_path / "priv" / "model.pt")
    priv = train_cli("privileged", "--data", str(data), "--out", str(tmp_path / "priv"))
    assert priv.returncode == 0, priv.stderr
    r = train_cli("distill", "--data", str(data), "--out", str(tmp_path / "distill"), "--teacher", teacher,
                  "--nproc", "2")
    assert r.returncode == 0, r.stderr
    assert load_checkpoint(tmp_path / "distill" / "model.pt", "camera")["profile"] == "smoke"
    assert (tmp_path / "distill" / "tb").is_dir() and (tmp_path / "distill" / "result.json").exists()
    r = train_cli("dagger", "--data", str(data), "--out", str(tmp_path / "dagger"), "--teacher", teacher, "--init",
                  str(tmp_path / "distill" / "model.pt"), "--town", "town02", "--nproc", "2")
    assert r.returncode == 0, r.stderr
    (iteration,) = json.loads(r.stdout.strip().splitlines()[-1])["history"]
    assert iteration["frames"] == SMOKE.dagger.frames_per_iteration and iteration["train_steps"] >= 1
    assert load_checkpoint(tmp_path / "dagger" / "model.pt", "camera")["stage"] == "dagger"


def test_bad_rank_counts_are_one_clear_line(data, tmp_path):
    r = train_cli("privileged", "--data", str(data), "--out", str(tmp_path / "p"), "--nproc", "0")
    assert r.returncode == 2 and r.stderr.strip() == "lbc: error: --nproc must be >= 1, got 0"


def test_a_failing_rank_is_one_line_on_the_command_line(tmp_path):
    missing = tmp_path / "no-data"
    r = train_cli("privileged", "--data", str(missing), "--out", str(tmp_path / "p"), "--nproc", "2")
    assert r.returncode == 2
    assert r.stderr.strip() == f"lbc: error: dataset folder '{missing}' does not exist; run `lbc collect --out " \
                               f"{missing}` first"
