"""Exceptions raised by safenav.

Every error safenav raises on bad input is a :class:`SafenavError`, which
subclasses :class:`ValueError`, so ``except ValueError`` keeps working for
callers who do not care about the details.
"""

__all__ = [
    "InvalidGridError",
    "InvalidOptionError",
    "InvalidQueryError",
    "MapFormatError",
    "MapTooLargeError",
    "SafenavError",
    "check_choice",
]


class SafenavError(ValueError):
    """Base class of every error safenav raises on bad input.

    Examples
    --------
    >>> import safenav as sn
    >>> try:
    ...     sn.random_map((2, 2))
    ... except sn.SafenavError as err:
    ...     print(type(err).__name__, isinstance(err, ValueError))
    InvalidOptionError True
    """


class InvalidGridError(SafenavError):
    """An array or a grid parameter (shape, codes, resolution) is not a valid grid.

    Examples
    --------
    >>> import safenav as sn
    >>> sn.Grid.from_codes([[0, 7]])
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidGridError: ...
    """


class InvalidOptionError(SafenavError):
    """A keyword option has a value outside what it accepts (a method name, a count, a seed).

    A value of the wrong *type* raises :class:`TypeError` instead.

    Examples
    --------
    >>> import safenav as sn
    >>> sn.astar(sn.Grid.from_codes([[-1, 0, -2]]), heuristic="l2")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: heuristic must be one of (...), got 'l2'
    """


class InvalidQueryError(SafenavError):
    """A start or goal is outside the grid, on an obstacle or on a virtual cell.

    Examples
    --------
    >>> import safenav as sn
    >>> sn.astar(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 5))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidQueryError: goal (0, 5) is outside the grid...
    """


class MapTooLargeError(SafenavError):
    """A map would need more memory than this machine can give.

    Examples
    --------
    >>> import numpy as np
    >>> import safenav as sn
    >>> sn.Grid(np.zeros((1, 1), bool)).shape    # a small map is fine; a huge one raises this
    (1, 1)
    >>> issubclass(sn.MapTooLargeError, sn.SafenavError)
    True
    """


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

    Examples
    --------
    >>> err = MapFormatError("room.map", "expected 'type octile'", line=1)
    >>> print(err)
    room.map, line 1: expected 'type octile'
    >>> err.path, err.line, err.reason
    ('room.map', 1, "expected 'type octile'")
    """

    def __init__(self, path, message, *, line=None):
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = message
        where = self.path if self.path is not None else "<input>"
        if line is not None:
            where = f"{where}, line {line}"
        super().__init__(f"{where}: {message}")


def check_choice(value, options, name):
    """Return ``value`` if it is one of ``options``, else raise :class:`InvalidOptionError`.

    Examples
    --------
    >>> check_choice("octile", ("euclidean", "octile"), "heuristic")
    'octile'
    >>> check_choice("l2", ("euclidean", "octile"), "heuristic")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: heuristic must be one of ('euclidean', 'octile'), got 'l2'
    >>> check_choice(2, ("euclidean", "octile"), "heuristic")
    Traceback (most recent call last):
    ...
    TypeError: heuristic must be a str, one of ('euclidean', 'octile'), got int 2
    """
    if isinstance(value, str) and value in options:
        return value
    if not isinstance(value, str) and any(value is o or (type(value) is type(o) and value == o) for o in options):
        return value
    shown = repr(value)
    if len(shown) > 60:
        shown = shown[:57] + "..."
    if (options and all(isinstance(o, str) for o in options) and not isinstance(value, str)
            and value is not None):
        raise TypeError(f"{name} must be a str, one of {tuple(options)}, got {type(value).__name__} {shown}")
    raise InvalidOptionError(f"{name} must be one of {tuple(options)}, got {shown}")
