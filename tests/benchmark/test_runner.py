"""The runner on real SUMO: success rules on scripted episodes, resume after a kill, determinism."""

import dataclasses
import json
import signal
import subprocess
import sys
import time

import libsumo
import numpy as np
import pytest

from lbc.benchmark.records import OFF_ROUTE_FAILURE_M, read_records
from lbc.benchmark.runner import BenchmarkConfig, EpisodeRunner, plan, run_benchmark
from lbc.benchmark.suites import STUCK_S, load_routes
from lbc.errors import LbcError
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town


class Scripted:
    """A stand-in driver with a fixed control (and an optional blocker put in its way)."""

    name, sensors, ego_driver = "scripted", (), "agent"

    def __init__(self, control, blocker_m=None):
        self.control, self.blocker_m, self.env = np.asarray(control, np.float32), blocker_m, None

    def reset(self):
        self.placed = False

    def act(self, obs):
        if self.blocker_m is not None and not self.placed:
            route = self.env.world.route
            libsumo.route.add("blk_route", list(route.edges))
            libsumo.vehicle.add("blocker", "blk_route", departPos=str(route.start_pos_m + self.blocker_m),
                                departSpeed="0")
            libsumo.vehicle.setSpeed("blocker", 0.0)
            self.placed = True
        return self.control


def _spec(suite, task, route_id=0):
    town = resolve_town("town02")
    routes = load_routes(town.name, True, load_roadmap(town.net_path))
    cfg = BenchmarkConfig(suite=suite, town="town02", agent="autopilot", tasks=task, seeds=1)
    return cfg, [s for s in plan(cfg, routes) if s.route_id == route_id][0]


def _run(suite, task, agent):
    cfg, spec = _spec(suite, task)
    runner = EpisodeRunner(cfg, agent=agent)
    if hasattr(agent, "env"):
        agent.env = runner.env
    return runner.run(spec)


class RouteCutter:
    """The autopilot drives, but SUMO's route of the ego ends on its first edge: SUMO removes the car there."""

    name, sensors, ego_driver = "route_cutter", (), "autopilot"

    def reset(self):
        self.cut = False

    def act(self, obs):
        if not self.cut:
            libsumo.vehicle.setRoute("ego", [libsumo.vehicle.getRoadID("ego")])
            self.cut = True
        return np.zeros(3, np.float32)


def test_an_ego_sumo_removes_is_a_named_failure_not_an_error():
    record = _run("nocrash", "empty", RouteCutter())
    assert record.failure == "ego_lost" and record.error is None and record.steps < record.time_limit_s * 10


def test_standing_still_runs_to_the_time_limit_and_is_stuck_there():
    record = _run("corl2017", "straight", Scripted([0.0, 0.0, 1.0]))  # a limit of 118 s, over STUCK_S
    assert not record.success and record.failure == "stuck" and record.time_s == record.time_limit_s > STUCK_S
    cfg, spec = _spec("corl2017", "straight")
    short = EpisodeRunner(dataclasses.replace(cfg, max_steps=200), agent=Scripted([0.0, 0.0, 1.0])).run(spec)
    assert short.failure == "timeout" and short.time_s == short.time_limit_s == 20.0


class Waiting:
    """The autopilot drives, but SUMO holds its car standing for ``wait_s`` first (a gap that does not come)."""

    name, sensors, ego_driver = "waiting", (), "autopilot"

    def __init__(self, wait_s):
        self.wait_steps = int(wait_s * 10)

    def reset(self):
        self.steps = 0

    def act(self, obs):
        self.steps += 1
        libsumo.vehicle.setSpeed("ego", 0.0 if self.steps <= self.wait_steps else -1.0)
        return np.zeros(3, np.float32)


def test_an_ego_that_waits_longer_than_stuck_s_and_drives_on_succeeds():
    record = _run("nocrash", "empty", Waiting(STUCK_S + 5.0))
    assert record.success and record.time_s > STUCK_S + 5.0


def test_collision_fails_nocrash_but_not_corl2017():
    nocrash = _run("nocrash", "empty", Scripted([0.0, 0.6, 0.0], blocker_m=40.0))
    assert nocrash.failure == "collision" and nocrash.collisions[0]["kind"] == "vehicle"
    corl = _run("corl2017", "straight", Scripted([0.0, 0.6, 0.0], blocker_m=40.0))
    assert corl.collisions and corl.failure != "collision"  # logged, the episode went on


def test_autopilot_arrives():
    record = _run("corl2017", "straight", None)
    assert record.success and record.failure is None and record.route_completion > 0.9
    assert record.end_off_route_m < 0.5


def test_a_car_that_leaves_its_route_ends_far_from_it():
    """Steering left from the start drives the car off its straight route: the record says how far."""
    cfg, spec = _spec("corl2017", "straight")
    runner = EpisodeRunner(dataclasses.replace(cfg, max_steps=80), agent=Scripted([0.15, 0.5, 0.0]))
    record = runner.run(spec)
    assert not record.success and record.end_off_route_m > 3.0


def test_a_car_that_drives_on_without_progress_is_off_route_not_stuck():
    """Circling at full lock makes no route progress: after STUCK_S it ends "off_route" by the distance it drove,
    wherever it ends; standing still without progress is "stuck"."""
    cfg, spec = _spec("corl2017", "navigation")  # collisions do not end it; the limit (115 s) is over STUCK_S
    circling = EpisodeRunner(cfg, agent=Scripted([1.0, 0.3, 0.0])).run(spec)
    assert circling.failure == "off_route" and circling.no_progress_driven_m > OFF_ROUTE_FAILURE_M
    assert circling.time_s < circling.time_limit_s
    cfg, spec = _spec("nocrash", "empty")
    standing = EpisodeRunner(cfg, agent=Scripted([0.0, 0.0, 1.0])).run(spec)
    assert standing.failure == "stuck" and standing.no_progress_driven_m < 1.0


def test_same_seed_same_results(tmp_path):
    cfg = BenchmarkConfig(suite="nocrash", town="town02", agent="autopilot", tasks="regular", seeds=1)
    a = run_benchmark(cfg, tmp_path / "a", episodes=2, progress=False)
    b = run_benchmark(cfg, tmp_path / "b", episodes=2, progress=False)
    strip = lambda rs: [{k: v for k, v in r.__dict__.items() if k != "wall_s"} for r in rs]
    assert strip(read_records(tmp_path / "a" / "episodes.jsonl")) == strip(read_records(tmp_path / "b" / "episodes.jsonl"))
    assert a["episodes"] == b["episodes"] == 2


def test_resume_after_kill_never_double_counts(tmp_path):
    cmd = [sys.executable, "-m", "lbc.cli", "benchmark", "--agent", "autopilot", "--suite", "corl2017", "--tasks",
           "straight", "--town", "town02", "--seeds", "1", "--episodes", "5", "--out", str(tmp_path), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    episodes = tmp_path / "episodes.jsonl"
    deadline = time.time() + 180
    while time.time() < deadline and (not episodes.exists() or len(episodes.read_text().splitlines()) < 2):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    before = len(read_records(episodes))
    assert 1 <= before < 5
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    records = read_records(episodes)
    assert len(records) == 5 and len({x.key for x in records}) == 5
    assert json.loads(r.stdout)["new_episodes"] == 5 - before


def test_resume_after_a_torn_last_line_drives_that_episode_again_on_a_line_of_its_own(tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="autopilot", tasks="straight", seeds=1)
    run_benchmark(cfg, tmp_path, episodes=3, progress=False)
    episodes = tmp_path / "episodes.jsonl"
    lines = episodes.read_text().splitlines(keepends=True)
    episodes.write_text("".join(lines[:2]) + lines[2][:40])  # a kill while the third record was written
    summary = run_benchmark(cfg, tmp_path, episodes=3, progress=False)
    assert summary["new_episodes"] == 1 and summary["episodes"] == 3
    again = [json.loads(line) for line in episodes.read_text().splitlines()]  # every line whole
    for record in again:
        record.pop("wall_s")
    assert again == [{k: v for k, v in json.loads(line).items() if k != "wall_s"} for line in lines]


def _pool_workers(pid: int) -> list[int]:
    """The multiprocessing pool workers among a process's children (Linux /proc)."""
    try:
        children = open(f"/proc/{pid}/task/{pid}/children").read().split()
    except OSError:
        return []
    workers = []
    for child in map(int, children):
        try:
            cmdline = open(f"/proc/{child}/cmdline", "rb").read()
        except OSError:
            continue
        if b"spawn_main" in cmdline and b"resource_tracker" not in cmdline:
            workers.append(child)
    return workers


def _alive(pid: int) -> bool:
    try:
        state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_sigterm_stops_the_workers_and_keeps_the_records(tmp_path):
    cmd = [sys.executable, "-m", "lbc.cli", "benchmark", "--agent", "autopilot", "--suite", "corl2017", "--tasks",
           "straight", "--town", "town02", "--seeds", "1", "--episodes", "6", "--workers", "2", "--out",
           str(tmp_path), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    episodes = tmp_path / "episodes.jsonl"
    deadline, workers = time.time() + 180, []
    while time.time() < deadline and (len(workers) < 2 or not episodes.exists()):
        workers = _pool_workers(proc.pid) or workers
        time.sleep(0.05)
    assert len(workers) == 2, (workers, episodes.exists(), proc.poll())
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and err.strip().splitlines()[-1] == "lbc: interrupted"
    deadline = time.time() + 20
    while time.time() < deadline and any(_alive(w) for w in workers):
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers)  # not left running their episodes as orphans
    before = len(read_records(episodes))
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert len(read_records(episodes)) == 6 and json.loads(r.stdout)["new_episodes"] == 6 - before


def test_results_folder_of_another_run_is_refused(tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="autopilot", tasks="straight", seeds=1)
    run_benchmark(cfg, tmp_path, episodes=1, progress=False)
    other = BenchmarkConfig(suite="nocrash", town="town02", agent="autopilot", seeds=1)
    with pytest.raises(LbcError, match="holds results of another run"):
        run_benchmark(other, tmp_path, episodes=1, progress=False)


def test_a_results_folder_whose_config_lacks_a_compared_key_or_has_an_unknown_one_is_refused(tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="autopilot", tasks="straight", seeds=1)
    run_benchmark(cfg, tmp_path, episodes=1, progress=False)
    config = json.loads((tmp_path / "config.json").read_text())
    (tmp_path / "config.json").write_text(json.dumps({k: v for k, v in config.items() if k != "controller_overrides"}))
    with pytest.raises(LbcError, match=r"another lbc \(controller_overrides not recorded there\)"):
        run_benchmark(cfg, tmp_path, episodes=2, progress=False)
    (tmp_path / "config.json").write_text(json.dumps({**config, "pedestrians_yield": True}))
    with pytest.raises(LbcError, match=r"another lbc \(pedestrians_yield recorded there, not now\)"):
        run_benchmark(cfg, tmp_path, episodes=2, progress=False)
    (tmp_path / "config.json").write_text(json.dumps(config))
    assert run_benchmark(cfg, tmp_path, episodes=2, progress=False)["new_episodes"] == 1


def test_missing_checkpoint_is_one_clear_line(tmp_path):
    r = subprocess.run([sys.executable, "-m", "lbc.cli", "benchmark", "--agent", "camera", "--checkpoint",
                        str(tmp_path / "nope.pt"), "--out", str(tmp_path / "o"), "--quiet"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.strip() == f"lbc: error: checkpoint '{tmp_path / 'nope.pt'}' not found"


def test_a_learned_agents_folder_records_its_inference_backend_and_refuses_another(tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="privileged", checkpoint="checkpoints/cpu/teacher.pt",
                          tasks="straight", seeds=1, max_steps=20)
    run_benchmark(cfg, tmp_path, episodes=1, progress=False)
    config = json.loads((tmp_path / "config.json").read_text())
    assert config["inference"] == "openvino" and config["environment"]["openvino"]
    (tmp_path / "config.json").write_text(json.dumps({**config, "inference": "eager"}))
    with pytest.raises(LbcError, match=r"another run \(inference: 'eager' there, 'openvino' now\)"):
        run_benchmark(cfg, tmp_path, episodes=2, progress=False)


def test_a_learned_agent_drives_alike_alone_and_in_parallel_workers(tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="privileged", checkpoint="checkpoints/cpu/teacher.pt",
                          tasks="one_turn", seeds=1, max_steps=80)
    run_benchmark(cfg, tmp_path / "one", episodes=2, progress=False)
    run_benchmark(cfg, tmp_path / "two", workers=2, episodes=2, progress=False)
    strip = lambda rs: sorted(({k: v for k, v in r.__dict__.items() if k != "wall_s"} for r in rs),
                              key=lambda r: r["route_id"])
    one, two = (strip(read_records(tmp_path / d / "episodes.jsonl")) for d in ("one", "two"))
    assert one == two and all(r["distance_m"] > 5 for r in one)
