"""Shared by the bench scripts: per-frame timing of a renderer over snapshots (ms statistics)."""

import time

import numpy as np


def time_frames(renderer, snaps: list, warmup: int) -> dict:
    """Mean / median / p95 milliseconds of ``renderer.render`` over ``snaps`` after ``warmup`` frames."""
    for s in snaps[:warmup]:
        renderer.render(s)
    times = []
    for s in snaps:
        t0 = time.perf_counter()
        renderer.render(s)
        times.append(time.perf_counter() - t0)
    ms = np.array(times) * 1e3
    return {"mean": round(float(ms.mean()), 4), "p50": round(float(np.median(ms)), 4),
            "p95": round(float(np.percentile(ms, 95)), 4)}
