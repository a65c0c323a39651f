"""Training on several processes: torch.distributed's DistributedDataParallel, gloo on the CPU, nccl on CUDA.

``lbc train STAGE --nproc N`` spawns N ranks on this machine; ``torchrun --nproc-per-node N -m lbc.cli train
STAGE ...`` (one or several nodes) starts them itself. Every rank reads its share of each batch; rank 0 alone
writes the stage's files, drives its rollouts and validates, and its result is the command's.
"""

from __future__ import annotations

import logging
import os
import pickle
import socket
import tempfile
from collections.abc import Callable
from datetime import timedelta
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.distributed as dist

from lbc.errors import LbcError

# a rank waits this long for the others (rank 0's rollouts and validation included) before it gives up
RANK_TIMEOUT = timedelta(hours=6)
# a spawned rank's exit status after an LbcError (its message is in the launcher's folder)
_RANK_ERROR_EXIT = 3


def rank() -> int:
    return dist.get_rank() if dist.is_initialized() else 0


def world_size() -> int:
    return dist.get_world_size() if dist.is_initialized() else 1


def is_main() -> bool:
    return rank() == 0


def backend_for(device: torch.device) -> str:
    return "nccl" if device.type == "cuda" else "gloo"


def on_main(fn: Callable[[], Any]) -> Any:
    """``fn()`` run by rank 0 and its result given to every rank; an LbcError there is raised on every rank."""
    if world_size() == 1:
        return fn()
    box: list[Any] = [None]
    if is_main():
        try:
            box[0] = ("ok", fn())
        except LbcError as exc:
            box[0] = ("error", str(exc))
    dist.broadcast_object_list(box, src=0)
    status, value = box[0]
    if status == "error":
        raise LbcError(value)
    return value


def shard(batch: list[int]) -> list[int]:
    """This rank's part of a global batch (near-equal parts, rank order)."""
    return np.array_split(np.asarray(batch, np.int64), world_size())[rank()].tolist()


def mean_over_ranks(value: torch.Tensor) -> torch.Tensor:
    """The mean of a scalar over the ranks (itself on one)."""
    if world_size() == 1:
        return value
    total = value.detach().clone()
    dist.all_reduce(total)
    return total / world_size()


def gather_objects(value: Any) -> list[Any]:
    """Every rank's ``value``, in rank order."""
    if world_size() == 1:
        return [value]
    out: list[Any] = [None] * world_size()
    dist.all_gather_object(out, value)
    return out


def wrap(net: torch.nn.Module) -> torch.nn.Module:
    """``net`` for the training step: in DistributedDataParallel when there are several ranks."""
    if world_size() == 1:
        return net
    from torch.nn.parallel import DistributedDataParallel

    device = next(net.parameters()).device
    return DistributedDataParallel(net, device_ids=[device.index] if device.type == "cuda" else None)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def join_torchrun() -> bool:
    """Join the process group that ``torchrun`` set up in the environment (WORLD_SIZE > 1); False where none."""
    if dist.is_initialized() or int(os.environ.get("WORLD_SIZE", "1")) <= 1:
        return dist.is_initialized()
    local = int(os.environ.get("LOCAL_RANK", "0"))
    device = torch.device("cuda", local) if torch.cuda.is_available() else torch.device("cpu")
    if device.type == "cuda":
        torch.cuda.set_device(device)
    dist.init_process_group(backend_for(device), timeout=RANK_TIMEOUT)
    return True


def _rank_main(index: int, nproc: int, port: int, fn: Callable[..., Any], args: tuple, kwargs: dict,
               result_dir: str) -> None:
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port), RANK=str(index), LOCAL_RANK=str(index),
                      WORLD_SIZE=str(nproc))
    torch.set_num_threads(max(1, (os.cpu_count() or 1) // nproc))  # the machine's cores shared by the ranks
    join_torchrun()
    try:
        result = fn(*args, **kwargs)
    except LbcError as exc:
        # this rank's error for the launcher; exiting at once ends the others (they may wait in a collective)
        Path(result_dir, f"error{index}.txt").write_text(str(exc))
        os._exit(_RANK_ERROR_EXIT)
    try:
        if index == 0:
            Path(result_dir, "result.pkl").write_bytes(pickle.dumps(result))
        dist.barrier()
    finally:
        dist.destroy_process_group()


def launch(nproc: int, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """``fn(*args, **kwargs)`` on ``nproc`` ranks of this machine (spawned processes); rank 0's result. With one
    rank, or inside a process group already (torchrun), ``fn`` runs here."""
    if nproc < 1:
        raise LbcError(f"--nproc must be >= 1, got {nproc}")
    if join_torchrun() or nproc == 1:  # torchrun's ranks first: each is started with --nproc 1
        return fn(*args, **kwargs)
    import torch.multiprocessing as mp

    # its warning that it ends the other ranks after one failed would come before the failure's own line
    logging.getLogger("torch.multiprocessing.spawn").setLevel(logging.ERROR)
    with tempfile.TemporaryDirectory(prefix="lbc-ranks-") as tmp:
        try:
            mp.start_processes(_rank_main, args=(nproc, _free_port(), fn, args, kwargs, tmp), nprocs=nproc,
                               start_method="spawn")
        except mp.ProcessRaisedException as exc:
            raise LbcError(f"a training rank failed: {str(exc).strip().splitlines()[-1]}") from None
        except mp.ProcessExitedException as exc:
            errors = sorted(Path(tmp).glob("error*.txt"))
            if errors:
                raise LbcError(errors[0].read_text()) from None
            raise LbcError(f"a training rank ended with exit status {exc.exit_code}") from None
        return pickle.loads(Path(tmp, "result.pkl").read_bytes())
