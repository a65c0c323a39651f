"""The on-disk episode format: compact, append-only while recording, atomic when finished.

An episode is a folder::

    meta.json    what was driven (town, weather, route, seed, profile, counts, events)
    frames.npz   per-frame arrays: pose (x, y, yaw), speed, command, control, time, blob offsets,
                 optional teacher labels
    bev.bin      per frame: zlib(packbits(7 x 320 x 320 binary channels))
    rgb.bin      per frame: JPEG bytes
    rgb_side.bin optional, per frame: JPEG of the side view (``lbc.data.side_views``), whose
                 (rotation, shift) is the ``side_view`` array of frames.npz
    seg.bin      optional, per frame: zlib(the camera image's semantic classes, H x W uint8:
                 ``lbc.sensors.camera_labels``); seg_side.bin the same of the side view

It is written into a hidden temp folder and renamed into place by :meth:`EpisodeWriter.finish`,
so a killed writer leaves no half episode behind. The same episode gives the same bytes: a worker elsewhere
(Ray) returns its files (:func:`episode_files`) and the driver publishes them (:func:`publish_episode_files`).
"""

from __future__ import annotations

import io
import json
import os
import shutil
import zipfile
import zlib
from pathlib import Path
from typing import Any, Callable

import cv2
import numpy as np

from lbc.errors import LbcError
from lbc.fileio import atomic_path, json_text, write_json_atomic
from lbc.sensors.bev import BEV_CHANNELS

FORMAT_VERSION = 1
JPEG_QUALITY = 92
_ARRAYS = ("pose", "speed_mps", "command", "control", "time_s")


_NPZ_TIME = (1980, 1, 1, 0, 0, 0)  # every member's zip timestamp: an episode's bytes do not depend on when it ran


def save_npz(path: Path | io.BytesIO, arrays: dict[str, np.ndarray]) -> None:
    """``np.savez`` with fixed member timestamps (same arrays, same bytes); ``np.load`` reads it."""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
        for key, value in arrays.items():
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.asanyarray(value), allow_pickle=False)
            zf.writestr(zipfile.ZipInfo(f"{key}.npy", date_time=_NPZ_TIME), buf.getvalue())


def pack_bev(bev: np.ndarray) -> bytes:
    """(7, H, W) 0/1 uint8 -> compressed bytes."""
    return zlib.compress(np.packbits(bev.astype(bool), axis=None).tobytes(), 1)


def unpack_bev(blob: bytes, shape: tuple[int, int, int]) -> np.ndarray:
    bits = np.frombuffer(zlib.decompress(blob), dtype=np.uint8)
    return np.unpackbits(bits, count=int(np.prod(shape))).reshape(shape)


def unpack_bev_channel(blob: bytes, shape: tuple[int, int, int], channel: int) -> np.ndarray:
    """One channel (H, W) of a packed BEV, unpacking only its bits."""
    _, h, w = shape
    bits = np.frombuffer(zlib.decompress(blob), dtype=np.uint8)
    start = channel * h * w
    lo, skip = divmod(start, 8)
    return np.unpackbits(bits[lo:lo + (skip + h * w + 7) // 8])[skip:skip + h * w].reshape(h, w)


def pack_seg(seg: np.ndarray) -> bytes:
    """(H, W) uint8 classes -> compressed bytes."""
    return zlib.compress(np.ascontiguousarray(seg, np.uint8).tobytes(), 1)


def unpack_seg(blob: bytes, shape: tuple[int, int]) -> np.ndarray:
    return np.frombuffer(zlib.decompress(blob), np.uint8).reshape(shape)


def encode_rgb(rgb: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    assert ok
    return buf.tobytes()


def decode_rgb(blob: bytes | np.ndarray) -> np.ndarray:
    img = cv2.imdecode(np.frombuffer(blob, np.uint8), cv2.IMREAD_COLOR)
    if img is None:
        raise ValueError("corrupt JPEG")
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


class _BlobFile:
    """One append-only blob file of an episode being written, with the byte offset of every blob."""

    def __init__(self, path: Path):
        self._file = open(path, "wb")
        self.offsets = [0]

    def write(self, blob: bytes) -> None:
        self._file.write(blob)
        self.offsets.append(self.offsets[-1] + len(blob))

    def drop_last(self, n: int) -> None:
        del self.offsets[-n:]
        self._file.truncate(self.offsets[-1])
        self._file.seek(self.offsets[-1])

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()


PARTIAL_PREFIX = ".tmp-"  # an episode being recorded lives in PARTIAL_PREFIX + name + "-" + pid until ``finish``


def remove_partial_episodes(episodes_dir: Path) -> None:
    """Delete the folders of episodes whose recording never finished (a killed or stopped writer's)."""
    for partial in Path(episodes_dir).glob(PARTIAL_PREFIX + "*"):
        shutil.rmtree(partial, ignore_errors=True)


DROPPED_SUFFIX = ".dropped"  # ``NAME.dropped``: why episode NAME was recorded but not kept


def episode_files(root: Path, name: str) -> dict[str, bytes]:
    """The files of the finished episode ``name`` in ``root`` (``"NAME/FILE"`` -> bytes), or of its dropped
    marker (``"NAME.dropped"``); empty if neither exists."""
    root = Path(root)
    marker = root / f"{name}{DROPPED_SUFFIX}"
    if marker.exists():
        return {marker.name: marker.read_bytes()}
    folder = root / name
    if not folder.is_dir():
        return {}
    return {f"{name}/{f.name}": f.read_bytes() for f in sorted(folder.iterdir()) if f.is_file()}


def publish_episode_files(root: Path, name: str, files: dict[str, bytes]) -> None:
    """Write what :func:`episode_files` returned into ``root``, atomically (a temp folder renamed into place)."""
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    marker = f"{name}{DROPPED_SUFFIX}"
    if marker in files:
        with atomic_path(root / marker) as tmp:
            tmp.write_bytes(files[marker])
        return
    tmp = root / f"{PARTIAL_PREFIX}{name}-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    for rel, data in files.items():
        folder, _, file = rel.partition("/")
        if folder != name or not file or "/" in file:
            raise ValueError(f"episode file {rel!r} is not in episode {name!r}")
        (tmp / file).write_bytes(data)
    final = root / name
    shutil.rmtree(final, ignore_errors=True)
    os.replace(tmp, final)


def cut_episode_files(files: dict[str, bytes], name: str, n: int, meta_update: dict[str, Any]) -> dict[str, bytes]:
    """The files (as :func:`episode_files` returns them) of episode ``name``'s first ``n`` frames, its meta.json
    updated with ``meta_update``: the bytes the writer would have written had the episode stopped there."""
    prefix = f"{name}/"
    with np.load(io.BytesIO(files[prefix + "frames.npz"])) as z:
        arrays = {k: z[k][:n + 1] if k.endswith("_offsets") else z[k][:n] for k in z.files}
    out = {}
    for file in ("bev.bin", "rgb.bin", "rgb_side.bin", "seg.bin", "seg_side.bin"):
        if prefix + file in files:
            out[prefix + file] = files[prefix + file][:int(arrays[file.replace(".bin", "_offsets")][n])]
    npz = io.BytesIO()
    save_npz(npz, arrays)
    out[prefix + "frames.npz"] = npz.getvalue()
    meta = json.loads(files[prefix + "meta.json"])
    meta.update(meta_update, n_frames=n)
    out[prefix + "meta.json"] = json_text(meta).encode()
    return out


class EpisodeWriter:
    """Accumulates frames of one episode; ``finish`` publishes it atomically."""

    def __init__(self, root: Path, name: str, meta: dict[str, Any]):
        self.root, self.name, self.meta = Path(root), name, dict(meta)
        self.tmp = self.root / f"{PARTIAL_PREFIX}{name}-{os.getpid()}"
        shutil.rmtree(self.tmp, ignore_errors=True)
        self.tmp.mkdir(parents=True)
        self._bev = _BlobFile(self.tmp / "bev.bin")
        self._rgb = _BlobFile(self.tmp / "rgb.bin")
        self._side: _BlobFile | None = None  # rgb_side.bin, opened by the first frame with a side view
        self._side_view: list[tuple[float, float]] = []
        self._seg: dict[str, _BlobFile] = {}  # "seg" / "seg_side" -> its .bin, opened by the first frame with classes
        self._cols: dict[str, list] = {k: [] for k in _ARRAYS}
        self._labels: list[np.ndarray] = []
        self._expert: list[bool] = []
        self.bev_shape: tuple[int, ...] | None = None
        self.rgb_shape: tuple[int, ...] | None = None

    def __len__(self) -> int:
        return len(self._cols["pose"])

    def add(self, *, pose, speed_mps, command, control, time_s, bev: np.ndarray, rgb: np.ndarray,
            labels: np.ndarray | None = None, expert: bool | None = None, side_rgb: np.ndarray | None = None,
            side_view: tuple[float, float] | None = None, seg: np.ndarray | None = None,
            side_seg: np.ndarray | None = None) -> None:
        """One frame. ``expert`` (recovery episodes): whether the expert drove the step from this frame
        to the next (frames are then labelled only where the expert drove their whole future).
        ``side_rgb``: the camera image of the side view ``side_view`` (every frame or none); ``seg`` /
        ``side_seg``: the semantic classes of the image / of the side view's (every frame or none)."""
        for key, value in zip(_ARRAYS, (pose, speed_mps, command, control, time_s)):
            self._cols[key].append(value)
        self.bev_shape, self.rgb_shape = bev.shape, rgb.shape
        self._bev.write(pack_bev(bev))
        self._rgb.write(encode_rgb(rgb))
        if labels is not None:
            self._labels.append(np.asarray(labels, np.float32))
        if expert is not None:
            self._expert.append(bool(expert))
        if side_rgb is not None:
            if self._side is None:
                self._side = _BlobFile(self.tmp / "rgb_side.bin")
            self._side.write(encode_rgb(side_rgb))
            self._side_view.append((float(side_view[0]), float(side_view[1])))
        for key, classes in (("seg", seg), ("seg_side", side_seg)):
            if classes is not None:
                if key not in self._seg:
                    self._seg[key] = _BlobFile(self.tmp / f"{key}.bin")
                self._seg[key].write(pack_seg(classes))

    def add_step(self, step, **extra: Any) -> None:
        """The frame of one :func:`lbc.env.episode.run_episode` step: the observation the step began from, the
        control the ego applied in it (``info["applied_control"]``) and that observation's time; ``extra``:
        ``labels``, ``expert``, ``side_rgb`` / ``side_view`` as :meth:`add` takes them."""
        obs = step.obs
        self.add(pose=obs["pose"], speed_mps=float(obs["speed_mps"][0]), command=obs["command"], control=step.control,
                 time_s=step.time_s, bev=obs["bev"], rgb=obs["rgb"], **extra)

    def drop_last(self, n: int) -> None:
        """Forget the last ``n`` frames (e.g. just before a collision)."""
        n = min(n, len(self))
        if n <= 0:
            return
        for key in _ARRAYS:
            del self._cols[key][-n:]
        if self._labels:
            del self._labels[-n:]
        if self._expert:
            del self._expert[-n:]
        self._bev.drop_last(n)
        self._rgb.drop_last(n)
        if self._side is not None:
            self._side.drop_last(n)
            del self._side_view[-n:]
        for blobs in self._seg.values():
            blobs.drop_last(n)

    def finish(self, extra_meta: dict[str, Any] | None = None) -> Path:
        self._close()
        arrays = {
            "pose": np.asarray(self._cols["pose"], np.float64).reshape(-1, 3),
            "speed_mps": np.asarray(self._cols["speed_mps"], np.float32),
            "command": np.asarray(self._cols["command"], np.uint8),
            "control": np.asarray(self._cols["control"], np.float32).reshape(-1, 3),
            "time_s": np.asarray(self._cols["time_s"], np.float32),
            "bev_offsets": np.asarray(self._bev.offsets, np.int64),
            "rgb_offsets": np.asarray(self._rgb.offsets, np.int64),
        }
        if self._labels:
            arrays["labels"] = np.stack(self._labels)
        if self._expert:
            arrays["expert"] = np.asarray(self._expert, bool)
        if self._side is not None:
            if len(self._side_view) != len(self):
                raise ValueError("side views must be given for every frame of an episode or for none")
            arrays["side_view"] = np.asarray(self._side_view, np.float32).reshape(-1, 2)
            arrays["rgb_side_offsets"] = np.asarray(self._side.offsets, np.int64)
        for key, blobs in self._seg.items():
            if len(blobs.offsets) != len(self) + 1:
                raise ValueError("semantic classes must be given for every frame of an episode or for none")
            arrays[f"{key}_offsets"] = np.asarray(blobs.offsets, np.int64)
        save_npz(self.tmp / "frames.npz", arrays)
        meta = {**self.meta, **(extra_meta or {}), "format_version": FORMAT_VERSION, "n_frames": len(self),
                "bev_shape": list(self.bev_shape or ()), "rgb_shape": list(self.rgb_shape or ())}
        write_json_atomic(self.tmp / "meta.json", meta)
        final = self.root / self.name
        shutil.rmtree(final, ignore_errors=True)
        os.replace(self.tmp, final)
        return final

    def _close(self) -> None:
        for f in (self._bev, self._rgb, self._side, *self._seg.values()):
            if f is not None:
                f.close()

    def abort(self) -> None:
        self._close()
        shutil.rmtree(self.tmp, ignore_errors=True)


class Episode:
    """Read access to one finished episode (blobs read into memory once, decoded per frame)."""

    def __init__(self, path: Path):
        self.path = Path(path)
        try:
            self.meta = json.loads((self.path / "meta.json").read_text())
            with np.load(self.path / "frames.npz") as z:
                self.arrays = {k: z[k] for k in z.files}
            self._bev = np.fromfile(self.path / "bev.bin", dtype=np.uint8)
            self._rgb = np.fromfile(self.path / "rgb.bin", dtype=np.uint8)
            side = self.path / "rgb_side.bin"
            self._side = np.fromfile(side, dtype=np.uint8) if "side_view" in self.arrays else None
            self._seg = {key: np.fromfile(self.path / f"{key}.bin", dtype=np.uint8)
                         for key in ("seg", "seg_side") if f"{key}_offsets" in self.arrays}
        except (OSError, ValueError, KeyError, json.JSONDecodeError) as exc:
            raise LbcError(f"corrupt episode {str(self.path)!r} ({type(exc).__name__}: {exc}); "
                           "delete it and rerun the collection to redo it") from None
        n = self.meta.get("n_frames", -1)
        ok = (self.meta.get("format_version") == FORMAT_VERSION and len(self.arrays.get("pose", ())) == n
              and self.arrays["bev_offsets"][-1] == len(self._bev) and self.arrays["rgb_offsets"][-1] == len(self._rgb)
              and len(self.meta.get("bev_shape", ())) == 3 and self.meta["bev_shape"][0] == len(BEV_CHANNELS)
              and (self._side is None or (len(self.arrays["side_view"]) == n
                                          and self.arrays["rgb_side_offsets"][-1] == len(self._side)))
              and all(len(self.arrays[f"{k}_offsets"]) == n + 1 and self.arrays[f"{k}_offsets"][-1] == len(b)
                      for k, b in self._seg.items()))
        if not ok:
            raise LbcError(f"corrupt episode {str(self.path)!r} (sizes do not match meta.json); "
                           "delete it and rerun the collection to redo it")
        self.bev_shape = tuple(self.meta["bev_shape"])

    def __len__(self) -> int:
        return int(self.meta["n_frames"])

    def _decode(self, what: str, blobs: np.ndarray, offsets: str, i: int,
                decode: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
        """``decode`` of frame i's blob in ``blobs`` (bounds from the ``offsets`` array); a damaged blob (sizes
        intact, bytes not) is one clear error."""
        o = self.arrays[offsets]
        try:
            return decode(blobs[o[i]:o[i + 1]])
        except (zlib.error, ValueError) as exc:
            raise LbcError(f"damaged {what} of frame {i} in episode {str(self.path)!r} ({exc}); "
                           "delete the episode and rerun the collection to redo it") from None

    def bev(self, i: int) -> np.ndarray:
        return self._decode("BEV", self._bev, "bev_offsets", i, lambda b: unpack_bev(b.tobytes(), self.bev_shape))

    def bev_channel(self, i: int, channel: int) -> np.ndarray:
        """Channel ``channel`` (H, W) of frame i's BEV."""
        return self._decode("BEV", self._bev, "bev_offsets", i,
                            lambda b: unpack_bev_channel(b.tobytes(), self.bev_shape, channel))

    def rgb(self, i: int) -> np.ndarray:
        return self._decode("image", self._rgb, "rgb_offsets", i, decode_rgb)

    @property
    def has_side_views(self) -> bool:
        return self._side is not None

    def side_rgb(self, i: int) -> np.ndarray:
        """The camera image of frame i's side view (``self["side_view"][i]``)."""
        return self._decode("side view", self._side, "rgb_side_offsets", i, decode_rgb)

    @property
    def has_seg(self) -> bool:
        """Whether the frames carry their camera images' semantic classes (and, with side views, the views')."""
        return "seg" in self._seg and (self._side is None or "seg_side" in self._seg)

    def seg(self, i: int, side: bool = False) -> np.ndarray:
        """(H, W) uint8 semantic classes of frame i's image (``side``: of its side view's)."""
        key = "seg_side" if side else "seg"
        shape = tuple(self.meta["rgb_shape"][:2])
        return self._decode("semantic classes", self._seg[key], f"{key}_offsets", i,
                            lambda b: unpack_seg(b.tobytes(), shape))

    def __getitem__(self, key: str) -> np.ndarray:
        return self.arrays[key]
