"""Progress of long work on one stderr line: a tqdm bar with its rate and ETA (``--quiet``
silences it).

:class:`StageProgress` is both the ``progress(stage, iteration, gbest, w, evaluations)``
callback of :class:`glpose.fitting.Fitter`, :class:`glpose.tracking.Tracker` and
:class:`glpose.shapefit.ShapeEstimator`, and the owner of the bar that counts the work of a
known size: :meth:`StageProgress.task` opens a bar over frames (``glpose track``), steps
(``glpose shape``, ``glpose bench``) or any other unit, and the callback shows the optimiser
(stage, iteration, gbest, inertia ``w``, evaluations) as that bar's postfix. Without a task,
the callback's own bar counts the fitting stages: against the schedule's stage runs
(:func:`stage_runs`) when the schedule is given, which is what a single ``glpose fit`` shows.

On a terminal the line is redrawn in place every :data:`TTY_INTERVAL` seconds at most. To a
file or a pipe (a log) it is written as a line of its own every :data:`LOG_INTERVAL` seconds
at most, and once more when the bar closes: no carriage returns in the log.
"""

import re
import sys
import time

TTY_INTERVAL = 0.2  # seconds between redraws of the line on a terminal
LOG_INTERVAL = 30.0  # seconds between lines when stderr is a file or a pipe (a log)
_SUB_CHAINS = re.compile(r"(\d+) sub-chains$")  # glpose.fitting's label for >= 3 batched stages


def stage_runs(stages):
    """How many stage runs :meth:`glpose.fitting.Fitter.run_stages` makes for ``stages``.

    A ``mirror`` stage starts a beam of two facing hypotheses: the stages after it, up to the
    next ``decide`` stage (or the end), run once per hypothesis; the rest once. Where a
    ``decide`` stage follows and the body has no legs, the second hypothesis is the facing
    scan (:meth:`~glpose.fitting.Fitter._facing_scan`: a torso compass per turn, then the
    hypothesis compass) instead, as a Fitter with a hull (every command's) runs it. The restarts
    :meth:`~glpose.fitting.Fitter.recover` may add to a poor fit, and the runs of
    :meth:`~glpose.fitting.Fitter.polish` and :meth:`~glpose.fitting.Fitter.fine_compass`,
    are not known in advance.

    Parameters
    ----------
    stages : sequence of glpose.fitting.Stage or str
        A schedule, or its name in :data:`glpose.fitting.SCHEDULES`.

    Returns
    -------
    int
    """
    if isinstance(stages, str):
        from .fitting import get_schedule

        stages = get_schedule(stages)
    stages = list(stages)
    for k, stage in enumerate(stages):
        if stage.mirror and k + 1 < len(stages):
            decide = next((j for j in range(k + 1, len(stages)) if stages[j].decide),
                          len(stages))
            from .fitting import FACING_TURNS, scans_facing
            from .skeleton import LEG_DOF_NAMES

            legs = any(d in LEG_DOF_NAMES for st in stages for d in st.dofs)
            other = (len(FACING_TURNS) + 1 if scans_facing(stages, decide, legs)
                     else decide - k - 1)
            return k + 1 + (decide - k - 1) + other + stage_runs(stages[decide:])
    return len(stages)


def _stages_in(label):
    """Stages a Fitter progress label stands for: ``"a + b"`` two, ``"3 sub-chains"`` three."""
    many = _SUB_CHAINS.search(label)
    return int(many.group(1)) if many else len(label.split(" + "))


class _LogLines:
    """A file for tqdm that turns its redraws (``"\\r" + line``) into whole lines of
    ``stream`` (a line the same as the one before is left out), for a stream that is not a
    terminal."""

    def __init__(self, stream):
        self.stream, self.last = stream, None

    def write(self, text):
        if text.startswith("\r"):
            line = text[1:].rstrip()
            if line and line != self.last:
                self.stream.write(line + "\n")
                self.last = line
        elif text != "\n":  # the newline tqdm ends a bar with: each line has its own
            self.stream.write(text)

    def flush(self):
        getattr(self.stream, "flush", lambda: None)()


class _NoBar:
    """What :func:`open_task` returns for a progress that has no bar: it does nothing."""

    n = 0

    def update(self, n=1):
        pass

    def set_postfix_str(self, s="", refresh=True):
        pass

    def close(self):
        pass


class StageProgress:
    """One tqdm line on stderr for glpose's long work (module docstring).

    Parameters
    ----------
    quiet : bool
        Write nothing at all.
    stream : file-like, optional
        Where the line goes (default ``sys.stderr``).
    interval : float, optional
        Seconds between redraws; default :data:`TTY_INTERVAL` when ``stream`` is a terminal,
        else :data:`LOG_INTERVAL`.
    prefix : str
        Put before the optimiser's postfix (e.g. ``"frame 12: "``); may be set at any time.
    schedule : sequence of glpose.fitting.Stage or str, optional
        The schedule a single fit runs: the stage bar (opened by the callback when no
        :meth:`task` is open) then has :func:`stage_runs` as its total, so it shows an ETA.

    Examples
    --------
    >>> progress = StageProgress(quiet=True)
    >>> bar = progress.task(10, "frame", "track", initial=3)  # a resumed run: 3 done
    >>> progress("root location", 0, 0.5, 2.0, 10)  # the Fitter's callback: the postfix
    >>> bar.update()  # a frame done: 4/10
    >>> progress.close()
    """

    def __init__(self, quiet=False, stream=None, interval=None, prefix="", schedule=None):
        self.quiet, self.stream, self.prefix = bool(quiet), stream, prefix
        self.interval = interval
        self.total_stages = stage_runs(schedule) if schedule is not None else None
        self.bar = None  # the open tqdm bar
        self._task = False  # the open bar is a task's (not the callback's stage bar)
        self._unit = None  # (last iteration, stages) of the stage run now reported
        self._shown = 0.0  # perf_counter of the last redraw of the postfix

    def _file(self):
        return self.stream if self.stream is not None else sys.stderr

    def _isatty(self):
        isatty = getattr(self._file(), "isatty", None)
        return bool(isatty is not None and isatty())

    def _interval(self):
        if self.interval is not None:
            return float(self.interval)
        return TTY_INTERVAL if self._isatty() else LOG_INTERVAL

    def _open(self, total, unit, desc, initial):
        from tqdm import tqdm  # imported when the first bar opens: ``import glpose`` stays light

        self.close()
        interval = self._interval()
        out = self._file() if self._isatty() else _LogLines(self._file())
        # miniters=1: every update is shown once ``interval`` has passed (tqdm's dynamic
        # miniters would skip updates of slow work, and let its monitor thread redraw)
        self.bar = tqdm(total=total, initial=initial, unit=unit, desc=desc, file=out,
                        mininterval=interval, miniters=1, dynamic_ncols=True,
                        disable=self.quiet, leave=True)
        self._shown = time.perf_counter()
        return self.bar

    def task(self, total, unit="it", desc="", initial=0):
        """Open a bar over ``total`` units of known work (closing any open bar) and return it:
        the caller advances it with ``bar.update(n)``; tqdm shows the count, the rate and the
        ETA, and the optimiser callback's postfix rides on the same line.

        Parameters
        ----------
        total : int
            Units of work in all (frames, steps, ...), those already done included.
        unit : str
            The unit's name, as the rate shows it (``frame/s``).
        desc : str
            The bar's label (e.g. ``"track"``).
        initial : int
            Units already done (a resumed run): the bar starts there and the rate and ETA
            count only the work done from now on.

        Returns
        -------
        tqdm.tqdm
            A disabled bar when ``quiet`` (its ``update`` writes nothing).
        """
        self._open(int(total), unit, desc, int(initial))
        self._task = True
        return self.bar

    def __call__(self, stage, iteration, gbest, w, evaluations):
        """The optimiser's report after an iteration (:class:`glpose.fitting.Fitter`).

        Parameters
        ----------
        stage : str
            The stage run's label: one stage name, ``"a + b"`` for stages run in one batch or
            ``"N sub-chains"``.
        iteration : int
            Iterations of the stage run so far (it starts again at 0 or 1 with the next run).
        gbest : float
            Best cost so far (lower is better).
        w : float
            The inertia weight (eq. 10; CMA-ES: its step size).
        evaluations : int
            Fitness evaluations so far.
        """
        if self.quiet:
            return
        if self.bar is None:  # no task: a bar over the stage runs
            self._open(self.total_stages, "stage", "fit" if self.total_stages else "", 0)
            self._task = False
        if not self._task:
            self._count_stage(stage, iteration)
        self.bar.set_postfix_str(
            f"{self.prefix}{stage} it {iteration} gbest {gbest:+.4f} w {w:.3f} "
            f"evals {evaluations}", refresh=False)
        now, interval = time.perf_counter(), self.bar.mininterval
        # at most one redraw an interval, counting tqdm's own (its clock is time.time)
        if now - self._shown >= interval and time.time() - self.bar.last_print_t >= interval:
            self._shown = now
            self.bar.refresh()

    def _count_stage(self, stage, iteration):
        """Advance the stage bar when a new stage run starts: its iteration count goes back
        (runs in one batch step in lockstep, so within a run it only grows)."""
        if self._unit is None or iteration <= self._unit[0]:
            self._finish_unit()
            self._unit = (iteration, _stages_in(stage))
        else:
            self._unit = (iteration, self._unit[1])

    def _finish_unit(self):
        if self._unit is None or not self._unit[1]:
            return
        done = self.bar.n + self._unit[1]
        if self.bar.total is not None and done > self.bar.total:  # a poor fit's restarts, a polish
            self.bar.total = done
        self.bar.update(self._unit[1])
        self._unit = None

    def close(self):
        """Close the open bar (its final line stays on the stream); the next :meth:`task` or
        callback opens a new one."""
        if self.bar is not None:
            self._finish_unit()
            self.bar.close()
        self.bar, self._task, self._unit = None, False, None


def open_task(progress, total, unit="it", desc="", initial=0):
    """``progress.task(...)`` (:meth:`StageProgress.task`) where ``progress`` has it, else a
    bar that does nothing: library code that counts its work takes any progress callback
    (or None)."""
    task = getattr(progress, "task", None)
    if task is None:
        return _NoBar()
    return task(total, unit, desc, initial)
