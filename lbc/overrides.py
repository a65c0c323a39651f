"""``--set key=VALUE`` overrides: one field of a nested frozen config dataclass replaced from the command line.

A key is a dotted path through the dataclass's fields (``distill.lr``, ``collect.episodes``); a dict field keyed by
integers takes the key as the next part (``controller.lateral.2.kp``, ``controller.waypoint_index.1``). The value is
parsed by the field's type hint. A wrong key lists the valid ones at its level; a wrong value says the type wanted.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any

from lbc.errors import LbcError

_TRUE, _FALSE, _NONE = ("true", "yes", "1"), ("false", "no", "0"), ("none", "null")


def parse_set_items(items: Sequence[str]) -> dict[str, str]:
    """``["a.b=1", ...]`` -> ``{"a.b": "1", ...}`` (a later item of the same key wins)."""
    pairs: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise LbcError(f"--set wants KEY=VALUE (e.g. distill.lr=5e-4), got {item!r}")
        pairs[key.strip()] = value.strip()
    return pairs


def apply_overrides(config: Any, overrides: Mapping[str, Any], prefix: str = "") -> Any:
    """``config`` with each ``key: value`` of ``overrides`` set (values parsed by the fields' types); ``prefix``
    is what the keys start with on the command line (e.g. ``controller.``), named in the error messages. Each
    dataclass is rebuilt once with all its changes, so that its checks see the overrides together."""
    items = {tuple(key.split(".")): (str(value), prefix + key) for key, value in overrides.items()}
    return _apply(config, items, prefix) if items else config


def valid_keys(config: Any, prefix: str = "") -> list[str]:
    """Every dotted key ``apply_overrides`` takes for ``config``."""
    keys = []
    for f in dataclasses.fields(config):
        value = getattr(config, f.name)
        if dataclasses.is_dataclass(value):
            keys += valid_keys(value, f"{prefix}{f.name}.")
        elif isinstance(value, dict):
            for k, v in value.items():
                keys += valid_keys(v, f"{prefix}{f.name}.{k}.") if dataclasses.is_dataclass(v) \
                    else [f"{prefix}{f.name}.{k}"]
        else:
            keys.append(f"{prefix}{f.name}")
    return keys


def _apply(config: Any, items: dict[tuple[str, ...], tuple[str, str]], prefix: str) -> Any:
    """``config`` with ``items`` (path below ``prefix`` -> (value, full key)) set."""
    hints = typing.get_type_hints(type(config))
    names = [f.name for f in dataclasses.fields(config)]
    groups: dict[str, dict[tuple[str, ...], tuple[str, str]]] = {}
    for path, item in items.items():
        if path[0] not in names:
            raise LbcError(f"unknown --set key {item[1]!r}; valid keys: {', '.join(valid_keys(config, prefix))}")
        groups.setdefault(path[0], {})[path[1:]] = item
    changes = {}
    for name, sub in groups.items():
        current, here = getattr(config, name), f"{prefix}{name}."
        if dataclasses.is_dataclass(current):
            if () in sub:
                raise LbcError(f"--set key {sub[()][1]!r} names a group; set one of its fields: "
                               f"{', '.join(valid_keys(current, here))}")
            changes[name] = _apply(current, sub, here)
        elif isinstance(current, dict):
            changes[name] = _apply_entries(current, typing.get_args(hints[name])[1], sub, here)
        else:
            wrong = [key for rest, (_, key) in sub.items() if rest]
            if wrong:
                raise LbcError(f"unknown --set key {wrong[0]!r}; valid keys: {', '.join(valid_keys(config, prefix))}")
            value, key = sub[()]
            changes[name] = _parse(value, hints[name], key)
    return dataclasses.replace(config, **changes)


def _apply_entries(current: dict, kind: Any, items: dict[tuple[str, ...], tuple[str, str]], here: str) -> dict:
    """A dict field keyed by integers (e.g. per command) with ``items`` (entry, ...) -> (value, key) set."""
    new = dict(current)
    by_entry: dict[int, dict[tuple[str, ...], tuple[str, str]]] = {}
    for path, (value, key) in items.items():
        entry = int(path[0]) if path and path[0].lstrip("-").isdigit() else None
        if entry not in current:
            raise LbcError(f"--set key {key!r} needs one of the entries {sorted(current)} after {here[:-1]!r}")
        by_entry.setdefault(entry, {})[path[1:]] = (value, key)
    for entry, sub in by_entry.items():
        item, at = current[entry], f"{here}{entry}."
        if dataclasses.is_dataclass(item):
            if () in sub:
                raise LbcError(f"--set key {sub[()][1]!r} names a group; set one of its fields: "
                               f"{', '.join(valid_keys(item, at))}")
            new[entry] = _apply(item, sub, at)
        else:
            wrong = [key for rest, (_, key) in sub.items() if rest]
            if wrong:
                raise LbcError(f"unknown --set key {wrong[0]!r}; valid keys: "
                               f"{', '.join(f'{here}{k}' for k in current)}")
            value, key = sub[()]
            new[entry] = _parse(value, kind, key)
    return new


def _parse(text: str, hint: Any, key: str) -> Any:
    """``text`` as a value of the type ``hint`` (int, float, bool, str, None-able, tuples)."""
    args = typing.get_args(hint)
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        if text.lower() in _NONE and type(None) in args:
            return None
        (hint,) = [a for a in args if a is not type(None)]
        return _parse(text, hint, key)
    if typing.get_origin(hint) is tuple:
        parts = [p.strip() for p in text.strip("()[] ").split(",") if p.strip()]
        kinds = [args[0]] * len(parts) if len(args) == 2 and args[1] is Ellipsis else list(args)
        if len(kinds) != len(parts):
            raise LbcError(f"--set {key} wants {len(kinds)} comma-separated values, got {text!r}")
        return tuple(_parse(p, k, key) for p, k in zip(parts, kinds))
    if hint is bool:
        if text.lower() not in _TRUE + _FALSE:
            raise LbcError(f"--set {key} wants true or false, got {text!r}")
        return text.lower() in _TRUE
    if hint in (int, float):
        try:
            return hint(text)
        except ValueError:
            raise LbcError(f"--set {key} wants {'an integer' if hint is int else 'a number'}, got {text!r}") from None
    if hint is str:
        return text
    raise LbcError(f"--set {key} cannot be set from the command line (a {hint} field)")
