"""Plots of fits and tracks: the convergence of a fit's stages (``glpose fit --dump``, demo)
and the fit quality of a tracked sequence over time.

Drawn with matplotlib's object API on an Agg canvas (``Figure`` + ``FigureCanvasAgg``: no
pyplot state, no display, safe in threads and batch jobs) and returned as OpenCV-style BGR
uint8 images of an exact pixel size. matplotlib is imported by the plotting functions, not by
``import glpose.plot``: it costs about a second and only the runs that draw a plot pay it.
"""

import numpy as np

# matplotlib's "tab10" then darker ones, RGB 0-255: one per stage, cycling
COLOURS = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207),
           (0, 0, 128), (128, 128, 0), (0, 128, 128), (128, 0, 0), (90, 90, 200), (0, 0, 0)]
DPI = 100  # pixels per inch of the figures: sizes are given in pixels, fonts in points
FONT_PT = 8  # points: tick labels and legend names (11 px at DPI)
LEGEND_WIDTH = 190  # pixels right of the plot area per column of stage names
LEGEND_PITCH = 15  # pixels per stage name
MARGINS = (70, 15, 30, 35)  # pixels left, right (beyond the legend), top, bottom of a panel


def legend_rows(height, top=MARGINS[2]):
    """Stage names that fit in one legend column of a panel ``height`` pixels high."""
    return max(1, (height - top - 5) // LEGEND_PITCH)


def legend_columns(n_names, height):
    """Legend columns that ``n_names`` stage names need beside a panel ``height`` px high."""
    return -(-n_names // legend_rows(height))


def _figure(width, height):
    """An empty matplotlib Figure of ``width`` x ``height`` pixels on its own Agg canvas."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width / DPI, height / DPI), dpi=DPI, facecolor="white")
    FigureCanvasAgg(fig)
    return fig


def _panel_axes(fig, index, panel_height, right):
    """Axes of panel ``index`` (0 = top) of a figure of stacked panels ``panel_height`` px
    high, with the :data:`MARGINS` and ``right`` pixels free on the right."""
    width, height = fig.canvas.get_width_height()
    left, _, top, bottom = MARGINS
    y0 = height - (index + 1) * panel_height + bottom
    ax = fig.add_axes((left / width, y0 / height, (width - left - right) / width,
                       (panel_height - top - bottom) / height))
    ax.tick_params(labelsize=FONT_PT)
    ax.grid(True, color="0.9", linewidth=0.8)
    ax.set_axisbelow(True)
    return ax


def figure_image(fig):
    """Render ``fig`` on its Agg canvas: (h, w, 3) uint8 BGR, h and w the figure's pixels."""
    fig.canvas.draw()
    rgba = np.asarray(fig.canvas.buffer_rgba())
    return np.ascontiguousarray(rgba[..., 2::-1])


def _colour(i):
    return tuple(c / 255.0 for c in COLOURS[i % len(COLOURS)])


def convergence_figure(stage_results, size=(1090, 320)):
    """The matplotlib Figure of :func:`convergence_plot` (for tests and notebooks): axes 0
    the gbest panel, axes 1 the inertia panel, one line per stage in each, in stage order."""
    if not stage_results:
        raise ValueError("a convergence plot needs at least one stage result")
    width, panel = size
    columns = legend_columns(len(stage_results), panel)
    width += LEGEND_WIDTH * (columns - 1)
    right = MARGINS[1] + LEGEND_WIDTH * columns
    fig = _figure(width, 2 * panel)
    axes = [_panel_axes(fig, k, panel, right) for k in range(2)]
    offset = 0
    for i, r in enumerate(stage_results):
        gbest = np.asarray(r.gbest_trace, np.float64)
        w = np.asarray(r.w_trace, np.float64)
        gbest = np.where(np.isfinite(gbest), gbest, np.nan)  # the first swarm costs may be inf
        w = np.where(np.isfinite(w) & (w > 0), w, np.nan)  # log scale
        axes[0].plot(offset + np.arange(len(gbest)), gbest, color=_colour(i), linewidth=1.5)
        axes[1].plot(offset + np.arange(len(w)), w, color=_colour(i), linewidth=1.5)
        offset += len(gbest)
    axes[1].set_yscale("log")
    for ax, title in zip(axes, ("gbest (cost, lower is better)", "inertia weight w (eq. 10)")):
        ax.set_title(title, loc="left", fontsize=FONT_PT + 2)
        ax.set_xlabel("iteration", fontsize=FONT_PT + 1, labelpad=1)
        ax.set_xlim(0, max(offset - 1, 1))
    _stage_legend(fig, [r.stage for r in stage_results], panel, columns)
    return fig


def _stage_legend(fig, names, panel, columns):
    """Stage names in ``columns`` columns of :data:`LEGEND_WIDTH` px right of the top panel,
    each after a stroke of its line's colour."""
    from matplotlib.lines import Line2D

    width, height = fig.canvas.get_width_height()
    rows = legend_rows(panel)
    for i, name in enumerate(names):
        column, row = divmod(i, rows)
        x = width - LEGEND_WIDTH * (columns - column)
        y = height - (MARGINS[2] + 12 + LEGEND_PITCH * row)  # baseline, pixels from the bottom
        fig.add_artist(Line2D([x / width, (x + 14) / width], [(y + 4) / height] * 2,
                              color=_colour(i), linewidth=2))
        fig.text((x + 18) / width, y / height, name, color=_colour(i), fontsize=FONT_PT,
                 va="baseline")


def convergence_plot(stage_results, size=(1090, 320)):
    """Image (h, w, 3) BGR uint8: gbest (top, linear) and inertia w (bottom, log scale) per
    iteration, one curve per stage, stages laid end to end along the iteration axis. The
    stage names go in as many legend columns beside the curves as they need; each column
    beyond the first widens the image by :data:`LEGEND_WIDTH`.

    Parameters
    ----------
    stage_results : list of glpose.pso.PSOResult
        Each with ``stage`` (its name), ``gbest_trace`` and ``w_trace`` (per iteration).
    size : (int, int)
        Width and height of each panel in pixels (with one legend column); the image is
        ``2 * size[1]`` pixels high.
    """
    return figure_image(convergence_figure(stage_results, size))


def _quality_series(rows):
    """Time (s), mean IoU, worst-camera IoU, poor, doubtful and reinitialised flags (F,) of
    result rows (frame index where a row has no ``time_s``; NaN IoUs where it has no
    ``quality``)."""
    t, mean, worst, poor, doubtful, reinit = [], [], [], [], [], []
    for k, row in enumerate(rows):
        t.append(float(row.get("time_s", row.get("frame", k))))
        quality = row.get("quality") or {}
        mean.append(float(quality.get("score", np.nan)))
        worst.append(float(quality.get("worst_camera_iou", np.nan)))
        poor.append(bool(quality.get("poor", False)))
        doubtful.append(bool(quality.get("doubtful", False)))
        reinit.append(bool(row.get("reinitialised", False)))
    return (np.array(t), np.array(mean), np.array(worst), np.array(poor, bool),
            np.array(doubtful, bool), np.array(reinit, bool))


def quality_figure(rows, size=(1090, 320)):
    """The matplotlib Figure of :func:`quality_plot` (for tests and notebooks): one axes whose
    lines are the mean IoU, the worst camera's IoU, then the two "poor" thresholds."""
    from .fitness import POOR_CAMERA_IOU, POOR_MEAN_IOU

    if not rows:
        raise ValueError("a quality plot needs at least one result row")
    t, mean, worst, poor, doubtful, reinit = _quality_series(rows)
    fig = _figure(*size)
    ax = _panel_axes(fig, 0, size[1], MARGINS[1] + LEGEND_WIDTH)
    ax.plot(t, mean, color=_colour(0), linewidth=1.5, marker="." if len(t) < 60 else None,
            label="mean IoU (cameras)")
    ax.plot(t, worst, color=_colour(1), linewidth=1.2, label="worst camera IoU")
    ax.axhline(POOR_MEAN_IOU, color=_colour(0), linewidth=0.8, linestyle="--",
               label=f"poor below {POOR_MEAN_IOU:g} (mean)")
    ax.axhline(POOR_CAMERA_IOU, color=_colour(1), linewidth=0.8, linestyle="--",
               label=f"poor below {POOR_CAMERA_IOU:g} (camera)")
    if poor.any():
        ax.plot(t[poor], np.where(np.isfinite(mean[poor]), mean[poor], 0.0), "x",
                color=_colour(3), markersize=6, markeredgewidth=1.5,
                label=f"poor fit ({poor.sum()} of {len(t)} frames)")
    if doubtful.any():
        ax.plot(t[doubtful], mean[doubtful], "o", color=_colour(2), markersize=5,
                fillstyle="none", label=f"doubtful fit ({doubtful.sum()} of {len(t)} frames)")
    if reinit.any():
        ax.plot(t[reinit], np.full(reinit.sum(), 0.02), "^", color="0.4", markersize=5,
                label=f"re-fitted from scratch ({reinit.sum()})")
    ax.set_ylim(0.0, 1.0)
    span = float(t.max() - t.min()) if len(t) > 1 else 1.0
    ax.set_xlim(float(t.min()) - 0.01 * span, float(t.max()) + 0.01 * span)
    ax.set_title("fit quality per frame (no ground truth: silhouette IoU)", loc="left",
                 fontsize=FONT_PT + 2)
    ax.set_xlabel("time (s)", fontsize=FONT_PT + 1, labelpad=1)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=FONT_PT, frameon=False,
              borderaxespad=0.0)
    return fig


def quality_plot(rows, size=(1090, 320)):
    """Image (h, w, 3) BGR uint8 of a tracked sequence's fit quality over time: per frame the
    mean IoU over the cameras and the worst camera's IoU (:func:`glpose.fitness.
    quality_report`), their "poor" thresholds, the frames flagged poor or doubtful (a doubt
    comes from the outlines' distance or a residual piece, not from these IoUs) and those
    re-fitted from scratch.

    Parameters
    ----------
    rows : sequence of dict
        Result rows as ``results.jsonl`` holds them (:func:`glpose.pipeline.result_dict`
        plus ``frame``, ``time_s`` in seconds and ``reinitialised``); their ``quality`` gives
        ``score``, ``worst_camera_iou``, ``poor`` and ``doubtful``.
    size : (int, int)
        Width and height in pixels.
    """
    return figure_image(quality_figure(rows, size))
