"""The speed benchmarks run and print the records they promise (no timing is asserted)."""

import json
import subprocess
import sys


def test_world_benchmark_records():
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "bench", "world", "--town", "town02", "--steps", "5",
                        "--traffic", "regular", "--sensors", "none", "both", "--camera", "192x96", "--json"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    records = json.loads(r.stdout)
    assert [(x["traffic"], x["sensors"]) for x in records] == [("regular", "none"), ("regular", "both")]
    for x in records:
        assert x["steps_per_s"] > 0 and x["sumo_only_steps_per_s"] > 0 and x["camera"] == "192x96"


def test_bad_sensor_set_is_one_line():
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "bench", "world", "--sensors", "lidar", "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "unknown sensor set 'lidar'" in r.stderr
