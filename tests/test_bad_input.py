"""Hostile but realistic input: one clear message, exit status 2, no traceback, nothing lost.

Every row of :data:`CASES` builds its inputs in a fresh folder, runs one command in process and
checks the promise of the README: the exit code, a message that names the file or option at
fault, no traceback, and a folder that holds exactly what it held before (nothing new, nothing
overwritten, nothing written elsewhere: every input and output of a case lives in that folder).
"""

import hashlib
import json
import os
import tomllib
from pathlib import Path

import cv2
import numpy as np
import pytest
import tomli_w

from glpose.calibration import load_rig
from glpose.cli import main
from glpose.errors import InputError
from glpose.resources import asset_path
from glpose.segment import save_masks

STUDIO = asset_path("rigs", "studio.toml")
POSE = asset_path("poses", "seated_ground_truth.json")
NAMES = ("left", "centre", "right", "top")


# --- helpers ------------------------------------------------------------------------------------


def snapshot(root):
    """``{relative path: ("file", sha1) | ("link", target) | ("dir",)}`` of a tree, links
    not followed."""
    out = {}
    for folder, dirs, files in os.walk(root, followlinks=False):
        for name in dirs + files:
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            if os.path.islink(path):
                out[rel] = ("link", os.readlink(path))
            elif os.path.isdir(path):
                out[rel] = ("dir",)
            else:
                with open(path, "rb") as f:
                    out[rel] = ("file", hashlib.sha1(f.read()).hexdigest())
    return out


def run(argv, capsys):
    """``main(argv)`` in process: (exit code, stdout, stderr); argparse's exits included."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = e.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def studio_text():
    return Path(STUDIO).read_text()


def rig_with_name(tmp, name):
    """The studio rig with camera ``left`` renamed to ``name`` (a TOML string)."""
    path = tmp / "rig.toml"
    path.write_text(studio_text().replace('name = "left"', f"name = {json.dumps(name)}"))
    return path


def rig_in_mm(tmp):
    """The studio rig with its translations written in millimetres and no unit metadata."""
    data = tomllib.loads(studio_text())
    for table in data.values():
        if "translation" in table:
            table["translation"] = [1000 * v for v in table["translation"]]
    data["metadata"].pop("glpose_units", None)
    path = tmp / "rig_mm.toml"
    path.write_text(tomli_w.dumps(data))
    return path


@pytest.fixture(scope="module")
def studio_masks(gl_session):
    """Silhouettes of the ground-truth pose in the studio rig: ``{camera: (h, w) bool}``."""
    from glpose.body import BodyModel
    from glpose.skeleton import Pose
    from glpose.synthetic import camera_images

    rig = load_rig(STUDIO)
    masks = camera_images(BodyModel(up=rig.up), rig, Pose.load(POSE).vector, ctx=gl_session)[0]
    return {c.name: m for c, m in zip(rig, masks)}


def write_masks(folder, masks, change=None):
    folder.mkdir(parents=True, exist_ok=True)
    for name, mask in masks.items():
        image = mask.astype(np.uint8) * 255
        if change is not None and name == "left":
            image = change(image)
        cv2.imwrite(str(folder / f"{name}.png"), image)
    return folder


def write_sequence(folder, masks, frames=(0, 1)):
    for index in frames:
        save_masks(folder, index, masks)
    return folder


def write_chroma_frames(folder, masks, frames=2):
    """Per camera a folder of ``frames`` BGR images: a grey person on a blue backdrop."""
    spec = []
    for name, mask in masks.items():
        sub = folder / name
        sub.mkdir(parents=True)
        for k in range(frames):
            image = np.zeros(mask.shape + (3,), np.uint8)
            image[:] = (200, 40, 20)  # BGR blue
            image[mask] = (128, 128, 128)
            cv2.imwrite(str(sub / f"{k:04d}.png"), image)
        spec.append(f"{name}={sub}")
    return spec


# --- cases --------------------------------------------------------------------------------------
# Each case: (setup(tmp, masks) -> argv, expected exit code, text the message must contain).


def _track_masks(tmp, masks, *extra):
    write_sequence(tmp / "seq", masks)
    return ["track", "--calib", STUDIO, "--masks", tmp / "seq", "--scale", "0.25", "--quiet",
            "--out", tmp / "out", *extra]


def _with_rig(argv, rig):
    argv[argv.index("--calib") + 1] = rig
    return argv


def _part_leftover(tmp, masks):
    argv = _track_masks(tmp, masks)
    (tmp / "out").mkdir()
    (tmp / "out" / "results.jsonl.part").write_text('{"frame": 0}\n')
    return argv


def _part_symlink(tmp, masks, *extra):
    argv = _track_masks(tmp, masks, *extra)
    (tmp / "out").mkdir()
    (tmp / "victim.txt").write_text("the user's own file\n")
    os.symlink(tmp / "victim.txt", tmp / "out" / "results.jsonl.part")
    return argv


def _render(tmp, rig, *extra):
    return ["render", "--calib", rig, "--pose", POSE, "--out", tmp / "out", *extra]


def _fit(tmp, masks, rig=STUDIO, change=None, *extra):
    write_masks(tmp / "masks", masks, change)
    return ["fit", "--calib", rig, "--masks", tmp / "masks", "--scale", "0.25", "--quiet",
            "--out", tmp / "result.json", *extra]


def _opencv(tmp, text):
    (tmp / "calib").mkdir()
    (tmp / "calib" / "cam1.xml").write_bytes(text)
    return ["calib", "show", tmp / "calib" / "cam1.xml"]


XML_MATRIX = (b'<?xml version="1.0"?>\n<opencv_storage>\n<CameraMatrix type_id="opencv-matrix">'
              b"<rows>3</rows><cols>%d</cols><dt>d</dt><data>%s</data></CameraMatrix>\n"
              b"</opencv_storage>\n")


def _easymocap(tmp, masks):
    (tmp / "calib").mkdir()
    (tmp / "calib" / "intri.yml").write_bytes(b"%YAML:1.0\n---\nnames: [\x00\x01 garbage")
    (tmp / "calib" / "extri.yml").write_text("%YAML:1.0\n---\n")
    return ["calib", "show", tmp / "calib"]


def _huge_rig(tmp, masks):
    path = tmp / "rig.toml"
    data = tomllib.loads(studio_text())
    data["cam_0"]["size"] = [100000000, 480]
    path.write_text(tomli_w.dumps(data))
    return _render(tmp, path)


def _shape(tmp, masks, data):
    (tmp / "shape.json").write_text(json.dumps(data))
    return ["model", "--shape", tmp / "shape.json", "--export", tmp / "body.obj"]


def _inverted(image):
    return 255 - image


def _white(image):
    return np.full_like(image, 255)


def _existing(tmp, *names):
    for name in names:
        path = tmp / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("the user's earlier output\n")


def _track_videos(tmp, masks, *extra):
    spec = write_chroma_frames(tmp / "frames", masks)
    return ["track", "--calib", STUDIO, "--videos", *spec, "--segment", "chroma", "--scale",
            "0.25", "--quiet", "--out", tmp / "out", *extra]


def _existing_overlay(tmp, masks):
    argv = _track_videos(tmp, masks)
    _existing(tmp, "out/overlay_top.mp4")
    return argv


def _existing_dump(tmp, masks):
    argv = _fit(tmp, masks, STUDIO, None, "--dump", tmp / "dump")
    _existing(tmp, "dump/overlap_sheet.png")
    return argv


def _existing_joints(tmp, masks):
    _existing(tmp, "joints.json")
    return ["model", "--export", tmp / "body.obj", "--joints", tmp / "joints.json"]


def _existing_mesh(tmp, masks):
    argv = _track_masks(tmp, masks, "--meshes", "obj")
    _existing(tmp, "out/meshes/frame_000001.obj")
    return argv


def _existing_saved_mask(tmp, masks):
    argv = _track_videos(tmp, masks, "--save-masks", tmp / "saved")
    _existing(tmp, "saved/right/000001.png")
    return argv


def _meshes_blocked(tmp, masks):
    argv = _track_masks(tmp, masks, "--meshes", "obj")
    _existing(tmp, "out/meshes")
    return argv


def _easymocap_names(tmp, masks):
    (tmp / "calib").mkdir()
    (tmp / "calib" / "intri.yml").write_text("%YAML:1.0\n---\nnames:\n  - [1, 2]\n")
    (tmp / "calib" / "extri.yml").write_text("%YAML:1.0\n---\n")
    return ["calib", "show", tmp / "calib"]


def _missing_mask(tmp, masks):
    argv = _track_masks(tmp, masks)
    os.remove(tmp / "seq" / "top" / "000001.png")
    return argv


def _binary_json(tmp, masks, data):
    (tmp / "pose.json").write_bytes(data)
    return _render(tmp, STUDIO, "--pose", tmp / "pose.json")


def _svoboda(tmp, masks, pmat, res):
    (tmp / "cal").mkdir()
    (tmp / "cal" / "camera1.Pmat.cal").write_bytes(pmat)
    if res is not None:
        (tmp / "cal" / "Res.dat").write_bytes(res)
    return ["calib", "show", tmp / "cal"]


PMAT = b"600 0 320 0\n0 600 240 0\n0 0 1 3\n"


def _truncated_video(tmp, masks):
    argv = _track_videos(tmp, masks)
    video = tmp / "top.avi"
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 25, (640, 480))
    for _ in range(10):
        writer.write(np.full((480, 640, 3), 90, np.uint8))
    writer.release()
    data = video.read_bytes()
    video.write_bytes(data[: len(data) // 8])
    i = argv.index("--videos")
    argv[i + 1:i + 5] = [a if not str(a).startswith("top=") else f"top={video}"
                         for a in argv[i + 1:i + 5]]
    return argv


def _wrong_plate(tmp, masks):
    spec = write_chroma_frames(tmp / "frames", masks)
    plates = []
    for name in masks:
        size = (320, 240) if name == "right" else (640, 480)
        cv2.imwrite(str(tmp / f"plate_{name}.png"), np.zeros(size[::-1] + (3,), np.uint8))
        plates.append(f"{name}={tmp / f'plate_{name}.png'}")
    return ["track", "--calib", STUDIO, "--videos", *spec, "--segment", "background",
            "--background", *plates, "--quiet", "--out", tmp / "out"]


def _deep_json(tmp, masks):
    (tmp / "pose.json").write_text("[" * 100000 + "]" * 100000)
    return _render(tmp, STUDIO, "--pose", tmp / "pose.json")


def _deep_toml(tmp, masks):
    (tmp / "rig.toml").write_text("a = " + "[" * 100000 + "]" * 100000 + "\n")
    return _render(tmp, tmp / "rig.toml")


CASES = {
    # HIGH 1-3: the partial results file
    "part-left-over": (_part_leftover, 2, "results.jsonl.part: a partial run is here"),
    "part-symlink-resume": (lambda t, m: _part_symlink(t, m, "--resume"), 2, "symbolic link"),
    "part-symlink": (_part_symlink, 2, "results.jsonl.part"),
    # HIGH 4: camera names become file names
    "camera-escapes": (lambda t, m: _render(t, rig_with_name(t, "../../escape")), 2,
                       "'../../escape' cannot be a file name"),
    "camera-absolute": (lambda t, m: _render(t, rig_with_name(t, "/tmp/glpose-x")), 2,
                        "rig.toml: camera name '/tmp/glpose-x'"),
    "camera-slash-fit": (lambda t, m: _fit(t, m, rig_with_name(t, "a/b")), 2, "camera name 'a/b'"),
    "camera-slash-track": (lambda t, m: _with_rig(_track_masks(t, m), rig_with_name(t, "a/b")),
                           2, "camera name 'a/b'"),
    "camera-empty": (lambda t, m: _fit(t, m, rig_with_name(t, "")), 2, "camera name ''"),
    "camera-escape-char": (lambda t, m: _render(t, rig_with_name(t, "\x1b[31mred")), 2,
                           "\\x1b[31mred"),
    "camera-newline": (lambda t, m: _render(t, rig_with_name(t, "a\nb")), 2, "'a\\nb'"),
    # HIGH 5
    "fps-zero": (lambda t, m: _track_masks(t, m, "--fps", "0"), 2, "--fps: must be a frame rate"),
    "fps-tiny": (lambda t, m: _track_masks(t, m, "--fps", "1e-310"), 2, "--fps"),
    "fps-negative": (lambda t, m: _track_masks(t, m, "--fps", "-25"), 2, "--fps"),
    # MED 7: malformed OpenCV FileStorage files
    "xml-garbage": (lambda t, m: _opencv(t, b"garbage \x00\x01 stuff"), 2, "cam1.xml: not a"),
    "xml-empty": (lambda t, m: _opencv(t, b""), 2, "cam1.xml"),
    "xml-nan": (lambda t, m: _opencv(t, XML_MATRIX % (3, b"nan 0 1 0 1 1 0 0 1")), 2,
                "cam1.xml: node CameraMatrix is malformed"),
    "xml-rows-cols": (lambda t, m: _opencv(t, XML_MATRIX % (4, b"1 0 1 0 1 1 0 0 1")), 2,
                      "cam1.xml: node CameraMatrix is malformed"),
    "easymocap-garbage": (_easymocap, 2, "intri.yml"),
    # MED 9: sizes too large
    "render-scale-1000": (lambda t, m: _render(t, STUDIO, "--scale", "1000"), 2, "--scale"),
    "rig-size-1e8": (_huge_rig, 2, "rig.toml: camera 'left': size 100000000x480 is larger"),
    # MED 10: option values
    "grid-zero": (lambda t, m: ["boundary", "--grid", "0", "--out", t / "b"], 2, "--grid"),
    "grid-negative": (lambda t, m: ["boundary", "--grid", "-1", "--out", t / "b"], 2, "--grid"),
    "grid-nan": (lambda t, m: ["boundary", "--grid", "nan", "--out", t / "b"], 2, "--grid"),
    "up-zero": (lambda t, m: _render(t, STUDIO, "--up", "0", "0", "0"), 2, "--up must be"),
    "up-zero-convert": (lambda t, m: ["calib", "convert", STUDIO, t / "x.toml", "--up", "0", "0",
                                      "0"], 2, "--up must be"),
    "seed-negative": (lambda t, m: _fit(t, m, STUDIO, None, "--seed", "-1"), 2, "--seed"),
    "soak-scale-zero": (lambda t, m: ["bench", "--soak-scale", "0"], 2, "--soak-scale"),
    "seconds-negative": (lambda t, m: ["bench", "--seconds", "-1"], 2, "--seconds"),
    "soak-negative": (lambda t, m: ["bench", "--soak", "-5"], 2, "--soak"),
    "size-zero": (lambda t, m: ["calib", "show", STUDIO, "--size", "0", "480"], 2, "--size"),
    # MED 11: the units of a shape file
    "shape-mm-without-units": (lambda t, m: _shape(t, m, {"torso_length": 480}), 2,
                               "shape.json: shape entry 'torso_length' is 480 m"),
    "shape-unknown-units": (lambda t, m: _shape(t, m, {"units": "ft", "torso_length": 1.5}), 2,
                            "shape.json: unknown units 'ft'"),
    "shape-1e308": (lambda t, m: _shape(t, m, {"torso_length": 1e308}), 2, "shape.json"),
    # MED 12: all-white and inverted masks
    "mask-white": (lambda t, m: _fit(t, m, STUDIO, _white), 2, "left.png: the silhouette covers"),
    "mask-inverted": (lambda t, m: _fit(t, m, STUDIO, _inverted), 2,
                      "left.png: the silhouette covers"),
    # MED 13: millimetres read as metres
    "rig-in-mm": (lambda t, m: _fit(t, m, rig_in_mm(t)), 2, "rig_mm.toml: the cameras are"),
    # MED 14: existing outputs are refused before any work
    "existing-overlay": (_existing_overlay, 2, "overlay_top.mp4: already exists"),
    "existing-dump": (_existing_dump, 2, "overlap_sheet.png: already exists"),
    "existing-joints": (_existing_joints, 2, "joints.json: already exists"),
    "existing-mesh": (_existing_mesh, 2, "frame_000001.obj: already exists"),
    "existing-saved-mask": (_existing_saved_mask, 2, "000001.png: already exists"),
    "meshes-folder-is-a-file": (_meshes_blocked, 2, "meshes: exists and is not a folder"),
    "easymocap-names-list": (_easymocap_names, 2, "intri.yml: the 'names' list must hold"),
    "smooth-negative": (lambda t, m: _track_masks(t, m, "--smooth", "-4"), 2, "--smooth"),
    "frames-backwards": (lambda t, m: _track_masks(t, m, "--frames", "1:0:-1"), 2,
                         "--frames step must be a positive number"),
    # MED 15: a frame whose mask is missing is not dropped
    "sequence-missing-mask": (_missing_mask, 2, "top/000001.png: frame 1 has no mask"),
    # LOW: messages that name the file
    "pose-binary": (lambda t, m: _binary_json(t, m, b"\x89PNG\r\n\x1a\n\x00\xff"), 2,
                    "pose.json: not a UTF-8 text file"),
    "pose-utf16": (lambda t, m: _binary_json(t, m, '{"dof": {}}'.encode("utf-16")), 2,
                   "pose.json"),
    "pose-nan": (lambda t, m: _binary_json(t, m, b'{"dof": {"root_x": NaN}}'), 2,
                 "pose.json: not valid JSON (NaN"),
    "pmat-binary": (lambda t, m: _svoboda(t, m, b"\xff\xfe\x00\x89", None), 2,
                    "camera1.Pmat.cal: not a text file"),
    "res-binary": (lambda t, m: _svoboda(t, m, PMAT, b"\xff\xfe\x00\x89"), 2,
                   "Res.dat: not a text file"),
    "video-truncated": (_truncated_video, 2, "top.avi"),
    "plate-wrong-size": (_wrong_plate, 2, "plate_right.png: the clean plate of camera 'right'"),
    "json-deep": (_deep_json, 2, "pose.json: not valid JSON (nested too deeply)"),
    "toml-deep": (_deep_toml, 2, "rig.toml"),
}


@pytest.mark.gl
@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_case(case, tmp_path, studio_masks, capsys):
    setup, expected_code, expected_text = CASES[case]
    argv = setup(tmp_path, studio_masks)
    before = snapshot(tmp_path)
    code, out, err = run(argv, capsys)
    assert code == expected_code, (code, err)
    assert expected_text in err, err
    assert "Traceback" not in err
    assert "\x1b" not in err
    assert len([line for line in err.splitlines() if "error" in line]) == 1, err
    assert snapshot(tmp_path) == before  # nothing new, nothing changed, nothing removed


# --- outputs: strict JSON, full disks, videos ---------------------------------------------------


def test_what_legitimate_users_have_still_passes(tmp_path):
    """Camera names of real tools, a close-up silhouette, "metres" in a shape file, and a
    mask sequence whose incomplete frame lies outside the selection."""
    from glpose.camera import check_camera_name
    from glpose.segment import mask_sequence_indices, silhouette_problem
    from glpose.shape import SubjectShape

    for name in ("cam1", "cam_0", "01", "Camera (1)", "caméra", "cam:0", "-1", "A"):
        assert check_camera_name(name) == name
    close_up = np.zeros((480, 640), bool)
    close_up[130:] = True  # shoulders filling the lower frame, the head above them
    close_up[20:130, 250:390] = True
    assert close_up.mean() > 0.75 and silhouette_problem(close_up) is None
    assert silhouette_problem(~close_up) is None  # not every edge covered: not "inverted"
    frame = np.zeros((480, 640), bool)
    frame[100:300, 200:400] = True
    assert "inverted" in silhouette_problem(~frame)
    (tmp_path / "s.json").write_text('{"units": "metres", "torso_length": 0.5}')
    assert SubjectShape.load(tmp_path / "s.json").torso_length == 0.5
    rig = load_rig(STUDIO)
    for index in (0, 1):
        save_masks(tmp_path / "seq", index, {c.name: frame for c in rig})
    os.remove(tmp_path / "seq" / "top" / "000001.png")
    assert mask_sequence_indices(tmp_path / "seq", rig, "0:1") == [0]
    with pytest.raises(InputError, match="frame 1 has no mask for camera"):
        mask_sequence_indices(tmp_path / "seq", rig, None)


def test_write_json_refuses_non_finite_numbers(tmp_path):
    from glpose.fileio import write_json

    with pytest.raises(ValueError, match="out.json: refusing to write a non-finite number"):
        write_json(tmp_path / "out.json", {"cost": float("nan")})
    with pytest.raises(ValueError, match="non-finite"):
        write_json(tmp_path / "out.json", {"x": [1.0, float("inf")]})
    assert list(tmp_path.iterdir()) == []


def test_shape_units_are_honoured(tmp_path):
    from glpose.shape import SubjectShape

    (tmp_path / "s.json").write_text('{"units": "mm", "torso_length": 480}')
    shape = SubjectShape.load(tmp_path / "s.json")
    assert shape.torso_length == pytest.approx(0.48)
    assert shape.head_height == SubjectShape().head_height  # defaults stay in metres
    (tmp_path / "c.json").write_text('{"units": "cm", "forearm_length": 30}')
    assert SubjectShape.load(tmp_path / "c.json").forearm_length == pytest.approx(0.30)


def _disk_full(monkeypatch, target_name):
    """Make atomic writes of files named ``target_name`` fail as on a full disk."""
    import errno

    import glpose.fileio as fileio

    real = fileio.os.fdopen

    class Full:
        """A file whose writes fail as on a full disk (an OSError naming no file)."""

        def __init__(self, f):
            self.f = f

        def write(self, data):
            raise OSError(errno.ENOSPC, "No space left on device")

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

    def fdopen(fd, *args, **kwargs):
        path = os.readlink(f"/proc/self/fd/{fd}")
        f = real(fd, *args, **kwargs)
        return Full(f) if os.path.basename(path).startswith(f".{target_name}.") else f

    monkeypatch.setattr(fileio.os, "fdopen", fdopen)


@pytest.mark.gl
def test_full_disk_fit_keeps_the_result(tmp_path, studio_masks, capsys, monkeypatch):
    argv = _fit(tmp_path, studio_masks, STUDIO, None, "--particles", "6", "--method",
                "hierarchical")
    _disk_full(monkeypatch, "result.json")
    code, out, err = run(argv, capsys)
    assert code == 2 and "Traceback" not in err
    assert "No space left on device" in err and "result.json" in err
    printed = json.loads(out[out.index("{"):])  # the result is on stdout, not lost
    assert set(printed["dof"]) >= {"root_x", "alpha7"}
    assert not (tmp_path / "result.json").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary file


def test_full_disk_calib_convert(tmp_path, capsys, monkeypatch):
    _disk_full(monkeypatch, "rig.toml")
    code, _, err = run(["calib", "convert", STUDIO, tmp_path / "rig.toml"], capsys)
    assert code == 2 and "Traceback" not in err and "No space left on device" in err
    assert "rig.toml" in err
    assert list(tmp_path.iterdir()) == []


def test_video_writer_failure_is_an_error(tmp_path, monkeypatch):
    from glpose import sequence

    class Closed:
        def __init__(self, *args):
            pass

        def isOpened(self):
            return False

        def release(self):
            pass

    monkeypatch.setattr(sequence.cv2, "VideoWriter", Closed)
    videos = sequence.OverlayVideos(tmp_path, load_rig(STUDIO), 25.0)
    with pytest.raises(OSError, match="overlay_left.mp4: OpenCV cannot write"):
        videos.write("left", np.zeros((480, 640, 3), np.uint8))
    videos.discard()
    assert list(tmp_path.iterdir()) == []


# --- world up: one rule in every command --------------------------------------------------------


def test_world_up_is_one_rule_and_the_help_says_it(tmp_path, capsys):
    from glpose.calibration import Rig, world_up
    from glpose.errors import InputError

    rig = load_rig(STUDIO)
    bare = Rig(rig.cameras, up=None)
    assert world_up(None, rig) == tuple(rig.up)
    assert world_up((0, 1, 0), rig) == (0.0, 1.0, 0.0)
    assert world_up(None, bare) == (0.0, 0.0, 1.0)  # the cameras do not decide ...
    flipped = Rig([c.__class__(c.name, c.K, c.dist, np.diag([1, -1, -1]) @ c.R,
                               np.diag([1, -1, -1]) @ c.t, c.size) for c in rig], up=None)
    with pytest.raises(InputError, match=r"cameras look mounted for up \(.*pass --up"):
        world_up(None, flipped)  # ... nor is a +z far from what they suggest used silently
    assert world_up((0, 0, -1), flipped) == (0.0, 0.0, -1.0)
    for command in ("render", "fit", "track", "model"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        text = " ".join(capsys.readouterr().out.split())
        assert "else +z" in text, command


@pytest.mark.gl
def test_render_and_model_agree_on_a_tilted_rig_without_up(tmp_path, gl_session, capsys):
    """On a rig with tilted cameras and no up, ``render`` and ``model`` pose the same body:
    the model's exported mesh, rasterised on the CPU, matches render's silhouettes."""
    import trimesh
    from _cpu_raster import silhouette

    from glpose.calibration import Rig, save_toml
    from glpose.camera import Camera
    from glpose.skeleton import Pose

    tilt = np.array([[1, 0, 0], [0, np.cos(0.3), -np.sin(0.3)], [0, np.sin(0.3), np.cos(0.3)]])
    rig = load_rig(STUDIO)
    cams = [Camera(c.name, c.K, c.dist, tilt @ c.R, tilt @ c.t, c.size) for c in list(rig)[:3]]
    save_toml(Rig(cams, up=None), tmp_path / "tilted.toml")
    pose = Pose.load(POSE)
    assert run(_render(tmp_path, tmp_path / "tilted.toml"), capsys)[0] == 0
    assert run(["model", "--pose", POSE, "--level", "2", "--export", tmp_path / "m.ply"],
               capsys)[0] == 0
    mesh = trimesh.load(tmp_path / "m.ply", process=False)
    assert pose is not None
    for cam in cams:
        cpu = silhouette(cam, np.asarray(mesh.vertices), np.asarray(mesh.faces))
        gl = cv2.imread(str(tmp_path / "out" / f"{cam.name}.png"), cv2.IMREAD_GRAYSCALE) > 127
        iou = (cpu & gl).sum() / (cpu | gl).sum()
        assert iou > 0.93, (cam.name, iou)


def test_the_cli_boundary_names_what_went_wrong():
    import errno

    from glpose.cli import printable, user_message

    assert user_message(OSError(errno.ENOSPC, "No space left on device", "out/r.json")) == \
        "out/r.json: No space left on device"
    assert "not enough memory" in user_message(MemoryError("Unable to allocate 2.2 PiB"))
    assert "2.2 PiB" in user_message(MemoryError("Unable to allocate 2.2 PiB"))
    assert user_message(RecursionError()) == "the input is nested too deeply to read"
    try:
        cv2.resize(np.zeros((0, 0), np.uint8), (4, 4))
    except cv2.error as e:
        assert user_message(e).startswith("OpenCV could not process the input: ")
    else:
        raise AssertionError("cv2.resize of an empty image should fail")
    assert user_message(cv2.error("bare")) == "OpenCV could not process the input: bare"
    assert user_message(ZeroDivisionError()) is None  # a bug keeps its traceback
    assert printable("cam\x1b[31m\nx") == "cam\\x1b[31m\\nx"


def test_an_interrupted_temporary_path_leaves_no_file(tmp_path, monkeypatch):
    """A signal (Ctrl-C, SIGTERM) while ``temporary_path`` makes its file removes it: the
    caller never held the name, so nothing else could (a video writer's half MP4 otherwise)."""
    from glpose import fileio

    def interrupted(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(fileio.os, "chmod", interrupted)
    with pytest.raises(KeyboardInterrupt):
        fileio.temporary_path(tmp_path / "overlay_cam1.mp4")
    assert list(tmp_path.iterdir()) == []
