"""The ``glpose`` command line: ``glpose <command> --help`` for each command.

Every command lives in a module of :mod:`glpose.commands` with ``add_parser(subparsers)``
(which sets ``func``). Errors a user can fix (:class:`glpose.errors.GlposeError`,
``ValueError``, missing or existing files) end with one message on stderr and exit status 2;
``--debug`` shows the traceback instead.
"""

import argparse
import importlib
import logging
import sys

from . import __version__
from .commands import COMMANDS
from .errors import GlposeError

USER_ERRORS = (GlposeError, ValueError, KeyError, FileNotFoundError, FileExistsError,
               IsADirectoryError, NotADirectoryError, PermissionError)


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


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.debug else logging.WARNING,
                        format="glpose: %(message)s")
    try:
        return args.func(args) or 0
    except USER_ERRORS as e:
        if args.debug:
            raise
        message = e.args[0] if isinstance(e, KeyError) and e.args else e
        print(f"glpose {args.command}: error: {message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("glpose: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
