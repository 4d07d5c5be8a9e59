"""The ``glpose`` command line: ``glpose <command> --help`` for each command.

Every command lives in a module of :mod:`glpose.commands` with ``add_parser(subparsers)``
(which sets ``func``). Errors a user can fix end with one message on stderr and exit status 2
(``--debug`` shows the traceback instead): :class:`glpose.errors.GlposeError`, ``ValueError``,
``OSError`` (missing, existing or unwritable files, a full disk; the message names the file),
OpenCV's errors, ``MemoryError`` (sizes too large for this machine) and ``RecursionError``
(absurdly nested input). Ctrl-C exits with 130 and SIGTERM with 143, after the same clean-up:
temporary files are removed, finished outputs kept.
"""

import argparse
import importlib
import logging
import re
import signal
import sys

from . import __version__
from .commands import COMMANDS
from .config import apply_config, check_exclusive, resolved_config
from .errors import GlposeError, Terminated

EXIT_USER_ERROR = 2  # bad input, refused or failed output: one message, no traceback
EXIT_INTERRUPTED = 130  # Ctrl-C (128 + SIGINT)
EXIT_TERMINATED = 143  # SIGTERM (128 + SIGTERM)
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def build_parser():
    parser = argparse.ArgumentParser(
        prog="glpose",
        description="Multi-camera upper-body pose estimation with particle swarm optimisation "
        "over a layered subdivision body model (Ivekovic & Trucco, CEC 2006).",
    )
    parser.add_argument("--version", action="version", version=f"glpose {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).add_parser(sub)
    return parser


def user_message(error):
    """One line for an error a user can act on, or None for a programming error."""
    import cv2

    if isinstance(error, OSError):
        if error.filename is not None and error.strerror:
            return f"{error.filename}: {error.strerror}"
        return str(error)
    if isinstance(error, KeyError):
        return str(error.args[0]) if error.args else "missing key"
    if isinstance(error, (GlposeError, ValueError)):
        return str(error)
    if isinstance(error, cv2.error):
        err = getattr(error, "err", None)  # OpenCV's short reason (a stale class attribute
        short = err if err and err in str(error) else str(error)  # on errors made by hand)
        return f"OpenCV could not process the input: {short}"
    if isinstance(error, MemoryError):
        return ("not enough memory for the requested sizes (image size, --scale, particles); "
                f"{error}".rstrip("; "))
    if isinstance(error, RecursionError):
        return "the input is nested too deeply to read"
    return None


def printable(text):
    """``text`` with control characters (ESC, newlines from file or camera names) escaped, so a
    message is one line that cannot drive the terminal."""
    return _CONTROL.sub(lambda m: ascii(m.group())[1:-1], text)


def _log_above_progress():
    """Warnings printed above an open progress bar, not onto its line (tqdm's logging
    redirect, for commands that show one)."""
    from tqdm.contrib.logging import logging_redirect_tqdm

    return logging_redirect_tqdm()  # the root logger, where basicConfig put the handler


def _terminate(signum, frame):
    raise Terminated()


def _configured(parser, argv):
    """Parse ``argv``; for a command with ``--config FILE``, the file's options become that
    command's defaults first (:func:`glpose.config.apply_config`) and the resolved options
    are kept as ``args.resolved_config`` for the command to write beside its outputs."""
    argv = list(sys.argv[1:] if argv is None else argv)
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    k = next((k for k, token in enumerate(argv) if token in commands.choices), None)
    sub = commands.choices[argv[k]] if k is not None else None
    configurable = sub is not None and any(a.dest == "config" for a in sub._actions)
    rest = argv[k + 1:] if configurable else []
    if configurable and not {"-h", "--help"} & set(rest):  # help never needs the file
        pre = argparse.ArgumentParser(add_help=False)
        pre.add_argument("--config")
        known, _ = pre.parse_known_args(rest)
        if known.config:
            apply_config(sub, known.config, rest)
    args = parser.parse_args(argv)
    if configurable:
        check_exclusive(sub, args)
        args.resolved_config = resolved_config(sub, args)
    return args


def main(argv=None):
    parser = build_parser()
    args = _configured(parser, argv)
    logging.basicConfig(level=logging.DEBUG if args.debug else logging.WARNING,
                        format="glpose: %(message)s")
    try:
        previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread: leave SIGTERM alone
        previous = None
    try:
        with _log_above_progress():
            return args.func(args) or 0
    except Terminated:
        print(f"glpose {args.command}: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print(f"glpose {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:
        message = user_message(e)
        if message is None or args.debug:
            raise
        print(f"glpose {args.command}: error: {printable(message)}", file=sys.stderr)
        return EXIT_USER_ERROR
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
