"""Where jobs run: :class:`LocalPool` (``--workers 1``: a loop in this process) or :class:`RayPool` (Ray actors,
one per GPU, or one per CPU slot on llvmpipe), both calling the same :meth:`Worker.run`.

The Ray pool keeps every actor fed (``PREFETCH`` jobs in flight each). When an actor's process dies (killed,
out of memory, a driver crash) its in-flight jobs go back to the queue, to whichever actor is free first, and
the actor is replaced by a fresh one (at most ``MAX_REPLACEMENTS`` per slot); a job that has lost its worker
``MAX_ATTEMPTS`` times fails. A result is handed on once per job, so every job completes exactly once.

Ray is imported only here, and only when a Ray pool is built: ``import rgraph`` stays light.
"""

from __future__ import annotations

import collections
import logging
import os
import socket
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from ..core.errors import Loc, RGraphError, UsageError
from ..core.extras import require
from .jobs import Job
from .worker import JobResult, Worker, WorkerInfo

__all__ = ["LocalPool", "RayPool", "OnResult", "MAX_ATTEMPTS"]

OnResult = Callable[[Job, JobResult, int], None]  # (job, result, attempts)
PREFETCH = 2  # jobs in flight per actor: one running, one ready so the actor never waits on the driver
MAX_ATTEMPTS = 3  # times a job may lose its worker before it fails
MAX_REPLACEMENTS = 3  # fresh actors per slot after deaths
MAX_WORKERS = 1024


class LocalPool:
    """``--workers 1``: the jobs run one after another in this process, through the same :class:`Worker`."""

    size = 1

    def __init__(self, allow_paths: Sequence[str] = ()) -> None:
        self.worker = Worker(list(allow_paths))

    def infos(self) -> list[WorkerInfo]:
        return [self.worker.info()]

    def run(self, jobs: Sequence[Job], on_result: OnResult) -> None:
        for job in jobs:
            on_result(job, self.worker.run(job), 1)

    def close(self) -> None:
        self.worker.close()


class _ActorBody:
    """What each Ray actor holds: one :class:`Worker` in its own process (so its own GL context)."""

    def __init__(self, allow_paths: list[str], lp_threads: int | None) -> None:
        import ray

        gpus = ray.get_gpu_ids()
        if gpus:  # EGL's device list follows CUDA's order on NVIDIA drivers; see docs/distributed.md
            os.environ.setdefault("RGRAPH_EGL_DEVICE", str(gpus[0]))
        self.worker = Worker(allow_paths, lp_threads)

    def info(self) -> WorkerInfo:
        return self.worker.info()

    def run(self, job: Job) -> JobResult:
        return self.worker.run(job)

    def render_config(self, spec: Any) -> dict[str, Any]:
        """One timed tradeoff configuration (:func:`rgraph.studies.tradeoff.render_config`) on this worker."""
        from ..studies.configs import render_config

        try:
            return render_config(self.worker.renderer, spec)
        except RGraphError as exc:  # a configuration that does not compile: the driver reports it
            return {"error": exc.diagnostics}


@dataclass
class _Slot:
    actor: Any
    generation: int = 0
    inflight: int = 0
    replacements: int = 0
    dead: bool = False
    last: str = ""  # the cache key of its latest job


def _key(job: Job) -> str:
    """What a worker compiles once and reuses: the job less its camera."""
    return repr((job.pipeline, job.scene, job.size, job.overrides, job.aovs))


class _Queue:
    """Jobs grouped by cache key, so each worker keeps rendering what it has compiled: a slot takes the next
    job of its own key, else a key no other slot works on (the largest), else steals the tail of another's."""

    def __init__(self, items: Sequence[Any], key: Callable[[Any], str]) -> None:
        self.key = key
        self.keys: dict[str, collections.deque[Any]] = {}
        for j in items:
            self.keys.setdefault(key(j), collections.deque()).append(j)
        self.owner: dict[str, int] = {}

    def __bool__(self) -> bool:
        return any(self.keys.values())

    def take(self, slot_id: int, last: str) -> Any:
        if self.keys.get(last):
            return self.keys[last].popleft()
        live = [k for k, q in self.keys.items() if q]
        free = [k for k in live if self.owner.get(k, slot_id) == slot_id]
        if free:
            k = max(free, key=lambda k: len(self.keys[k]))
            self.owner[k] = slot_id
            return self.keys[k].popleft()
        k = max(live, key=lambda k: len(self.keys[k]))
        return self.keys[k].pop()

    def put_back(self, item: Any) -> None:
        self.keys.setdefault(self.key(item), collections.deque()).appendleft(item)

    def drain(self) -> list[Any]:
        out = [j for q in self.keys.values() for j in q]
        self.keys.clear()
        return out


_UNIX_SOCKET_PATH = 107  # bytes in sockaddr_un.sun_path (Linux), the terminating NUL excluded
_RAY_SOCKET_SUFFIX = len("/ray/session_2026-12-23_23-06-34_123456_12345/sockets/plasma_store")


def ray_temp_dir() -> str:
    """Where a local Ray instance keeps its sockets: the temp folder, unless its path is so long that Ray's
    socket paths would pass the kernel's limit (Ray then crashed at start with TMPDIR over ~40 characters);
    then a short folder of this user's under /tmp, or one line saying why Ray cannot start."""
    base = os.environ.get("RAY_TMPDIR") or tempfile.gettempdir()  # where Ray itself would look
    if len(os.fsencode(base)) + _RAY_SOCKET_SUFFIX <= _UNIX_SOCKET_PATH:
        return os.path.join(base, "ray")
    short = f"/tmp/rgraph-ray-{os.getuid()}"
    try:
        os.makedirs(short, mode=0o700, exist_ok=True)
        if os.access(short, os.W_OK) and os.stat(short).st_uid == os.getuid():
            return short
    except OSError:
        pass
    raise UsageError.at(Loc("--ray", 1, 1), f"the temporary folder {base} is too long a path for Ray's sockets "
                        f"({_UNIX_SOCKET_PATH} bytes at most with Ray's names) and /tmp is not writable: set TMPDIR "
                        "to a shorter folder", "ray")


class RayPool:
    """Ray actors over a local Ray instance (started here, with ``workers`` CPU slots) or a cluster (``address``)."""

    def __init__(self, workers: int | None, address: str | None, allow_paths: Sequence[str] = (),
                 purpose: str = "rgraph batch on Ray workers (all but --workers 1)") -> None:
        self.ray = ray = require("ray", purpose, "batch")  # the missing-extra line names the command that needs it
        if address:
            _probe(address)
        self._owns_ray = not ray.is_initialized()
        if self._owns_ray:
            cpus = os.cpu_count() or 1
            kw: dict[str, Any] = {"address": address} if address else {"num_cpus": max(workers or cpus, cpus),
                                                                          "include_dashboard": False,
                                                                          "_temp_dir": ray_temp_dir()}
            try:
                ray.init(logging_level=logging.ERROR, log_to_driver=False, **kw)
            except (ConnectionError, RuntimeError, ValueError, OSError) as exc:
                raise UsageError.at(Loc("--ray", 1, 1), f"cannot connect to Ray at {address or 'a local instance'}: "
                                    f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}", "ray") from None
        res = ray.cluster_resources()
        gpus, cpus = int(res.get("GPU", 0)), max(1, int(res.get("CPU", 1)))
        n = min(workers or gpus or cpus, MAX_WORKERS)
        self.size = n
        if gpus:  # one actor per GPU (a share of one when more workers than GPUs are asked for)
            self._options: dict[str, Any] = {"num_gpus": min(1.0, gpus / n), "num_cpus": 0}
            lp = None
        else:  # llvmpipe: one actor per CPU slot, each rasterising on its share of the cores
            self._options = {"num_cpus": min(1.0, cpus / n)}
            lp = max(1, (os.cpu_count() or 1) // n) if not address else None
        self._args = (list(allow_paths), int(os.environ.get("LP_NUM_THREADS", 0)) or lp)
        self._remote = ray.remote(_ActorBody).options(max_restarts=0, max_task_retries=0, **self._options)
        self.slots = [_Slot(self._remote.remote(*self._args)) for _ in range(n)]

    def infos(self) -> list[WorkerInfo]:
        out: list[WorkerInfo] = self.ray.get([s.actor.info.remote() for s in self.slots])
        return out

    def _replace(self, slot: _Slot) -> None:
        self.ray.kill(slot.actor, no_restart=True)
        if slot.replacements >= MAX_REPLACEMENTS:
            slot.dead = True
            return
        slot.actor = self._remote.remote(*self._args)
        slot.generation += 1
        slot.replacements += 1
        slot.inflight = 0

    def run(self, jobs: Sequence[Job], on_result: OnResult) -> None:
        """Every job once, on whichever actor is free (favouring the one that compiled its pipeline)."""
        self.map(jobs, "run", lambda j: j.id, _key, on_result, _lost)

    def map(self, items: Sequence[Any], method: str, ident: Callable[[Any], str], key: Callable[[Any], str],
            on_done: Callable[[Any, Any, int], None], lost: Callable[[Any, str], Any]) -> None:
        """Call the actors' ``method`` on every item; ``on_done(item, result, attempts)`` once per item (with
        ``lost(item, why)`` as the result of an item whose workers kept dying, or that raised)."""
        queue = _Queue(items, key)
        attempts: collections.Counter[str] = collections.Counter()
        inflight: dict[Any, tuple[_Slot, int, Any]] = {}
        while queue or inflight:
            for i, slot in enumerate(self.slots):
                while queue and not slot.dead and slot.inflight < PREFETCH:
                    item = queue.take(i, slot.last)
                    slot.last = key(item)
                    attempts[ident(item)] += 1
                    inflight[getattr(slot.actor, method).remote(item)] = (slot, slot.generation, item)
                    slot.inflight += 1
            if not inflight:  # every slot is dead: the rest cannot run
                for item in queue.drain():
                    on_done(item, lost(item, "every worker process died"), attempts[ident(item)])
                return
            ready, _ = self.ray.wait(list(inflight), num_returns=1, timeout=1.0)
            for ref in ready:
                slot, gen, item = inflight.pop(ref)
                n = attempts[ident(item)]
                result = self._result(ref, item, lost)
                if result is not None:
                    slot.inflight -= gen == slot.generation
                    on_done(item, result, n)
                    continue
                if gen == slot.generation:  # the first of its lost items to come back replaces the actor
                    self._replace(slot)
                if n >= MAX_ATTEMPTS:
                    on_done(item, lost(item, f"its worker process died {n} times"), n)
                else:
                    queue.put_back(item)

    def _result(self, ref: Any, item: Any, lost: Callable[[Any, str], Any]) -> Any:
        """The item's result; None when its worker died (the item is to run again)."""
        exc = self.ray.exceptions
        try:
            return self.ray.get(ref)
        except exc.RayTaskError as e:  # the method raised: a bug, this item fails
            return lost(item, f"internal error: {str(e).splitlines()[0][:200]}")
        except exc.RayError:
            return None

    def close(self) -> None:
        for slot in self.slots:
            try:
                self.ray.kill(slot.actor, no_restart=True)
            except Exception:
                pass
        if self._owns_ray:
            self.ray.shutdown()


def _probe(address: str) -> None:
    """``HOST:PORT`` that nothing listens on: one line now, not Ray's minutes of retries."""
    host, sep, port = address.rpartition(":")
    if address.startswith("ray://") or not sep or not port.isdigit() or not host:
        return  # 'auto', a Ray Client address: Ray tells quickly itself
    try:
        socket.create_connection((host, int(port)), timeout=5).close()
    except OSError as exc:
        raise UsageError.at(Loc("--ray", 1, 1), f"cannot connect to Ray at {address}: {exc.strerror or exc}", "ray") from None


def _lost(job: Job, why: str) -> JobResult:
    return JobResult(job.id, False, diagnostics=[f"{job.where}: error: job {job.view} of {job.pipeline} on {job.scene}: "
                                                 f"{why} [worker-lost]"])
