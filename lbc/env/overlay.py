"""Frames for people: camera | colour BEV side by side, with command, speed, route and waypoints."""

from __future__ import annotations

import cv2
import numpy as np

from lbc.sensors.bev import BevConfig, bev_to_rgb, world_to_bev_pixel
from lbc.sim.routes import Command
from lbc.sim.snapshot import WorldSnapshot

FRAME_HEIGHT_PX = 320
ROUTE_BGR = (255, 200, 0)
WAYPOINT_RGB = (255, 40, 40)


def _text(img: np.ndarray, text: str, org: tuple[int, int]) -> None:
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)


def compose_frame(snapshot: WorldSnapshot, rgb: np.ndarray | None, bev: np.ndarray | None,
                  bev_cfg: BevConfig = BevConfig(), waypoints_bev_px: np.ndarray | None = None,
                  waypoints_rgb_px: np.ndarray | None = None) -> np.ndarray:
    """One RGB video frame (height 320) from the rendered sensors of ``snapshot``.

    ``waypoints_bev_px``: (K, 2) predicted waypoints as (col, row) BEV pixels;
    ``waypoints_rgb_px``: (K, 2) as (u, v) camera pixels (drawn on the camera panel).
    """
    panels = []
    if rgb is not None:
        scale = FRAME_HEIGHT_PX / rgb.shape[0]
        cam = cv2.resize(rgb, (int(round(rgb.shape[1] * scale)), FRAME_HEIGHT_PX), interpolation=cv2.INTER_LINEAR)
        if waypoints_rgb_px is not None:
            for u, v in np.asarray(waypoints_rgb_px):
                cv2.circle(cam, (int(u * scale), int(v * scale)), 4, WAYPOINT_RGB, -1, cv2.LINE_AA)
        panels.append(cam)
    if bev is not None:
        top = bev_to_rgb(bev, bev_cfg)
        if len(snapshot.route_xy) > 1:
            pts = world_to_bev_pixel(snapshot.route_xy, snapshot.ego.pose, bev_cfg)
            cv2.polylines(top, [np.round(pts).astype(np.int32)], False, ROUTE_BGR[::-1], 1, cv2.LINE_AA)
        if waypoints_bev_px is not None:
            for c, r in np.asarray(waypoints_bev_px):
                cv2.circle(top, (int(c), int(r)), 3, WAYPOINT_RGB, -1, cv2.LINE_AA)
        if top.shape[0] != FRAME_HEIGHT_PX:
            s = FRAME_HEIGHT_PX / top.shape[0]
            top = cv2.resize(top, (int(round(top.shape[1] * s)), FRAME_HEIGHT_PX), interpolation=cv2.INTER_NEAREST)
        panels.append(top)
    if not panels:
        panels.append(np.zeros((FRAME_HEIGHT_PX, FRAME_HEIGHT_PX, 3), np.uint8))
    frame = np.ascontiguousarray(np.concatenate(panels, axis=1))
    _text(frame, f"{Command(snapshot.command).name}  {snapshot.ego.speed_mps * 3.6:5.1f} km/h  t={snapshot.time_s:6.1f}s",
          (8, 20))
    _text(frame, f"{snapshot.town} / {snapshot.weather}", (8, FRAME_HEIGHT_PX - 10))
    return frame
