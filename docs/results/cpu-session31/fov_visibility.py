"""Whether the pedestrians of recorded collisions were inside the camera image before the contact, for several
horizontal fields of view of the cpu camera (192x96, the paper's mounting; and a taller 192x128 at 90 deg): any point of a body column (ground to
1.7 m, as session 25's ped_view.py) at the pedestrian's recorded ego-frame position projects inside the image.

    python docs/results/cpu-session31/fov_visibility.py > docs/results/cpu-session31/fov_visibility.json

Inputs: session 25's ped_view_daggerA.json (13 pedestrian collisions of a camera student, 2 seeds) and session 28's
contact_view_E4_ped.json (the shipped student's 23 pedestrian collisions, 4 seeds). The car would drive otherwise
with another camera: this counts what the same states show, nothing more.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from lbc.sensors.camera import CameraConfig

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "cpu-session25"))
from ped_view import in_image  # noqa: E402  (session 25's body column in the image)

CAMERAS = [(192, 96, fov) for fov in (90.0, 100.0, 110.0, 120.0)] + [(192, 128, 90.0)]  # (width, height, fov)
LAGS = ("0.5s_before", "1.0s_before", "2.0s_before", "3.0s_before")
RESULTS = Path(__file__).resolve().parents[1]
SOURCES = {  # file: (x key, y key) of the pedestrian in the ego frame
    "cpu-session25/ped_view_daggerA.json": ("ped_x_m", "ped_y_m"),
    "cpu-session28/contact_view_E4_ped.json": ("other_x_m", "other_y_m"),
}


def main() -> None:
    out = {}
    for name, (kx, ky) in SOURCES.items():
        episodes = [e for e in json.loads((RESULTS / name).read_text())["episodes"] if e["same_collision_again"]]
        rows = {}
        for width, height, fov in CAMERAS:
            camera = CameraConfig(width_px=width, height_px=height, fov_deg=fov)
            rows[f"{width}x{height} fov {fov:g} deg"] = {
                lag: sum(1 for e in episodes if e["at"].get(lag) and in_image(e["at"][lag][kx], e["at"][lag][ky], camera))
                for lag in LAGS}
        out[name] = {"collisions": len(episodes), "pedestrian_in_image": rows}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
