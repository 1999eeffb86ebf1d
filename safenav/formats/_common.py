"""Helpers shared by the format modules (not public API)."""

import os
from pathlib import Path

from ..errors import InvalidGridError, MapFormatError, MapTooLargeError
from ..grid import Grid, check_size

__all__ = ["as_path", "read_bytes", "decode_text", "sized", "from_codes", "check_grid",
           "check_virtual", "VIRTUAL_POLICIES"]

#: What a writer that cannot store virtual cells may do with them.
VIRTUAL_POLICIES = ("error", "free", "occupied")


def as_path(path):
    """``path`` (str or os.PathLike) as a :class:`pathlib.Path`."""
    if isinstance(path, (bytes, bytearray)):
        path = os.fsdecode(path)
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    return Path(path)


def read_bytes(path):
    """The bytes of ``path``, with every failure to read it as :class:`MapFormatError`."""
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise MapFormatError(path, "file not found") from None
    except IsADirectoryError:
        raise MapFormatError(path, "is a directory, not a map file") from None
    except PermissionError:
        raise MapFormatError(path, "permission denied") from None
    except OSError as exc:
        raise MapFormatError(path, f"cannot read the file: {exc.strerror or exc}") from exc


def decode_text(path, data):
    """``data`` decoded as UTF-8 (an optional BOM is dropped)."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise MapFormatError(path, f"not a UTF-8 text file (byte 0x{data[exc.start]:02x} at offset "
                             f"{exc.start})", line=line) from None
    return text


def sized(path, shape, *, line=None, bytes_per_cell=None):
    """Refuse, with :class:`MapFormatError`, a map too large for this machine."""
    kw = {} if bytes_per_cell is None else {"bytes_per_cell": bytes_per_cell}
    rows, cols = (int(s) for s in shape)
    if rows > 0 and cols > 0 and rows * cols > 1 << 60:  # check_size's float division would overflow
        raise MapFormatError(path, f"map of {rows} x {cols} cells would need more than "
                             "10^18 bytes; far more than this machine has", line=line)
    try:
        check_size((rows, cols), what="map", **kw)
    except MapTooLargeError as exc:
        raise MapFormatError(path, str(exc), line=line) from exc
    except InvalidGridError as exc:  # negative sizes
        raise MapFormatError(path, str(exc), line=line) from exc


def from_codes(path, codes, **kw):
    """:meth:`Grid.from_codes` with :class:`InvalidGridError` as :class:`MapFormatError`."""
    try:
        return Grid.from_codes(codes, name=path.name, **kw)
    except InvalidGridError as exc:
        raise MapFormatError(path, str(exc)) from exc


def check_grid(grid):
    """Raise :class:`TypeError` unless ``grid`` is a :class:`Grid`."""
    if not isinstance(grid, Grid):
        raise TypeError(f"expected a safenav.Grid, got {type(grid).__name__}")


def check_virtual(grid, path, virtual, fmt):
    """The occupied layer to write for a format that cannot hold virtual cells.

    ``virtual`` is one of :data:`VIRTUAL_POLICIES`: ``"error"`` refuses a grid
    with virtual cells, ``"free"`` drops them, ``"occupied"`` writes them as
    real obstacles.
    """
    if virtual not in VIRTUAL_POLICIES:
        raise InvalidGridError(f"virtual must be one of {VIRTUAL_POLICIES}, got {virtual!r}")
    n = int(grid.virtual.sum())
    if n and virtual == "error":
        raise MapFormatError(
            path, f"{fmt} cannot hold virtual obstacles and the grid has {n}; pass "
            "virtual='free' to write them as free cells or virtual='occupied' to write them "
            "as obstacles, or save to .txt/.codes/.npy, which keep them")
    if virtual == "occupied":
        return grid.occupied | grid.virtual
    return grid.occupied
