"""Atomic writes (a reader or a resumed job never sees a half-written file) and checked JSON reads."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path
from typing import Any, Iterator

from lbc.errors import LbcError


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """A temp file beside ``path`` (its folder created) for the block to write; renamed to ``path`` after it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    yield tmp
    os.replace(tmp, path)


def json_text(data: Any) -> str:
    """``data`` as the JSON text lbc writes (indented, one final newline)."""
    return json.dumps(data, indent=2) + "\n"


def write_json_atomic(path: Path, data: Any) -> None:
    """Write ``data`` as JSON to ``path`` through a temp file and a rename."""
    with atomic_path(path) as tmp:
        tmp.write_text(json_text(data))


def read_json(path: Path, if_corrupt: str, default: Any = None) -> Any:
    """The JSON object in ``path`` (``default`` where the file does not exist); a file that does not parse, or
    holds no object, is one LbcError: "PATH is corrupt; " + ``if_corrupt`` (what the user should do)."""
    path = Path(path)
    if not path.exists():
        return default
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError:
        data = None
    if not isinstance(data, dict):
        raise LbcError(f"{path} is corrupt; {if_corrupt}")
    return data
