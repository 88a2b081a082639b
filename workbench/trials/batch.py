"""Batch trials: a play's trials spread over local processes or a Dask cluster, same results as one.

A :class:`TrialPool` runs :class:`Batch` es (one play, one set of param overrides, some seeds)
in this process (``workers=1``), over local worker processes (``workers=W``), or on a Dask
cluster (``cluster="tcp://HOST:PORT"`` or a ``distributed.Client``). Whatever runs them, the
results are the same for the same seeds:

- a trial's outcome depends only on its seed, the play, the vision preset, the param values
  and the workspace's files, never on which worker ran it or when: every worker runs the same
  :class:`Snapshot` of ``skills/``, ``params/`` and ``plays/``, taken when the pool opens, so an
  edit saved in the browser during a sweep does not leak into half of its trials;
- records are returned ordered by seed, whatever order the workers finished them in.

Every :class:`TrialRecord` carries the exact param values the trial ran with and a hash of
them (``params_hash``), so ``workbench run PLAY --seed S --set SKILL.PARAM=VALUE ...``
reproduces it. :func:`wilson_interval` gives the 95% confidence interval of a success rate.
"""

from __future__ import annotations

import collections
import concurrent.futures as cf
import ctypes
import hashlib
import json
import math
import multiprocessing
import os
import re
import shutil
import signal
import socket
import statistics
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, Protocol

from workbench.plays.play import Play, load_play
from workbench.runtime.runner import Outcome, Session, TrialResult
from workbench.runtime.vision import VisionPreset
from workbench.workspace import Workspace

__all__ = [
    "Batch",
    "BatchError",
    "BatchStopped",
    "BatchSummary",
    "Progress",
    "Snapshot",
    "TrialPool",
    "TrialRecord",
    "check_batch",
    "default_workers",
    "median_interval",
    "params_hash",
    "reproduce_command",
    "run_batch",
    "summarize",
    "wilson_interval",
]

Z_95 = 1.959963984540054  # two-sided 95% normal quantile
CONNECT_TIMEOUT_S = 5.0  # a scheduler on the team's network answers in milliseconds
SESSION_CACHE_SIZE = 4  # sessions a worker keeps (a sweep moves from cell to cell)

Overrides = Mapping[str, Mapping[str, Any]]


class BatchError(Exception):
    """The pool cannot be used (an unreachable cluster, workers without the workbench): one line."""


class BatchStopped(Exception):
    """``should_stop`` asked a running batch to stop; what had finished is in ``records``."""

    def __init__(self, records: list[list[TrialRecord]]) -> None:
        super().__init__("stopped")
        self.records = records


# ----- statistics --------------------------------------------------------------------------


def wilson_interval(successes: int, n: int, *, z: float = Z_95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95% by default); (0, 1) for no trials.

    Unlike the normal approximation it stays inside [0, 1] and is not zero-width at 0/n or n/n.
    """
    if n <= 0:
        return (0.0, 1.0)
    p = successes / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def median_interval(values: Sequence[float], *, z: float = Z_95) -> tuple[float, float] | None:
    """A distribution-free ~95% interval of the median (order statistics); None if empty.

    With few values it is their whole range: honest about how little five times say.
    """
    xs = sorted(values)
    m = len(xs)
    if m == 0:
        return None
    half = z * math.sqrt(m) / 2
    lo = max(0, math.floor(m / 2 - half))
    hi = min(m - 1, math.ceil(m / 2 + half) - 1)
    return (xs[lo], xs[hi])


def params_hash(params: Mapping[str, Mapping[str, Any]]) -> str:
    """A short, stable hash of param values (skill -> name -> value); equal values, equal hash."""
    text = json.dumps(params, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


# ----- records and summaries ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class TrialRecord:
    """One trial's result with the exact param values it ran with."""

    result: TrialResult
    params: dict[str, dict[str, Any]]
    params_hash: str

    @property
    def seed(self) -> int:
        return self.result.seed

    def to_json(self) -> dict[str, Any]:
        r = self.result
        return {
            **r.to_json(),
            "params_hash": self.params_hash,
            "params": self.params,
        }


@dataclass(frozen=True, slots=True)
class BatchSummary:
    """Trials of one play (one seed range, one vision preset): the per-trial records, sorted by
    seed, and their statistics (:func:`summarize`); what ``run`` prints and ``run --json`` writes."""

    play: str
    seed: int
    vision: str
    records: tuple[TrialRecord, ...] = ()

    @property
    def results(self) -> list[TrialResult]:
        return [rec.result for rec in self.records]

    @property
    def params(self) -> dict[str, dict[str, Any]]:
        """The params of the first trial (every trial's own are in its record)."""
        return self.records[0].params if self.records else {}

    @property
    def successes(self) -> int:
        return sum(rec.result.outcome is Outcome.SUCCESS for rec in self.records)

    def to_json(self) -> dict[str, Any]:
        hashes = sorted({rec.params_hash for rec in self.records})
        return {
            "play": self.play,
            "seed": self.seed,
            "vision": self.vision,
            **summarize(self.records),
            "params_hash": hashes[0] if len(hashes) == 1 else hashes,
            "trials_detail": [rec.to_json() for rec in self.records],
            "params": self.params,
        }

    @classmethod
    def of(cls, play: str, seed: int, vision: VisionPreset, records: Sequence[TrialRecord]) -> BatchSummary:
        return cls(play, seed, vision.value, tuple(sorted(records, key=lambda rec: rec.seed)))


def reproduce_command(
    play: str,
    *,
    seed: int,
    trials: int = 1,
    vision: VisionPreset = VisionPreset.PERFECT,
    overrides: Overrides | None = None,
) -> str:
    """The ``workbench run`` line that reruns these trials with these overrides."""
    parts = ["workbench", "run", play, "--seed", str(seed)]
    if trials != 1:
        parts += ["--trials", str(trials)]
    if vision is not VisionPreset.PERFECT:
        parts += ["--vision", vision.value]
    for skill, values in (overrides or {}).items():
        for key, value in values.items():
            parts += ["--set", f"{skill}.{key}={_plain_number(value)}"]
    return " ".join(parts)


def _plain_number(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.12g}"
    return str(value)


# ----- the workspace every worker runs -----------------------------------------------------


@dataclass(frozen=True, slots=True)
class Snapshot:
    """The content files of a workspace at one moment (text by relative path), and their digest."""

    files: tuple[tuple[str, str], ...]
    digest: str

    @classmethod
    def of(cls, workspace: Workspace) -> Snapshot:
        files: list[tuple[str, str]] = []
        for sub, pattern in (("skills", "*.py"), ("params", "*.yaml"), ("plays", "*.yaml")):
            for path in sorted((workspace.root / sub).glob(pattern)):
                files.append((f"{sub}/{path.name}", path.read_text(encoding="utf-8")))
        h = hashlib.sha256()
        for rel, text in files:
            h.update(rel.encode() + b"\0" + text.encode() + b"\0")
        return cls(tuple(files), h.hexdigest()[:16])

    def write_to(self, root: Path) -> Path:
        for sub in ("skills", "params", "plays"):
            (root / sub).mkdir(parents=True, exist_ok=True)
        for rel, text in self.files:
            (root / rel).write_text(text, encoding="utf-8")
        return root


@dataclass(frozen=True, slots=True)
class _LocalCopy:
    """A snapshot the parent already wrote to a folder on this machine."""

    root: str
    digest: str


def _materialize_remote(snapshot: Snapshot) -> Path:
    """On a cluster worker: the snapshot in a folder of its own machine (once per digest)."""
    base = Path(tempfile.gettempdir()) / f"skill-workbench-{os.getuid()}" / "snapshots"
    target = base / snapshot.digest
    if not target.is_dir():
        base.mkdir(parents=True, exist_ok=True)
        _prune(base, keep_s=7 * 24 * 3600)
        tmp = Path(tempfile.mkdtemp(dir=base, prefix=f".{snapshot.digest}."))
        snapshot.write_to(tmp)
        try:
            os.rename(tmp, target)  # atomic: another worker on this machine may race us
        except OSError:
            shutil.rmtree(tmp, ignore_errors=True)
    return target


def _prune(base: Path, *, keep_s: float) -> None:
    """Remove snapshots not written for ``keep_s`` (each edit of a params file makes a new one)."""
    now = time.time()
    for old in base.iterdir():
        try:
            if now - old.stat().st_mtime > keep_s:
                shutil.rmtree(old, ignore_errors=True)
        except OSError:
            pass  # another worker removed it first


# ----- the worker side ---------------------------------------------------------------------


class _WorkerState:
    """What one worker keeps between chunks: workspaces by digest, a few sessions.

    One per thread (``threading.local``), because a threaded Dask worker runs chunks side by
    side and a Session is not thread-safe.
    """

    def __init__(self) -> None:
        self.workspaces: dict[str, Workspace] = {}
        self.plays: dict[tuple[str, str], Play] = {}
        self.sessions: collections.OrderedDict[tuple[Any, ...], Session] = collections.OrderedDict()


_worker_local = threading.local()
_import_lock = threading.Lock()  # skill discovery writes sys.modules


def _state() -> _WorkerState:
    state = getattr(_worker_local, "state", None)
    if state is None:
        state = _worker_local.state = _WorkerState()
    return state


def _source_key(source: Snapshot | _LocalCopy) -> str:
    # A local copy lives only as long as its pool: key it by its folder, not only its content.
    return f"{source.digest}@{source.root}" if isinstance(source, _LocalCopy) else source.digest


def _forget(source_key: str) -> None:
    """Drop this thread's cached workspace, plays and sessions of a closed pool's copy."""
    state = _state()
    state.workspaces.pop(source_key, None)
    for cache in (state.plays, state.sessions):
        for k in [k for k in cache if k[0] == source_key]:
            del cache[k]


def _session_for(source: Snapshot | _LocalCopy, play_name: str, vision: str, overrides: Overrides) -> Session:
    state = _state()
    skey = _source_key(source)
    key = (skey, play_name, vision, json.dumps(overrides, sort_keys=True, default=str))
    session = state.sessions.get(key)
    if session is not None:
        state.sessions.move_to_end(key)
        return session
    with _import_lock:
        ws = state.workspaces.get(skey)
        if ws is None:
            root = Path(source.root) if isinstance(source, _LocalCopy) else _materialize_remote(source)
            ws = state.workspaces[skey] = Workspace(root)
        catalog = ws.skills()
        play = state.plays.get((skey, play_name))
        if play is None:
            play = state.plays[(skey, play_name)] = load_play(ws.play_file(play_name), skill_names=set(catalog.classes))
    session = Session(ws, play, seed=0, vision=VisionPreset(vision), overrides=overrides, catalog=catalog)
    state.sessions[key] = session
    while len(state.sessions) > SESSION_CACHE_SIZE:
        state.sessions.popitem(last=False)
    return session


def run_chunk(
    source: Snapshot | _LocalCopy, play: str, vision: str, overrides: Overrides, seeds: Sequence[int]
) -> list[TrialRecord]:
    """Run trials of one play on the given seeds (the unit of work sent to a worker)."""
    session = _session_for(source, play, vision, overrides)
    out = []
    for seed in seeds:
        session.reset(seed)
        result = session.run_to_end()
        params = session.params_in_use()
        out.append(TrialRecord(result, params, params_hash(params)))
    return out


def _probe() -> str:
    """Run on each Dask worker before any work: proves it can import the workbench."""
    import workbench

    return getattr(workbench, "__version__", "?")


def _worker_start(parent_pid: int) -> None:
    """A local worker's start: Ctrl-C is the parent's to handle (it cancels what is queued and
    reports what finished), and the worker dies with the process that made the pool, even one
    killed with -9: a thread checks twice a second that it is still there (a forkserver's worker
    is that server's child, so the parent-death signal alone would not do), and on Linux the
    parent-death signal ends a forked worker at once."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux") and os.getppid() == parent_pid:
        pr_set_pdeathsig = 1
        ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, signal.SIGKILL)
    threading.Thread(target=_exit_when_gone, args=(parent_pid,), name="workbench-parent-watch", daemon=True).start()


def _exit_when_gone(pid: int) -> None:
    while True:
        time.sleep(0.5)
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            os._exit(1)
        except PermissionError:  # alive, under another user (the pid was reused): keep going
            pass


# ----- the parent side ---------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Batch:
    """Trials of one play with one set of overrides, on some seeds."""

    play: str
    seeds: tuple[int, ...]
    vision: VisionPreset = VisionPreset.PERFECT
    overrides: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)

    @classmethod
    def of(
        cls,
        play: str,
        *,
        trials: int,
        seed: int = 0,
        vision: VisionPreset = VisionPreset.PERFECT,
        overrides: Overrides | None = None,
    ) -> Batch:
        """Trial i uses seed ``seed + i``."""
        plain = {k: dict(v) for k, v in (overrides or {}).items()}
        return cls(play, tuple(range(seed, seed + trials)), vision, plain)


def default_workers() -> int:
    """All the cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def check_batch(
    workspace: Workspace, play: Play, *, vision: VisionPreset = VisionPreset.PERFECT, overrides: Overrides | None = None
) -> dict[str, dict[str, Any]]:
    """Build the play's session once here (ParamsError if it cannot start); its param values."""
    session = Session(workspace, play, seed=0, vision=vision, overrides=overrides)
    return session.params_in_use()


class _Backend(Protocol):
    workers: int

    def submit(self, batch: Batch, seeds: tuple[int, ...]) -> Any: ...

    def completed(self, futures: list[Any]) -> Iterator[Any]: ...

    def result(self, future: Any) -> list[TrialRecord]: ...

    def cancel(self, futures: list[Any]) -> None: ...

    def close(self) -> None: ...


class _InProcess:
    """``workers=1``: the trials run here, one after the other (no pool to start)."""

    workers = 1

    def __init__(self, source: _LocalCopy) -> None:
        self.source = source

    def submit(self, batch: Batch, seeds: tuple[int, ...]) -> Any:
        return (batch, seeds)

    def completed(self, futures: list[Any]) -> Iterator[Any]:
        return iter(futures)

    def result(self, future: Any) -> list[TrialRecord]:
        batch, seeds = future
        return run_chunk(self.source, batch.play, batch.vision.value, batch.overrides, seeds)

    def cancel(self, futures: list[Any]) -> None:
        pass

    def close(self) -> None:
        _forget(_source_key(self.source))


class _LocalProcesses:
    """``workers=W``: a pool of W worker processes on this machine."""

    def __init__(self, source: _LocalCopy, workers: int) -> None:
        self.source = source
        self.workers = workers
        # fork starts workers at once but is unsafe in a threaded process (the browser UI runs
        # tunes from a thread): there, a forkserver that preloads the workbench (about 1 s).
        if threading.active_count() == 1 and "fork" in multiprocessing.get_all_start_methods():
            ctx = multiprocessing.get_context("fork")
        else:
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload(["workbench.trials.batch"])
        self.executor = cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_start,
                                             initargs=(os.getpid(),))

    def submit(self, batch: Batch, seeds: tuple[int, ...]) -> Any:
        return self.executor.submit(run_chunk, self.source, batch.play, batch.vision.value, batch.overrides, seeds)

    def completed(self, futures: list[Any]) -> Iterator[Any]:
        return cf.as_completed(futures)

    def result(self, future: Any) -> list[TrialRecord]:
        return future.result()

    def cancel(self, futures: list[Any]) -> None:
        for f in futures:
            f.cancel()

    def close(self) -> None:
        self.executor.shutdown(wait=True, cancel_futures=True)


def _check_reachable(address: str, timeout_s: float) -> None:
    """Fail at once on a refused or unresolvable scheduler address, before Dask retries it for the timeout."""
    match = re.fullmatch(r"(?:tcp|tls)://\[?([^\]]+?)\]?:(\d+)", address)
    if match is None:
        return  # another transport: Dask's own connect says what is wrong
    host, port = match.group(1), int(match.group(2))
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise BatchError(f"cannot reach the Dask scheduler at {address}: {reason}") from None


class _Dask:
    """``cluster=...``: the trials run on a Dask cluster's workers."""

    def __init__(self, snapshot: Snapshot, cluster: Any, connect_timeout_s: float) -> None:
        if isinstance(cluster, str):
            _check_reachable(cluster, connect_timeout_s)  # at once, before the 2 s import of distributed
        try:
            from distributed import Client
        except ImportError:  # pragma: no cover - a dependency, but say it plainly if missing
            raise BatchError("--cluster needs dask.distributed: pip install 'dask[distributed]'") from None
        self._own_client = isinstance(cluster, str)
        if isinstance(cluster, str):
            self.address = cluster
            try:
                self.client = Client(cluster, timeout=connect_timeout_s, set_as_default=False)
            except (OSError, TimeoutError) as exc:
                raise BatchError(f"cannot reach the Dask scheduler at {cluster}: {exc}") from None
        else:
            self.client = cluster
            self.address = getattr(cluster, "scheduler", None) and cluster.scheduler.address or "a Dask client"
        try:
            try:
                self.client.wait_for_workers(1, timeout=connect_timeout_s)
            except (OSError, TimeoutError):
                raise BatchError(f"the Dask scheduler at {self.address} has no workers") from None
            try:
                self.client.run(_probe)
            except Exception as exc:
                raise BatchError(
                    f"Dask workers at {self.address} cannot run the workbench ({type(exc).__name__}: {exc}); "
                    "install skill-workbench on every worker"
                ) from None
            self.workers = max(1, sum(w.get("nthreads", 1) for w in self.client.scheduler_info()["workers"].values()))
            self.snapshot = self.client.scatter(snapshot, broadcast=True, hash=False)
        except BaseException:
            self.close()
            raise

    def submit(self, batch: Batch, seeds: tuple[int, ...]) -> Any:
        return self.client.submit(
            run_chunk, self.snapshot, batch.play, batch.vision.value, dict(batch.overrides), seeds, pure=False
        )

    def completed(self, futures: list[Any]) -> Iterator[Any]:
        from distributed import as_completed

        return iter(as_completed(futures, loop=self.client.loop))

    def result(self, future: Any) -> list[TrialRecord]:
        return future.result()

    def cancel(self, futures: list[Any]) -> None:
        self.client.cancel(futures)

    def close(self) -> None:
        if self._own_client:
            self.client.close()


class TrialPool:
    """Where trials run: here (``workers=1``), local processes (``workers=W``) or a Dask cluster.

    Open it once and run many batches through it (a sweep's cells, a tune's candidates): the
    workers and their loaded sessions are reused. Use it as a context manager, or ``close()``.
    The workspace's files are snapshotted when the pool opens; every trial runs on that
    snapshot. Raises :class:`BatchError` if the cluster cannot be used (before any work).
    """

    def __init__(
        self,
        workspace: Workspace,
        *,
        workers: int | None = None,
        cluster: str | Any | None = None,
        connect_timeout_s: float = CONNECT_TIMEOUT_S,
    ) -> None:
        if workers is not None and workers < 1:
            raise BatchError(f"--workers must be at least 1, got {workers}")
        self.workspace = workspace
        self.snapshot = Snapshot.of(workspace)
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._backend: _Backend
        if cluster is not None:
            self._backend = _Dask(self.snapshot, cluster, connect_timeout_s)
            self.description = f"Dask cluster {self._backend.address} ({self._backend.workers} worker threads)"
            return
        self._tmp = tempfile.TemporaryDirectory(prefix="skill-workbench-")
        source = _LocalCopy(str(self.snapshot.write_to(Path(self._tmp.name))), self.snapshot.digest)
        n = default_workers() if workers is None else workers
        if n == 1:
            self._backend = _InProcess(source)
            self.description = "1 worker (this process)"
        else:
            self._backend = _LocalProcesses(source, n)
            self.description = f"{n} local worker processes"

    @property
    def workers(self) -> int:
        return self._backend.workers

    def __enter__(self) -> TrialPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        try:
            self._backend.close()
        finally:
            if self._tmp is not None:
                self._tmp.cleanup()
                self._tmp = None

    def run(
        self,
        batches: Sequence[Batch],
        *,
        on_record: Callable[[int, TrialRecord], None] | None = None,
        should_stop: Callable[[], bool] | None = None,
    ) -> list[list[TrialRecord]]:
        """Every batch's records, ordered by seed (``on_record(batch_index, record)`` as they come).

        All batches' trials go to the workers together, so a sweep keeps every worker busy.
        If ``should_stop()`` turns true, queued work is cancelled and :class:`BatchStopped`
        carries what finished.
        """
        backend = self._backend
        total = sum(len(b.seeds) for b in batches)
        # Several chunks per worker balance the load; chunks of a few trials keep task overhead low.
        size = max(1, min(16, math.ceil(total / (4 * backend.workers)))) if backend.workers > 1 else 8
        owner: dict[Any, int] = {}
        futures: list[Any] = []
        for index, batch in enumerate(batches):
            for start in range(0, len(batch.seeds), size):
                f = backend.submit(batch, batch.seeds[start : start + size])
                owner[id(f)] = index
                futures.append(f)
        out: list[list[TrialRecord]] = [[] for _ in batches]
        try:
            for f in backend.completed(futures):
                if should_stop is not None and should_stop():
                    raise BatchStopped([sorted(r, key=lambda rec: rec.seed) for r in out])
                index = owner[id(f)]
                for rec in backend.result(f):
                    out[index].append(rec)
                    if on_record is not None:
                        on_record(index, rec)
        except BaseException:
            backend.cancel(futures)
            raise
        return [sorted(r, key=lambda rec: rec.seed) for r in out]


def run_batch(
    workspace: Workspace,
    play: Play,
    *,
    trials: int,
    seed: int = 0,
    vision: VisionPreset = VisionPreset.PERFECT,
    overrides: Overrides | None = None,
    pool: TrialPool | None = None,
    workers: int | None = None,
    cluster: str | Any | None = None,
    on_record: Callable[[TrialRecord], None] | None = None,
) -> BatchSummary:
    """Trials of a play on a pool; trial i uses seed ``seed + i``.

    Checks that the play can start first (ParamsError), then opens a pool unless one is given.
    """
    check_batch(workspace, play, vision=vision, overrides=overrides)
    batch = Batch.of(play.name, trials=trials, seed=seed, vision=vision, overrides=overrides)
    callback = None if on_record is None else (lambda _i, rec: on_record(rec))
    if pool is None:
        with TrialPool(workspace, workers=min(workers or default_workers(), trials), cluster=cluster) as own:
            records = own.run([batch], on_record=callback)[0]
    else:
        records = pool.run([batch], on_record=callback)[0]
    return BatchSummary.of(play.name, seed, vision, records)


def summarize(records: Sequence[TrialRecord]) -> dict[str, Any]:
    """Successes, rate, Wilson interval and median time (with its interval) of some records."""
    n = len(records)
    successes = sum(rec.result.outcome is Outcome.SUCCESS for rec in records)
    times = [rec.result.time_s for rec in records if rec.result.outcome is Outcome.SUCCESS]
    lo, hi = wilson_interval(successes, n)
    mci = median_interval(times)
    return {
        "trials": n,
        "successes": successes,
        "success_rate": successes / n if n else 0.0,
        "success_ci": [round(lo, 4), round(hi, 4)],
        "median_time_s": round(statistics.median(times), 4) if times else None,
        "median_time_ci": None if mci is None else [round(mci[0], 4), round(mci[1], 4)],
        "outcomes": {o.value: sum(rec.result.outcome is o for rec in records) for o in Outcome},
        "errors": sum(len(rec.result.errors) for rec in records),  # skill errors over all trials
        "trials_with_errors": sum(bool(rec.result.errors) for rec in records),
    }


# ----- progress on a terminal --------------------------------------------------------------


class Progress:
    """A one-line progress bar on a terminal (nothing when the stream is not a TTY)."""

    def __init__(self, total: int, label: str, *, stream: IO[str] | None = None, enabled: bool | None = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.total = max(1, total)
        self.label = label
        self.done = 0
        self.successes = 0
        self.note = ""
        self._start = time.perf_counter()
        self._last_draw = 0.0

    def advance(self, n: int = 1, *, note: str | None = None, succeeded: bool | None = None) -> None:
        """``n`` more trials done; ``succeeded`` counts successes into the note."""
        self.done += n
        if succeeded is not None:
            self.successes += succeeded
            self.note = f"{self.successes} succeeded"
        if note is not None:
            self.note = note
        now = time.perf_counter()
        if self.enabled and (now - self._last_draw > 0.1 or self.done >= self.total):
            self._last_draw = now
            self._draw(now)

    def _draw(self, now: float) -> None:
        width = 24
        filled = round(width * min(self.done, self.total) / self.total)
        rate = self.done / max(now - self._start, 1e-9)
        bar = "#" * filled + "." * (width - filled)
        text = f"\r{self.label} [{bar}] {self.done}/{self.total} trials, {rate:.1f}/s {self.note}"
        self.stream.write(text[: shutil.get_terminal_size().columns + 1] + "\033[K")
        self.stream.flush()

    def clear(self) -> None:
        """Blank the bar's line so another line can be printed; the next advance redraws it."""
        if self.enabled:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self._last_draw = 0.0

    def close(self) -> None:
        self.clear()
