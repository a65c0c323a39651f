"""Whether the pedestrians of recorded collisions were inside the camera image before the contact, for several
horizontal fields of view of the cpu camera (192x96, the paper's mounting): any point of a body column (ground to
1.7 m, as session 25's ped_view.py) at the pedestrian's recorded ego-frame position projects inside the image.

    python docs/results/cpu-session31/fov_visibility.py > docs/results/cpu-session31/fov_visibility.json

Inputs: session 25's ped_view_daggerA.json (13 pedestrian collisions of a camera student, 2 seeds) and session 28's
contact_view_E4_ped.json (the shipped student's 23 pedestrian collisions, 4 seeds). The car would drive otherwise
with another camera: this counts what the same states show, nothing more.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from lbc.sensors.camera import CameraConfig, ego_to_pixel

BODY_HEIGHTS_M = np.linspace(0.0, 1.7, 8)
FOVS_DEG = (90.0, 100.0, 110.0, 120.0)
LAGS = ("0.5s_before", "1.0s_before", "2.0s_before", "3.0s_before")
RESULTS = Path(__file__).resolve().parents[1]
SOURCES = {  # file: (x key, y key) of the pedestrian in the ego frame
    "cpu-session25/ped_view_daggerA.json": ("ped_x_m", "ped_y_m"),
    "cpu-session28/contact_view_E4_ped.json": ("other_x_m", "other_y_m"),
}


def in_image(x_m: float, y_m: float, camera: CameraConfig) -> bool:
    pts = np.stack([np.full_like(BODY_HEIGHTS_M, x_m), np.full_like(BODY_HEIGHTS_M, y_m), BODY_HEIGHTS_M], axis=1)
    uv = ego_to_pixel(pts, camera)
    ok = np.isfinite(uv).all(1) & (uv[:, 0] >= 0) & (uv[:, 0] < camera.width_px) & (uv[:, 1] >= 0) \
        & (uv[:, 1] < camera.height_px)
    return bool(ok.any())


def main() -> None:
    out = {}
    for name, (kx, ky) in SOURCES.items():
        episodes = [e for e in json.loads((RESULTS / name).read_text())["episodes"] if e["same_collision_again"]]
        rows = {}
        for fov in FOVS_DEG:
            camera = CameraConfig(width_px=192, height_px=96, fov_deg=fov)
            rows[f"fov {fov:g} deg"] = {
                lag: sum(1 for e in episodes if e["at"].get(lag) and in_image(e["at"][lag][kx], e["at"][lag][ky], camera))
                for lag in LAGS}
        out[name] = {"collisions": len(episodes), "pedestrian_in_image": rows}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
