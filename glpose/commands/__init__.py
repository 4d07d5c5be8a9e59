"""Subcommands of the ``glpose`` CLI, one module each (see :mod:`glpose.cli`)."""

COMMANDS = ["model", "calib", "render", "fit", "demo", "boundary", "shape", "track", "batch",
            "info", "bench"]
