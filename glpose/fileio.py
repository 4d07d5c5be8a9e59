"""Safe output files: never replace a file unless asked, and write atomically.

Every glpose output goes through :func:`write_bytes_atomic`: the data is written to a
temporary file in the target's folder and renamed over the target (``os.replace``), so a
crash never leaves a half-written result and an existing file survives a refused write.
"""

import contextlib
import json
import os
import tempfile

import numpy as np


def check_writable(path, overwrite=False):
    """Raise if ``path`` exists and ``overwrite`` is False, or its folder is missing.

    Raises
    ------
    FileExistsError, FileNotFoundError
    """
    path = os.fspath(path)
    if os.path.lexists(path) and not overwrite:
        raise FileExistsError(f"{path}: already exists (pass --overwrite, or overwrite=True, "
                              "to replace it)")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"{path}: folder {folder} does not exist")
    return path


def refuse_existing(paths, overwrite=False):
    """Before doing any work: raise if any of ``paths`` (None entries skipped) exists and
    ``overwrite`` is False, or (even with ``overwrite``) if the nearest existing folder above
    one is not a folder, so that its writer would fail after the work. Folders need not
    exist yet.

    Raises
    ------
    FileExistsError, NotADirectoryError
    """
    for path in paths:
        if path is None:
            continue
        path = os.fspath(path)
        if os.path.lexists(path) and not overwrite:
            raise FileExistsError(f"{path}: already exists (pass --overwrite, or "
                                  "overwrite=True, to replace it)")
        parent = os.path.dirname(os.path.abspath(path))
        while not os.path.lexists(parent):
            parent = os.path.dirname(parent)
        if not os.path.isdir(parent):
            raise NotADirectoryError(f"{parent}: exists and is not a folder, so {path} cannot "
                                     "be written")


def write_bytes_atomic(path, data, overwrite=False):
    """Write ``data`` (bytes) to ``path`` atomically; returns the path as a string."""
    path = check_writable(path, overwrite)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as exc:
        discard(tmp)
        if exc.filename is None:  # a failed write (a full disk) names no file by itself
            raise OSError(exc.errno, exc.strerror or str(exc), path) from exc
        raise
    except BaseException:
        discard(tmp)
        raise
    return path


def write_text_atomic(path, text, overwrite=False):
    """Write UTF-8 ``text`` (``\\n`` line ends) to ``path`` atomically."""
    return write_bytes_atomic(path, text.encode("utf-8"), overwrite)


def json_text(data, path=None, indent=None):
    """``data`` as strict JSON text: NaN and Infinity, which JSON does not have, raise
    ValueError naming ``path`` instead of being written."""
    try:
        return json.dumps(data, indent=indent, allow_nan=False)
    except ValueError:
        where = f"{os.fspath(path)}: " if path is not None else ""
        raise ValueError(f"{where}refusing to write a non-finite number (NaN or Infinity), "
                         "which JSON cannot hold") from None


def write_json(path, data, overwrite=False):
    """Write ``data`` as indented strict JSON (:func:`json_text`) atomically."""
    return write_text_atomic(path, json_text(data, path, indent=2) + "\n", overwrite)


def temporary_path(path, suffix=None):
    """A new, empty file beside ``path`` with a unique hidden name (created exclusively, so it
    never follows a link or reuses a file), for writers that need a file name, such as video
    writers, before the result is renamed to ``path`` (:func:`commit`).

    ``suffix`` (default: ``path``'s extension) ends the name, so that writers that pick a
    container by extension still see it.
    """
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1] if suffix is None else suffix
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=f".tmp{suffix}",
                               dir=folder)
    try:
        os.close(fd)
        os.chmod(tmp, 0o644)
    except BaseException:  # a signal (Ctrl-C, SIGTERM) before the caller holds the name
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return tmp


def commit(tmp, path, overwrite=False):
    """Rename the finished temporary file ``tmp`` to ``path`` (refusing an existing ``path``
    unless ``overwrite``); the temporary file is removed when the rename is refused."""
    try:
        check_writable(path, overwrite)
        os.replace(tmp, path)
    except BaseException:
        discard(tmp)
        raise
    return os.fspath(path)


def discard(tmp):
    """Remove a temporary file if it is still there (never raises)."""
    try:
        os.remove(tmp)
    except OSError:
        pass


def write_png(path, image, overwrite=False):
    """Write an RGB (h, w, 3) or grey (h, w) uint8 image as PNG atomically."""
    import cv2  # only image writers need OpenCV; keeps ``import glpose.skeleton`` light

    image = np.asarray(image, np.uint8)
    bgr = image[..., ::-1] if image.ndim == 3 else image
    ok, data = cv2.imencode(".png", np.ascontiguousarray(bgr))
    if not ok:
        raise ValueError(f"{os.fspath(path)}: the image could not be encoded as PNG")
    return write_bytes_atomic(path, data.tobytes(), overwrite)
