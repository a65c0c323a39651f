"""The video frame: crisp labels, waypoints in a colour of their own, a BEV legend, and event marks."""

from __future__ import annotations

import numpy as np

from lbc.env.overlay import (EVENT_MARK_S, EVENT_RGB, FRAME_HEIGHT_PX, LEGEND_WIDTH_PX, ROUTE_RGB, WAYPOINT_RGB,
                             EventMarks, FrameLabels, compose_frame, legend_panel)
from lbc.sensors.bev import BACKGROUND_RGB, BEV_CHANNELS, BEV_COLOURS_RGB, EGO_RGB, BevConfig
from lbc.sim.snapshot import EgoState, WorldSnapshot

MIN_COLOUR_DISTANCE = 100.0  # RGB distance that tells two marks apart at a glance


def snapshot() -> WorldSnapshot:
    ego = EgoState(x_m=0.0, y_m=0.0, yaw_rad=0.0, speed_mps=2.78, length_m=4.6, width_m=1.9)
    return WorldSnapshot(town="town02", weather="ClearNoon", time_s=10.0, ego=ego, vehicles=np.zeros((0, 6)),
                         pedestrians=np.zeros((0, 6)), signals=np.zeros((0, 4)), route_xy=np.zeros((0, 2)), command=4)


def sensors(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    n = BevConfig().size_px
    bev = (rng.uniform(size=(len(BEV_CHANNELS), n, n)) > 0.6).astype(np.uint8)
    return rng.integers(0, 256, (160, 384, 3), dtype=np.uint8), bev


def test_waypoints_have_a_colour_no_bev_mark_uses():
    others = [*BEV_COLOURS_RGB.values(), BACKGROUND_RGB, EGO_RGB, ROUTE_RGB]
    assert min(np.linalg.norm(np.subtract(WAYPOINT_RGB, c)) for c in others) >= MIN_COLOUR_DISTANCE
    rgb, bev = sensors()
    frame = compose_frame(snapshot(), rgb, bev, waypoints_bev_px=np.array([[160.0, 200.0]]),
                          waypoints_rgb_px=np.array([[200.0, 120.0]]))
    cam_w = 2 * rgb.shape[1]
    assert tuple(frame[200, cam_w + 160]) == WAYPOINT_RGB  # on the BEV panel
    assert tuple(frame[240, 400]) == WAYPOINT_RGB  # on the camera panel (scaled x2)


def test_legend_shows_every_bev_colour():
    legend = legend_panel()
    colours = {tuple(p) for p in legend.reshape(-1, 3)}
    assert all(c in colours for c in BEV_COLOURS_RGB.values()) and WAYPOINT_RGB in colours
    rgb, bev = sensors()
    frame = compose_frame(snapshot(), rgb, bev)
    assert frame.shape == (FRAME_HEIGHT_PX, 2 * rgb.shape[1] + BevConfig().size_px + LEGEND_WIDTH_PX, 3)
    np.testing.assert_array_equal(frame[:, -LEGEND_WIDTH_PX:], legend)


def test_labels_are_drawn_at_the_final_resolution_whatever_lies_under_them():
    """The text sits on an opaque box on the finished frame: the same pixels over any image, of any size."""
    labels = FrameLabels(agent="camera", route_completion=0.42)
    a = compose_frame(snapshot(), *sensors(0), labels=labels)
    small_rgb, bev = sensors(1)
    b = compose_frame(snapshot(), np.repeat(np.repeat(small_rgb[::2, ::2], 2, 0), 2, 1), bev, labels=labels)
    for box in ((slice(6, 26), slice(8, 270)), (slice(30, 49), slice(8, 100))):  # agent ... time; route
        np.testing.assert_array_equal(a[box], b[box])
        assert (a[box] == 255).all(axis=-1).sum() > 40  # white glyphs
    unlabelled = compose_frame(snapshot(), *sensors(0), labels=FrameLabels(route_completion=0.42))
    assert not np.array_equal(a[6:26, 8:270], unlabelled[6:26, 8:270])  # the agent's name is there


def test_a_collision_marks_the_frame():
    rgb, bev = sensors()
    plain = compose_frame(snapshot(), rgb, bev)
    marked = compose_frame(snapshot(), rgb, bev, labels=FrameLabels(events=("COLLISION: pedestrian",)))
    border = np.concatenate([marked[:4].reshape(-1, 3), marked[-4:].reshape(-1, 3), marked[:, :4].reshape(-1, 3)])
    assert (border == EVENT_RGB).all()
    assert np.abs(marked.astype(int) - plain).max(axis=-1).astype(bool).mean() > 0.02


def test_event_marks_last_about_a_second_of_video():
    fps = 10
    marks = EventMarks(fps)
    assert marks.update({"collisions": [], "red_lights": []}) == ()
    shown = [marks.update({"collisions": [{"kind": "pedestrian"}], "red_lights": []})]
    shown += [marks.update({"collisions": [], "red_lights": []}) for _ in range(2 * fps)]
    on = [s for s in shown if s]
    assert on[0] == ("COLLISION: pedestrian",) and len(on) == round(EVENT_MARK_S * fps)
    assert marks.update({"collisions": [], "red_lights": [{"tls_id": "j"}]}) == ("RED LIGHT",)
