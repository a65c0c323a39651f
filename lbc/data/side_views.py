"""Side views: camera images of each expert frame rendered from a pose beside the expert's.

SUMO's autopilot drives the lane centre exactly, so the expert's own camera frames never show the
car off centre or askew, and a student distilled on them has nothing to learn a way back from
(traced in docs/RESULTS.md: on a straight its waypoints stayed on its own axis while the teacher's
pulled back to the lane). CARLA's expert wandered; ours does not, so the collector renders a
second image per frame from the expert's pose rotated and shifted sideways by the teacher's own
augmentation range (+-5 deg, +-1 m). The teacher labels such a frame from its BEV warped by the
same ego-frame affine (``lbc.sensors.bev_affine.transform_bev``), the direct baseline from the expert's
future moved by it: the labels of a car that has drifted, without the car having to drift.

A view is stored as ``(rotation_rad, shift_m)`` of :func:`lbc.sensors.bev_affine.ego_transform`: a point
at ``p`` in the expert's ego frame is at ``R(rotation) p + (0, shift)`` in the view's.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lbc.geometry import ego_to_world
from lbc.sim.snapshot import WorldSnapshot


def view_pose(pose: tuple[float, float, float], view: tuple[float, float]) -> tuple[float, float, float]:
    """World pose (x, y, yaw) of the view ``(rotation_rad, shift_m)`` of an ego at ``pose``."""
    rot, shift = float(view[0]), float(view[1])
    # the view's origin o satisfies R o + (0, shift) = 0; its forward axis is R^T (1, 0)
    origin_ego = np.array([-shift * math.sin(rot), -shift * math.cos(rot)])
    x, y = ego_to_world(origin_ego, pose)
    return float(x), float(y), float(pose[2]) - rot


def view_snapshot(snapshot: WorldSnapshot, view: tuple[float, float]) -> WorldSnapshot:
    """The snapshot with the ego moved to the view's pose (what the sensors render from)."""
    x, y, yaw = view_pose(snapshot.ego.pose, view)
    return dataclasses.replace(snapshot, ego=dataclasses.replace(snapshot.ego, x_m=x, y_m=y, yaw_rad=yaw))
