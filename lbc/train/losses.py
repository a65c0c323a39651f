"""The one waypoint loss of every stage."""

import torch


def waypoint_l1(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error over the trailing (K, 2) (or (C, K, 2)) dims: one value per sample."""
    diff = (pred - target).abs()
    return diff.reshape(diff.shape[0], -1).mean(dim=1)
