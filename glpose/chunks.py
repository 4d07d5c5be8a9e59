"""One long sequence tracked as chunks in parallel, stitched where neighbours agree.

``glpose track --chunks N`` (:func:`track_chunked`). The selected frames are split into ``N``
contiguous chunks of about equal length; each chunk but the first also takes the ``overlap``
frames before its own, so that neighbours share frames. Every chunk is a trial of
:func:`glpose.batch.run_batch` (processes or Ray, one GL context each, retried when a worker
dies, resumed when interrupted) tracked into ``OUT/.chunks/chunk_NNN/`` with
:func:`glpose.sequence.track_sequence`, so each starts with a full fit of its first frame.

Stitching: on each pair of neighbours' shared frames the two tracks are compared by the
mean distance of their joints (mm, the *agreement*), and the sequence switches from the
earlier chunk to the later one after the shared frame where they agree best. The outputs are
those of ``glpose track`` from the stitched rows (each row records its ``chunk``), except the
overlay videos and sheet, plus ``chunks.json``: every chunk's frames, status and seconds and
every boundary's shared frames, agreement per shared frame and switch frame. The chunk
folders are removed once the outputs are written; an interrupted run keeps them, and the
same command with ``--resume`` skips finished chunks and continues the partial ones.
"""

import dataclasses
import logging
import os
import shutil
from pathlib import Path

import numpy as np

from .body import BodyModel
from .calibration import load_rig_checked, world_up
from .config import CONFIG_FILE, config_text
from .errors import InputError
from .fileio import json_text, refuse_existing, write_text_atomic
from .pipeline import MaskPreparation, check_fit_options, load_ignore_masks
from .sequence import (
    RESULTS,
    SHAPE_FILE,
    FrameSource,
    _check_out,
    _staged,
    _write_outputs,
    estimate_shape,
    frame_rate,
    planned_outputs,
)
from .shape import SubjectShape

log = logging.getLogger("glpose")

CHUNKS_FOLDER = ".chunks"  # the chunks' own track folders, inside the output folder
CHUNKS_REPORT = "chunks.json"
OVERLAP = 5  # frames each chunk shares with the one before it


def split_frames(indices, chunks, overlap=OVERLAP):
    """The frame lists of ``chunks`` contiguous chunks of ``indices``: about equal cores, each
    after the first also taking the ``overlap`` frames before its core.

    Raises
    ------
    InputError
        For fewer than one chunk, an overlap below one, or chunks with no frame of their own
        beyond the shared ones.
    """
    chunks, overlap = int(chunks), int(overlap)
    if chunks < 1:
        raise InputError(f"--chunks must be at least 1, got {chunks}")
    if overlap < 1:
        raise InputError(f"--overlap must be at least 1 frame (the chunks are stitched on "
                         f"shared frames), got {overlap}")
    n = len(indices)
    if n < chunks * (overlap + 1):
        raise InputError(f"{n} selected frames are too few for {chunks} chunks sharing "
                         f"{overlap} frame(s) each: at least {chunks * (overlap + 1)} needed")
    edges = np.linspace(0, n, chunks + 1).round().astype(int)
    return [list(indices[max(edges[c] - (overlap if c else 0), 0): edges[c + 1]])
            for c in range(chunks)]


def agreement_mm(row_a, row_b):
    """Mean distance (mm) of the joints of two result rows of one frame."""
    a = np.array(list(row_a["joints"].values()), float)
    b = np.array(list(row_b["joints"].values()), float)
    return float(1000.0 * np.linalg.norm(a - b, axis=1).mean())


def stitch(chunk_rows):
    """The stitched rows of every chunk's rows (lists in frame order), and one record per
    boundary: ``shared_frames``, ``agreement_mm`` per shared frame and ``switch_frame``, the
    shared frame of best agreement after which the later chunk takes over."""
    rows, boundaries = [dict(r, chunk=0) for r in chunk_rows[0]], []
    for c, later in enumerate(chunk_rows[1:], 1):
        earlier = {r["frame"]: r for r in rows}
        shared = [r["frame"] for r in later if r["frame"] in earlier]
        if not shared:
            raise ValueError(f"chunk {c} shares no frame with the chunk before it")
        agree = [agreement_mm(earlier[f], r) for f, r in zip(shared, later)]
        switch = shared[int(np.argmin(agree))]
        rows = [r for r in rows if r["frame"] <= switch]
        rows += [dict(r, chunk=c) for r in later if r["frame"] > switch]
        boundaries.append({"chunks": [c - 1, c], "shared_frames": shared,
                           "agreement_mm": agree, "switch_frame": switch,
                           "agreement_at_switch_mm": float(min(agree))})
    return rows, boundaries


def track_chunked(settings, out, chunks, overlap=OVERLAP, workers=None, engine="local",
                  address=None, overwrite=False, resume=False, progress=None, config=None):
    """Track ``settings`` into ``out`` as ``chunks`` chunks in parallel (module docstring).

    Parameters
    ----------
    settings : glpose.sequence.TrackSettings
        As for :func:`glpose.sequence.track_sequence`; ``save_masks`` cannot apply (shared
        frames would be saved twice) and is an error. ``fit_shape`` estimates the shape once,
        before the chunks, and every chunk tracks with it.
    out : str or os.PathLike
    chunks, overlap : int
        Chunks, and frames each shares with the one before it (:func:`split_frames`).
    workers, engine, address
        As for :func:`glpose.batch.run_batch` (default workers: the cores, at most
        ``chunks``).
    overwrite, resume, progress, config
        As for :func:`glpose.sequence.track_sequence`.

    Returns
    -------
    rows : list of dict
        The stitched result rows, in frame order.
    written : list of str
        The files written.
    report : dict
        What ``chunks.json`` holds.
    """
    from .batch import _kept_rows, failed, run_batch
    from .trials import Trial

    out = Path(out)
    _check_out(out)
    check_fit_options(settings)
    if settings.save_masks:
        raise InputError("--save-masks cannot apply with --chunks (the chunks' shared frames "
                         "would be saved twice); save the masks with a plain glpose track run")
    rig = load_rig_checked(settings.calib, settings.units, settings.size)
    up = world_up(settings.up, rig)
    ignore = load_ignore_masks(settings.ignore_masks, rig)
    source = FrameSource(settings, rig)
    source.close()
    parts = split_frames(source.indices, chunks, overlap)
    fps = frame_rate(settings, source)
    folder = out / CHUNKS_FOLDER
    leftover = os.path.lexists(folder)
    if leftover and not resume and not overwrite:
        raise FileExistsError(f"{folder}: an interrupted chunked run is here; pass --resume to "
                              "continue it, or --overwrite to start again")
    final = dataclasses.replace(settings, no_overlay=True)
    planned = planned_outputs(out, final, rig, len(source.indices), source.has_images)
    planned += [out / CHUNKS_REPORT] + ([out / CONFIG_FILE] if config else [])
    reuse_shape = settings.fit_shape and leftover and resume and (out / SHAPE_FILE).is_file()
    refuse_existing([p for p in planned if not (reuse_shape and p.name == SHAPE_FILE)],
                    overwrite)
    if leftover and not resume:  # overwrite: start again
        shutil.rmtree(folder)
    shape_path = settings.shape
    if settings.fit_shape:
        if not reuse_shape:
            start = SubjectShape.load(settings.shape) if settings.shape else SubjectShape()
            fit = estimate_shape(settings, rig, up, start, source.indices, progress, ignore)
            os.makedirs(out, exist_ok=True)
            fit.shape.save(out / SHAPE_FILE, overwrite=overwrite)
        shape_path = str((out / SHAPE_FILE).resolve())
    each = dataclasses.replace(settings, no_overlay=True, fit_shape=0, shape=shape_path,
                               smooth=0.0, meshes=None, fps=fps)
    trials = [Trial(f"chunk_{c:03d}", dataclasses.replace(each, frames=frames))
              for c, frames in enumerate(parts)]
    if workers is None and not (engine == "ray" and address):
        workers = min(len(parts), len(os.sched_getaffinity(0)))
    os.makedirs(out, exist_ok=True)
    records, _ = run_batch(trials, folder, workers=workers, engine=engine, address=address,
                           overwrite=overwrite, progress=progress)
    bad = failed(records)
    if bad:
        raise InputError(f"chunk {bad[0]['name']} failed: {bad[0]['error']} (the finished "
                         "chunks are kept; fix the cause and run again with --resume)", folder)
    chunk_rows = [_kept_rows(folder / t.name) for t in trials]  # each one's results.jsonl
    rows, boundaries = stitch(chunk_rows)
    report = {"chunks": [{"name": t.name, "frames": [p[0], p[-1]], "n_frames": len(p),
                          "status": r["status"], "seconds": r["seconds"]}
                         for t, p, r in zip(trials, parts, records)],
              "overlap": int(overlap), "boundaries": boundaries}
    model = BodyModel(SubjectShape.load(shape_path) if shape_path else SubjectShape(), up=up,
                      max_level=settings.level, body=settings.body)
    pinhole = MaskPreparation(rig, up).rig
    with _staged(out, overwrite) as stage:
        text = "".join(json_text(r, out / RESULTS) + "\n" for r in rows)
        write_text_atomic(stage / RESULTS, text)
        _write_outputs(stage, settings, model, up, rows, [], fps, pinhole, out.name)
        write_text_atomic(stage / CHUNKS_REPORT, json_text(report, out / CHUNKS_REPORT) + "\n")
        if config:
            write_text_atomic(stage / CONFIG_FILE, config_text("track", config))
    shutil.rmtree(folder, ignore_errors=True)
    written = stage.committed + ([str(out / SHAPE_FILE)] if settings.fit_shape else [])
    for b in boundaries:
        log.info("chunks %d/%d: switched after frame %d, where they agree within %.1f mm",
                 *b["chunks"], b["switch_frame"], b["agreement_at_switch_mm"])
    return rows, written, report
