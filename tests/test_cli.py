"""The glpose command line: help for every command, outputs, and clean errors (exit 2)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import trimesh

from glpose.cli import build_parser, main
from glpose.commands import COMMANDS

ROOT = Path(__file__).resolve().parents[1]


def run_cli(*argv, cwd=None):
    """Run ``python -m glpose`` in a subprocess, importing this checkout's glpose."""
    path = os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])
    env = {**os.environ, "PYTHONPATH": path}
    return subprocess.run([sys.executable, "-m", "glpose", *map(str, argv)], cwd=cwd,
                          capture_output=True, text=True, env=env)


def test_every_command_has_help(capsys):
    for name in COMMANDS:
        with pytest.raises(SystemExit) as e:
            main([name, "--help"])
        assert e.value.code == 0
        assert "usage: glpose" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["calib", "convert", "--help"])
    assert "OUT.toml" in capsys.readouterr().out
    assert set(COMMANDS) <= set(build_parser()._subparsers._group_actions[0].choices)


def test_model_export_and_joints(tmp_path, capsys):
    pose = tmp_path / "pose.json"
    pose.write_text(json.dumps({"dof": {n: 0.0 for n in (
        "root_x root_y root_z alpha0 beta0 gamma0 alpha1 gamma1 alpha2 gamma2 alpha3 beta3 "
        "gamma3 alpha4 alpha5 gamma5 alpha6 beta6 gamma6 alpha7").split()}}))
    out = tmp_path / "body.ply"
    assert main(["model", "--pose", str(pose), "--level", "1", "--export", str(out),
                 "--joints", str(tmp_path / "j.json")]) == 0
    assert len(trimesh.load(out, process=False).faces) == 2 * 976
    joints = json.loads((tmp_path / "j.json").read_text())["joints"]
    assert joints["head_top"][2] == pytest.approx(0.78)
    # refuses to overwrite
    assert main(["model", "--level", "1", "--export", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err


@pytest.mark.parametrize("argv,message", [
    (["model", "--pose", "missing.json", "--export", "x.obj"], "missing.json: file not found"),
    (["model", "--export", "x.stl"], "unsupported mesh format"),
    (["calib", "show", "nowhere.toml"], "nowhere.toml"),
])
def test_bad_input_is_one_message_and_exit_2(tmp_path, argv, message):
    done = run_cli(*argv, cwd=tmp_path)
    assert done.returncode == 2
    assert message in done.stderr
    assert "Traceback" not in done.stderr


def test_bad_pose_and_toml_messages(tmp_path):
    (tmp_path / "p.json").write_text('{"dof": {"root_x": 0}}')
    done = run_cli("model", "--pose", "p.json", "--export", "x.obj", cwd=tmp_path)
    assert done.returncode == 2 and "p.json: missing DOF root_y" in done.stderr
    (tmp_path / "empty.toml").write_text("[metadata]\nup = [0, 0, 1]\n")
    done = run_cli("calib", "show", "empty.toml", cwd=tmp_path)
    assert done.returncode == 2 and "empty.toml" in done.stderr and "Traceback" not in done.stderr
    done = run_cli("--debug", "calib", "show", "empty.toml", cwd=tmp_path)
    assert "Traceback" in done.stderr


def test_calib_convert_and_show(tmp_path, capsys):
    from glpose.resources import asset_path

    out = tmp_path / "rig.toml"
    assert main(["calib", "convert", str(asset_path("rigs", "studio.toml")), str(out)]) == 0
    assert main(["calib", "show", str(out)]) == 0
    text = capsys.readouterr().out
    for name in ("left", "centre", "right", "top"):
        assert name in text
    assert main(["calib", "convert", str(asset_path("rigs", "studio.toml")), str(out)]) == 2
