"""Checkpoint I/O: an lbc model file written and read (one clear error for a file this lbc does not build),
the net it holds built, and a training stage's net started from one (``--init``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import torch

from lbc.agents.models import CameraNet, PrivilegedNet
from lbc.errors import LbcError
from lbc.fileio import atomic_path
from lbc.profiles import NetConfig, Profile, config_difference, config_from_dict, get_profile
from lbc.sensors.bev import bev_record, check_bev_record
from lbc.sensors.camera import CameraConfig

CHECKPOINT_VERSION = 1
NET_KINDS: dict[str, type] = {"privileged": PrivilegedNet, "camera": CameraNet}


def save_checkpoint(path: Path, payload: dict[str, Any]) -> None:
    """torch.save through a temp file + rename (a kill never leaves a half checkpoint)."""
    with atomic_path(path) as tmp:
        torch.save(payload, tmp)


def load_checkpoint(path: Path, kind: str | None = None) -> dict[str, Any]:
    """Load an lbc checkpoint; one clear error if missing, unreadable, of another model kind, or with a net, camera
    or BEV record that this lbc does not build (a field missing or unknown)."""
    path = Path(path)
    if not path.is_file():
        raise LbcError(f"checkpoint {str(path)!r} not found")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as exc:
        raise LbcError(f"cannot read checkpoint {str(path)!r} ({type(exc).__name__}); is it an lbc checkpoint?") from None
    if not isinstance(payload, dict) or payload.get("lbc_checkpoint") != CHECKPOINT_VERSION:
        raise LbcError(f"{str(path)!r} is not an lbc checkpoint")
    if kind is not None and payload["kind"] != kind:
        raise LbcError(f"{str(path)!r} holds a {payload['kind']} model, but a {kind} model is needed here")
    where, fix = f"checkpoint {str(path)!r}", "train it again with this lbc"
    config_from_dict(NetConfig, payload.get("net"), where, fix)
    if payload["kind"] == "camera":  # the camera its images came from
        config_from_dict(CameraConfig, payload.get("camera"), where, fix)
    if payload["kind"] == "privileged":  # its input is the BEV: one rendered otherwise would mislead it
        check_bev_record(payload.get("bev"), where, "train it again with `lbc train privileged`")
    return payload


def build_net(kind: str, profile: Profile) -> torch.nn.Module:
    cfg = profile.privileged_net if kind == "privileged" else profile.camera_net
    return NET_KINDS[kind](cfg)


def saved_net_config(payload: dict[str, Any]) -> NetConfig:
    """The net config of a checkpoint :func:`load_checkpoint` read."""
    return NetConfig(**payload["net"])


def checkpoint_camera(payload: dict[str, Any]) -> CameraConfig:
    """The camera a camera-kind checkpoint :func:`load_checkpoint` read was trained with."""
    return CameraConfig(**payload["camera"])


def load_init(net: torch.nn.Module, path: Path, kind: str, camera: CameraConfig | None = None) -> dict[str, Any]:
    """Start ``net`` from the weights of checkpoint ``path`` (``--init``) and return the checkpoint; one clear
    error when that net was built otherwise (another width or up-sampling) than this profile's, or (``camera``
    given, for the camera stages) trained on the images of another camera."""
    payload = load_checkpoint(path, kind)
    if camera is not None and (trained_camera := checkpoint_camera(payload)) != camera:
        raise LbcError(f"--init {str(path)!r} was trained on the images of another camera: "
                       f"{config_difference(trained_camera, camera)}; start from a checkpoint trained with "
                       "this profile's camera")
    theirs, ours = saved_net_config(payload), net.cfg
    if theirs != ours:
        raise LbcError(f"--init {str(path)!r} holds a {kind} net that differs from this profile's: "
                       f"{config_difference(theirs, ours)}; start from a checkpoint trained with this profile's net")
    net.load_state_dict(payload["model"])
    return payload


def net_from_checkpoint(payload: dict[str, Any]) -> tuple[torch.nn.Module, Profile]:
    """The model (eval mode, CPU) and profile of a loaded checkpoint; a camera net's profile carries the camera it
    was trained with (its record), whatever the profile's camera is now."""
    profile = get_profile(payload["profile"])
    if payload["kind"] == "camera":
        profile = dataclasses.replace(profile, camera=checkpoint_camera(payload))
    net = NET_KINDS[payload["kind"]](saved_net_config(payload))
    net.load_state_dict(payload["model"])
    net.eval()
    return net, profile


def model_payload(kind: str, profile: Profile, net: torch.nn.Module, stage: str, extra: dict | None = None) -> dict:
    return {"lbc_checkpoint": CHECKPOINT_VERSION, "kind": kind, "profile": profile.name, "stage": stage,
            "net": dataclasses.asdict(net.cfg), "model": {k: v.detach().cpu() for k, v in net.state_dict().items()},
            "bev": bev_record(), **({"camera": dataclasses.asdict(profile.camera)} if kind == "camera" else {}),
            **(extra or {})}
