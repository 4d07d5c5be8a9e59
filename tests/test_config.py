"""``--config FILE.toml`` for ``fit`` and ``track``: options from a file, the command line
winning, clear errors, and the resolved configuration that repeats a run exactly."""

import json
import tomllib

import pytest
from _truth_sequence import save_truth_sequence

from glpose.calibration import load_rig
from glpose.cli import main
from glpose.resources import asset_path

STUDIO = str(asset_path("rigs", "studio.toml"))


@pytest.fixture
def sequence(gl_session, tmp_path):
    """Two frames of masks of the ground-truth pose, the second with the elbow moved."""
    save_truth_sequence(gl_session, tmp_path / "data" / "masks")
    return tmp_path / "data"


def _rows(folder):
    return [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]


@pytest.mark.gl
def test_track_config_file_resolved_and_repeated(sequence, tmp_path):
    config = sequence / "track.toml"  # relative paths: from the file's folder
    config.write_text(f'calib = "{STUDIO}"\nmasks = "masks"\nscale = 0.25\nparticles = 8\n'
                      'seed = 3\nno-overlay = true\nexport-up = "z"\nfps = 10\n')
    out = tmp_path / "run"
    assert main(["track", "--config", str(config), "--seed", "4", "--quiet",
                 "--out", str(out)]) == 0
    resolved = tomllib.loads((out / "config.toml").read_text())
    assert resolved["masks"] == str((sequence / "masks").resolve())
    assert resolved["particles"] == 8 and resolved["scale"] == 0.25
    assert resolved["seed"] == 4  # the command line wins over the file
    assert resolved["export-up"] == "z" and resolved["no-overlay"] is True
    assert resolved["out"] == str(out.resolve())
    rows = _rows(out)
    assert all(r["seed"] == 4 for r in rows)
    again = tmp_path / "again"  # the resolved file repeats the run
    assert main(["track", "--config", str(out / "config.toml"), "--quiet",
                 "--out", str(again)]) == 0
    assert [r["pose_vector"] for r in _rows(again)] == [r["pose_vector"] for r in rows]
    assert (again / "motion.bvh").read_text() == (out / "motion.bvh").read_text()


@pytest.mark.parametrize("text, message", [
    ("particles = 8\nbogus = 1\n", "unknown option 'bogus'"),
    ("particles = 'many'\n", "particles: must be a positive integer"),
    ("particles = [8]\n", "particles must be a single value"),
    ("up = [0, 1]\n", "up must have 3 values"),
    ("no-crop = 1\n", "no-crop must be true or false"),
    ("method = 'fast'\n", "method must be one of"),
    ("particles = = 8\n", "not valid TOML"),
    ("particles = 10.0\n", "particles: must be a positive integer"),  # the default, as a float
    ("backdrop = true\n", "backdrop: True is not a value"),
    ('masks = "m"\nvideo-dir = "v"\n', "masks, video-dir exclude each other"),
])
def test_bad_config_names_the_file_and_key(tmp_path, capsys, text, message):
    config = tmp_path / "bad.toml"
    config.write_text(text)
    with pytest.raises(SystemExit) as exit_:
        main(["track", "--config", str(config), "--calib", STUDIO, "--masks", str(tmp_path),
              "--out", str(tmp_path / "out")])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert str(config) in err and message in err, err
    assert not (tmp_path / "out").exists()


def test_config_supplies_required_options_and_sources(tmp_path, capsys):
    """A file may give what the command line would have to (--calib, --out, the source);
    the command line still picks another source of the same group."""
    config = tmp_path / "c.toml"
    config.write_text(f'calib = "{STUDIO}"\nvideos = {{cam1 = "a.avi"}}\nout = "o"\n')
    from glpose.cli import _configured, build_parser

    (tmp_path / "broken.toml").write_text("bogus = 1\n")
    with pytest.raises(SystemExit) as exit_:  # help does not read (or choke on) the file
        main(["track", "--config", str(tmp_path / "broken.toml"), "--help"])
    assert exit_.value.code == 0 and "--config FILE.toml" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exit_:  # an abbreviated option of the file's group
        _configured(build_parser(), ["track", "--config", str(config), "--video-d", "d"])
    assert exit_.value.code == 2 and "exclude each other" in capsys.readouterr().err

    args = _configured(build_parser(), ["track", "--config", str(config)])
    assert args.videos == [f"cam1={tmp_path / 'a.avi'}"] and args.out == tmp_path / "o"
    args = _configured(build_parser(), ["track", "--config", str(config), "--masks", "m"])
    assert args.videos is None and str(args.masks) == "m"


@pytest.mark.gl
def test_fit_config_writes_its_resolved_configuration(sequence, tmp_path):
    frame = tmp_path / "frame"  # fit reads DIR/<camera>.png: the first frame of each camera
    frame.mkdir()
    for cam in load_rig(STUDIO):
        (frame / f"{cam.name}.png").write_bytes(
            (sequence / "masks" / cam.name / "000000.png").read_bytes())
    config = tmp_path / "fit.toml"
    config.write_text(f'calib = "{STUDIO}"\nmasks = "frame"\nmethod = "hierarchical"\n'
                      'scale = 0.25\n')
    out = tmp_path / "result.json"
    assert main(["fit", "--config", str(config), "--quiet", "--out", str(out)]) == 0
    resolved = tomllib.loads((tmp_path / "result.config.toml").read_text())
    assert resolved["method"] == "hierarchical" and resolved["masks"] == str(frame.resolve())
    assert json.loads(out.read_text())["method"] == "hierarchical"
    assert main(["fit", "--config", str(config), "--quiet", "--out", str(out)]) == 2  # exists
