"""Exceptions raised by safenav.

Every error safenav raises on bad input is a :class:`SafenavError`, which
subclasses :class:`ValueError`, so ``except ValueError`` keeps working for
callers who do not care about the details.
"""

__all__ = [
    "SafenavError",
    "MapFormatError",
    "InvalidGridError",
    "InvalidQueryError",
    "MapTooLargeError",
]


class SafenavError(ValueError):
    """Base class of every error safenav raises on bad input."""


class InvalidGridError(SafenavError):
    """An array or parameter does not describe a valid grid or option."""


class InvalidQueryError(SafenavError):
    """A start or goal is outside the grid, on an obstacle or on a virtual cell."""


class MapTooLargeError(SafenavError):
    """A map would need more memory than this machine can give."""


class MapFormatError(SafenavError):
    """A map or scenario file is malformed.

    Parameters
    ----------
    path : str or os.PathLike or None
        The file that is malformed.
    message : str
        What was wrong and what was expected.
    line : int, optional
        1-based line number in the file, where it applies.
    """

    def __init__(self, path, message, *, line=None):
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = message
        where = self.path if self.path is not None else "<input>"
        if line is not None:
            where = f"{where}, line {line}"
        super().__init__(f"{where}: {message}")
