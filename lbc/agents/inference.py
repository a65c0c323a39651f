"""The learned nets' forward pass for driving: OpenVINO's compiled CPU model (the default on the CPU: BatchNorm folded
into the convolutions, fused kernels, no Python per layer), or eager PyTorch (a net on the GPU, and the reference).

Both take a batch of inputs (B, C, H, W) float32 and speeds (B,) and return every branch's waypoints (B, C, K, 2) in
the net's normalised frame. OpenVINO's differ from eager PyTorch's by float rounding, at most
``WAYPOINT_TOLERANCE``; a closed loop amplifies such differences, so a benchmark records the backend it drove with.
OpenVINO compiles a copy of the weights: a learned agent drives with those until its ``refresh_net()``."""

from __future__ import annotations

from typing import Protocol

import numpy as np
import torch

from lbc.errors import LbcError, choose

INFERENCE_BACKENDS = ("openvino", "eager")
WAYPOINT_TOLERANCE = 1e-4  # normalised units ([-1, 1] across the input): 0.005 px of the cpu camera's 192 columns
# float32 as trained (OpenVINO may pick bfloat16 on CPUs that have it); no thread pinning: pinned, the threads of
# every worker process take the same cores
OPENVINO_CONFIG = {"PERFORMANCE_HINT": "LATENCY", "INFERENCE_PRECISION_HINT": "f32", "ENABLE_CPU_PINNING": False}


class NetForward(Protocol):
    """A net's forward pass on arrays: inputs (B, C, H, W) float32, speeds (B,) float32 -> (B, C, K, 2)."""

    def __call__(self, inputs: np.ndarray, speeds_mps: np.ndarray) -> np.ndarray: ...


class EagerForward:
    """Eager PyTorch, on the net's own device."""

    def __init__(self, net: torch.nn.Module):
        self.net = net
        self.device = next(net.parameters()).device

    @torch.inference_mode()
    def __call__(self, inputs: np.ndarray, speeds_mps: np.ndarray) -> np.ndarray:
        x = torch.from_numpy(np.ascontiguousarray(inputs, np.float32)).to(self.device)
        s = torch.from_numpy(np.ascontiguousarray(speeds_mps, np.float32)).to(self.device)
        return self.net(x, s).float().cpu().numpy()


class OpenVinoForward:
    """The net converted to OpenVINO and compiled for this CPU in float32 (any batch size), ``threads`` threads."""

    def __init__(self, net: torch.nn.Module, input_shape: tuple[int, int, int], threads: int):
        import os
        import warnings

        os.environ.setdefault("OPENVINO_TELEMETRY_OPTOUT", "1")  # its converter reports usage otherwise
        import openvino as ov

        was_training = net.training
        net.eval()
        try:
            example = (torch.zeros(1, *input_shape), torch.zeros(1))
            with torch.no_grad(), warnings.catch_warnings():
                warnings.simplefilter("ignore")  # torch.jit's deprecation notes, from the converter's tracing
                model = ov.convert_model(net, example_input=example, share_weights=False,  # a copy: training goes on
                                         input=[ov.PartialShape([-1, *input_shape]), ov.PartialShape([-1])])
        finally:
            net.train(was_training)
        compiled = ov.Core().compile_model(model, "CPU", {**OPENVINO_CONFIG, "INFERENCE_NUM_THREADS": threads})
        self.request = compiled.create_infer_request()
        self._tensor = ov.Tensor
        self._inputs: tuple[np.ndarray, np.ndarray] | None = None  # the request's input buffers (the last batch size)

    def __call__(self, inputs: np.ndarray, speeds_mps: np.ndarray) -> np.ndarray:
        if self._inputs is None or self._inputs[0].shape != inputs.shape:
            self._inputs = (np.empty(inputs.shape, np.float32), np.empty(speeds_mps.shape, np.float32))
            for i, buffer in enumerate(self._inputs):  # shared with the request: no copy, no per-call wrapping
                self.request.set_input_tensor(i, self._tensor(buffer, shared_memory=True))
        np.copyto(self._inputs[0], inputs)
        np.copyto(self._inputs[1], speeds_mps)
        self.request.infer()
        return np.array(self.request.get_output_tensor(0).data)  # a copy: the request reuses its output buffer


def _on_cpu(net: torch.nn.Module) -> bool:
    return next(net.parameters()).device.type == "cpu"


def backend_name(net: torch.nn.Module, backend: str | None) -> str:
    """The backend ``backend`` names (None: :func:`default_backend`), checked."""
    return choose("inference backend", backend or default_backend(net), INFERENCE_BACKENDS)


def default_backend(net: torch.nn.Module) -> str:
    """OpenVINO for a net on the CPU, eager PyTorch for one on another device."""
    return "openvino" if _on_cpu(net) else "eager"


def compile_forward(net: torch.nn.Module, input_shape: tuple[int, int, int], backend: str | None = None,
                    threads: int | None = None) -> NetForward:
    """``net``'s forward pass by ``backend`` (:data:`INFERENCE_BACKENDS`; None: :func:`default_backend`), for inputs
    of ``input_shape`` (C, H, W); OpenVINO runs ``threads`` threads (None: torch's thread count)."""
    backend = backend_name(net, backend)
    if backend == "eager":
        return EagerForward(net)
    if not _on_cpu(net):
        raise LbcError("the openvino inference backend runs nets on the CPU; use the eager backend for a GPU net")
    return OpenVinoForward(net, input_shape, threads or torch.get_num_threads())
