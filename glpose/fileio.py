"""Safe output files: never replace a file unless asked, and write atomically.

Every glpose output goes through :func:`write_bytes_atomic`: the data is written to a
temporary file in the target's folder and renamed over the target (``os.replace``), so a
crash never leaves a half-written result and an existing file survives a refused write.
"""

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
    if os.path.exists(path) and not overwrite:
        raise FileExistsError(f"{path}: already exists (pass --overwrite, or overwrite=True, "
                              "to replace it)")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"{path}: folder {folder} does not exist")
    return path


def refuse_existing(paths, overwrite=False):
    """Before doing any work: raise if any of ``paths`` (None entries skipped) exists and
    ``overwrite`` is False. Folders need not exist yet."""
    if overwrite:
        return
    for path in paths:
        if path is not None and os.path.exists(path):
            raise FileExistsError(f"{os.fspath(path)}: already exists (pass --overwrite, or "
                                  "overwrite=True, to replace it)")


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
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    return path


def write_text_atomic(path, text, overwrite=False):
    """Write UTF-8 ``text`` (``\\n`` line ends) to ``path`` atomically."""
    return write_bytes_atomic(path, text.encode("utf-8"), overwrite)


def write_json(path, data, overwrite=False):
    """Write ``data`` as indented JSON atomically."""
    return write_text_atomic(path, json.dumps(data, indent=2) + "\n", overwrite)


def write_png(path, image, overwrite=False):
    """Write an RGB (h, w, 3) or grey (h, w) uint8 image as PNG atomically."""
    import cv2  # only image writers need OpenCV; keeps ``import glpose.skeleton`` light

    image = np.asarray(image, np.uint8)
    bgr = image[..., ::-1] if image.ndim == 3 else image
    ok, data = cv2.imencode(".png", np.ascontiguousarray(bgr))
    if not ok:
        raise ValueError(f"{os.fspath(path)}: the image could not be encoded as PNG")
    return write_bytes_atomic(path, data.tobytes(), overwrite)
