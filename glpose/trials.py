"""Where a batch's trials come from: a session tree or a manifest (``glpose batch``).

**A folder tree** (:func:`find_trials`): every folder ``ROOT/<session>/<trial>/`` is a trial
named ``<session>/<trial>`` (folders whose name starts with ``.``, folders named
``calibration`` or ``masks``, and the batch's own output folder are not trials). Its
calibration is the first of these that exists, looked for in the trial folder, then the
session folder, then ``ROOT``:

* ``calibration.toml``;
* a folder ``calibration/``: any layout :func:`glpose.calibration.load_rig` reads (OpenCV
  files per camera, EasyMocap ``intri.yml`` + ``extri.yml``, Svoboda ``*.Pmat.cal``), or a
  folder holding exactly one ``*.toml`` (Pose2Sim's ``calibration/Calib_*.toml``);
* (trial folder only) the trial folder itself when it is such a layout, e.g.
  ``<trial>/<camera>/config.xml`` beside ``<trial>/<camera>/video.avi`` (the Utrecht layout).

Its frames are the folder ``<trial>/masks/`` when there is one (laid out as ``track
--save-masks`` writes it: ``masks/<camera>/<frame:06d>.png``), else the trial folder as
``track --video-dir`` reads it (``<trial>/<camera>/video.*``, ``<trial>/<camera>/`` images or
``<trial>/<camera>.avi``; clean plates ``<trial>/<camera>/background.*``).

**A manifest** (:func:`read_manifest`), a TOML file::

    [defaults]              # options for every trial
    scale = 0.25
    [[trial]]
    name = "s1/t1"          # its output folder under the batch's, and its name
    calib = "s1/rig.toml"   # relative paths: from the manifest's folder
    video-dir = "s1/t1"     # or masks = ..., or videos = {cam1 = "a.avi", ...}
    frames = "0:400:5"

Options, in ``--config FILE``, ``[defaults]`` and ``[[trial]]`` tables alike, are
``glpose track``'s, keyed by option name as in ``track --config`` (:mod:`glpose.config`;
``no-crop`` and ``no_crop`` both work, and the underscore spelling is the
:class:`~glpose.sequence.TrackSettings` field). A trial's table wins over ``[defaults]``,
which wins over ``--config``; ``out`` is the batch's to set. Each trial writes its resolved
configuration as ``config.toml`` with its outputs, so ``glpose track --config`` repeats it.

The trials then run with :func:`glpose.batch.run_batch`.
"""

import argparse
import dataclasses
import tomllib
from pathlib import Path, PurePosixPath

from .calibration import detect_format
from .config import NOT_CONFIGURABLE, apply_config, check_exclusive, option_value, resolved_config
from .errors import InputError
from .sequence import TrackSettings

CALIBRATION = ("calibration.toml", "calibration")  # looked for in trial, session, root
MASKS = "masks"  # a trial's mask folder (as track --save-masks writes it)
NOT_TRIALS = frozenset(CALIBRATION) | {MASKS}  # folder names that are never trials


@dataclasses.dataclass
class Trial:
    """One recording of a batch.

    Attributes
    ----------
    name : str
        ``session/trial`` (or a manifest's ``name``): its output folder under the batch's.
    settings : glpose.sequence.TrackSettings or None
        What to track; None when the trial cannot run (``error`` says why).
    config : dict, optional
        Its resolved configuration (:func:`glpose.config.resolved_config`), written with its
        outputs as ``config.toml``.
    error : str, optional
        Why the trial cannot run, found before any work (no calibration, a bad option).
    """

    name: str
    settings: TrackSettings = None
    config: dict = None
    error: str = None


# --- options: glpose track's, from --config files and tables ----------------------------------


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors raise InputError instead of exiting."""

    def error(self, message):
        raise InputError(message)


def _track_parser():
    """A fresh ``glpose track`` option parser (its defaults are changed per trial)."""
    from .commands import track

    sub = _Parser(prog="glpose").add_subparsers()
    track.add_parser(sub)
    return sub.choices["track"]


def _apply_table(parser, table, folder, where):
    """Make the options of a manifest table the defaults of ``parser`` (as
    :func:`glpose.config.apply_config` does for a file): a source (``masks``, ``video-dir``,
    ``videos``) replaces one that an earlier table gave."""

    def fail(message):
        raise InputError(message, where)

    actions = {a.dest: a for a in parser._actions
               if a.option_strings and a.dest not in NOT_CONFIGURABLE | {"out"}}
    for key, value in table.items():
        dest = key.replace("-", "_")
        if dest not in actions:
            valid = ", ".join(sorted(d.replace("_", "-") for d in actions))
            fail(f"unknown option {key!r}; options: {valid}")
        action = actions[dest]
        for group in parser._mutually_exclusive_groups:
            if action in group._group_actions:
                for other in group._group_actions:
                    other.default = None
                group.required = False
        action.default = option_value(action, key, value, str(folder), fail)
        action.required = False


def _settings(config, tables, argv, where):
    """``(TrackSettings, resolved configuration)`` of the ``--config`` file, the manifest
    ``tables`` (``(table, folder)``, later ones winning) and ``argv`` (winning over all)."""
    from .commands.track import settings_from_args

    parser = _track_parser()
    if config is not None:
        apply_config(parser, config, argv)
    for table, folder in tables:
        _apply_table(parser, table, folder, where)
    try:
        args = parser.parse_args(argv)
        check_exclusive(parser, args)
    except InputError as exc:
        raise InputError(str(exc), where) from None
    if args.chunks:
        raise InputError("chunks is an option of glpose track: a batch tracks each trial "
                         "whole, several trials at once (--workers)", where)
    return settings_from_args(args), resolved_config(parser, args)


def check_config(config):
    """Raise InputError (naming the file and key) if the ``--config`` file ``config`` is not a
    valid ``glpose track`` configuration."""
    if config is not None:
        apply_config(_track_parser(), config)


# --- finding trials ---------------------------------------------------------------------------


def _subfolders(folder, skip=()):
    from .video import natural_key

    out = [p for p in Path(folder).iterdir() if p.is_dir() and not p.name.startswith(".")
           and p.name not in NOT_TRIALS and p.resolve() not in skip]
    return sorted(out, key=lambda p: natural_key(p.name))


def _calibration_in(folder, itself=False):
    """The calibration a trial, session or root ``folder`` holds (module docstring), or None."""
    if (folder / "calibration.toml").is_file():
        return folder / "calibration.toml"
    calib = folder / "calibration"
    if calib.is_dir():
        tomls = sorted(calib.glob("*.toml"))
        return tomls[0] if len(tomls) == 1 and detect_format(calib) is None else calib
    if itself and detect_format(folder) is not None:
        return folder
    return None


def find_trials(root, out=None, config=None):
    """The trials of the folder tree ``root``: every ``root/<session>/<trial>/`` (module
    docstring), in natural order.

    Parameters
    ----------
    root : str or os.PathLike
    out : str or os.PathLike, optional
        The batch's output folder: left out of the search when it lies inside ``root``.
    config : str or os.PathLike, optional
        A ``glpose track --config`` file: the options of every trial.

    Returns
    -------
    list of Trial
        A trial without a calibration, or whose options are refused, has ``error`` set.

    Raises
    ------
    InputError
        If ``root`` is not a folder, holds no trial, or ``config`` is not valid.
    """
    root = Path(root)
    if not root.is_dir():
        raise InputError("not a folder (expected ROOT/<session>/<trial>/ folders, or a "
                         "manifest .toml)", root)
    check_config(config)
    skip = {Path(out).resolve()} if out is not None else set()
    trials = []
    for session in _subfolders(root, skip):
        for folder in _subfolders(session, skip):
            name = f"{session.name}/{folder.name}"
            calib = (_calibration_in(folder, itself=True) or _calibration_in(session)
                     or _calibration_in(root))
            if calib is None:
                trials.append(Trial(name, error=f"{folder}: no calibration: looked for "
                                    f"calibration.toml or calibration/ in {folder}, {session} "
                                    f"and {root}, and a camera layout in {folder}"))
                continue
            masks = folder / MASKS
            source = ["--masks", str(masks)] if masks.is_dir() else ["--video-dir", str(folder)]
            trials.append(_trial(name, config, [], ["--calib", str(calib), *source], folder))
    if not trials:
        raise InputError("holds no trial: expected ROOT/<session>/<trial>/ folders, each with "
                         "a calibration (calibration.toml or calibration/, here or above) and "
                         "masks/ or camera videos", root)
    return trials


def _trial(name, config, tables, argv, where):
    try:
        settings, resolved = _settings(config, tables, argv + ["--out", "."], where)
    except InputError as exc:
        return Trial(name, error=str(exc))
    return Trial(name, settings, resolved)


def _check_name(name, path, k):
    where = f"[[trial]] {k + 1}"
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"{where} needs a name (its output folder, e.g. \"s1/t1\")", path)
    parts = PurePosixPath(name).parts
    if (name.startswith("/") or "\\" in name or any(p in (".", "..") for p in parts)
            or any(ord(c) < 32 for c in name)):
        raise InputError(f"{where}: name {name!r} must be a relative folder path without "
                         "'.', '..' or backslashes", path)
    return "/".join(parts)


def read_manifest(path, config=None):
    """The trials a manifest TOML file lists (module docstring), in its order.

    Raises
    ------
    InputError
        If the file is not TOML, has keys other than ``defaults`` and ``trial``, a trial
        without a valid ``name``, or two trials of one name. A trial whose options are
        refused is returned with ``error`` set (the others still run).
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(exc.strerror or str(exc), path) from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"not valid TOML: {exc}", path) from None
    unknown = sorted(set(data) - {"defaults", "trial"})
    if unknown:
        raise InputError(f"unknown key(s) {', '.join(unknown)}; a manifest has a [defaults] "
                         "table and [[trial]] tables", path)
    defaults, tables = data.get("defaults", {}), data.get("trial", [])
    if not isinstance(defaults, dict) or not isinstance(tables, list) or not all(
            isinstance(t, dict) for t in tables):
        raise InputError("[defaults] must be a table and trial an array of [[trial]] tables",
                         path)
    if not tables:
        raise InputError("lists no [[trial]]", path)
    check_config(config)
    folder, trials, seen = path.parent, [], set()
    for k, table in enumerate(tables):
        name = _check_name(table.get("name"), path, k)
        if name in seen:
            raise InputError(f"two trials are named {name!r}", path)
        seen.add(name)
        options = {key: v for key, v in table.items() if key != "name"}
        trials.append(_trial(name, config, [(defaults, folder), (options, folder)], [],
                             f"{path}: [[trial]] {name}"))
    return trials


def load_trials(root, out=None, config=None):
    """:func:`read_manifest` when ``root`` is a ``.toml`` file, else :func:`find_trials`."""
    if Path(root).suffix.lower() == ".toml" and not Path(root).is_dir():
        return read_manifest(root, config)
    return find_trials(root, out, config)
