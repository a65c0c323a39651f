"""What a run ran on: library versions, the CPU (model, usable cores, the vector extensions torch's kernels use),
recorded beside benchmark and training results.

A learned agent's closed-loop episodes are chaotic: float differences of the CPU kernels torch picks (AVX2 against
AVX-512, say) flip some of them, so the same checkpoint and code can score differently on another machine. Wall
times too depend on the machine, so a time is comparable only with the CPU named."""

from __future__ import annotations

import os
import platform
import sys
from importlib import metadata

PACKAGES = ("torch", "openvino", "numpy", "opencv-python-headless", "eclipse-sumo", "libsumo")


def cpu_model() -> str | None:
    """The CPU's model name as the kernel reports it (``/proc/cpuinfo``; with the family and model numbers where the
    name alone is generic, e.g. a VM's "AMD EPYC"), else ``platform.processor()``; None when neither says."""
    try:
        fields: dict[str, str] = {}
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if not line.strip():
                    break  # the first processor's block is enough
                key, _, value = line.partition(":")
                fields.setdefault(key.strip(), value.strip())
        name = fields.get("model name")
        if name:
            numbers = [f"{k} {fields[k]}" for k in ("cpu family", "model") if k in fields]
            return f"{name} ({', '.join(numbers)})" if numbers else name
    except OSError:
        pass
    return platform.processor() or None


def usable_cpus() -> int:
    """Cores this process may run on (its affinity where the OS has one, else ``os.cpu_count``)."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def runtime_environment(with_torch_cpu: bool) -> dict[str, str | int | None]:
    """Python, machine, CPU model and usable cores, package versions (None where not installed) and, with
    ``with_torch_cpu``, the vector extension torch's CPU kernels use (imports torch)."""
    env: dict[str, str | int | None] = {"python": sys.version.split()[0], "machine": platform.machine(),
                                        "cpu_model": cpu_model(), "cpus": usable_cpus()}
    for name in PACKAGES:
        try:
            env[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            env[name] = None
    if with_torch_cpu:
        import torch

        env["torch_cpu_capability"] = torch.backends.cpu.get_cpu_capability()
    return env
