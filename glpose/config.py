"""Configuration files for ``glpose fit`` and ``glpose track``: ``--config FILE.toml``.

A configuration file is a TOML table of the command's options, keyed by option name
(``particles = 20``, ``no-crop = true`` or ``no_crop = true``), each value what the option
takes on the command line: a string, number or bool; a list for options with several values
(``up = [0, 0, -1]``, ``videos = ["cam1=a.avi"]``); and, for ``videos`` and ``background``,
also a table ``{cam1 = "a.avi"}``. Relative paths are relative to the file's folder. Options
given on the command line win over the file. An unknown key, a wrong type or a value the
option refuses is an error that names the file and the key.

After the run the command writes the **resolved configuration** (every option that decides
the result, paths made absolute, defaults included) into its output: ``DIR/config.toml`` for
``track``, ``RESULT.config.toml`` beside ``fit``'s result. ``--config`` on that file repeats
the run exactly (add ``--overwrite`` to replace its outputs).
"""

import argparse
import os
import tomllib
from pathlib import Path

import tomli_w

CONFIG_FILE = "config.toml"  # the resolved configuration in track's output folder
# Options that say how to run, not what to compute: never read from nor written to a file.
NOT_CONFIGURABLE = frozenset({"help", "config", "func", "command", "debug", "overwrite",
                              "resume", "quiet"})
PAIR_OPTIONS = frozenset({"videos", "background"})  # CAM=PATH lists; a table is accepted too


def add_config_arg(parser):
    parser.add_argument("--config", type=Path, metavar="FILE.toml",
                        help="read options from a TOML file (keys are option names, e.g. "
                        "particles = 20); options on the command line win; the resolved "
                        "configuration of a run is written beside its outputs")


def _actions(parser):
    return {a.dest: a for a in parser._actions if a.dest not in NOT_CONFIGURABLE}


def _is_path(action):
    return action.type is Path or action.dest in PAIR_OPTIONS


def _relative_to(folder, text, pair):
    if pair:
        name, sep, value = text.partition("=")
        return f"{name}={_relative_to(folder, value, False)}" if sep else text
    return text if os.path.isabs(text) else os.path.join(folder, text)


def option_value(action, key, value, folder, fail):
    """The parsed value of ``action`` for the file's ``value`` (or ``fail(message)``)."""
    if isinstance(action, argparse._StoreTrueAction):
        if not isinstance(value, bool):
            fail(f"{key} must be true or false, got {value!r}")
        return value
    if action.dest in PAIR_OPTIONS and isinstance(value, dict):
        value = [f"{k}={v}" for k, v in value.items()]
    if action.nargs == "?" and isinstance(value, bool):  # e.g. fit-shape = true
        return action.const if value else action.default
    if type(value) is type(action.default) and value == action.default:
        return value  # the default itself (smooth = 0.0: off), as a resolved file records it
    many = action.nargs in ("+", "*") or isinstance(action.nargs, int)
    if many != isinstance(value, list):
        fail(f"{key} must be {'a list' if many else 'a single value'}, got {value!r}")
    items = value if many else [value]
    if isinstance(action.nargs, int) and len(items) != action.nargs:
        fail(f"{key} must have {action.nargs} values, got {len(items)}")
    if action.nargs == "+" and not items:
        fail(f"{key} must not be empty")
    out = []
    for item in items:
        if isinstance(item, (dict, list, bool)):
            fail(f"{key}: {item!r} is not a value this option takes")
        text = str(item)
        if _is_path(action):
            text = _relative_to(folder, text, action.dest in PAIR_OPTIONS)
        try:
            parsed = action.type(text) if action.type is not None else text
        except (argparse.ArgumentTypeError, TypeError, ValueError) as exc:
            fail(f"{key}: {exc}")
        if action.choices is not None and parsed not in action.choices:
            fail(f"{key} must be one of {', '.join(map(str, action.choices))}, got {item!r}")
        out.append(parsed)
    return out if many else out[0]


def apply_config(parser, path, argv=()):
    """Make the options of the TOML file ``path`` the defaults of ``parser`` (a command's
    subparser), so that the command line still overrides them.

    An option the file gives stops being required; in a group of mutually exclusive options
    (``--videos | --video-dir | --masks``) the file's choice is dropped when the command line
    ``argv`` names another member. Errors go through ``parser.error`` (exit status 2) and
    name the file.
    """
    path = Path(path)

    def fail(message):
        parser.error(f"{path}: {message}")

    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        fail(exc.strerror or str(exc))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        fail(f"not valid TOML: {exc}")
    actions = _actions(parser)
    given = {a.dest for a in parser._actions for opt in a.option_strings
             for arg in argv if arg == opt or arg.startswith(opt + "=")}
    sources = [k for k in data if any(k.replace("-", "_") in {a.dest for a in g._group_actions}
                                      for g in parser._mutually_exclusive_groups)]
    for group in parser._mutually_exclusive_groups:
        members = {a.dest for a in group._group_actions}
        chosen = [k for k in sources if k.replace("-", "_") in members]
        if len(chosen) > 1:
            fail(f"{', '.join(chosen)} exclude each other; give one")
    for key, value in data.items():
        dest = key.replace("-", "_")
        if dest not in actions:
            valid = ", ".join(sorted(d.replace("_", "-") for d in actions))
            fail(f"unknown option {key!r}; options: {valid}")
        if any(dest in {a.dest for a in g._group_actions} and given & {a.dest for a in
               g._group_actions} - {dest} for g in parser._mutually_exclusive_groups):
            continue  # the command line chose another source
        action = actions[dest]
        action.default = option_value(action, key, value, str(path.parent), fail)
        action.required = False
        for group in parser._mutually_exclusive_groups:
            if action in group._group_actions:
                group.required = False


def check_exclusive(parser, args):
    """``parser.error`` when a file and the command line together set two options of one
    mutually exclusive group (argparse checks only the command line's)."""
    for group in parser._mutually_exclusive_groups:
        chosen = [a.option_strings[0] for a in group._group_actions
                  if getattr(args, a.dest, None) not in (None, False)]
        if len(chosen) > 1:
            parser.error(f"{' and '.join(chosen)} exclude each other (one comes from --config)")


def _toml(value):
    if isinstance(value, Path):
        return str(value.resolve())
    if isinstance(value, (list, tuple)):
        return [_toml(v) for v in value]
    return value


def resolved_config(parser, args):
    """Every configurable option of ``args`` as TOML values (paths absolute, ``CAM=PATH``
    lists with absolute paths), leaving out options that are unset (None)."""
    out = {}
    for dest, action in _actions(parser).items():
        value = getattr(args, dest, None)
        if value is None:
            continue
        if dest in PAIR_OPTIONS:
            value = [_relative_to(os.getcwd(), v, True) for v in value]
            value = [f"{k}={os.path.abspath(p)}" for k, _, p in (v.partition("=") for v in value)]
        out[dest.replace("_", "-")] = _toml(value)
    return out


def config_text(command, values):
    """The TOML text of a resolved configuration, with a header naming the command."""
    return (f"# glpose {command}: the resolved configuration of a run; repeat it with\n"
            f"# glpose {command} --config THIS_FILE (add --overwrite to replace its outputs)\n"
            + tomli_w.dumps(values))
