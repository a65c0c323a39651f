"""What every stage shares: device, seeding, resumable training state, config files, batching, logging, the training
loop (a model file's I/O is :mod:`lbc.agents.checkpoints`)."""

from __future__ import annotations

import contextlib
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset
from tqdm import tqdm

from lbc.agents.checkpoints import save_checkpoint
from lbc.errors import LbcError
from lbc.fileio import write_json_atomic
from lbc.runtime import runtime_environment
from lbc.train.distributed import gather_objects, is_main, mean_over_ranks, on_main, shard, world_size, wrap

# Training keeps nets and image batches channels-last (NHWC): oneDNN's CPU convolutions run faster so. Driving agents
# keep PyTorch's default layout.
TRAIN_MEMORY_FORMAT = torch.channels_last


def write_stage_result(out: Path, result: dict[str, Any]) -> dict[str, Any]:
    """``result`` with the environment it ran in (CPU model, cores, versions), written to ``out/result.json``."""
    result = {**result, "environment": runtime_environment(with_torch_cpu=True)}
    write_json_atomic(Path(out) / "result.json", result)
    return result


def pick_device() -> torch.device:
    """CUDA when present, else the CPU."""
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def seed_everything(seed: int) -> None:
    torch.manual_seed(seed)
    np.random.seed(seed % 2**32)  # only for third-party code; ours passes explicit generators


def _differing_keys(old: Any, new: Any, prefix: str = "") -> list[str]:
    """The dotted paths of the leaves where two nested dicts differ."""
    if not (isinstance(old, dict) and isinstance(new, dict)):
        return [prefix] if old != new else []
    return [path for key in sorted(set(old) | set(new))
            for path in _differing_keys(old.get(key), new.get(key), f"{prefix}.{key}" if prefix else key)]


def save_on_main(path: Path, payload: dict[str, Any]) -> None:
    """:func:`save_checkpoint` by rank 0 alone (every rank where training is not distributed)."""
    if is_main():
        save_checkpoint(path, payload)


def prepare_out(out: Path, config: dict[str, Any]) -> dict[str, Any] | None:
    """Create ``out``, write ``config.json`` (rank 0); return the resume state in ``out/last.pt`` if any (every
    rank reads it).

    A folder that holds a run with a different config is refused (one clear error); one where a run stopped
    before it wrote anything but its config (e.g. at a wrong ``--init``) is started afresh."""
    out = Path(out)
    on_main(lambda: _write_config(out, config))
    last = out / "last.pt"
    if last.exists():
        try:
            return torch.load(last, map_location="cpu", weights_only=False)
        except Exception:
            raise LbcError(f"{last} is corrupt; delete it to restart this stage from scratch") from None
    return None


def _write_config(out: Path, config: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    cfg_path = out / "config.json"
    ran = any(p.name not in ("config.json", "tb") for p in out.iterdir())
    if cfg_path.exists() and ran:
        try:
            old = json.loads(cfg_path.read_text())
        except json.JSONDecodeError:
            old = None
        new = json.loads(json.dumps(config))
        old = old if isinstance(old, dict) else None  # not a config: rewritten, as a corrupt one
        if old is not None and old != new:
            diff = _differing_keys(old, new)
            shown = ", ".join(diff[:4]) + (f" and {len(diff) - 4} more" if len(diff) > 4 else "")
            raise LbcError(f"{out} holds a run with another config ({shown} differ); use another --out")
    write_json_atomic(cfg_path, config)


def group_share_weights(weights: np.ndarray, second: np.ndarray, share: float) -> np.ndarray:
    """``weights`` rescaled so the frames flagged ``second`` get ``share`` of the total draw probability; each
    group keeps its own relative weights (a group that is empty gets nothing)."""
    w = np.asarray(weights, np.float64)
    second = np.asarray(second, bool)
    share = min(max(float(share), 0.0), 1.0)
    out = np.zeros_like(w)
    for mask, part in ((~second, 1.0 - share), (second, share)):
        total = w[mask].sum()
        if total > 0:
            out[mask] = w[mask] / total * part
    return out if out.sum() > 0 else np.ones_like(w)


def epoch_batches(n: int, batch_size: int, seed: int, epoch: int, start_batch: int = 0,
                  weights: np.ndarray | None = None) -> list[list[int]]:
    """The epoch's batches of dataset indices (a seeded permutation, or weighted resampling)."""
    rng = np.random.default_rng((seed, epoch))
    if weights is None:
        order = rng.permutation(n)
    else:
        p = np.asarray(weights, np.float64)
        order = rng.choice(n, size=n, replace=True, p=p / p.sum())
    batches = [order[i:i + batch_size].tolist() for i in range(0, n, batch_size)]
    return batches[start_batch:]


def make_loader(ds: Dataset, batches: list[list[int]], workers: int) -> DataLoader:
    return DataLoader(ds, batch_sampler=batches, num_workers=workers, persistent_workers=False,
                      prefetch_factor=4 if workers else None)


def to_device(batch: dict[str, torch.Tensor], device: torch.device) -> dict[str, torch.Tensor]:
    """A batch on ``device``, its images (4-D tensors) in the training layout."""
    return {k: v.to(device, non_blocking=True, memory_format=TRAIN_MEMORY_FORMAT) if v.dim() == 4
            else v.to(device, non_blocking=True) for k, v in batch.items()}


def to_train_layout(net: torch.nn.Module) -> torch.nn.Module:
    """``net`` with its weights in the training layout (in place; returned for chaining)."""
    return net.to(memory_format=TRAIN_MEMORY_FORMAT)


class _NoLog:
    """The log of a rank other than 0: it writes nothing."""

    def add_scalar(self, *args: Any, **kwargs: Any) -> None:
        pass

    def close(self) -> None:
        pass


def tensorboard(out: Path):
    """A TensorBoard SummaryWriter in ``out/tb`` (rank 0; the other ranks log nothing)."""
    if not is_main():
        return _NoLog()
    from torch.utils.tensorboard import SummaryWriter

    return SummaryWriter(str(Path(out) / "tb"))


CHECKPOINT_EVERY_BATCHES = 200


def lr_factor(cfg: Any, step: int, total_steps: int) -> float:
    """Share of the base learning rate at ``step``: 1 (constant) or a cosine decay to
    ``cfg.final_lr_fraction`` at ``total_steps``."""
    if getattr(cfg, "lr_schedule", "constant") != "cosine" or total_steps <= 1:
        return 1.0
    floor = cfg.final_lr_fraction
    progress = min(step / (total_steps - 1), 1.0)
    return floor + (1.0 - floor) * 0.5 * (1.0 + math.cos(math.pi * progress))


PRECISIONS = ("fp32", "bf16")


def training_autocast(cfg: Any, device: torch.device):
    """The context a training step's forward runs in: bfloat16 autocast for ``cfg.precision == "bf16"``, else none."""
    precision = getattr(cfg, "precision", "fp32")
    if precision not in PRECISIONS:
        raise LbcError(f"training precision must be one of {', '.join(PRECISIONS)}; got {precision!r}")
    if precision == "fp32":
        return contextlib.nullcontext()
    return torch.autocast(device.type, dtype=torch.bfloat16)


def optimisation_step(opt: torch.optim.Optimizer, autocast, per_sample_loss) -> tuple[torch.Tensor, torch.Tensor]:
    """One optimisation step: ``per_sample_loss()`` runs under ``autocast`` (``training_autocast``) and is taken in
    float32, its mean back-propagated and applied; returns (per-sample losses, their mean)."""
    with autocast:
        per_sample = per_sample_loss().float()
    loss = per_sample.mean()
    opt.zero_grad(set_to_none=True)
    loss.backward()
    opt.step()
    return per_sample, loss


def fit(net: torch.nn.Module, opt: torch.optim.Optimizer, ds: Any, cfg: Any, *, seed: int, workers: int,
        progress: bool, desc: str, sample_loss, validate, publish, log, state_path: Path | None,
        resume: dict[str, Any] | None = None, epochs: int | None = None, epoch_offset: int = 0,
        weights: np.ndarray | None = None, record_losses=None, log_tag=lambda step: "train/loss") -> dict[str, Any]:
    """The training loop every stage shares.

    ``sample_loss(model, batch, step)`` -> per-sample losses of ``model`` (``net``, or the distributed wrapper
    around it); ``validate()`` -> validation loss; ``publish(val_loss, step)`` writes the stage's model;
    ``state_path`` (when given) receives a resumable state every few hundred batches and at each epoch end;
    ``weights`` resample the data (loss-weighted); ``record_losses(indices, losses)`` sees every sample's loss.

    On several ranks (:mod:`lbc.train.distributed`) a step's batch is ``world_size`` times ``cfg.batch_size``, each
    rank training on its share; rank 0 alone validates and writes.
    """
    device = next(net.parameters()).device
    autocast = training_autocast(cfg, device)
    to_train_layout(net)
    model, ranks = wrap(net), world_size()
    epochs = cfg.epochs if epochs is None else epochs
    epoch, batch_in_epoch, step = 0, 0, 0
    if resume is not None:
        net.load_state_dict(resume["model"])
        opt.load_state_dict(resume["optimizer"])
        epoch, batch_in_epoch, step = resume["epoch"], resume["batch_in_epoch"], resume["step"]
    start, samples, val_loss = time.perf_counter(), 0, float("nan")
    base_lrs = [g.get("initial_lr", g["lr"]) for g in opt.param_groups]
    for g, lr in zip(opt.param_groups, base_lrs):
        g["initial_lr"] = lr
    global_batch = cfg.batch_size * ranks
    total_steps = epochs * max(1, -(-len(ds) // global_batch))
    if cfg.max_iters is not None:
        total_steps = min(total_steps, cfg.max_iters)

    def save_state() -> None:
        if state_path is not None and is_main():
            save_checkpoint(state_path, {"model": net.state_dict(), "optimizer": opt.state_dict(), "epoch": epoch,
                                         "batch_in_epoch": batch_in_epoch, "step": step})

    def validate_and_publish() -> float:
        if not is_main():
            return float("nan")
        loss = validate()
        publish(loss, step)
        return loss

    finished = not (epoch < epochs and (cfg.max_iters is None or step < cfg.max_iters))
    if finished:  # a finished run resumed, perhaps killed between its last state and its model: publish it again
        val_loss = validate_and_publish()
    while epoch < epochs and (cfg.max_iters is None or step < cfg.max_iters):
        ds.epoch = epoch_offset + epoch
        batches = epoch_batches(len(ds), global_batch, seed, epoch_offset + epoch, batch_in_epoch, weights)
        if ranks > 1:  # each rank its share; a last batch too small to give every rank a sample is left out
            batches = [shard(b) for b in batches if len(b) >= ranks]
        bar = tqdm(make_loader(ds, batches, workers), total=len(batches), disable=not progress or not is_main(),
                   desc=f"{desc} epoch {epoch + 1}/{epochs}")
        for batch in bar:
            batch = to_device(batch, device)
            for g, lr in zip(opt.param_groups, base_lrs):
                g["lr"] = lr * lr_factor(cfg, step, total_steps)
            per_sample, loss = optimisation_step(opt, autocast, lambda: sample_loss(model, batch, step))
            if record_losses is not None:
                for idx, losses in gather_objects((batch["index"].cpu().numpy(), per_sample.detach().cpu().numpy())):
                    record_losses(idx, losses)
            step += 1
            batch_in_epoch += 1
            samples += len(per_sample) * ranks
            if step % cfg.log_every == 0:
                loss = mean_over_ranks(loss)
                log.add_scalar(log_tag(step), loss.item(), step)
                log.add_scalar("train/lr", opt.param_groups[0]["lr"], step)
                bar.set_postfix(loss=f"{loss.item():.4f}")
            if step % CHECKPOINT_EVERY_BATCHES == 0:
                save_state()
            if cfg.max_iters is not None and step >= cfg.max_iters:
                break
        else:
            epoch, batch_in_epoch = epoch + 1, 0
        save_state()
        val_loss = validate_and_publish()
        log.add_scalar("val/loss", val_loss, step)
    wall = time.perf_counter() - start
    return {"steps": step, "val_loss": round(val_loss, 5), "wall_s": round(wall, 1),
            "samples_per_s": round(samples / wall, 1) if wall > 0 and samples else None}
