"""The matplotlib plots (glpose.plot): their size, and the data drawn where matplotlib's own
transforms put the data points (the oracle: ``Axes.transData``, not glpose's arithmetic)."""

from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("matplotlib")


def colour_near(image, xy, rgb, radius=2, tolerance=40):
    """Whether a pixel within ``radius`` of the display point ``xy`` (matplotlib: pixels from
    the bottom left) has the colour ``rgb`` (0..1) in the BGR ``image``."""
    h = image.shape[0]
    col, row = int(round(xy[0])), int(round(h - xy[1]))
    patch = image[max(row - radius, 0) : row + radius + 1,
                  max(col - radius, 0) : col + radius + 1].astype(int)
    target = np.array(rgb[::-1]) * 255.0
    return bool((np.abs(patch - target).max(axis=-1) <= tolerance).any())


def line_rgb(line):
    from matplotlib.colors import to_rgb

    return to_rgb(line.get_color())


def runs(n=3, length=30):
    return [SimpleNamespace(stage=f"stage {i}",
                            gbest_trace=np.r_[np.inf, np.linspace(2.0, 1.0, length - 1)] - 0.2 * i,
                            w_trace=np.geomspace(2.0, 0.05 + 0.02 * i, length))
            for i in range(n)]


def test_convergence_plot_draws_each_stage_where_the_transforms_say():
    from glpose.plot import convergence_figure, convergence_plot, figure_image

    stages = runs()
    image = convergence_plot(stages)
    assert image.shape == (640, 1090, 3) and image.dtype == np.uint8
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50  # not blank
    fig = convergence_figure(stages)
    image = figure_image(fig)
    gbest_axes, w_axes = fig.axes
    assert w_axes.get_yscale() == "log" and gbest_axes.get_yscale() == "linear"
    offset = 0
    for i, run in enumerate(stages):
        rgb = line_rgb(gbest_axes.lines[i])
        assert rgb != line_rgb(gbest_axes.lines[(i + 1) % len(stages)])
        for j in (5, 15, 25):  # the stage's own iterations, laid after the earlier stages'
            x = offset + j
            at = gbest_axes.transData.transform((x, run.gbest_trace[j]))
            assert colour_near(image, at, rgb), (run.stage, j)
            at = w_axes.transData.transform((x, run.w_trace[j]))
            assert colour_near(image, at, rgb), (run.stage, j, "w")
            # and not where the other stages' values are at that iteration
            other = stages[(i + 1) % len(stages)]
            away = gbest_axes.transData.transform((x, other.gbest_trace[j]))
            assert not colour_near(image, away, rgb, radius=1)
        offset += len(run.gbest_trace)


def test_convergence_plot_refuses_no_stages():
    from glpose.plot import convergence_plot

    with pytest.raises(ValueError, match="at least one stage"):
        convergence_plot([])


def quality_rows(n=50):
    rows = []
    for k in range(n):
        score = 0.9 - 0.4 * (k == 20) - 0.3 * (k == 40)
        rows.append({"frame": 2 * k, "time_s": 2 * k / 25.0, "reinitialised": k == 21,
                     "quality": {"score": score, "worst_camera_iou": score - 0.1,
                                 "poor": k == 20, "doubtful": k == 40}})
    rows[30]["quality"] = None  # a row without its figure is a gap, not an error
    return rows


def test_quality_plot_draws_mean_and_worst_iou_and_the_poor_frames():
    from glpose.plot import figure_image, quality_figure, quality_plot

    rows = quality_rows()
    image = quality_plot(rows, size=(900, 300))
    assert image.shape == (300, 900, 3) and image.dtype == np.uint8
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50
    fig = quality_figure(rows)
    image = figure_image(fig)
    (ax,) = fig.axes
    mean_line, worst_line = ax.lines[:2]
    poor = next(line for line in ax.lines if line.get_marker() == "x")
    for k in (5, 20, 45):
        row = rows[k]
        at = ax.transData.transform((row["time_s"], row["quality"]["score"]))
        assert colour_near(image, at, line_rgb(mean_line)) or k == 20, k
        at = ax.transData.transform((row["time_s"], row["quality"]["worst_camera_iou"]))
        assert colour_near(image, at, line_rgb(worst_line)), k
    at = ax.transData.transform((rows[20]["time_s"], rows[20]["quality"]["score"]))
    assert colour_near(image, at, line_rgb(poor))  # the poor frame's cross
    at = ax.transData.transform((rows[5]["time_s"], rows[5]["quality"]["score"]))
    assert not colour_near(image, at, line_rgb(poor))  # only there
    assert "1 of 50" in poor.get_label()
    doubtful = next(line for line in ax.lines if line.get_marker() == "o")
    at = ax.transData.transform((rows[40]["time_s"], rows[40]["quality"]["score"]))
    assert colour_near(image, at, line_rgb(doubtful), radius=6)  # the doubtful frame's ring
    assert "1 of 50" in doubtful.get_label()
