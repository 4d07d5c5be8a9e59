"""Locate the files that ship with glpose: ``assets/`` and ``shaders/``.

In the repository both folders are top-level; in a wheel they are installed as the data
packages ``glpose/assets`` and ``glpose/shaders`` (see ``[tool.setuptools]`` in
pyproject.toml). Both layouts are searched, the installed one first.
"""

from functools import cache
from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


@cache
def _root(name):
    for candidate in (_PACKAGE_DIR / name, _PACKAGE_DIR.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(
        f"glpose's {name}/ folder was not found beside {_PACKAGE_DIR}; the installation is "
        "incomplete (reinstall with `pip install .` from the repository)"
    )


def asset_path(*parts):
    """Path of a file under ``assets/``, e.g. ``asset_path("rigs", "studio.toml")``.

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    """
    path = _root("assets").joinpath(*parts)
    if not path.exists():
        raise FileNotFoundError(f"glpose asset not found: {path}")
    return path


def shader_path(name):
    """Path of a GLSL file under ``shaders/``."""
    path = _root("shaders") / name
    if not path.exists():
        raise FileNotFoundError(f"glpose shader not found: {path}")
    return path
