"""Error types that the command line turns into one clear message and exit status 2."""


class GlposeError(Exception):
    """Base class of errors that glpose reports to the user without a traceback."""


class InputError(GlposeError, ValueError):
    """A user-supplied file or value is malformed.

    Parameters
    ----------
    message : str
        What was expected and what was found.
    path : str or os.PathLike, optional
        The file the problem is in; it is prefixed to the message.
    """

    def __init__(self, message, path=None):
        self.path = None if path is None else str(path)
        super().__init__(message if path is None else f"{path}: {message}")


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the same clean-up runs (temporary files removed,
    finished work kept); the command line exits with status 143."""
