"""The `lbc` command end to end: drive with video + metrics, and one-line errors on bad input."""

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from torch.utils.data import DataLoader, Dataset

from lbc.cli import run_command
from lbc.sim.towns import resolve_town
from lbc.env.overlay import LEGEND_WIDTH_PX
from lbc.data.episodes import Episode, EpisodeWriter
from tests.data.damage import damage_frame


def _lbc(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "lbc.cli", *args], capture_output=True, text=True, timeout=timeout)


def test_drive_autopilot_writes_video_and_metrics(tmp_path):
    video, metrics = tmp_path / "out.mp4", tmp_path / "m.json"
    r = _lbc("drive", "--agent", "autopilot", "--town", "town02", "--weather", "WetSunset", "--traffic", "regular",
             "--seed", "0", "--steps", "60", "--video", str(video), "--metrics", str(metrics), "--quiet")
    assert r.returncode == 0, r.stderr
    m = json.loads(metrics.read_text())
    for key in ("steps", "distance_m", "collisions", "red_lights", "arrived", "wall_s", "steps_per_s"):
        assert key in m
    assert m["steps"] == 60 and m["distance_m"] > 1.0
    assert video.stat().st_size > 10_000
    import imageio.v2 as imageio

    reader = imageio.get_reader(video)
    first = reader.get_data(0)
    assert first.shape[0] == 320 and first.shape[1] == 768 + 320 + LEGEND_WIDTH_PX  # camera | BEV | legend
    reader.close()


@pytest.mark.parametrize("args, expected", [
    (["drive", "--town", "town99"], "unknown town 'town99'; valid choices: town01, town02"),
    (["drive", "--weather", "Sunny"], "unknown weather 'Sunny'; valid choices: ClearNoon"),
    (["drive", "--traffic", "heavy"], "unknown traffic level 'heavy'; valid choices: empty, regular, dense"),
    (["drive", "--agent", "tesla"], "unknown agent 'tesla'; valid choices: autopilot"),
    (["drive", "--set", "controller.brake_below_mps=0.5"], "--set controller.KEY=VALUE applies to the learned agents"),
    (["drive", "--town", "/no/such.net.xml"], "does not exist"),
    (["drive", "--town", "town01", "--start-edge", "a0a1", "--goal-edge", "zz"], "not a drivable edge"),
])
def test_bad_input_is_one_clear_line(args, expected):
    r = _lbc(*args, "--quiet", "--steps", "5")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("lbc: error: ") and expected in lines[0], r.stderr
    assert "Traceback" not in r.stderr


def test_edge_ids_that_begin_with_a_minus_are_taken_as_values(tmp_path):
    """OSM nets name reverse directions "-123#0": ``--start-edge -X --goal-edge -Y`` drives that route."""
    net = Path(__file__).resolve().parent / "nets" / "braunschweig_cut.net.xml"
    metrics = tmp_path / "m.json"
    r = _lbc("drive", "--agent", "autopilot", "--town", str(net), "--traffic", "empty", "--start-edge",
             "-25363135#2", "--goal-edge", "-25363135#0", "--metrics", str(metrics), "--quiet")
    assert r.returncode == 0, r.stderr
    assert json.loads(metrics.read_text())["arrived"]


def test_non_net_file_is_one_clear_line(tmp_path):
    junk = tmp_path / "junk.net.xml"
    junk.write_text("<routes/>")
    r = _lbc("drive", "--town", str(junk), "--quiet", "--steps", "5")
    assert r.returncode == 2 and "is not a SUMO net" in r.stderr and len(r.stderr.strip().splitlines()) == 1


class _WorkerEndsItself(Dataset):
    """Each item is its index; reading the first sends ``signum`` to the data-loader worker (after a pause, so that
    the main process waits on the worker's queue, as a training does between batches)."""

    def __init__(self, signum: int):
        self.signum = signum

    def __len__(self) -> int:
        return 100

    def __getitem__(self, index: int) -> int:
        if index == 0:
            time.sleep(0.5)
            os.kill(os.getpid(), self.signum)
        return index


@pytest.mark.parametrize("signum, status, line", [
    (signal.SIGTERM, 130, "lbc: interrupted"),  # `kill` of the job's process group, `pkill -f`
    (signal.SIGKILL, 2, "lbc: error: a data-loader worker ended (DataLoader worker (pid"),  # e.g. out of memory
])
def test_a_data_loader_worker_ending_first_is_one_line(capsys, signum, status, line):
    def job(_args) -> int:
        for _ in DataLoader(_WorkerEndsItself(signum), batch_size=1, num_workers=1):
            pass
        return 0

    assert run_command(job, argparse.Namespace()) == status
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(line), err


class _DamagedFrames(Dataset):
    """Reads the images of a real episode whose frame 1 has a damaged JPEG, as a training's loader worker does."""

    def __init__(self, episode):
        self.episode = episode

    def __len__(self) -> int:
        return len(self.episode)

    def __getitem__(self, index: int):
        return self.episode.rgb(index)


def test_a_damaged_frame_read_in_a_data_loader_worker_is_one_line(tmp_path, capsys):
    writer = EpisodeWriter(tmp_path, "ep_00000", {})
    for t in range(3):
        writer.add(pose=(t, 0.0, 0.0), speed_mps=1.0, command=4, control=(0.0, 0.5, 0.0), time_s=0.1 * t,
                   bev=np.zeros((7, 32, 32), np.uint8), rgb=np.full((16, 24, 3), 60 * t, np.uint8))
    path = writer.finish()
    damage_frame(path, "rgb.bin", "rgb_offsets", 1)  # the JPEG's header of frame 1, sizes intact

    def job(_args) -> int:
        for _ in DataLoader(_DamagedFrames(Episode(path)), batch_size=1, num_workers=1):
            pass
        return 0

    assert run_command(job, argparse.Namespace()) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("lbc: error: damaged image of frame 1 in episode "), err
    assert "rerun the collection" in err[0]


def test_town_generate_writes_the_net_and_refuses_a_bad_out(tmp_path):
    out = tmp_path / "town.net.xml"
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "town", "generate", "--seed", "4", "--size", "small",
                        "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["town"] == "gen:4:small:carla" and summary["signals"] == summary["junctions"] > 0
    assert out.read_bytes() == resolve_town("gen:4:small").net_path.read_bytes()
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "town", "generate", "--seed", "4", "--out",
                        str(tmp_path / "town.xml")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.strip() == f"lbc: error: --out must name a .net.xml file, got '{tmp_path / 'town.xml'}'"
