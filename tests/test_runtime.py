import platform

import torch

from lbc.runtime import runtime_environment


def test_runtime_environment_names_versions_and_the_cpu_kernels():
    env = runtime_environment(with_torch_cpu=True)
    assert env["python"] == platform.python_version() and env["machine"] == platform.machine()
    assert env["torch"].split("+")[0] == torch.__version__.split("+")[0] and env["eclipse-sumo"]
    assert env["torch_cpu_capability"] == torch.backends.cpu.get_cpu_capability()
    assert "torch_cpu_capability" not in runtime_environment(with_torch_cpu=False)


def test_runtime_environment_names_the_cpu_and_its_usable_cores():
    import os

    env = runtime_environment(with_torch_cpu=False)
    assert env["cpus"] == len(os.sched_getaffinity(0)) >= 1
    with open("/proc/cpuinfo") as f:
        name = next(line.partition(":")[2].strip() for line in f if line.startswith("model name"))
    assert env["cpu_model"].startswith(name)
