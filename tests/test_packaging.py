"""The wheel ships assets/ and shaders/, and an installed glpose finds them from anywhere."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    pytest.importorskip("setuptools")
    pytest.importorskip("wheel")
    src = tmp_path_factory.mktemp("src")  # build from a copy: no build/ in the checkout
    for name in ("pyproject.toml", "README.md", "glpose", "assets", "shaders"):
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy(ROOT / name, src / name)
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "--quiet", "-w", str(out), str(src)], check=True)
    (path,) = out.glob("glpose-*.whl")
    return path


def test_wheel_contains_assets_and_shaders(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for asset in (ROOT / "assets").rglob("*"):
        if asset.is_file() and asset.suffix in (".obj", ".json", ".toml"):
            assert f"glpose/assets/{asset.relative_to(ROOT / 'assets').as_posix()}" in names
    for shader in (ROOT / "shaders").glob("*"):
        if shader.suffix in (".glsl", ".vert", ".frag", ".comp", ".geom"):
            assert f"glpose/shaders/{shader.name}" in names
    assert any(n.endswith("entry_points.txt") for n in names)


def test_installed_wheel_loads_its_assets_from_another_directory(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = (
        "import glpose.resources as r, glpose.body as b, glpose.cli as c;"
        "m = b.BodyModel(max_level=1);"
        "print(r.asset_path('rigs', 'studio.toml'));"
        "print(len(m.faces));"
        "print(len(c.build_parser()._subparsers._group_actions[0].choices))"
    )
    env = {"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin"}
    done = subprocess.run([sys.executable, "-c", code], cwd=elsewhere, env=env,
                          capture_output=True, text=True, check=True)
    asset, quads, commands = done.stdout.split()
    assert Path(asset).is_relative_to(site)  # found inside the installed package
    assert int(quads) > 100
    from glpose.commands import COMMANDS

    assert int(commands) == len(COMMANDS)  # every subcommand module ships in the wheel
