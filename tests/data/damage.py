"""Damage one frame of a written episode as a disk error would: its blob's bytes broken, every size intact."""

from pathlib import Path

import numpy as np


def damage_frame(path: Path, blob: str, offsets: str, frame: int) -> None:
    """Zero the first 4 bytes of frame ``frame``'s blob in ``blob`` (the JPEG or zlib header); ``offsets`` names the
    frames.npz array that bounds the blobs."""
    start = int(np.load(path / "frames.npz")[offsets][frame])
    with open(path / blob, "r+b") as f:
        f.seek(start)
        f.write(bytes(4))
