"""Frames for people: camera | colour BEV | legend side by side, with the agent, command, speed, route
completion, predicted waypoints, and a red border with a label for a moment after a collision or a red light.

Text is drawn once on the finished frame (never resized) in white on an opaque dark box, so it stays crisp.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from lbc.sensors.bev import BACKGROUND_RGB, BEV_COLOURS_RGB, EGO_RGB, BevConfig, bev_to_rgb, world_to_bev_pixel
from lbc.sim.routes import Command
from lbc.sim.snapshot import WorldSnapshot

FRAME_HEIGHT_PX = 320
ROUTE_RGB = (0, 200, 255)
WAYPOINT_RGB = (100, 255, 180)  # mint: far from every BEV channel, the ego and the route
WAYPOINT_RING_RGB = (0, 0, 0)
EVENT_RGB = (235, 20, 20)
EVENT_BORDER_PX = 6
EVENT_MARK_S = 1.0  # a collision or red-light mark stays this long in the video
LEGEND_WIDTH_PX = 128
TEXT_RGB = (255, 255, 255)
TEXT_BOX_RGB = (16, 16, 18)
TEXT_PAD_PX = 3
FONT, FONT_SCALE = cv2.FONT_HERSHEY_SIMPLEX, 0.5
LEGEND_ROW_PX = 20
SWATCH_PX = 12


@dataclass(frozen=True)
class FrameLabels:
    """What a frame tells beside the sensors: who drives, how far along the route, what just happened."""

    agent: str = ""
    route_completion: float | None = None  # 0..1
    events: tuple[str, ...] = ()  # e.g. "COLLISION: pedestrian", "RED LIGHT": the frame is marked while any


def event_labels(info: dict) -> tuple[str, ...]:
    """Labels of the collisions and red-light violations in one step's env ``info``."""
    return (tuple(f"COLLISION: {c['kind']}" for c in info.get("collisions", ()))
            + ("RED LIGHT",) * len(info.get("red_lights", ())))


class EventMarks:
    """Keeps each step's event labels on screen for ``EVENT_MARK_S`` of video at ``fps`` frames per second."""

    def __init__(self, fps: float):
        self.hold_frames = max(1, int(round(EVENT_MARK_S * fps)))
        self._labels: tuple[str, ...] = ()
        self._left = 0

    def reset(self) -> None:
        self._labels, self._left = (), 0

    def update(self, info: dict) -> tuple[str, ...]:
        """The labels to show on the frame of a step with ``info`` (new events replace older ones)."""
        new = event_labels(info)
        if new:
            self._labels, self._left = new, self.hold_frames
        elif self._left > 0:
            self._left -= 1
        if self._left == 0:
            self._labels = ()
        return self._labels


def _text(img: np.ndarray, text: str, org: tuple[int, int], rgb: tuple[int, int, int] = TEXT_RGB,
          box_rgb: tuple[int, int, int] = TEXT_BOX_RGB) -> None:
    """``text`` with its baseline's left end at ``org``, on an opaque box (anti-aliased glyphs, no outline)."""
    (w, h), base = cv2.getTextSize(text, FONT, FONT_SCALE, 1)
    x, y = org
    cv2.rectangle(img, (x - TEXT_PAD_PX, y - h - TEXT_PAD_PX), (x + w + TEXT_PAD_PX, y + base + TEXT_PAD_PX - 1),
                  box_rgb, -1)
    cv2.putText(img, text, org, FONT, FONT_SCALE, rgb, 1, cv2.LINE_AA)


def _waypoint(img: np.ndarray, centre: tuple[int, int], radius_px: int) -> None:
    cv2.circle(img, centre, radius_px + 1, WAYPOINT_RING_RGB, -1, cv2.LINE_8)
    cv2.circle(img, centre, radius_px, WAYPOINT_RGB, -1, cv2.LINE_8)


def legend_panel(height_px: int = FRAME_HEIGHT_PX) -> np.ndarray:
    """A column naming each BEV colour (and the ego, route, predicted waypoints) beside its swatch."""
    panel = np.full((height_px, LEGEND_WIDTH_PX, 3), BACKGROUND_RGB, np.uint8)
    entries = [*BEV_COLOURS_RGB.items(), ("ego", EGO_RGB), ("route", ROUTE_RGB), ("waypoints", WAYPOINT_RGB)]
    for i, (name, rgb) in enumerate(entries):
        y = 2 * LEGEND_ROW_PX + i * LEGEND_ROW_PX
        cv2.rectangle(panel, (8, y - SWATCH_PX), (8 + SWATCH_PX, y), rgb, -1)
        cv2.putText(panel, name.replace("_", " "), (8 + SWATCH_PX + 8, y - 1), FONT, 0.42, TEXT_RGB, 1, cv2.LINE_AA)
    return panel


def compose_frame(snapshot: WorldSnapshot, rgb: np.ndarray | None, bev: np.ndarray | None,
                  bev_cfg: BevConfig = BevConfig(), waypoints_bev_px: np.ndarray | None = None,
                  waypoints_rgb_px: np.ndarray | None = None, labels: FrameLabels = FrameLabels()) -> np.ndarray:
    """One RGB video frame (height 320) from the rendered sensors of ``snapshot``.

    ``waypoints_bev_px``: (K, 2) predicted waypoints as (col, row) BEV pixels;
    ``waypoints_rgb_px``: (K, 2) as (u, v) camera pixels (drawn on the camera panel);
    ``labels``: the agent, route completion and events printed on the frame.
    """
    panels = []
    if rgb is not None:
        scale = FRAME_HEIGHT_PX / rgb.shape[0]
        cam = cv2.resize(rgb, (int(round(rgb.shape[1] * scale)), FRAME_HEIGHT_PX), interpolation=cv2.INTER_LINEAR)
        if waypoints_rgb_px is not None:
            for u, v in np.asarray(waypoints_rgb_px):
                _waypoint(cam, (int(u * scale), int(v * scale)), 4)
        panels.append(cam)
    if bev is not None:
        top = bev_to_rgb(bev, bev_cfg)
        s = FRAME_HEIGHT_PX / top.shape[0]
        if s != 1:
            top = cv2.resize(top, (int(round(top.shape[1] * s)), FRAME_HEIGHT_PX), interpolation=cv2.INTER_NEAREST)
        if len(snapshot.route_xy) > 1:  # drawn at the frame's scale, so lines stay one pixel wide
            pts = world_to_bev_pixel(snapshot.route_xy, snapshot.ego.pose, bev_cfg) * s
            cv2.polylines(top, [np.round(pts).astype(np.int32)], False, ROUTE_RGB, 1, cv2.LINE_AA)
        if waypoints_bev_px is not None:
            for c, r in np.asarray(waypoints_bev_px):
                _waypoint(top, (int(c * s), int(r * s)), 3)
        panels += [top, legend_panel()]
    if not panels:
        panels.append(np.zeros((FRAME_HEIGHT_PX, FRAME_HEIGHT_PX, 3), np.uint8))
    frame = np.ascontiguousarray(np.concatenate(panels, axis=1))
    _hud(frame, snapshot, labels)
    return frame


def _hud(frame: np.ndarray, snapshot: WorldSnapshot, labels: FrameLabels) -> None:
    """Text lines and the event mark on the finished frame."""
    line = f"{Command(snapshot.command).name}  {snapshot.ego.speed_mps * 3.6:5.1f} km/h  t={snapshot.time_s:.1f} s"
    _text(frame, f"{labels.agent}  {line}" if labels.agent else line, (10, 22))
    if labels.route_completion is not None:
        _text(frame, f"route {100 * labels.route_completion:5.1f}%", (10, 46))
    _text(frame, f"{snapshot.town} / {snapshot.weather}", (10, FRAME_HEIGHT_PX - 12))
    if labels.events:
        h, w = frame.shape[:2]
        cv2.rectangle(frame, (0, 0), (w - 1, h - 1), EVENT_RGB, 2 * EVENT_BORDER_PX)
        text = "  ".join(labels.events)
        (tw, _), _ = cv2.getTextSize(text, FONT, FONT_SCALE, 1)
        _text(frame, text, (max(10, (w - tw) // 2), 78), TEXT_RGB, EVENT_RGB)
