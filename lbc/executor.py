"""Where episodes run: this machine's process pool (``local``, the default) or a Ray cluster (``ray``).

A job's episodes run in ``workers`` workers, each holding what its ``factory`` built once (an env, an agent) and
asked for one episode at a time. On Ray, a worker killed mid-episode is restarted and its episode retried by Ray
itself; the driver writes every result, so a job's output is the same on either executor.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from multiprocessing import get_context
from typing import Any

from lbc.errors import LbcError

EXECUTORS = ("local", "ray")
RAY_INSTALL_HINT = "pip install -e \".[ray]\" (or pip install 'ray>=2.40,<3')"
RAY_NAMESPACE = "lbc"
# how often Ray restarts a dead worker and reruns the episode it held (a SUMO crash is the caller's retry)
WORKER_RESTARTS = 2


@dataclass(frozen=True)
class Executor:
    """``kind``: local or ray; ``address``: the Ray cluster to join (None: ``RAY_ADDRESS`` or a new local one);
    ``cpus_per_worker``: the CPUs Ray reserves for each worker (one SUMO each)."""

    kind: str = "local"
    address: str | None = None
    cpus_per_worker: float = 1.0

    def __post_init__(self) -> None:
        if self.kind not in EXECUTORS:
            raise LbcError(f"unknown executor {self.kind!r}; valid choices: {', '.join(EXECUTORS)}")
        if self.address is not None and self.kind != "ray":
            raise LbcError("--ray-address needs --executor ray")
        if not self.cpus_per_worker > 0:
            raise LbcError(f"--cpus-per-worker must be positive, got {self.cpus_per_worker}")

    @property
    def is_ray(self) -> bool:
        return self.kind == "ray"

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "address": self.address, "cpus_per_worker": self.cpus_per_worker}


LOCAL = Executor()


def import_ray():
    """The ``ray`` module, or one clear error saying how to install it."""
    try:
        import ray
    except ImportError:
        raise LbcError(f"--executor ray needs Ray, which is not installed: {RAY_INSTALL_HINT}") from None
    return ray


def connect_ray(executor: Executor):
    """``ray``, connected: through the connection this process already holds, else to ``executor.address`` (or a
    new local cluster)."""
    ray = import_ray()
    if not ray.is_initialized():
        try:
            ray.init(address=executor.address, namespace=RAY_NAMESPACE, include_dashboard=False,
                     log_to_driver=False, configure_logging=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            where = executor.address or "a new local cluster"
            raise LbcError(f"cannot start or join Ray at {where} ({exc}); check --ray-address or `ray status`") \
                from None
    return ray


class _Worker:
    """One worker (a Ray actor or a pool process): ``factory(*args)`` built at its first item, then called with
    each item."""

    def __init__(self, factory: Callable[..., Callable[[Any], Any]]):
        self.factory = factory
        self.call: Callable[[Any], Any] | None = None

    def run(self, args: tuple, item: Any) -> Any:
        if self.call is None:
            self.call = self.factory(*args)
        return self.call(item)


class WorkerFailed(Exception):
    """An item whose call raised, or whose worker died more often than it is restarted."""


def share(executor: Executor, value: Any) -> Any:
    """``value`` for the workers of :func:`map_items`: put in Ray's object store once (a reference), or as is."""
    return connect_ray(executor).put(value) if executor.is_ray else value


def fetch(value: Any) -> Any:
    """A worker's side of :func:`share`: the object behind a Ray reference, or ``value`` itself."""
    if type(value).__name__ == "ObjectRef":
        import ray

        return ray.get(value)
    return value


def map_items(executor: Executor, factory: Callable[..., Callable[[Any], Any]], args: tuple, items: Iterable[Any],
              workers: int, *, ordered: bool = False, more: Callable[[int], bool] = lambda in_flight: True,
              name: str = "worker") -> Iterator[tuple[Any, Any]]:
    """``(item, factory(*args)(item))`` for each item, run by ``workers`` workers (Ray actors, or processes of a
    local pool), each of which calls ``factory`` once; a failed item yields a :class:`WorkerFailed` in place of
    its result. Items are taken lazily: the next one only while ``more(number taken, not yet yielded)`` holds.
    ``ordered``: results in the items' order, else as they finish. Closing the iterator stops the workers."""
    backend = _RayBackend(executor, factory, args, workers, name) if executor.is_ray else \
        _PoolBackend(factory, args, workers)
    source = iter(items)
    in_flight: dict[Any, tuple[int, Any]] = {}  # handle -> (position, item)
    finished: dict[int, tuple[Any, Any]] = {}
    next_position, next_out, exhausted = 0, 0, False
    try:
        while True:
            while len(in_flight) < workers and not exhausted and more(len(in_flight) + len(finished)):
                try:
                    item = next(source)
                except StopIteration:
                    exhausted = True
                    break
                in_flight[backend.submit(item)] = (next_position, item)
                next_position += 1
            if not in_flight:
                break
            handle, result = backend.next_done(list(in_flight))
            position, item = in_flight.pop(handle)
            finished[position] = (item, result)
            if ordered:
                while next_out in finished:
                    yield finished.pop(next_out)
                    next_out += 1
            else:
                yield finished.pop(position)
    finally:
        backend.stop(list(in_flight))


def _failure(exc: BaseException) -> WorkerFailed:
    lines = str(exc).strip().splitlines() or [""]
    return WorkerFailed(f"{type(exc).__name__}: {lines[-1][:300]}")


class _RayBackend:
    """``workers`` named Ray actors (``lbc-NAME-JOB-I`` in namespace ``lbc``), each restarted after a death and
    its episode rerun, up to :data:`WORKER_RESTARTS` times. ``args`` go with every call (Ray references in them
    are not copied); a restarted actor builds its state again from them."""

    def __init__(self, executor: Executor, factory, args: tuple, workers: int, name: str):
        self.ray = ray = connect_ray(executor)
        actor_class = ray.remote(_Worker)
        job = uuid.uuid4().hex[:8]
        self.actors = [actor_class.options(num_cpus=executor.cpus_per_worker, max_restarts=WORKER_RESTARTS,
                                           max_task_retries=WORKER_RESTARTS, name=f"lbc-{name}-{job}-{i}",
                                           namespace=RAY_NAMESPACE).remote(factory) for i in range(workers)]
        self.args = args
        self.idle = list(self.actors)
        self.busy: dict[Any, Any] = {}

    def submit(self, item: Any) -> Any:
        actor = self.idle.pop()
        ref = actor.run.remote(self.args, item)
        self.busy[ref] = actor
        return ref

    def next_done(self, handles: list) -> tuple[Any, Any]:
        [ref], _ = self.ray.wait(handles, num_returns=1)
        self.idle.append(self.busy.pop(ref))
        try:
            return ref, self.ray.get(ref)
        except Exception as exc:  # the call raised (RayTaskError), or its worker died too often (RayActorError)
            return ref, _failure(exc)

    def stop(self, handles: list) -> None:
        for ref in handles:  # cancelled first: a running call is then not retried when its actor goes
            self.ray.cancel(ref)
        for actor in self.actors:  # its running episode with it
            self.ray.kill(actor)


_POOL_WORKER: _Worker | None = None
_POOL_ARGS: tuple = ()


def _init_pool_worker(factory, args: tuple) -> None:
    global _POOL_WORKER, _POOL_ARGS
    _POOL_WORKER, _POOL_ARGS = _Worker(factory), args


def _run_in_pool_worker(item: Any) -> Any:
    assert _POOL_WORKER is not None
    return _POOL_WORKER.run(_POOL_ARGS, item)


class _PoolBackend:
    """``workers`` spawned processes of this machine."""

    def __init__(self, factory, args: tuple, workers: int):
        self.pool = ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=_init_pool_worker,
                                        initargs=(factory, args))

    def submit(self, item: Any) -> Future:
        return self.pool.submit(_run_in_pool_worker, item)

    def next_done(self, handles: list[Future]) -> tuple[Future, Any]:
        done, _ = wait(handles, return_when=FIRST_COMPLETED)
        fut = next(iter(done))
        try:
            return fut, fut.result()
        except (Exception, BrokenProcessPool) as exc:
            return fut, _failure(exc)

    def stop(self, handles: list) -> None:
        stop_pool(self.pool)


def stop_pool(pool: ProcessPoolExecutor) -> None:
    """Terminate a pool's worker processes now (``shutdown`` alone waits for their running tasks)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())  # no public handle before Python 3.14
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        proc.terminate()
    for proc in processes:
        proc.join(timeout=10)
