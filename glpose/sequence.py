"""Tracking a sequence into an output folder: the pipeline behind ``glpose track``.

:func:`track_sequence` fits every selected frame (:class:`glpose.tracking.Tracker`) and writes
the outputs into one folder. How it keeps a user's files safe:

* **Every check before any work.** Options, inputs (calibration, shape, frame sources, clean
  plates) and every output path (results, the motion files of :data:`MOTION_FILES`, smoothed
  poses, the configuration, overlay videos and sheet, meshes, saved masks) are checked before
  the first frame is fitted; an existing output is refused unless ``overwrite``.
* **Finished frames survive an interruption.** Each fitted frame is appended to
  ``results.jsonl.part`` (flushed and synced) as soon as it is done. The file is created
  exclusively and opened without following links. Its first line records the settings that
  decide the results (:func:`result_settings`); the next lines are the result rows that
  ``results.jsonl`` will hold.
* **Resume.** With ``resume``, the run continues after the last complete line of the
  ``.part`` file, once its recorded settings match this run's. The tracker is restored from the
  rows (:meth:`glpose.tracking.Tracker.restore`) and the frames already done are decoded again
  only to rebuild the overlay videos (and, for ``mog2``, the background model). The results are
  the same as those of a run that was never interrupted. A leftover ``.part`` without
  ``resume`` is refused, or with ``overwrite`` deleted and started again; it is never
  truncated behind the user's back. A run that stops before its first frame is finished
  removes its ``.part`` (there is nothing to resume).
* **Atomic outputs.** Videos are written under hidden temporary names and renamed when the run
  ends; the other final files are made in a hidden staging folder inside the output folder
  and renamed into place only once all of them are made (:class:`_staged`), so an
  interruption while they are written leaves none under a final name and ``resume`` finishes
  the run. An interrupted or failed
  run removes its temporary files and leaves no half-written output under a final name.
"""

import contextlib
import dataclasses
import hashlib
import json
import logging
import os
import queue
import shutil
import stat
import tempfile
import threading
from pathlib import Path

import cv2
import numpy as np

from . import __version__
from .body import DEFAULT_LEVEL, LEG_PARTS, PARTS, BodyModel
from .calibration import load_rig_checked, world_up
from .config import CONFIG_FILE, config_text
from .errors import InputError
from .evaluator import Evaluator
from .export import (
    export_rotation,
    write_bvh,
    write_c3d,
    write_joints_csv,
    write_mesh_sequence,
    write_trc,
)
from .fileio import (
    check_writable,
    commit,
    discard,
    json_text,
    refuse_existing,
    temporary_path,
    write_json,
    write_png,
    write_text_atomic,
)
from .fitness import quality_warning
from .gltf import write_motion_glb
from .keypoints import KEYPOINT_WEIGHT, Keypoints, KeypointSource, keypoint_report
from .overlap import contact_sheet, outline_image
from .pipeline import (
    FitOptions,
    MaskPreparation,
    check_fit_options,
    ignore_mask_files,
    keypoint_root_bounds,
    load_ignore_masks,
    result_dict,
    search_bounds,
)
from .plot import quality_plot
from .segment import (
    Segmenter,
    load_mask_sequence,
    mask_path,
    mask_sequence_indices,
    save_masks,
    silhouette_problem,
)
from .shape import SubjectShape
from .shapefit import ROUNDS, ShapeEstimator
from .skeleton import N_DOF, SEATED, SKELETONS, Pose
from .tracking import SMOOTH_ORDER, Tracker, smooth_poses
from .video import MultiCameraFrames, layout_paths
from .viewer import viewer_cameras, write_viewer

log = logging.getLogger("glpose")

RESULTS = "results.jsonl"
PART = RESULTS + ".part"
PART_HEADER = "glpose_track"  # key of the .part file's first line
SHEET_ROWS = 4  # about this many frames (plus the first and last) go on the overlay sheet
DEFAULT_FPS = 25.0  # frames per second assumed for image folders and masks without --fps
SHAPE_FILE = "shape.json"  # the shape track --fit-shape estimated (and a resumed run reuses)
MAX_SHAPE_FRAMES = 12  # frames a shape estimate may use: each keeps an evaluator and its fits
CHECK_FRAMES = 5  # frames the calibration check carves by default
WARNED_FRAMES = 3  # frames whose quality warning track prints; the rest are counted at the end
MOTION_FILES = ("motion.bvh", "motion.trc", "motion.c3d", "joints.csv", "motion.glb",
                "viewer.html", "quality.png")  # _write_outputs


@dataclasses.dataclass(kw_only=True)
class TrackSettings(FitOptions):
    """What ``glpose track`` does, as plain values (the command line's options): the shared
    :class:`~glpose.pipeline.FitOptions` and what follows.

    Frames come from exactly one of ``masks`` (a folder laid out as
    :func:`glpose.segment.save_masks` writes it), ``videos`` (``{camera: video or image
    folder}``) or ``video_dir`` (a rig folder, :mod:`glpose.video`). Lengths are metres,
    ``up`` a world direction, ``fps`` the frame rate of image folders and mask sequences
    (videos record their own; :func:`frame_rate`).
    """

    masks: str = None
    videos: dict = None
    video_dir: str = None
    segment: str = "background"
    backdrop: str = "blue"
    background: dict = None
    frames: str = None
    no_crop: bool = False
    save_masks: str = None
    smooth: float = 0.0  # low-pass cutoff of the motion outputs, Hz (0: raw poses)
    fps: float = None
    meshes: str = None
    no_overlay: bool = False
    fit_shape: int = 0  # estimate the subject's shape on this many frames first (0: no)
    shape_rounds: int = ROUNDS
    export_up: str = "y"  # up axis of the motion files (glpose.export.export_rotation)
    keypoints: str = None  # a folder of 2-D keypoint files (glpose.keypoints), or None
    keypoint_weight: float = KEYPOINT_WEIGHT  # their term's weight beside the silhouettes


# Settings a resumed run must share with the interrupted one: those that decide the fitted
# poses, and save_masks (the finished frames' masks were saved, or not, by that run).
RESULT_SETTINGS = ("calib", "masks", "videos", "video_dir", "units", "size", "up", "segment",
                   "backdrop", "background", "frames", "no_crop", "shape", "body", "method",
                   "fitness", "ignore_masks",
                   "particles", "seed", "scale", "level", "save_masks", "fit_shape",
                   "shape_rounds", "fps", "keypoints", "keypoint_weight")


def result_settings(settings, rig=None, shape=None, files=()):
    """What a ``.part`` file records of its run, as JSON values: the settings of
    :data:`RESULT_SETTINGS` (paths absolute), the glpose version, and a digest of the inputs
    as read (the rig's cameras, the subject shape, and the size and modification time of
    every frame source file), so that a changed input at the same path is noticed."""
    out = {"glpose_version": __version__}
    for key in RESULT_SETTINGS:
        value = getattr(settings, key)
        if key in ("calib", "masks", "video_dir", "shape", "save_masks", "ignore_masks") \
                and value is not None:
            value = os.path.abspath(value)
        elif isinstance(value, dict):
            value = {k: os.path.abspath(v) for k, v in sorted(value.items())}
        elif isinstance(value, tuple):
            value = list(value)
        out[key] = value
    digest = hashlib.sha256()
    for cam in rig or ():
        digest.update(repr((cam.name, cam.size, cam.K.tolist(), cam.dist.tolist(),
                            cam.R.tolist(), cam.t.tolist())).encode())
    if shape is not None:
        digest.update(repr(sorted(shape.to_dict().items())).encode())
    for path in files:
        info = os.stat(path)
        digest.update(f"{os.path.abspath(path)}|{info.st_size}|{info.st_mtime_ns}".encode())
    out["inputs"] = digest.hexdigest()
    return out


def _check_row(row, names, n_dof=N_DOF):
    """True if ``row`` has what :meth:`glpose.tracking.Tracker.restore` and the exports use
    (a pose vector of ``n_dof``: 20, or 28 for the seated body)."""
    try:
        vector = np.asarray(row["pose_vector"], dtype=np.float64)
        for n in names:  # the pixel counts the reference IoU is recomputed from
            for k in ("model_pixels", "overlap_pixels", "silhouette_pixels"):
                int(row["cameras"][n][k])
        return (vector.shape == (n_dof,) and bool(np.isfinite(vector).all())
                and isinstance(row["reinitialised"], bool) and isinstance(row["frame"], int))
    except (KeyError, TypeError, ValueError, IndexError):
        return False


# --- the .part file ---------------------------------------------------------------------------


class PartFile:
    """``results.jsonl.part``: the settings line, then one result row per finished frame.

    Created exclusively (``O_EXCL``) and opened with ``O_NOFOLLOW``: a link or anything but a
    regular file under this name is refused, never followed.
    """

    def __init__(self, path, fd, rows):
        self.path, self.rows = Path(path), rows
        self._file = os.fdopen(fd, "r+b")
        self._file.seek(0, os.SEEK_END)

    @classmethod
    def create(cls, path, settings):
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644)
        part = cls(path, fd, [])
        part._append({PART_HEADER: {"glpose_version": __version__, "settings": settings}})
        return part

    @classmethod
    def resume(cls, path, settings, names):
        """Open an existing ``.part`` after checking its settings against ``settings`` and
        every row (cameras ``names``); a last line left incomplete by the interruption (no
        newline after it) is cut off, a damaged complete line is an error."""
        try:
            fd = os.open(path, os.O_RDWR | os.O_NOFOLLOW)
        except OSError as exc:
            if os.path.islink(path):
                raise InputError("is a symbolic link; glpose does not follow links to its "
                                 "partial results (remove it)", path) from None
            raise exc
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                raise InputError("is not a regular file", path)
            data = os.read(fd, os.fstat(fd).st_size)
            complete = data.split(b"\n")[:-1]  # what follows the last newline was cut short
            lines = []
            for k, raw in enumerate(complete):
                try:
                    lines.append(json.loads(raw))
                except (ValueError, RecursionError):
                    raise InputError(f"line {k + 1} is damaged; remove the file to start "
                                     "again", path) from None
            header = lines[0].get(PART_HEADER) if lines and isinstance(lines[0], dict) else None
            if not isinstance(header, dict) or not isinstance(header.get("settings"), dict):
                raise InputError("not a glpose partial results file (no settings line); "
                                 "remove it to start again", path)
            differ = sorted(k for k in set(settings) | set(header["settings"])
                            if header["settings"].get(k) != settings.get(k))
            if differ:
                was = ", ".join(f"{k}={header['settings'].get(k)!r}" for k in differ)
                raise InputError(f"was made with other settings or inputs ({was}); resume "
                                 "with the same options and files, or remove it to start "
                                 "again", path)
            rows = lines[1:]
            n_dof = SKELETONS[settings.get("body") or "upper"].n_dof
            for k, row in enumerate(rows):
                if not _check_row(row, names, n_dof):
                    raise InputError(f"line {k + 2} is not a result row of this rig", path)
            os.ftruncate(fd, sum(len(raw) + 1 for raw in complete))
        except BaseException:
            os.close(fd)
            raise
        return cls(path, fd, rows)

    def _append(self, value):
        try:
            self._file.write((json_text(value, self.path) + "\n").encode("utf-8"))
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as exc:  # a full disk: say which file
            raise OSError(exc.errno, exc.strerror or str(exc), str(self.path)) from exc

    def append(self, row):
        """Add one finished frame's row and make it durable."""
        self._append(row)
        self.rows.append(row)

    def close(self):
        self._file.close()

    def finished_on_disk(self):
        """How many frame rows the file holds complete (an interruption can land after a row
        reached the disk but before :meth:`append` recorded it in ``rows``)."""
        try:
            fd = self._file.fileno()
            return max(os.pread(fd, os.fstat(fd).st_size, 0).count(b"\n") - 1, 0)
        except (OSError, ValueError):  # unreadable (or closed): what append recorded
            return len(self.rows)


# --- overlay videos ---------------------------------------------------------------------------


class OverlayVideos:
    """One MP4 per camera, written under a hidden temporary name and renamed by
    :meth:`commit`; :meth:`discard` removes them (interrupted or failed runs)."""

    def __init__(self, out, rig, fps):
        self.paths = {c.name: Path(out) / f"overlay_{c.name}.mp4" for c in rig}
        self.sizes = {c.name: tuple(c.size) for c in rig}
        self.fps, self._writers, self._tmp = fps, {}, {}

    def write(self, name, picture):
        """Append one RGB (h, w, 3) uint8 frame to camera ``name``'s video."""
        if name not in self._writers:
            tmp = temporary_path(self.paths[name])
            self._tmp[name] = tmp
            writer = cv2.VideoWriter(tmp, cv2.VideoWriter_fourcc(*"mp4v"), self.fps,
                                     self.sizes[name])
            if not writer.isOpened():
                raise OSError(f"{self.paths[name]}: OpenCV cannot write an MP4 video here")
            self._writers[name] = writer
        self._writers[name].write(cv2.cvtColor(picture, cv2.COLOR_RGB2BGR))

    def commit(self, overwrite):
        for writer in self._writers.values():
            writer.release()
        done = [commit(tmp, self.paths[name], overwrite) for name, tmp in self._tmp.items()]
        self._writers, self._tmp = {}, {}
        return done

    def discard(self):
        for writer in self._writers.values():
            writer.release()
        for tmp in self._tmp.values():
            discard(tmp)
        self._writers, self._tmp = {}, {}


# --- frames -----------------------------------------------------------------------------------


class FrameSource:
    """The selected frames of a run: ``(index, {camera: mask}, {camera: image} or None)``.

    Opening checks every source (files, sizes, clean plates) and resolves the frame list;
    :meth:`frames` yields them, segmenting only frames it is asked for (``need_masks``) unless
    the segmenter keeps state from frame to frame (``mog2``).
    """

    def __init__(self, settings, rig):
        self.settings, self.rig = settings, rig
        self.segmenter, self._video, self._plates = None, None, {}
        if settings.masks is not None:
            self.indices = mask_sequence_indices(settings.masks, rig, settings.frames)
            return
        spec = settings.videos if settings.videos is not None else settings.video_dir
        self._video = MultiCameraFrames(spec, rig, settings.frames)
        self.indices = list(self._video.frames)
        try:
            options = {"backdrop": settings.backdrop} if settings.segment == "chroma" else {}
            self.segmenter = Segmenter(settings.segment, **options)
            if settings.segment == "background":
                self._set_plates(settings, rig)
        except BaseException:
            self._video.close()
            raise

    def _set_plates(self, settings, rig):
        plates = (settings.background if settings.background else
                  layout_paths(settings.video_dir, rig, stem="background")
                  if settings.video_dir else None)
        if not plates:
            raise InputError("--segment background needs clean plates: --background CAM=PATH ... "
                             "or a --video-dir with <camera>/background.*")
        unknown = sorted(set(plates) - set(rig.names))
        if unknown:
            raise InputError(f"--background names unknown camera(s) {', '.join(unknown)}; the "
                             f"rig's cameras are {', '.join(rig.names)}")
        for camera in rig:
            if camera.name not in plates:
                raise InputError(f"no clean plate for camera {camera.name!r} (--background)")
            self.segmenter.set_plate(camera.name, plates[camera.name],
                                     expected_size=camera.size)
        self._plates = plates

    def files(self):
        """Every file the run reads its frames from (for :func:`result_settings`)."""
        if self._video is None:
            return [mask_path(self.settings.masks, c.name, i) for i in self.indices
                    for c in self.rig]
        out = []
        for source in self._video.sources.values():
            out += list(getattr(source, "files", [source.path]))
        for plate in self._plates.values():
            plate = Path(plate)
            out += sorted(p for p in plate.rglob("*") if p.is_file()) if plate.is_dir() \
                else [plate]
        return out

    @property
    def has_images(self):
        return self._video is not None

    @property
    def fps(self):
        """The videos' recorded frame rate, or None (image folders, masks)."""
        return self._video.fps if self._video is not None else None

    def __len__(self):
        return len(self.indices)

    def frames(self, need_masks):
        """Yield ``(k, index, masks or None, images or None)``; ``need_masks(k)`` says whether
        frame ``k`` (position in the run) needs its silhouettes."""
        if self._video is None:
            seq = load_mask_sequence(self.settings.masks, self.rig, self.indices)
            for k, (index, masks) in enumerate(seq):
                yield k, index, masks, None
            return
        stateful = self.settings.segment == "mog2"
        with self._video:
            for k, (index, images) in enumerate(self._video):
                masks = None
                if need_masks(k) or stateful:
                    masks = self.segmenter.masks(images)
                    for name, mask in masks.items():
                        problem = silhouette_problem(mask)
                        if problem and need_masks(k):
                            log.warning("frame %d, camera %s: %s", index, name, problem)
                yield k, index, masks, images

    def close(self):
        if self._video is not None:
            self._video.close()


# --- the run ----------------------------------------------------------------------------------


def prefetched(items, depth=1):
    """Iterate ``items`` (an iterator) on a background thread, at most ``depth`` items ahead
    of the consumer, so that producing the next item (decoding, segmenting and preparing a
    frame: OpenCV and numpy, which release the GIL for most of it) overlaps with consuming
    this one (the fit). Items come in order; an exception raised by ``items`` is raised here
    where its item would have come. When the consumer stops early (an error, Ctrl-C, a closed
    generator) the thread stops at its next item and ``items`` is closed on it (a video
    reader's ``with`` block ends there); this waits for that."""
    slots = queue.Queue(maxsize=max(int(depth), 1))
    stop = threading.Event()
    end = object()

    def put(entry):
        while not stop.is_set():
            try:
                slots.put(entry, timeout=0.05)
                return True
            except queue.Full:
                continue
        return False

    def produce():
        try:
            for item in items:
                if not put((item, None)):
                    return
            put((end, None))
        except BaseException as exc:  # handed to the consumer, raised there
            put((end, exc))
        finally:
            close = getattr(items, "close", None)
            if close is not None:
                close()

    worker = threading.Thread(target=produce, name="glpose-prefetch", daemon=True)
    worker.start()
    try:
        while True:
            item, exc = slots.get()
            if exc is not None:
                raise exc
            if item is end:
                return
            yield item
    finally:
        stop.set()
        worker.join()


def _prepared_frames(source, prepare, rig, model, resumed):
    """:meth:`FrameSource.frames` with each frame from ``resumed`` on prepared for the fit:
    ``(k, index, masks, images, prepared masks, search bounds)``, None for frames before."""
    for k, index, masks, images in source.frames(lambda k: k >= resumed):
        if k < resumed:
            yield k, index, masks, images, None, None
            continue
        prepared = prepare(masks)
        yield k, index, masks, images, prepared, search_bounds(rig, prepared, model)


def planned_outputs(out, settings, rig, n_frames, has_images):
    """Every file a run writes into ``out`` (and ``save_masks``), for the up-front check."""
    out = Path(out)
    paths = [out / RESULTS] + [out / name for name in MOTION_FILES]
    if settings.fit_shape:
        paths.append(out / SHAPE_FILE)
    if settings.smooth:
        paths.append(out / "smoothed.jsonl")
    if has_images and not settings.no_overlay:
        paths += [out / f"overlay_{c.name}.mp4" for c in rig] + [out / "overlay_sheet.png"]
    if settings.meshes:
        paths += [out / "meshes" / f"frame_{k:06d}.{settings.meshes}" for k in range(n_frames)]
    return paths


def _check_out(out):
    out = Path(out)
    if os.path.lexists(out) and not out.is_dir():
        raise NotADirectoryError(f"{out}: exists and is not a folder")
    if not out.parent.is_dir() and not out.exists():
        raise FileNotFoundError(f"{out}: its folder {out.parent} does not exist")


def _overlay(camera, image, mask, joints):
    out = outline_image(mask, cv2.cvtColor(image, cv2.COLOR_BGR2RGB), camera.name)
    uv = np.round(camera.project(joints)).astype(int)
    for j, parent in enumerate(SEATED.parents[: len(joints)]):  # the paper's joints come first
        if parent >= 0:
            cv2.line(out, tuple(uv[parent]), tuple(uv[j]), (255, 60, 60), 2, cv2.LINE_AA)
    return out


def _frame_list(frames, shown=6):
    """``frames`` (ints) as a short text: all of them, or the first few and the last."""
    if len(frames) <= shown:
        return ", ".join(map(str, frames))
    return ", ".join(map(str, frames[: shown - 1])) + f", ..., {frames[-1]}"


def _on_sheet(k, n):
    return k == 0 or k == n - 1 or k % max(1, n // SHEET_ROWS) == 0


def frame_rate(settings, source):
    """Frames per second of the sequence: the videos' recorded rate, else ``settings.fps``,
    else :data:`DEFAULT_FPS` (with a warning).

    Raises
    ------
    InputError
        If ``settings.fps`` contradicts the rate the videos record (more than 0.1 % apart).
    """
    recorded = source.fps
    if recorded is not None:
        if settings.fps is not None and abs(settings.fps - recorded) > 1e-3 * recorded:
            raise InputError(f"--fps {settings.fps:g} contradicts the {recorded:g} fps the videos "
                             "record; --fps is for image folders and mask sequences")
        return float(recorded)
    if settings.fps is None:
        log.warning("the frames record no frame rate: assuming %g fps (pass --fps)", DEFAULT_FPS)
        return DEFAULT_FPS
    return float(settings.fps)


def frame_step(indices):
    """Frames of the source between two selected frames (the median step; 1 for one frame)."""
    return float(np.median(np.diff(indices))) if len(indices) > 1 else 1.0


def track_sequence(settings, out, overwrite=False, resume=False, progress=None, config=None):
    """Track a sequence and write its outputs into the folder ``out`` (module docstring).

    Parameters
    ----------
    settings : TrackSettings
    out : str or os.PathLike
        Output folder (created if missing): ``results.jsonl`` (one JSON row per frame, as
        :func:`glpose.pipeline.result_dict` plus ``frame``, ``reinitialised`` and
        ``pose_vector``), ``motion.bvh``, ``joints.csv``, optionally ``smoothed.jsonl``,
        ``overlay_<camera>.mp4``, ``overlay_sheet.png`` and ``meshes/``.
    overwrite : bool
        Replace existing outputs (and, without ``resume``, delete a leftover
        ``results.jsonl.part``).
    resume : bool
        Continue an interrupted run from its ``results.jsonl.part``.
    progress : glpose.progress.StageProgress, optional
    config : dict, optional
        The resolved command-line configuration (:func:`glpose.config.resolved_config`),
        written as ``config.toml`` with the other outputs.

    Returns
    -------
    rows : list of dict
        The result rows, in frame order.
    written : list of str
        The files written.
    """
    out = Path(out)
    _check_out(out)
    check_fit_options(settings)
    rig = load_rig_checked(settings.calib, settings.units, settings.size)
    up = world_up(settings.up, rig)
    shape = SubjectShape.load(settings.shape) if settings.shape else SubjectShape()
    model = BodyModel(shape, up=up, max_level=settings.level, body=settings.body)
    ignore = load_ignore_masks(settings.ignore_masks, rig)
    source = FrameSource(settings, rig)
    try:
        return _run(settings, out, overwrite, resume, progress, rig, up, model, source, config,
                    ignore)
    finally:
        source.close()


def ignore_files(settings, rig):
    """The ignore-mask files of ``settings.ignore_masks`` (:func:`load_ignore_masks`), for the
    inputs digest."""
    if not settings.ignore_masks:
        return []
    return list(ignore_mask_files(settings.ignore_masks, rig).values())


def open_keypoints(settings, rig, indices):
    """The :class:`~glpose.keypoints.KeypointSource` of ``settings.keypoints`` (None without
    one), checked against the selected frames: a folder with no file for any of them is an
    error, one that misses some is a warning (those frames are fitted on silhouettes alone)."""
    if not settings.keypoints:
        return None
    detections = KeypointSource(settings.keypoints, rig)
    missing = detections.missing(indices)
    if indices and len(missing) == len(indices):
        raise InputError(f"has no keypoint file for any of the {len(indices)} selected frames "
                         f"(the first is {indices[0]}; files are "
                         "<camera>/*_<frame>_keypoints.json)", settings.keypoints)
    if missing:
        log.warning("%s: no keypoint file for %d of the %d selected frames (%s): those are "
                    "fitted on their silhouettes alone", settings.keypoints, len(missing),
                    len(indices), _frame_list(missing))
    return detections


def _run(settings, out, overwrite, resume, progress, rig, up, model, source, config, ignore):
    n = len(source)
    detections = open_keypoints(settings, rig, source.indices)
    fps = frame_rate(settings, source)
    if settings.smooth:  # the cutoff against this sequence's rate, before any work
        try:
            smooth_poses(np.zeros((1, 20)), settings.smooth, fps / frame_step(source.indices))
        except ValueError as exc:
            raise InputError(f"--smooth: {exc}") from None
    overlays = source.has_images and not settings.no_overlay
    part_path = out / PART
    leftover = os.path.lexists(part_path)
    if leftover and not resume and not overwrite:
        raise FileExistsError(f"{part_path}: a partial run is here; pass --resume to continue "
                              "it, or --overwrite to start again")
    planned = planned_outputs(out, settings, rig, n, source.has_images)
    planned += [out / CONFIG_FILE] if config else []
    reuse_shape = settings.fit_shape and leftover and resume and os.path.isfile(out / SHAPE_FILE)
    refuse_existing([p for p in planned if not (reuse_shape and p.name == SHAPE_FILE)],
                    overwrite)
    if reuse_shape:  # the interrupted run's estimate: the recorded inputs digest checks it
        model = BodyModel(SubjectShape.load(out / SHAPE_FILE), up=up, max_level=settings.level,
                          body=settings.body)
    elif settings.fit_shape:
        fit = estimate_shape(settings, rig, up, model.shape, source.indices, progress, ignore)
        os.makedirs(out, exist_ok=True)
        fit.shape.save(out / SHAPE_FILE, overwrite=overwrite)
        model = BodyModel(fit.shape, up=up, max_level=settings.level, body=settings.body)
    recorded = result_settings(settings, rig, model.shape,
                               source.files() + ignore_files(settings, rig)
                               + (detections.paths(source.indices) if detections else []))
    part = PartFile.resume(part_path, recorded, rig.names) if leftover and resume else None
    try:
        done = part.rows if part is not None else []
        if [r["frame"] for r in done] != source.indices[: len(done)]:
            raise InputError("its rows are not the first frames of this selection", part_path)
        if settings.save_masks and not overwrite:
            # a resumed run's frame in flight may have saved its masks: compared when saved
            for index in source.indices[len(done) + (part is not None):]:
                refuse_existing([mask_path(settings.save_masks, c.name, index) for c in rig])
        prepare = MaskPreparation(rig, up, None if no_crop(settings) else model.shape, ignore)
        pinhole = prepare.rig
        undist = prepare.undistorters
        os.makedirs(out, exist_ok=True)
        if part is None:
            if leftover:  # overwrite: delete it (a link is removed, not followed)
                if os.path.isdir(part_path) and not os.path.islink(part_path):
                    raise InputError("is a folder, not partial results", part_path)
                os.remove(part_path)
            part = PartFile.create(part_path, recorded)
    except BaseException:
        if part is not None:
            part.close()
        raise
    videos = OverlayVideos(out, pinhole, fps / frame_step(source.indices))
    sheets, written, warned = [], [], []  # warned: the frames whose quality was warned about
    try:
        with Evaluator(model, pinhole, level=settings.level, scale=settings.scale) as ev, \
                Evaluator(model, pinhole, level=DEFAULT_LEVEL, scale=1.0, ctx=ev.ctx) as full, \
                contextlib.ExitStack() as stack:
            ev.set_ignored(prepare.ignore)
            tracker = Tracker(ev, model, pinhole, settings.fitness, settings.seed, progress,
                              particles=settings.particles, coarse=settings.coarse)
            tracker.restore(part.rows)
            resumed = len(part.rows)
            from .progress import open_task  # frames done / n, rate and ETA on one line

            frames_bar = open_task(progress, n, "frame", "track", initial=resumed)
            frames = prefetched(_prepared_frames(source, prepare, pinhole, model, resumed))
            # the next frame is decoded, segmented and prepared while this one is fitted
            stack.enter_context(contextlib.closing(frames))  # the thread ends with the run
            for k, index, masks, images, m, bounds in frames:
                if progress is not None:
                    progress.prefix = f"frame {index}: "
                if k < resumed:
                    pose = np.array(part.rows[k]["pose_vector"])
                else:
                    if settings.save_masks:  # the frame in flight may have saved some masks
                        save_masks(settings.save_masks, index, masks, overwrite=overwrite,
                                   keep_identical=k == resumed)
                    kp = None if detections is None else Keypoints.from_recorded(
                        detections.frame(index), prepare, settings.keypoint_weight)
                    bounds = keypoint_root_bounds(bounds, pinhole, m, model, kp)
                    fit, counts, reinit = tracker.fit_frame(m, bounds, keypoints=kp)
                    extra = {} if kp is None else {"keypoints": keypoint_report(kp, model,
                                                                                fit.pose)}
                    row = result_dict(fit, model, pinhole, counts, ev.observed_pixels, "track",
                                      settings.fitness, settings.seed, settings.scale,
                                      frame=int(index), time_s=float(index / fps),
                                      reinitialised=bool(reinit),
                                      pose_vector=[float(v) for v in fit.pose], **extra)
                    part.append(row)
                    line = quality_warning(fit.quality)
                    if line:
                        warned.append(int(index))
                        if len(warned) <= WARNED_FRAMES:
                            log.warning("frame %d: %s", index, line)
                    pose = fit.pose
                    frames_bar.update()
                if overlays:
                    model_masks = full.render_masks(pose)[0]
                    joints = model.joint_positions(pose)
                    pics = []
                    for i, cam in enumerate(pinhole):
                        pic = _overlay(cam, undist[cam.name].image(images[cam.name]),
                                       model_masks[i, : cam.height, : cam.width], joints)
                        videos.write(cam.name, pic)
                        pics.append(pic)
                    if _on_sheet(k, n):
                        sheets.append(pics)
        if progress is not None:
            progress.close()
        if len(warned) > WARNED_FRAMES:
            log.warning("%d of the %d frames tracked in this run look poor or doubtful "
                        "(frames %s): their quality is in %s and %s", len(warned),
                        n - resumed, _frame_list(warned), RESULTS, "quality.png")
        rows = part.rows
        with _staged(out, overwrite) as stage:  # nothing under a final name until all are made
            text = "".join(json_text(r, out / RESULTS) + "\n" for r in rows)
            write_text_atomic(stage / RESULTS, text)
            _write_outputs(stage, settings, model, up, rows, sheets, fps, pinhole, out.name)
            if config:
                write_text_atomic(stage / CONFIG_FILE, config_text("track", config))
        written += stage.committed
        written += videos.commit(overwrite)
    except BaseException:
        videos.discard()
        finished = part.finished_on_disk()
        part.close()
        if not finished:  # no frame finished: nothing to resume, leave no partial run behind
            discard(part_path)
        raise
    part.close()
    os.remove(part_path)
    return rows, written


def spread_frames(indices, n):
    """``n`` of the selected frame ``indices`` spread evenly from the first to the last (the
    poses of a shape estimate should differ as much as the sequence allows)."""
    if n >= len(indices):
        return list(indices)
    picks = np.unique(np.round(np.linspace(0, len(indices) - 1, n)).astype(int))
    return [indices[i] for i in picks]


def _check_outputs(paths, overwrite):
    """The up-front check of a command's output files (None entries are not asked for)."""
    paths = [Path(p) for p in paths if p is not None]
    refuse_existing(paths, overwrite)
    for path in paths:
        check_writable(path, overwrite)


def _selected_indices(settings, rig):
    """The frame indices ``settings`` selects (every source checked, nothing decoded)."""
    source = FrameSource(settings, rig)
    source.close()
    return source.indices


def _spread_masks(settings, rig, prepare, indices, n, what):
    """``n`` frames spread over ``indices`` (:func:`spread_frames`) and their silhouettes
    prepared by ``prepare`` (:class:`glpose.pipeline.MaskPreparation`), for ``what`` (named in
    the errors): refused for ``--segment mog2`` (its background model needs every frame) and
    for ``n`` outside 1 to :data:`MAX_SHAPE_FRAMES`."""
    if settings.masks is None and settings.segment == "mog2":
        raise InputError(f"{what} reads a few frames spread over the sequence, which --segment "
                         "mog2 cannot segment; use --segment background or chroma, or --masks")
    n = int(n)
    if not 1 <= n <= MAX_SHAPE_FRAMES:
        raise InputError(f"{what} uses 1 to {MAX_SHAPE_FRAMES} frames, asked for {n}")
    chosen = spread_frames(indices, n)
    source = FrameSource(dataclasses.replace(settings, frames=chosen), rig)
    try:
        return chosen, [prepare(masks) for _, _, masks, _ in source.frames(lambda k: True)]
    finally:
        source.close()


def no_crop(settings):
    """True where a track's silhouettes are not cropped below the waist: ``--no-crop``, or a
    body with legs, which explains what lies there."""
    return settings.no_crop or settings.body != "upper"


def estimate_shape(settings, rig, up, start, indices, progress=None, ignore=None):
    """The subject's shape (:class:`glpose.shapefit.ShapeEstimator`) from ``settings.fit_shape``
    of the selected frame ``indices`` (:func:`spread_frames`), their silhouettes prepared as
    tracking prepares them (:class:`glpose.pipeline.MaskPreparation`, cropped for the ``start``
    shape unless ``settings.no_crop``; ``ignore`` the loaded ignore masks of
    ``settings.ignore_masks``, :func:`glpose.pipeline.load_ignore_masks`).

    Returns
    -------
    glpose.shapefit.ShapeFit
        With ``frames`` (the frame indices used) set.

    Raises
    ------
    InputError
        For ``--segment mog2`` (its background model needs every frame, not a few spread
        over the sequence) or more than :data:`MAX_SHAPE_FRAMES` frames.
    """
    prepare = MaskPreparation(rig, up, None if no_crop(settings) else start, ignore)
    chosen, frames = _spread_masks(settings, rig, prepare, indices, settings.fit_shape,
                                   "shape estimation")
    model = BodyModel(start, up=up, max_level=settings.level, body=settings.body)
    keypoints = None
    detections = open_keypoints(settings, rig, chosen)
    if detections is not None:
        keypoints = [Keypoints.from_recorded(detections.frame(i), prepare,
                                             settings.keypoint_weight) for i in chosen]
    with ShapeEstimator(model, prepare.rig, frames, scale=settings.scale, level=settings.level,
                        fitness=settings.fitness, seed=settings.seed, progress=progress,
                        particles=settings.particles, ignore=prepare.ignore,
                        keypoints=keypoints) as estimator:
        fit = estimator.run(rounds=settings.shape_rounds)
    fit.frames = list(chosen)
    if progress is not None:
        progress.close()
    return fit


def shape_from_sequence(settings, out, report=None, overwrite=False, progress=None):
    """``glpose shape``: estimate the subject's shape from every selected frame of ``settings``
    (at most :data:`MAX_SHAPE_FRAMES`) and write it to ``out`` (a shape JSON file, as
    :meth:`glpose.shape.SubjectShape.load` reads it) and, if given, the estimate's record
    (:meth:`glpose.shapefit.ShapeFit.summary`) to ``report``. Every input and both outputs are
    checked before any work. Returns the :class:`~glpose.shapefit.ShapeFit`."""
    _check_outputs([out, report], overwrite)
    rig = load_rig_checked(settings.calib, settings.units, settings.size)
    up = world_up(settings.up, rig)
    start = SubjectShape.load(settings.shape) if settings.shape else SubjectShape()
    indices = _selected_indices(settings, rig)
    if len(indices) > MAX_SHAPE_FRAMES:
        raise InputError(f"--frames selects {len(indices)} frames; a shape estimate uses "
                         f"at most {MAX_SHAPE_FRAMES}: pick frames with different poses, e.g. "
                         f"--frames 0::{-(-len(indices) // MAX_SHAPE_FRAMES)} over these")
    settings = dataclasses.replace(settings, fit_shape=len(indices))
    check_fit_options(settings)
    ignore = load_ignore_masks(settings.ignore_masks, rig)
    fit = estimate_shape(settings, rig, up, start, indices, progress, ignore)
    fit.shape.save(out, overwrite=overwrite)
    if report is not None:
        write_json(report, fit.summary(), overwrite=overwrite)
    return fit


def check_calibration(settings, out=None, n_frames=CHECK_FRAMES, overwrite=False):
    """``glpose calib check``: :func:`glpose.calibcheck.check_rig` on ``n_frames`` frames
    spread over the selection of ``settings`` (undistorted, not cropped), written to ``out``
    (JSON) if given. Returns the report."""
    from .calibcheck import check_rig

    _check_outputs([out], overwrite)
    rig = load_rig_checked(settings.calib, settings.units, settings.size)
    ignore = load_ignore_masks(settings.ignore_masks, rig)
    prepare = MaskPreparation(rig, world_up(settings.up, rig), ignore=ignore)
    chosen, frames = _spread_masks(settings, rig, prepare, _selected_indices(settings, rig),
                                   n_frames, "the calibration check")
    report = {"frames": chosen, "cameras": check_rig(prepare.rig, frames,
                                                     ignore=prepare.ignore)}
    if out is not None:
        write_json(out, report, overwrite=overwrite)
    return report


def confidence_columns(rows):
    """Per-frame confidence of a fit, as columns ``{name: values}`` for ``joints.csv``: the
    ``quality`` of each row (:func:`glpose.fitness.quality_report`): ``quality_score`` (mean
    camera IoU), ``quality_recall``, ``quality_outline_px`` (the outlines' mean distance),
    ``quality_residual_share`` (the largest piece of silhouette left unexplained or of model
    outside it, over the silhouette), ``poor`` and ``doubtful`` (0/1) and
    ``<part>_precision`` for every body part (empty where the part was hidden in every view and
    not judged); the seated body's leg parts where the rows have them."""
    parts = list(PARTS) + [p for p in LEG_PARTS
                           if any(p in ((r.get("quality") or {}).get("parts") or {}) for r in rows)]
    q = [r.get("quality") or {} for r in rows]
    columns = {"quality_score": [x.get("score") for x in q],
               "quality_recall": [x.get("recall") for x in q],
               "quality_outline_px": [x.get("outline_px") for x in q],
               "quality_residual_share": [x.get("residual_share") for x in q],
               "poor": [x.get("poor") for x in q],
               "doubtful": [x.get("doubtful") for x in q]}
    for part in parts:
        columns[f"{part}_precision"] = [(x.get("parts") or {}).get(part) for x in q]
    return columns


class _staged:
    """A hidden staging folder inside ``out`` for the final outputs: they are written there
    and, once every one is made, renamed into ``out`` (refusing an existing file unless
    ``overwrite``); on failure the folder is removed. So an interruption while the exports
    are made leaves no output under a final name, and ``--resume`` can finish the run.
    ``committed`` lists the final paths."""

    def __init__(self, out, overwrite):
        self.out, self.overwrite, self.committed = Path(out), overwrite, []

    def __enter__(self):
        self.path = Path(tempfile.mkdtemp(prefix=".glpose-outputs.", dir=self.out))
        return self

    def __truediv__(self, name):
        return self.path / name

    def __exit__(self, kind, error, trace):
        try:
            if kind is None:
                for tmp in sorted(q for q in self.path.rglob("*") if q.is_file()):
                    target = self.out / tmp.relative_to(self.path)
                    os.makedirs(target.parent, exist_ok=True)
                    self.committed.append(commit(tmp, target, self.overwrite))
        finally:
            shutil.rmtree(self.path, ignore_errors=True)


def _write_outputs(out, settings, model, up, rows, sheets, fps, rig, name):
    """The motion files of :data:`MOTION_FILES` (and the optional ones) in the new folder
    ``out``, from the result rows: smoothed when ``settings.smooth`` asks
    (:func:`glpose.tracking.smooth_poses`; the raw poses stay in ``results.jsonl``) and turned
    into the ``settings.export_up`` frame (:func:`glpose.export.export_rotation`). ``name``
    titles the viewer."""
    overwrite = False  # a fresh staging folder (_staged commits into the output folder)
    poses = np.array([r["pose_vector"] for r in rows])
    indices = [int(r["frame"]) for r in rows]
    times = [i / fps for i in indices]
    rate = fps / frame_step(indices)
    if settings.smooth:
        poses = smooth_poses(poses, settings.smooth, rate)
    axes = export_rotation(up, settings.export_up)
    joints = model.joint_positions(poses) @ axes.T
    written = [write_bvh(out / "motion.bvh", poses, model.shape, up=up, axes=axes,
                         frame_time=1.0 / rate, overwrite=overwrite),
               write_trc(out / "motion.trc", joints, times, rate, overwrite=overwrite),
               write_c3d(out / "motion.c3d", joints, rate, up=axes @ np.asarray(up, float),
                         first_frame=round(indices[0] * rate / fps) + 1, overwrite=overwrite),
               write_joints_csv(out / "joints.csv", joints, indices, overwrite=overwrite,
                                times=times, columns=confidence_columns(rows))]
    to_gltf = export_rotation(up, "y")  # glTF is Y-up whatever --export-up says
    glb = write_motion_glb(out / "motion.glb", model, poses, times, level=settings.level,
                           to_gltf=to_gltf, overwrite=overwrite)
    quality = [{"iou": r["quality"]["score"], "poor": r["quality"]["poor"],
                "doubtful": bool(r["quality"].get("doubtful"))}
               if r.get("quality") else None for r in rows]
    written += [glb, write_viewer(out / "viewer.html", glb, viewer_cameras(rig, to_gltf),
                                  quality, title=f"glpose track: {name}",
                                  overwrite=overwrite),
                write_png(out / "quality.png", cv2.cvtColor(quality_plot(rows), cv2.COLOR_BGR2RGB),
                          overwrite=overwrite)]
    if settings.smooth:
        lines = [json_text({"frame": i, "time_s": t,
                            "filter": f"zero-phase Butterworth low-pass, order {SMOOTH_ORDER}, "
                            f"cutoff {settings.smooth:g} Hz at {rate:g} frames/s",
                            "dof": Pose(p).to_dict(),
                            "joints": model.joint_positions(p).tolist()}, "smoothed.jsonl")
                 for i, t, p in zip(indices, times, poses)]
        written.append(write_text_atomic(out / "smoothed.jsonl", "\n".join(lines) + "\n",
                                         overwrite))
    if settings.meshes:
        written += write_mesh_sequence(out / "meshes", model, poses, settings.level,
                                       settings.meshes, overwrite)
    if sheets:
        written.append(write_png(out / "overlay_sheet.png", contact_sheet(sheets),
                                 overwrite=overwrite))
    return [str(p) for p in written]
