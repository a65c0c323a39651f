"""The speed measurements run and print the records they promise (no timing is asserted)."""

import json
import subprocess
import sys


def _lbc(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "lbc.cli", *args], capture_output=True, text=True, timeout=timeout)


def test_world_speed_records():
    r = _lbc("speed", "world", "--town", "town02", "--steps", "5", "--traffic", "regular", "--sensors", "none", "both",
             "--camera", "192x96", "--json")
    assert r.returncode == 0, r.stderr
    records = json.loads(r.stdout)
    assert [(x["traffic"], x["sensors"]) for x in records] == [("regular", "none"), ("regular", "both")]
    for x in records:
        assert x["steps_per_s"] > 0 and x["sumo_only_steps_per_s"] > 0 and x["camera"] == "192x96"


def test_bad_sensor_set_is_one_line():
    r = _lbc("speed", "world", "--sensors", "lidar", "--json", timeout=120)
    assert r.returncode == 2 and "unknown sensor set 'lidar'" in r.stderr


def test_bev_render_speed_record():
    r = _lbc("speed", "render", "--sensor", "bev", "--town", "town02", "--frames", "4", "--vehicles", "10",
             "--pedestrians", "20", "--json")
    assert r.returncode == 0, r.stderr
    record = json.loads(r.stdout)
    assert {"sensor", "ms_per_frame", "p50_ms", "p95_ms", "all_in_view_ms_per_frame", "all_in_view_p95_ms",
            "static_prerender_ms", "static_image_hw", "mean_visible", "town", "vehicles", "pedestrians", "signals",
            "frames", "size_px", "opencv_threads"} <= set(record)
    assert record["sensor"] == "bev" and record["town"] == "town02" and record["frames"] == 4
    assert record["ms_per_frame"] > 0 and record["opencv_threads"] == 1
    assert set(record["mean_visible"]) == {"vehicles", "pedestrians"}


def test_camera_render_speed_record():
    r = _lbc("speed", "render", "--sensor", "camera", "--town", "town02", "--frames", "2", "--vehicles", "5",
             "--pedestrians", "5", "--weathers", "ClearNoon", "wetnoon", "--threads", "1", "--camera", "192x96")
    assert r.returncode == 0, r.stderr
    record = json.loads(r.stdout)
    assert {"sensor", "ms_per_frame", "worst_mean_ms_one_thread", "static_prerender_ms", "texture_hw_px_per_m",
            "image_hw", "town", "vehicles", "pedestrians", "signals", "buildings", "frames",
            "opencv_default_threads"} <= set(record)
    assert record["sensor"] == "camera" and record["image_hw"] == [96, 192] and record["frames"] == 2
    assert list(record["ms_per_frame"]) == ["1"] and list(record["ms_per_frame"]["1"]) == ["ClearNoon", "WetNoon"]
    assert set(record["ms_per_frame"]["1"]["ClearNoon"]) == {"mean", "p50", "p95"}


def test_a_camera_option_for_the_bev_is_one_line():
    r = _lbc("speed", "render", "--sensor", "bev", "--weathers", "ClearNoon", timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "--weathers and --camera are for --sensor camera" in r.stderr


def test_inference_speed_records_compare_the_backends():
    r = _lbc("speed", "infer", "--profiles", "smoke", "--nets", "camera", "--batch", "1", "2", "--rounds", "1",
             "--seconds", "0.05", "--threads", "1", "--json")
    assert r.returncode == 0, r.stderr
    records = json.loads(r.stdout)
    assert [(x["profile"], x["net"], x["batch"]) for x in records] == [("smoke", "camera", 1), ("smoke", "camera", 2)]
    for x in records:
        assert x["input"] == [3, 64, 96] and x["threads"] == 1
        assert x["eager_ms_per_image"] > 0 and x["openvino_ms_per_image"] > 0
        assert abs(x["speedup"] - x["eager_ms_per_image"] / x["openvino_ms_per_image"]) < 0.01 * x["speedup"] + 0.01
        assert x["max_waypoint_difference"] < 1e-4


def test_loop_speed_records_the_autopilot_beside_the_learned_agent():
    r = _lbc("speed", "loop", "--agent", "camera", "--checkpoint", "checkpoints/cpu/student.pt", "--suite",
             "corl2017", "--tasks", "straight", "--routes", "1", "--workers", "1", "--json")
    assert r.returncode == 0, r.stderr
    autopilot, camera = json.loads(r.stdout)
    assert (autopilot["agent"], camera["agent"]) == ("autopilot", "camera")
    for x in (autopilot, camera):
        assert x["episodes"] == 1 and x["workers"] == 1 and x["steps"] > 0 and x["steps_per_s"] > 0
    assert abs(camera["share_of_autopilot"] - camera["steps_per_s"] / autopilot["steps_per_s"]) < 0.01
