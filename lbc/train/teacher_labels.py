"""The frozen teacher's waypoints for the frames a camera stage trains on, computed once per frame and view.

The teacher of ``lbc train distill`` and ``lbc train dagger`` is frozen and sees each frame's BEV without
augmentation, so its output for a frame is the same at every draw: the stages label every (frame, view) of their
training set once, before training, and the loader then reads no BEV at all. Per draw that saves the teacher's
forward pass and the BEV's decoding. The expert frames' labels (320 bytes a frame) are saved beside the stage's checkpoint
(``LABELS_FILE``), for its resumption and for a DAgger stage started (``--init``) from a distilled checkpoint
with the same teacher and data; a saved file is used only where its key (the teacher file's SHA-256, the data
folder, the profile and its BEV crop size) matches.
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from pathlib import Path
from typing import Sequence

import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset

from lbc.agents.net_inputs import view_bev_input
from lbc.data.dataset import side_view_transform
from lbc.data.episodes import Episode
from lbc.fileio import atomic_path
from lbc.profiles import Profile
from lbc.train.common import to_device

OWN_VIEW, SIDE_VIEW = 0, 1
LABEL_BATCH = 128
LABELS_FILE = "teacher_labels.npz"
LABELS_FORMAT = 1  # raise when the teacher's input (lbc.agents.net_inputs.view_bev_input) changes
_KEY = "__key__"


def labels_key(teacher_path: Path, data: Path, profile: Profile) -> dict[str, str | int]:
    """What saved labels must have been computed from to be reused."""
    digest = hashlib.sha256(Path(teacher_path).read_bytes()).hexdigest()
    return {"format": LABELS_FORMAT, "teacher_sha256": digest, "data": str(Path(data).resolve()),
            "profile": profile.name, "bev_crop_px": profile.bev_crop_px}


def save_labels(path: Path, labels: dict[str, np.ndarray], key: dict) -> None:
    """Write ``labels`` (episode folder name -> array) and their key to ``path`` atomically."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        np.savez(f, **labels, **{_KEY: np.array(json.dumps(key, sort_keys=True))})


def load_labels(path: Path, key: dict) -> dict[str, np.ndarray]:
    """The labels saved in ``path`` under ``key``; empty where the file is missing, unreadable or of another key
    (they are then computed again)."""
    try:
        with np.load(path) as z:
            if _KEY not in z.files or json.loads(str(z[_KEY])) != json.loads(json.dumps(key)):
                return {}
            return {name: z[name] for name in z.files if name != _KEY}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return {}


class _TeacherInputs(Dataset):
    """(episode, frame, view) -> the teacher's BEV input and the frame's speed."""

    def __init__(self, episodes: Sequence[Episode], items: np.ndarray, profile: Profile):
        self.episodes, self.items, self.profile = episodes, items, profile

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        e, t, view = (int(v) for v in self.items[i])
        ep = self.episodes[e]
        m = side_view_transform(ep, t) if view == SIDE_VIEW else None
        return {"bev": torch.from_numpy(view_bev_input(ep.bev(t), m, self.profile)),
                "speed": torch.tensor(float(ep["speed_mps"][t]))}


def _per_episode(known: dict[str, np.ndarray], episodes: Sequence[Episode], shape: tuple[int, ...],
                 dtype: type) -> list[np.ndarray]:
    """Per episode the array ``known`` holds for it (one of ``len(ep)`` rows), else a new one of NaN (kept there);
    ``known`` loses the episodes not in ``episodes`` (e.g. buffer episodes deleted since)."""
    arrays = []
    for ep in episodes:
        arr = known.get(ep.path.name)
        if arr is None or len(arr) != len(ep):
            arr = known[ep.path.name] = np.full((len(ep), *shape), np.nan, dtype)
        arrays.append(arr)
    for name in set(known) - {ep.path.name for ep in episodes}:
        del known[name]
    return arrays


def label_frames(teacher: torch.nn.Module, episodes: Sequence[Episode], pairs: np.ndarray, profile: Profile, *,
                 side_views: bool, known: dict[str, np.ndarray] | None = None, workers: int = 1,
                 progress: bool = True) -> tuple[list[np.ndarray], int]:
    """Per episode, an array (n_frames, 2, C, K, 2) float32 of the teacher's crop-frame waypoints on all branches,
    ``[:, OWN_VIEW]`` from the frame's pose and ``[:, SIDE_VIEW]`` from its side view's (with ``side_views`` and
    where the episode has them), for every (episode, frame) row of ``pairs``; NaN elsewhere. ``known`` (episode
    folder name -> array) holds labels computed before: only what it lacks is computed; it is updated to hold
    the labels of ``episodes`` alone. Returns the labels and how many views were computed."""
    from tqdm import tqdm

    known = {} if known is None else known
    device = next(teacher.parameters()).device
    n_cmd, n_wp = profile.privileged_net.n_commands, profile.privileged_net.n_waypoints
    labels = _per_episode(known, episodes, (2, n_cmd, n_wp, 2), np.float32)
    todo = []
    for e, t in np.asarray(pairs, np.int64).reshape(-1, 2):
        views = (OWN_VIEW, SIDE_VIEW) if side_views and episodes[e].has_side_views else (OWN_VIEW,)
        todo += [(e, t, v) for v in views if np.isnan(labels[e][t, v, 0, 0, 0])]
    if not todo:
        return labels, 0
    items = np.asarray(todo, np.int64)
    # its own generator: labelling leaves the global random stream (the student's draws after it) untouched
    loader = DataLoader(_TeacherInputs(episodes, items, profile), batch_size=LABEL_BATCH, num_workers=workers,
                        prefetch_factor=4 if workers else None, generator=torch.Generator().manual_seed(0))
    done = 0
    with torch.no_grad(), tqdm(total=len(items), disable=not progress, desc="teacher labels", unit="view") as bar:
        for batch in loader:
            batch = to_device(batch, device)
            out = teacher(batch["bev"], batch["speed"]).float().cpu().numpy()
            for (e, t, v), y in zip(items[done:done + len(out)], out):
                labels[e][t, v] = y
            done += len(out)
            bar.update(len(out))
    return labels, len(items)
