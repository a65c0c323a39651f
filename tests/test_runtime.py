import platform

import torch

from lbc.runtime import runtime_environment


def test_runtime_environment_names_versions_and_the_cpu_kernels():
    env = runtime_environment(with_torch_cpu=True)
    assert env["python"] == platform.python_version() and env["machine"] == platform.machine()
    assert env["torch"].split("+")[0] == torch.__version__.split("+")[0] and env["eclipse-sumo"]
    assert env["torch_cpu_capability"] == torch.backends.cpu.get_cpu_capability()
    assert "torch_cpu_capability" not in runtime_environment(with_torch_cpu=False)
