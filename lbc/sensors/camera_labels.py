"""The camera's semantic classes: what each pixel of a camera image shows, drawn with the camera's own geometry
(the ground texture's surfaces and markings, the objects' faces far to near), so a camera net can be supervised on
them at no labelling cost (WorldOnRails, LAV). Sky, grass, buildings and the signals' poles, housings and unlit
lamps are ``other``; a lit lamp is ``red_light`` (red or yellow) or ``green_light``."""

from __future__ import annotations

SEG_CLASSES: tuple[str, ...] = ("other", "road", "lane_marking", "sidewalk", "vehicle", "pedestrian", "red_light",
                                "green_light")
OTHER, ROAD, LANE_MARKING, SIDEWALK, VEHICLE, PEDESTRIAN, RED_LIGHT, GREEN_LIGHT = range(len(SEG_CLASSES))
