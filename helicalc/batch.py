"""Many rotors in one call: each rotor's run as data, solved in worker processes, in order.

A batch is a list of sources (rotor files or bundled names) and a work function: a
module-level function (or a functools.partial of one with picklable arguments) that takes
one source and returns its RotorRun (helicalc.api.run lists one for each rotor command).
run_batch solves them in worker processes that share nothing but the runs they return
(forked on Linux, spawned elsewhere: the work items are picklable), or in this process
for one source or jobs=1, and gives the runs back in the order of the sources, whatever
order they finish in.

A source whose input is bad (helicalc.ConfigError, a polar file that cannot be read)
gives a RotorRun with ``error`` set and no rows; the other sources are still solved.
Python warnings raised while a source is solved travel with its run (``python_warnings``)
so that they are shown with it, never interleaved with another rotor's.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

DEFAULT_SOURCE = "default"  # the label of the bundled default rotor (no rotor given)


@dataclass
class RotorRun:
    """One rotor's answer to a command, as picklable data.

    source: the rotor file or name as given; rows: the output records (dicts in key order);
    keys: their keys; document: the JSON object of the rotor where the command's JSON is
    not its rows (check), else None; messages: the lines for stderr, in order ("warning:
    ...", "note: ...", "error: ..."), shown before the data; not_converged, no_solution:
    counts of points; outside: design checks outside their typical ranges (check);
    error: the input error that stopped this rotor (an exception: ConfigError or
    PolarFileError); python_warnings: (message, category, filename, lineno) of the Python
    warnings raised while solving it; study, result: the Study and the API's result, for the
    one-rotor form in the process that solved it (solve_one, a batch's unit, drops them)."""

    source: str
    rows: list[dict] = field(default_factory=list)
    keys: list[str] = field(default_factory=list)
    document: dict | None = None
    messages: list[str] = field(default_factory=list)
    not_converged: int = 0
    no_solution: int = 0
    outside: list[str] = field(default_factory=list)
    error: Exception | None = None
    python_warnings: list[tuple] = field(default_factory=list)
    study: object = None
    result: object = None


def source_label(source) -> str:
    """How a source is named in records and messages: as given, or DEFAULT_SOURCE for None."""
    return DEFAULT_SOURCE if source is None else str(source)


def input_errors() -> tuple[type[Exception], ...]:
    """The exceptions that mean bad input of one source (not a fault of the program)."""
    from helicalc.airfoil.readers import PolarFileError
    from helicalc.config import ConfigError

    return ConfigError, PolarFileError


def solve_one(work: Callable, source) -> RotorRun:
    """work(source), with bad input caught into the run's error and the Python warnings
    recorded into its python_warnings. The unit of work of a worker process."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        try:
            run = work(source)
        except input_errors() as exc:
            run = RotorRun(source_label(source), error=exc)
    run.python_warnings = [(str(w.message), w.category, w.filename, w.lineno) for w in caught]
    run.study = run.result = None  # a batch writes records only: nothing more to send back
    return run


def default_jobs() -> int:
    """The machine's cores available to this process."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _quiet_interrupts() -> None:
    """A worker's start: Ctrl-C is left to the parent, which ends the batch (and the workers)
    once; SIGTERM ends the worker at once (the parent sends it); both signals unblocked (the
    worker was started with them held, helicalc.signals.held)."""
    import signal

    from helicalc import signals

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signals.unblock()


def _end_workers(pool) -> None:
    """The pool's worker processes ended now (SIGTERM), whatever they are solving."""
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        try:
            process.terminate()
        except (OSError, ValueError, AttributeError):
            pass


def _start_context(start_method: str | None):
    """The multiprocessing context of the workers: start_method if given; else "fork" where it
    is safe and cheap (Linux, a process with one thread: the workers start with helicalc
    already imported), "spawn" elsewhere. The work items are picklable either way."""
    import multiprocessing
    import sys
    import threading

    if start_method is None:
        fork = sys.platform.startswith("linux") and threading.active_count() == 1
        start_method = "fork" if fork else "spawn"
    if start_method == "fork":  # a forked worker flushes what it inherited: leave it nothing
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (AttributeError, OSError, ValueError):
                pass
    return multiprocessing.get_context(start_method)


def run_batch(work: Callable, sources: Sequence, jobs: int | None = None,
              start_method: str | None = None) -> Iterator[RotorRun]:
    """The RotorRun of every source, in the order of sources, as each is ready.

    work: picklable, source -> RotorRun (solve_one catches its bad input). jobs: worker
    processes (default: default_jobs()); one source or jobs=1 runs in this process, with no
    pool to start. start_method: "spawn", "fork" or "forkserver" (default: _start_context's
    choice). Closing the generator early (``contextlib.closing``, a ``break`` out of
    its loop) or leaving it by an exception (a broken pipe, Ctrl-C) stops the batch: the
    sources not yet started are not solved and the workers are ended at once; SIGTERM and
    SIGINT end them too (helicalc.signals), from before the first worker is started."""
    sources = list(sources)
    jobs = default_jobs() if jobs is None else max(1, int(jobs))
    if jobs == 1 or len(sources) <= 1:
        for source in sources:
            yield solve_one(work, source)
        return
    from concurrent.futures import ProcessPoolExecutor

    from functools import partial

    from helicalc import signals

    context = _start_context(start_method)
    pool = ProcessPoolExecutor(max_workers=min(jobs, len(sources)), mp_context=context,
                               initializer=_quiet_interrupts)
    finished = False
    with signals.ending(partial(_end_workers, pool)):
        try:
            with signals.held():  # the workers start here: none unregistered when a signal comes
                futures = [pool.submit(solve_one, work, source) for source in sources]
            for future in futures:
                yield future.result()
            finished = True
        finally:
            if not finished:
                _end_workers(pool)
            pool.shutdown(wait=True, cancel_futures=True)
