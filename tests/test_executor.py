"""The Ray executor on a real local Ray cluster: the same datasets, records and DAgger buffers as this machine's
processes, a killed worker's episode retried, and one clear line where Ray is not installed."""

import dataclasses
import json
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from lbc.benchmark.records import read_records
from lbc.benchmark.runner import BenchmarkConfig, run_benchmark
from lbc.data.collect import collect
from lbc.errors import LbcError
from lbc.executor import RAY_NAMESPACE, Executor
from lbc.profiles import get_profile

ray = pytest.importorskip("ray")
RAY = Executor("ray")
SMOKE = get_profile("smoke")
TEACHER, STUDENT = Path("checkpoints/cpu/teacher.pt"), Path("checkpoints/cpu/student.pt")


@pytest.fixture(scope="module")
def cluster():
    """A local Ray cluster with this test process as its driver. SIGCHLD goes back to its default first, for the
    rest of the run: with PyTorch's DataLoader handler for it, which an earlier test leaves, this test process
    crashed after a Ray driver had run in it (lbc's own commands, one process each, ran through)."""
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    ray.init(num_cpus=2, namespace=RAY_NAMESPACE, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def folder_bytes(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def records_without_wall_time(folder: Path) -> list[dict]:
    rows = ({k: v for k, v in r.__dict__.items() if k != "wall_s"} for r in read_records(folder / "episodes.jsonl"))
    return sorted(rows, key=lambda r: (r["task"], r["route_id"], r["seed"]))


def test_a_collection_on_ray_has_the_bytes_of_one_local_worker(cluster, tmp_path):
    collect(tmp_path / "local", SMOKE, episodes=3, progress=False)
    stats = collect(tmp_path / "ray", SMOKE, episodes=3, workers=2, progress=False, executor=RAY)
    local, on_ray = folder_bytes(tmp_path / "local"), folder_bytes(tmp_path / "ray")
    assert stats["episodes"] == 3 and sum(name.endswith("meta.json") for name in on_ray) == 3
    assert on_ray == local  # every file, frames.npz included, byte for byte


def test_a_benchmark_on_ray_gives_the_records_of_the_local_pool(cluster, tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="privileged", checkpoint=str(TEACHER),
                          tasks="one_turn", seeds=1, max_steps=80)
    run_benchmark(cfg, tmp_path / "local", workers=2, episodes=3, progress=False)
    summary = run_benchmark(cfg, tmp_path / "ray", workers=2, episodes=3, progress=False, executor=RAY)
    assert summary["episodes"] == 3 and summary["new_episodes"] == 3
    local, on_ray = (records_without_wall_time(tmp_path / d) for d in ("local", "ray"))
    assert on_ray == local and all(r["error"] is None and r["distance_m"] > 5 for r in on_ray)


def test_a_worker_killed_mid_episode_is_restarted_and_its_episode_recorded_once(cluster, tmp_path):
    cfg = BenchmarkConfig(suite="corl2017", town="town02", agent="privileged", checkpoint=str(TEACHER),
                          tasks="one_turn", seeds=1, max_steps=200)
    out = tmp_path / "ray"
    job = threading.Thread(target=run_benchmark, args=(cfg, out), daemon=True,
                           kwargs=dict(workers=2, episodes=4, progress=False, executor=RAY))
    job.start()
    deadline = time.time() + 120
    while time.time() < deadline and not (out / "episodes.jsonl").exists():
        time.sleep(0.05)
    finished_at_kill = len(read_records(out / "episodes.jsonl"))
    workers = [a["name"] for a in ray.util.list_named_actors(all_namespaces=True)
               if a["name"].startswith("lbc-benchmark-")]
    for name in workers:  # both busy: one episode each still driving
        ray.kill(ray.get_actor(name, namespace=RAY_NAMESPACE), no_restart=False)
    job.join(timeout=240)
    assert not job.is_alive() and len(workers) == 2 and finished_at_kill < 4
    run_benchmark(cfg, tmp_path / "local", episodes=4, progress=False)
    assert records_without_wall_time(out) == records_without_wall_time(tmp_path / "local")  # no gap, no duplicate


def test_dagger_rollouts_on_ray_write_the_buffer_of_one_process(cluster, tmp_path):
    """The student's weights go to the object store once per iteration; the driver keeps the episodes in order and
    cuts the last one at the iteration's frames, as one process does."""
    from lbc.agents.checkpoints import load_checkpoint, net_from_checkpoint
    from lbc.agents.learned import CameraAgent, PrivilegedAgent
    from lbc.executor import share
    from lbc.train.dagger import rollout

    profile = get_profile("cpu")
    profile = dataclasses.replace(profile, dagger=dataclasses.replace(profile.dagger, frames_per_iteration=500),
                                  collect=dataclasses.replace(profile.collect, min_route_m=30.0, max_route_m=60.0))
    teacher_payload = load_checkpoint(TEACHER, "privileged")
    student = CameraAgent(net_from_checkpoint(load_checkpoint(STUDENT, "camera"))[0], profile)
    teacher = PrivilegedAgent(net_from_checkpoint(teacher_payload)[0], profile)
    one = rollout(student, teacher, profile, tmp_path / "one", 2, "town01,town02", 0, False)
    on_ray = rollout(student, teacher, profile, tmp_path / "ray", 2, "town01,town02", 0, False, RAY, 2,
                     share(RAY, teacher_payload))
    assert on_ray == one and one["frames"] == 500 and one["episodes"] >= 2
    assert folder_bytes(tmp_path / "ray") == folder_bytes(tmp_path / "one")
    metas = [json.loads(p.read_text()) for p in sorted((tmp_path / "one" / "episodes").glob("*/meta.json"))]
    assert sum(m["n_frames"] for m in metas) == 500


def test_an_unknown_executor_is_one_clear_error():
    with pytest.raises(LbcError, match="unknown executor 'spark'; valid choices: local, ray"):
        Executor("spark")
    with pytest.raises(LbcError, match="--ray-address needs --executor ray"):
        Executor("local", address="10.0.0.1:6379")


def test_without_ray_installed_the_executor_is_one_clear_line(tmp_path):
    code = ("import sys; sys.modules['ray'] = None; from lbc.cli import main; "
            f"sys.exit(main(['benchmark', '--executor', 'ray', '--out', {str(tmp_path / 'o')!r}, '--quiet']))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.strip() == ("lbc: error: --executor ray needs Ray, which is not installed: "
                                "pip install -e \".[ray]\" (or pip install 'ray>=2.40,<3')")
    assert not (tmp_path / "o").exists()


def square_after(delay_s: float):
    """A worker factory: squares its item after ``delay_s`` times the item (later items finish first)."""
    def call(x: int) -> int:
        time.sleep(delay_s * (5 - x))
        return x * x

    return call


def test_the_local_pool_gives_results_in_order_and_takes_items_only_while_asked():
    from lbc.executor import LOCAL, map_items

    taken = []

    def items():
        for x in range(100):
            taken.append(x)
            yield x

    got = []
    for x, y in map_items(LOCAL, square_after, (0.05,), items(), 2, ordered=True,
                          more=lambda in_flight: len(got) + in_flight < 4):
        got.append((x, y))
    assert got == [(0, 0), (1, 1), (2, 4), (3, 9)] and taken == [0, 1, 2, 3]
