"""`lbc reproduce --profile smoke --quick`: the whole chain end to end, then a resume that skips everything."""

import json
import subprocess
import sys

import pytest

from lbc.agents.control import CAMERA_CONTROLLER, PRIVILEGED_CONTROLLER, controller_to_dict


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro")
    cmd = [sys.executable, "-m", "lbc.cli", "reproduce", "--profile", "smoke", "--quick", "--workers", "1",
           "--out", str(out)]
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    return out, cmd, first


def test_every_stage_runs_and_the_report_is_written(run):
    out, _, first = run
    assert first.returncode == 0, first.stderr[-2000:]
    summary = json.loads(first.stdout.strip().splitlines()[-1])
    stages = json.loads((out / "stages.json").read_text())
    for name in ("collect", "train privileged", "train recover", "train distill (all branches)", "train dagger",
                 "train direct", "ablation: distill (taken branch)", "ablation: dagger (taken branch)", "report (quick)"):
        assert name in stages
    assert summary["stages"] == len(stages)
    report = (out / "report" / "report.md").read_text()
    assert "NoCrash" in report and "CoRL2017" in report and "Ablation" in report
    for label in ("AT", "PV", "LBC", "direct"):
        assert (out / "bench" / f"nocrash_town02_test_{label}" / "episodes.jsonl").exists()
    # a learned agent's benchmark folder records the controller it drove with
    pv = json.loads((out / "bench" / "nocrash_town02_test_PV" / "config.json").read_text())
    assert pv["controller"] == controller_to_dict(PRIVILEGED_CONTROLLER)
    lbc = json.loads((out / "bench" / "nocrash_town02_test_LBC" / "config.json").read_text())
    assert lbc["controller"] == controller_to_dict(CAMERA_CONTROLLER)


def test_rerun_resumes_without_redoing_work(run):
    out, cmd, _ = run
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr[-2000:]
    assert "[run ]" not in again.stdout and "[skip] train dagger" in again.stdout


def test_a_full_run_after_quick_reuses_the_training(run):
    out, cmd, _ = run
    full = [c for c in cmd if c != "--quick"]
    r = subprocess.run(full, capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "[run ] train" not in r.stdout and "[skip] train dagger" in r.stdout
    assert "[run ] benchmark nocrash town01/train AT" in r.stdout and "[run ] report ..." in r.stdout
    # the quick run's test-town benchmarks are kept, not run again (the smoke plan has one seed in both)
    assert "[skip] benchmark nocrash town02/test AT (1 seed)" in r.stdout


def test_another_profile_is_refused(run):
    out, _, _ = run
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "reproduce", "--profile", "cpu", "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "holds a reproduction of another profile" in r.stderr
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "reproduce", "--profile", "smoke", "--set",
                        "distill.lr=0.01", "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "other --set overrides" in r.stderr


def test_a_corrupt_stage_log_is_one_error_line(tmp_path):
    (tmp_path / "reproduce.json").write_text('{"profile": "smoke", "overrides": {}}')
    (tmp_path / "stages.json").write_text('{"collect": {"wall_s"')
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "reproduce", "--profile", "smoke", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "stages.json is corrupt" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
