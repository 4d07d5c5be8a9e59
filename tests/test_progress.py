"""The progress bar (glpose.progress): counts, rate and ETA on the stream, nothing when quiet,
a resumed start at its initial count, and the stage bar of a fit counted against the stage
runs a real Fitter makes (its optimiser calls, counted independently)."""

import dataclasses
import io
import re
import time

import numpy as np
import pytest

from glpose.progress import StageProgress, open_task, stage_runs

# tqdm's meter: "n/total [elapsed<remaining, rate unit/s" (remaining "?" before any rate)
METER = re.compile(r"(\d+)/(\d+) \[(\d\d:\d\d)<(\d\d:\d\d|\?), *([\d.]+|\?)(\w+)/s")


class Terminal(io.StringIO):
    def isatty(self):
        return True


def meters(text, unit):
    return [m for m in METER.finditer(text) if m.group(6) == unit]


def test_task_shows_count_rate_eta_and_the_optimiser_postfix():
    stream = io.StringIO()  # not a terminal: whole lines, no carriage returns
    progress = StageProgress(stream=stream, interval=0)
    bar = progress.task(10, "frame", "track")
    for k in range(4):
        progress.prefix = f"frame {k}: "
        for it in range(3):
            progress("root location", it, 0.5 - 0.1 * it, 1.2, 100 * (it + 1))
        time.sleep(0.01)
        bar.update()
    progress.close()
    text = stream.getvalue()
    assert "\r" not in text and text.endswith("\n")
    found = meters(text, "frame")
    assert found, text
    last = found[-1]
    assert (int(last.group(1)), int(last.group(2))) == (4, 10)  # the work done, of the total
    assert last.group(4) != "?" and float(last.group(5)) > 0  # an ETA and a rate
    # frames take >= 10 ms each: the rate cannot exceed 100 frames/s
    assert float(last.group(5)) <= 100.0
    final = text.strip().splitlines()[-1]
    assert final.startswith("track:") and " 40%" in final
    assert "frame 3: root location it 2 gbest +0.3000 w 1.200 evals 300" in final


def test_terminal_redraws_one_line_in_place():
    stream = Terminal()
    progress = StageProgress(stream=stream, interval=0)
    bar = progress.task(3, "step", "bench")
    for _ in range(3):
        bar.update()
    progress.close()
    text = stream.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")  # one line, redrawn with "\r"
    assert text.count("\r") >= 3
    assert meters(text, "step")[-1].group(1, 2) == ("3", "3")


def test_quiet_writes_nothing():
    stream = Terminal()
    progress = StageProgress(quiet=True, stream=stream, interval=0, schedule="combined")
    progress("root location", 0, 1.0, 2.0, 10)  # the stage bar stays shut too
    bar = progress.task(5, "frame", "track", initial=2)
    progress("root location", 1, 1.0, 2.0, 20)
    bar.update()
    progress.close()
    assert stream.getvalue() == ""


def test_a_resumed_task_starts_at_the_frames_done():
    stream = io.StringIO()
    progress = StageProgress(stream=stream, interval=0)
    bar = progress.task(10, "frame", "track", initial=7)
    first = meters(stream.getvalue(), "frame")
    assert [m.group(1, 2, 4) for m in first] == [("7", "10", "?")]  # no rate from old work
    time.sleep(0.02)
    bar.update()
    progress.close()
    last = meters(stream.getvalue(), "frame")[-1]
    assert last.group(1, 2) == ("8", "10")
    # the rate counts the one frame fitted now (>= 20 ms), not the 7 of the earlier run
    assert float(last.group(5)) <= 50.0


def test_open_task_of_a_plain_callback_does_nothing():
    bar = open_task(lambda *a: None, 10, "frame", "track")
    bar.update()
    bar.set_postfix_str("x")
    bar.close()
    assert open_task(None, 3).n == 0


def test_stage_runs_of_the_schedules():
    from glpose.fitting import FACING_TURNS, HIERARCHICAL, SCHEDULES

    # a mirror stage makes the stages up to the next decide stage run once per facing
    assert stage_runs("hierarchical") == 2 + 2 * (len(HIERARCHICAL) - 2)
    # combined: the second hypothesis is the facing scan, a torso compass per turn and the
    # hypothesis compass
    assert stage_runs("combined") == len(SCHEDULES["combined"]) + len(FACING_TURNS) + 1
    assert stage_runs("full") == 1
    assert stage_runs("paper-combined") == len(SCHEDULES["paper-combined"])  # no mirror


class FlatEvaluator:
    """Stands in for the GL evaluator: every pose covers the same pixels (no GPU)."""

    observed_pixels = np.array([1000.0, 1000.0])
    observed_masks = None

    def evaluate_transforms(self, T, groups=None):
        n = len(T)
        return np.full((n, 2), 800.0), np.full((n, 2), 600.0)


class CountingOptimiser:
    """The default PSO, counting the stage runs it is asked for (the oracle)."""

    def __init__(self):
        from glpose.optimisers import PSOOptimiser

        self.pso, self.calls = PSOOptimiser(), 0

    def __call__(self, *args, **kwargs):
        self.calls += 1
        return self.pso(*args, **kwargs)


@pytest.mark.parametrize("batched", [True, False])
def test_fit_stage_bar_counts_the_fitters_stage_runs(batched):
    from glpose.body import BodyModel
    from glpose.fitting import HIERARCHICAL, Fitter, default_start
    from glpose.skeleton import dof_bounds

    # the hierarchy with its beam of two facings, without the hull screens (no silhouettes);
    # the neck stage ends before the upper arms batched with it, so the label shrinks
    stages = tuple(dataclasses.replace(s, screen=0, preselect=0,
                                       n_changes=1 if s.name == "neck and head" else 3)
                   for s in HIERARCHICAL)
    model = BodyModel()
    bounds = dof_bounds(np.array([-0.2, -0.2, 0.8]), np.array([0.2, 0.2, 1.2]))
    stream = io.StringIO()
    progress = StageProgress(stream=stream, interval=0, schedule=stages)
    labels = []

    def spy(stage, *rest):
        labels.append(stage)
        progress(stage, *rest)

    optimiser = CountingOptimiser()
    fitter = Fitter(FlatEvaluator(), model, bounds, n_particles=4, progress=spy,
                    optimiser=optimiser)
    fitter.run_stages(stages, default_start(bounds), batched=batched)
    progress.close()
    assert optimiser.calls == stage_runs(stages) == 12
    if batched:
        assert "3 sub-chains" in labels and "left upper arm + right upper arm" in labels
    last = meters(stream.getvalue(), "stage")[-1]
    assert last.group(1, 2) == ("12", "12")
