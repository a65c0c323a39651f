"""The one waypoint loss of every stage."""

import torch


def waypoint_l1(pred: torch.Tensor, target: torch.Tensor, x_weight: float = 1.0) -> torch.Tensor:
    """Mean absolute error over the trailing (K, 2) (or (C, K, 2)) dims: one value per sample; ``x_weight``
    scales the first coordinate's part (the crop frame's columns: across the car)."""
    diff = (pred - target).abs()
    if x_weight != 1.0:
        diff = diff * torch.tensor([x_weight, 1.0], dtype=diff.dtype, device=diff.device)
    return diff.reshape(diff.shape[0], -1).mean(dim=1)
