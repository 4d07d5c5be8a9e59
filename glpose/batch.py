"""Many recordings: track every trial of a session tree or a manifest, resuming, in parallel.

:func:`run_batch` runs :func:`glpose.sequence.track_sequence` once per trial, each in a worker
process of its own (so each has its own GL context), and writes a summary.

Trials come from :mod:`glpose.trials` (a session tree or a manifest).

What a batch does with each trial
---------------------------------
Outputs go to ``OUT/<name>/`` (those of ``glpose track``). A trial whose ``results.jsonl``
is there and no ``results.jsonl.part`` is **skipped**; one with a ``.part`` is **resumed**
(``track --resume``); one with both (a finished run, then an interrupted one over it) is
reported as failed with both files left as they are; ``overwrite`` runs every trial again from
the start. A trial that fails (bad input, a refused output) is reported and the others go
on. A worker process that dies (killed, out of memory) takes its trial with it: the trial is
run again, resuming from its ``.part`` so no finished frame is lost, up to ``retries`` times.
While a worker runs a trial, the trial's folder holds :data:`ATTEMPTS` (the attempt count),
which is how a retry knows it is one, on either engine.

Engines: ``local`` (a pool of ``workers`` processes, started with the ``spawn`` method) or
``ray`` (:func:`run_batch`; the optional extra ``pip install ".[cluster]"``).

The summary (``OUT/batch_summary.json`` and ``.csv``) describes the latest batch run and is
replaced by each: per trial its name, status (done, resumed, skipped, failed), frames
finished, seconds this run spent on it, mean ``quality.score`` and poor frames of its result
rows, attempts and the error of a failed one.
"""

import contextlib
import csv
import dataclasses
import io
import json
import logging
import os
import signal
import sys
import time
from pathlib import Path

from . import __version__
from .errors import InputError, Terminated
from .fileio import discard, json_text, write_text_atomic
from .progress import open_task
from .sequence import PART, RESULTS, TrackSettings, track_sequence

log = logging.getLogger("glpose")

SUMMARY_JSON = "batch_summary.json"
SUMMARY_CSV = "batch_summary.csv"
ATTEMPTS = ".glpose-batch-attempts"  # in a trial's output folder while a worker runs it
ENGINES = ("local", "ray")
STATUSES = ("done", "resumed", "skipped", "failed")
RETRIES = 1  # times a trial whose worker died is run again (resuming)
COLUMNS = ("name", "status", "frames", "seconds", "quality_score", "poor_frames",
           "doubtful_frames", "attempts", "error", "out")  # of the summary, in this order
CLUSTER_HINT = 'pip install ".[cluster]" (or pip install "ray>=2.9")'
RAY_STOP_S = 30.0  # seconds an interrupted batch waits for its cancelled Ray tasks' clean-up
# Threads per worker. llvmpipe starts one rasteriser thread per core in every GL context
# (Mesa's LP_NUM_THREADS) and OpenBLAS one per core (OMP_NUM_THREADS), whose threads spin
# between glpose's small products. Each worker gets its share of the cores for llvmpipe, and a
# share of one core rasterises on the worker's own thread (LP_NUM_THREADS=0); OpenBLAS gets one
# thread. benchmarks/batch.py, 4 trials x 8 frames on 2 cores: 2 workers 44.9 s with LP 0 and
# OMP 1, 52.4 s with LP 2, 62.5 s with OMP 2 (89.9 / 103.1 / 102.0 s for LP 0 / 1 / 2 with
# OpenBLAS's default in another run); 1 worker 82.6 s with LP 2 and OMP 1, 90.3 s with OMP 2,
# 94.1 s with LP 0. Runs of one setting vary by about 15 % on this shared virtual machine.
# A variable the environment sets already is left alone.
THREAD_ENV = ("LP_NUM_THREADS", "OMP_NUM_THREADS")


@dataclasses.dataclass
class Job:
    """What a worker needs to run one trial (picklable)."""

    name: str
    settings: TrackSettings
    out: str
    resume: bool = False
    overwrite: bool = False
    config: dict = None


# --- one trial, in a worker -------------------------------------------------------------------


def _attempts(marker):
    try:
        return int(Path(marker).read_text().strip() or 0)
    except (OSError, ValueError):
        return 0


def _kept_rows(out):
    """The result rows of a trial's output folder: ``results.jsonl``, else the complete rows
    of its ``.part`` (a failed or interrupted run)."""
    for name, skip in ((RESULTS, 0), (PART, 1)):
        path = Path(out) / name
        if path.is_file() and not path.is_symlink():
            rows = []
            for line in path.read_bytes().split(b"\n")[skip:-1]:
                try:
                    rows.append(json.loads(line))
                except ValueError:
                    break
            return rows
    return []


def figures(rows):
    """``frames``, ``quality_score`` (mean ``quality.score``, None without any),
    ``poor_frames`` and ``doubtful_frames`` of a trial's result rows."""
    quality = [r.get("quality") or {} for r in rows if isinstance(r, dict)]
    scores = [q["score"] for q in quality if isinstance(q.get("score"), (int, float))]
    return {"frames": len(rows),
            "quality_score": sum(scores) / len(scores) if scores else None,
            "poor_frames": sum(1 for q in quality if q.get("poor") is True),
            "doubtful_frames": sum(1 for q in quality if q.get("doubtful") is True)}


def error_text(exc):
    """One line for a trial's failure: the command line's message for errors a user can fix
    (:func:`glpose.cli.user_message`), else the exception's type and text."""
    from .cli import printable, user_message

    message = user_message(exc)
    return printable(message if message is not None else f"{type(exc).__name__}: {exc}")


def run_trial(job):
    """Run one trial (a :class:`Job`) with :func:`glpose.sequence.track_sequence`, in the
    calling process; the default runner of :func:`run_batch`.

    Returns
    -------
    dict
        A summary record: ``name``, ``status`` (done, resumed or failed), ``frames``,
        ``quality_score``, ``poor_frames``, ``doubtful_frames``, ``attempts``, ``seconds`` and,
        when failed, ``error``. Errors become a failed record; only interruptions
        (KeyboardInterrupt) propagate.
    """
    out = Path(job.out)
    os.makedirs(out, exist_ok=True)
    marker = out / ATTEMPTS
    attempt = _attempts(marker) + 1
    write_text_atomic(marker, f"{attempt}\n", overwrite=True)
    # a retry after a worker died continues the attempt before it, whatever was asked
    resume = job.resume or (attempt > 1 and os.path.lexists(out / PART))
    record = {"name": job.name, "attempts": attempt}
    t0 = time.perf_counter()
    try:
        rows, _ = track_sequence(job.settings, out, job.overwrite, resume, None, job.config)
        record.update(status="resumed" if job.resume else "done", error=None, **figures(rows))
    except Exception as exc:  # a bad trial is reported; the others go on
        log.debug("trial %s failed", job.name, exc_info=True)
        record.update(status="failed", error=error_text(exc), **figures(_kept_rows(out)))
    finally:
        discard(marker)
    record["seconds"] = time.perf_counter() - t0
    return record


def _died(job, retries, engine, detail=""):
    """The record of a trial whose worker died on every attempt."""
    marker = Path(job.out) / ATTEMPTS
    attempts = max(_attempts(marker), 1)
    discard(marker)
    return {"name": job.name, "status": "failed", "attempts": attempts, "seconds": None,
            "error": f"its worker process died on {attempts} attempt(s) ({engine} engine, "
            f"{retries} retries){detail}; run the batch again to resume it",
            **figures(_kept_rows(job.out))}


# --- engines ----------------------------------------------------------------------------------


def worker_env(workers, cores=None):
    """The environment each of ``workers`` workers gets (:data:`THREAD_ENV`): its share of
    the ``cores`` (default: those this process may use) as llvmpipe threads where the share is
    more than one core, else 0 (rasterise on the worker's own thread), and one OpenBLAS
    thread. A variable the environment sets already is left out (the workers inherit it)."""
    cores = cores if cores is not None else len(os.sched_getaffinity(0))
    share = max(1, cores // max(1, workers))
    env = {"LP_NUM_THREADS": str(share if share > 1 else 0), "OMP_NUM_THREADS": "1"}
    return {k: v for k, v in env.items() if not os.environ.get(k)}


@contextlib.contextmanager
def _environment(env):
    """``os.environ`` with ``env`` added while the block runs (what spawned processes start
    with: a worker's thread counts must be set before it imports numpy)."""
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _terminate(signum, frame):
    raise Terminated()


def _init_worker():
    """A local worker's start: Ctrl-C is left to the parent, which passes an interruption on
    as SIGTERM, raised like Ctrl-C so that the trial's clean-up runs (finished frames kept in
    its ``.part``)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _terminate)


def _interrupt(pool):
    """Stop a local pool on an interruption: queued trials are dropped, running ones get
    SIGTERM (:func:`_init_worker`)."""
    processes = list((pool._processes or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            try:
                os.kill(process.pid, signal.SIGTERM)
            except OSError:
                pass


def _run_local(jobs, workers, runner, retries, env, done):
    """``runner(job)`` for every job in a pool of ``workers`` spawned processes started with
    the environment variables ``env``; jobs whose pool broke (a worker died) run again in a
    fresh pool, those that had started at most ``retries`` more times."""
    with _environment(env):
        _run_pools(list(jobs), workers, runner, retries, done)


def _run_pools(pending, workers, runner, retries, done):
    import concurrent.futures as cf
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    blind = 0  # pools that broke before any of their jobs had started
    while pending:
        again, started = [], False
        with cf.ProcessPoolExecutor(min(workers, len(pending)), mp_context=context,
                                    initializer=_init_worker) as pool:
            futures = {pool.submit(runner, job): job for job in pending}
            try:
                for future in cf.as_completed(futures):
                    job = futures[future]
                    try:
                        record = future.result()
                    except cf.process.BrokenProcessPool:
                        attempts = _attempts(Path(job.out) / ATTEMPTS)  # 0: had not started
                        started = started or attempts > 0
                        if attempts <= retries:
                            again.append(job)
                        else:
                            done(_died(job, retries, "local"))
                        continue
                    except Exception as exc:  # a runner that raised instead of reporting
                        record = _failed(job, exc)
                    done(record)
            except BaseException:  # Ctrl-C, SIGTERM: the workers stop too, keeping frames
                _interrupt(pool)
                raise
        blind = blind + 1 if again and not started else 0
        if blind > retries:  # the workers die before any trial starts
            for job in again:
                done(_died(job, retries, "local", ": before the trial started"))
            again = []
        pending = again


def _failed(job, exc):
    """The record of a trial whose runner raised ``exc`` instead of returning a record."""
    return {"name": job.name, "status": "failed", "error": error_text(exc), "attempts": None,
            "seconds": None, **figures(_kept_rows(job.out))}


def _ray_module():
    try:
        import ray
    except ImportError:
        raise InputError(f"--engine ray needs Ray, an optional extra: {CLUSTER_HINT}") from None
    return ray


def _run_ray(jobs, workers, runner, retries, env, address, done):
    """``runner(job)`` for every job as Ray tasks (``max_retries=retries``: Ray runs a task
    whose worker died again) with the environment variables ``env``, at most ``workers`` at a
    time. Ray starts locally with
    ``workers`` CPUs, or joins the cluster at ``address``; it is shut down afterwards unless
    it was running already."""
    ray = _ray_module()
    started = not ray.is_initialized()
    if started:
        options = {"address": address} if address else {"num_cpus": workers}
        if address is None:  # local workers import what this process imports
            path = os.pathsep.join(p for p in (os.path.abspath(q or ".") for q in sys.path)
                                   if os.path.isdir(p))
            options["runtime_env"] = {"env_vars": {"PYTHONPATH": path}}
        ray.init(**options, include_dashboard=False, logging_level=logging.WARNING)
    try:
        if workers is None:
            workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        task = ray.remote(num_cpus=1, max_retries=retries,
                          runtime_env={"env_vars": dict(env)})(runner)
        queue, flying = list(jobs), {}
        try:
            while queue or flying:
                while queue and len(flying) < workers:
                    job = queue.pop(0)
                    flying[task.remote(job)] = job
                ready, _ = ray.wait(list(flying), num_returns=1)
                for ref in ready:
                    job = flying.pop(ref)
                    try:
                        record = ray.get(ref)
                    except ray.exceptions.RayTaskError as exc:  # the runner raised
                        record = _failed(job, getattr(exc, "cause", None) or exc)
                    except ray.exceptions.RayError as exc:  # the worker died every time
                        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                        record = _died(job, retries, "ray", f": {type(exc).__name__} {reason}")
                    done(record)
        except BaseException:  # Ctrl-C, SIGTERM: Ctrl-C in the tasks too, keeping frames
            for ref in flying:
                ray.cancel(ref)
            ray.wait(list(flying), num_returns=len(flying), timeout=RAY_STOP_S)
            raise
    finally:
        if started:
            ray.shutdown()


# --- the batch --------------------------------------------------------------------------------


def plan(trial, out, overwrite=False):
    """What a batch does with ``trial``, its outputs going to ``out/<name>``: a finished
    record (skipped, or failed for a trial that cannot run) or a :class:`Job` (resume set
    when a ``.part`` is there and not ``overwrite``)."""
    folder = Path(out) / trial.name
    if trial.error is not None:
        return {"name": trial.name, "status": "failed", "error": trial.error, "attempts": 0,
                "seconds": None, **figures([])}
    discard(folder / ATTEMPTS)  # left by a worker that died in an earlier batch
    part = os.path.lexists(folder / PART)
    finished = os.path.lexists(folder / RESULTS)
    if not overwrite and finished and not part:
        return {"name": trial.name, "status": "skipped", "error": None, "attempts": 0,
                "seconds": 0.0, **figures(_kept_rows(folder))}
    if not overwrite and finished and part:  # a finished run, then an unfinished one over it
        return {"name": trial.name, "status": "failed", "attempts": 0, "seconds": None,
                "error": f"{folder}: holds a finished run ({RESULTS}) and an interrupted "
                f"later one ({PART}); remove {PART} to keep the finished run, or run the "
                "batch with --overwrite to track the trial again",
                **figures(_kept_rows(folder))}
    config = dict(trial.config, out=str(folder.resolve())) if trial.config else None
    return Job(trial.name, trial.settings, str(folder), resume=part and not overwrite,
               overwrite=overwrite, config=config)


def _check_out(out, trials):
    out = Path(out)
    if os.path.lexists(out) and not out.is_dir():
        raise NotADirectoryError(f"{out}: exists and is not a folder")
    if not out.exists() and not out.absolute().parent.is_dir():
        raise FileNotFoundError(f"{out}: its folder {out.absolute().parent} does not exist")
    saved = {}
    for trial in trials:
        where = trial.settings.save_masks if trial.settings is not None else None
        if where is not None:
            key = os.path.abspath(where)
            if key in saved:
                raise InputError(f"trials {saved[key]} and {trial.name} would both save their "
                                 f"masks to {key}; give save-masks per [[trial]] in a "
                                 "manifest")
            saved[key] = trial.name


def run_batch(trials, out, workers=None, engine="local", address=None, overwrite=False,
              progress=None, runner=run_trial, retries=RETRIES, env=None, root=None):
    """Track every trial into ``out/<name>/`` and write the summary (module docstring).

    Parameters
    ----------
    trials : list of glpose.trials.Trial
        From :func:`glpose.trials.load_trials`, or made by hand (``Trial(name,
        TrackSettings(...))``).
    out : str or os.PathLike
        The batch's output folder (created if missing; its parent must exist).
    workers : int, optional
        Trials run at once, each in its own process. Default: the CPU cores this process may
        use (``local`` and a local Ray), or the cluster's CPUs (Ray with ``address``).
    engine : {"local", "ray"}
        ``local``: a pool of processes (``spawn``). ``ray``: Ray tasks, on a local Ray started
        with ``workers`` CPUs or on the cluster at ``address``.
    address : str, optional
        A Ray cluster to join (``ray.init(address=...)``, e.g. ``"auto"`` or
        ``"ray://head:10001"``); every node needs glpose and the same paths to the inputs and
        ``out`` (a shared file system). Only with ``engine="ray"``.
    overwrite : bool
        Run every trial again from the start, replacing its outputs.
    progress : glpose.progress.StageProgress, optional
        A bar over the trials.
    runner : callable, optional
        ``runner(job) -> record`` run in the workers (default :func:`run_trial`); it must be
        picklable by reference (a module-level function).
    retries : int
        Times a trial whose worker died is run again, resuming (default :data:`RETRIES`).
    env : dict, optional
        Environment variables the workers start with; default :func:`worker_env` (on a
        cluster, that of one core per worker: each task has one CPU).
    root : str, optional
        Where the trials came from, for the summary.

    Returns
    -------
    records : list of dict
        One summary record per trial, in the order of ``trials`` (module docstring).
    written : list of str
        The summary files.
    """
    if engine not in ENGINES:
        raise InputError(f"unknown engine {engine!r}; engines: {', '.join(ENGINES)}")
    if address is not None and engine != "ray":
        raise InputError("--address joins a Ray cluster: it needs --engine ray")
    if workers is not None and int(workers) < 1:
        raise InputError(f"workers must be at least 1, got {workers}")
    if int(retries) < 0:
        raise InputError(f"retries must be at least 0, got {retries}")
    if engine == "ray":
        _ray_module()  # the error before any work
    names = [t.name for t in trials]
    if len(set(names)) != len(names):
        raise InputError("two trials have the same name")
    _check_out(out, trials)
    out = Path(out)
    os.makedirs(out, exist_ok=True)
    if workers is None and not (engine == "ray" and address):
        workers = len(os.sched_getaffinity(0))
    if env is None:  # a cluster's tasks have one CPU each (num_cpus=1)
        env = worker_env(1, cores=1) if engine == "ray" and address else worker_env(workers)
    t0 = time.perf_counter()
    records = {}
    bar = open_task(progress, len(trials), "trial", "batch")

    def done(record):
        records[record["name"]] = record
        if record["status"] == "failed":
            log.warning("trial %s failed: %s", record["name"], record["error"])
        bar.set_postfix_str(f"{record['name']} {record['status']}", refresh=False)
        bar.update()

    jobs = []
    for trial in trials:
        step = plan(trial, out, overwrite)
        if isinstance(step, Job):
            jobs.append(step)
        else:
            done(step)
    try:
        if jobs and engine == "local":
            _run_local(jobs, workers, runner, int(retries), env, done)
        elif jobs:
            _run_ray(jobs, workers, runner, int(retries), env, address, done)
    finally:
        if progress is not None:
            progress.close()
    ordered = [dict(records[n], out=str(out / n)) for n in names]
    meta = {"glpose_version": __version__, "root": None if root is None else str(root),
            "out": str(out), "engine": engine, "address": address, "workers": workers,
            "worker_env": env, "seconds": time.perf_counter() - t0,
            "counts": {s: sum(r["status"] == s for r in ordered) for s in STATUSES}}
    return ordered, write_summary(out, ordered, meta)


def write_summary(out, records, meta=None):
    """``out/batch_summary.json`` (``meta`` and the ``trials``) and ``out/batch_summary.csv``
    (one row per trial, :data:`COLUMNS`), replacing earlier ones; returns their paths."""
    out = Path(out)
    rows = [{c: r.get(c) for c in COLUMNS} for r in records]
    data = {**(meta or {}), "trials": rows}
    text = io.StringIO()
    writer = csv.DictWriter(text, COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if v is None else v for k, v in row.items()})
    return [write_text_atomic(out / SUMMARY_JSON, json_text(data, out / SUMMARY_JSON, 2) + "\n",
                              overwrite=True),
            write_text_atomic(out / SUMMARY_CSV, text.getvalue(), overwrite=True)]


def failed(records):
    """True when any record of a batch failed."""
    return any(r["status"] == "failed" for r in records)
