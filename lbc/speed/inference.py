"""Inference speed (``lbc speed infer``): images/s of each learned net, eager PyTorch against the compiled OpenVINO
model, side by side in one run (rounds alternate, so a drift of the machine's speed hits both alike)."""

from __future__ import annotations

import time

import numpy as np
import torch
from tqdm import tqdm

from lbc.agents.checkpoints import build_net
from lbc.agents.inference import INFERENCE_BACKENDS, compile_forward
from lbc.agents.learned import CameraAgent, PrivilegedAgent
from lbc.profiles import get_profile
from lbc.runtime import usable_cpus

NET_KINDS = ("camera", "privileged")
WARMUP_CALLS = 3


def run_inference_benchmark(profiles: tuple[str, ...] = ("cpu", "paper"), nets: tuple[str, ...] = NET_KINDS,
                            batch_sizes: tuple[int, ...] = (1,), rounds: int = 5, seconds_per_round: float = 1.0,
                            threads: int | None = None, progress: bool = True) -> list[dict]:
    """One record per (profile, net, batch size): milliseconds per image of each backend (the median over
    ``rounds`` alternating rounds of about ``seconds_per_round`` each), the speed-up, and the largest difference of
    their waypoints on the timed input (normalised units)."""
    threads = threads or usable_cpus()
    torch.set_num_threads(threads)
    records = []
    combos = [(p, n, b) for p in profiles for n in nets for b in batch_sizes]
    for profile_name, kind, batch in tqdm(combos, disable=not progress, desc="speed infer"):
        torch.manual_seed(0)
        profile = get_profile(profile_name)
        net = build_net(kind, profile).eval()
        shape = (CameraAgent if kind == "camera" else PrivilegedAgent)(net, profile).input_shape
        x = np.random.default_rng(0).random((batch, *shape), dtype=np.float32)
        speeds = np.full(batch, 3.0, np.float32)
        forwards = {b: compile_forward(net, shape, b, threads) for b in INFERENCE_BACKENDS}
        outputs = {b: f(x, speeds) for b, f in forwards.items()}
        for f in forwards.values():
            for _ in range(WARMUP_CALLS):
                f(x, speeds)
        ms: dict[str, list[float]] = {b: [] for b in forwards}
        for _ in range(rounds):
            for backend, f in forwards.items():
                calls, start = 0, time.perf_counter()
                while (elapsed := time.perf_counter() - start) < seconds_per_round or calls < 2:
                    f(x, speeds)
                    calls += 1
                ms[backend].append(elapsed / calls / batch * 1e3)
        median = {b: float(np.median(v)) for b, v in ms.items()}
        records.append({"profile": profile_name, "net": kind, "input": list(shape), "batch": batch,
                        "threads": threads, "eager_ms_per_image": round(median["eager"], 3),
                        "openvino_ms_per_image": round(median["openvino"], 3),
                        "speedup": round(median["eager"] / median["openvino"], 2),
                        "max_waypoint_difference": float(np.abs(outputs["eager"] - outputs["openvino"]).max())})
    return records
