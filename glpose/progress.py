"""A one-line progress display on stderr for long work (quiet with ``--quiet``)."""

import sys
import time


class StageProgress:
    """Prints ``stage | iteration | gbest | w | evaluations | elapsed`` on one updating line.

    Use as the ``progress`` callback of :class:`glpose.fitting.Fitter`. Updates at most every
    ``interval`` seconds; a stage change starts a new line so the history stays readable.
    """

    def __init__(self, quiet=False, stream=None, interval=0.2, prefix=""):
        self.quiet, self.stream = quiet, stream or sys.stderr
        self.interval, self.prefix = interval, prefix
        self.t0 = time.perf_counter()
        self.last, self.stage = 0.0, None

    def __call__(self, stage, iteration, gbest, w, evaluations):
        if self.quiet:
            return
        now = time.perf_counter()
        if stage != self.stage:
            if self.stage is not None:
                self.stream.write("\n")
            self.stage = stage
        elif now - self.last < self.interval:
            return
        self.last = now
        bar_len = 20
        filled = min(bar_len, int(bar_len * min(max((2.0 - w) / 1.9, 0.0), 1.0)))
        self.stream.write(
            f"\r{self.prefix}{stage:<17} [{'#' * filled}{'.' * (bar_len - filled)}]"
            f" it {iteration:4d}"
            f"  gbest {gbest:+.4f}  w {w:.3f}  evals {evaluations:6d}  {now - self.t0:6.1f}s")
        self.stream.flush()

    def close(self):
        if not self.quiet and self.stage is not None:
            self.stream.write("\n")
            self.stream.flush()
