"""What a run ran on: library versions and the CPU's vector extensions, recorded beside benchmark results.

A learned agent's closed-loop episodes are chaotic: float differences of the CPU kernels torch picks (AVX2 against
AVX-512, say) flip some of them, so the same checkpoint and code can score differently on another machine
(docs/RESULTS.md, session 20)."""

from __future__ import annotations

import platform
import sys
from importlib import metadata

PACKAGES = ("torch", "numpy", "opencv-python-headless", "eclipse-sumo", "libsumo")


def runtime_environment(with_torch_cpu: bool) -> dict[str, str | None]:
    """Python, machine, package versions (None where not installed) and, with ``with_torch_cpu``, the vector
    extension torch's CPU kernels use (imports torch)."""
    env: dict[str, str | None] = {"python": sys.version.split()[0], "machine": platform.machine()}
    for name in PACKAGES:
        try:
            env[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            env[name] = None
    if with_torch_cpu:
        import torch

        env["torch_cpu_capability"] = torch.backends.cpu.get_cpu_capability()
    return env
