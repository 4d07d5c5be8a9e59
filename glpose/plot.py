"""Small OpenCV line plots (no plotting dependency): convergence of fits."""

import cv2
import numpy as np

COLOURS = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207),
           (0, 0, 128), (128, 128, 0), (0, 128, 128), (128, 0, 0), (90, 90, 200), (0, 0, 0)]
LEGEND_WIDTH = 190  # pixels right of the plot area per column of stage names
LEGEND_PITCH = 15  # pixels per stage name


def legend_rows(height, top=30):
    """Stage names that fit in one legend column of a panel ``height`` pixels high."""
    return max(1, (height - top - 5) // LEGEND_PITCH)


def legend_columns(n_names, height):
    """Legend columns that ``n_names`` stage names need beside a panel ``height`` px high."""
    return -(-n_names // legend_rows(height))


def _panel(series, title, size, log=False):
    w, h = size
    img = np.full((h, w, 3), 255, np.uint8)
    rows, columns = legend_rows(h), legend_columns(len(series), h)
    left, right, top, bottom = 70, 15 + LEGEND_WIDTH * columns, 30, 35
    xs = np.concatenate([s[1] for s in series])
    ys = np.concatenate([s[2] for s in series])
    ys = ys[np.isfinite(ys)]
    if log:
        ys = np.log10(np.maximum(ys, 1e-12))
    x0, x1 = float(xs.min()), float(max(xs.max(), xs.min() + 1))
    y0, y1 = (float(ys.min()), float(ys.max())) if len(ys) else (0.0, 1.0)
    if y1 - y0 < 1e-12:
        y0, y1 = y0 - 0.5, y1 + 0.5
    px = lambda x: int(left + (x - x0) / (x1 - x0) * (w - left - right))  # noqa: E731
    py = lambda y: int(h - bottom - (y - y0) / (y1 - y0) * (h - top - bottom))  # noqa: E731
    cv2.rectangle(img, (left, top), (w - right, h - bottom), (0, 0, 0), 1)
    for k in range(5):
        yv = y0 + (y1 - y0) * k / 4
        label = f"{10 ** yv:.3g}" if log else f"{yv:.3g}"
        cv2.putText(img, label, (4, py(yv) + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1)
        xv = x0 + (x1 - x0) * k / 4
        cv2.putText(img, f"{xv:.0f}", (px(xv) - 10, h - bottom + 16), cv2.FONT_HERSHEY_SIMPLEX,
                    0.4, (0, 0, 0), 1)
    cv2.putText(img, title, (left, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (0, 0, 0), 1)
    cv2.putText(img, "iteration", ((left + w - right) // 2 - 30, h - 6),
                cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    for i, (label, x, y) in enumerate(series):
        colour = COLOURS[i % len(COLOURS)][::-1]
        y = np.log10(np.maximum(y, 1e-12)) if log else np.asarray(y, float)
        ok = np.isfinite(y)
        pts = np.array([[px(a), py(b)] for a, b in zip(np.asarray(x)[ok], y[ok])], np.int32)
        if len(pts) > 1:
            cv2.polylines(img, [pts], False, colour, 2, cv2.LINE_AA)
        column, row = divmod(i, rows)
        at = (w - LEGEND_WIDTH * (columns - column), top + 12 + LEGEND_PITCH * row)
        cv2.putText(img, label, at, cv2.FONT_HERSHEY_SIMPLEX, 0.42, colour, 1, cv2.LINE_AA)
    return img


def convergence_plot(stage_results, size=(1090, 320)):
    """Image (h, w, 3) BGR uint8: gbest (top) and inertia w (bottom) per iteration, one
    curve per stage, stages laid end to end along the iteration axis. The stage names go in
    as many legend columns beside the curves as they need; each column beyond the first
    widens the image by :data:`LEGEND_WIDTH`.

    Parameters
    ----------
    stage_results : list of glpose.pso.PSOResult
    """
    extra = max(legend_columns(len(stage_results), size[1]) - 1, 0)
    size = (size[0] + LEGEND_WIDTH * extra, size[1])
    series_g, series_w, offset = [], [], 0
    for r in stage_results:
        x = offset + np.arange(len(r.gbest_trace))
        series_g.append((r.stage, x, r.gbest_trace))
        series_w.append((r.stage, x, r.w_trace))
        offset += len(r.gbest_trace)
    return np.vstack([_panel(series_g, "gbest (cost, lower is better)", size),
                      _panel(series_w, "inertia weight w (eq. 10)", size, log=True)])
