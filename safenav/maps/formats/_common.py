"""Helpers shared by the format modules (not public API).

Every file is read through :func:`read_bytes`, which refuses anything that is
not a regular file (a FIFO, a device such as ``/dev/zero``, a socket) before
reading a byte, and reads at most a bounded number of bytes; every declared
map size goes through :func:`sized`, which enforces the cell ceiling
:data:`MAX_CELLS` (raise it with ``max_cells=``) and the machine's memory.
"""

import math
import numbers
import os
import stat
from pathlib import Path

from ...errors import (
    InvalidGridError,
    InvalidOptionError,
    MapFormatError,
    MapTooLargeError,
)
from ..grid import Grid, check_size, require_grid

__all__ = [
    "MAX_CELLS",
    "MAX_TEXT_BYTES",
    "VIRTUAL_POLICIES",
    "as_path",
    "check_grid",
    "check_max_cells",
    "check_virtual",
    "decode_text",
    "from_codes",
    "max_bytes_for",
    "read_bytes",
    "show",
    "sized",
]

#: What a writer that cannot store virtual cells may do with them.
VIRTUAL_POLICIES = ("error", "free", "occupied")
#: Default ceiling on the cells of a map a loader accepts (``max_cells=`` raises it).
MAX_CELLS = 50_000_000
#: Ceiling on the bytes of a side file that holds no cells (a ROS YAML, a .scen file).
MAX_TEXT_BYTES = 64 << 20

_KINDS = ((stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISDIR, "a directory"))


def as_path(path):
    """``path`` (str or os.PathLike) as a :class:`pathlib.Path`."""
    if isinstance(path, (bytes, bytearray)):
        path = os.fsdecode(path)
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file name (str or os.PathLike), got "
                        f"{type(path).__name__}; file objects such as BytesIO are not accepted")
    if "\x00" in os.fspath(path):
        raise MapFormatError(show(os.fspath(path)), "the file name contains a NUL byte")
    return Path(path)


def check_max_cells(max_cells):
    """``max_cells`` as a positive int (:class:`TypeError` / :class:`InvalidOptionError`)."""
    if isinstance(max_cells, bool) or not isinstance(max_cells, numbers.Integral):
        raise TypeError(f"max_cells must be an int, got {type(max_cells).__name__}")
    if max_cells < 1:
        raise InvalidOptionError(f"max_cells must be >= 1, got {int(max_cells)}")
    return int(max_cells)


def max_bytes_for(max_cells):
    """The largest map file read for a ceiling of ``max_cells`` cells (8 bytes a cell + 1 MiB)."""
    return 8 * check_max_cells(max_cells) + (1 << 20)


def read_bytes(path, *, max_bytes):
    """The bytes of ``path``, with every failure to read it as :class:`MapFormatError`.

    Only a regular file is read: the file is opened without blocking (a FIFO
    cannot hang the call) and checked with ``fstat`` before any byte is read.
    A file larger than ``max_bytes`` is refused from its size alone.
    """
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise MapFormatError(path, "file not found") from None
    except IsADirectoryError:
        raise MapFormatError(path, "is a directory, not a map file") from None
    except PermissionError:
        raise MapFormatError(path, "permission denied") from None
    except (OSError, ValueError) as exc:
        raise MapFormatError(path, f"cannot open the file: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            kind = next((name for test, name in _KINDS if test(info.st_mode)), "not a regular file")
            if kind == "a directory":
                raise MapFormatError(path, "is a directory, not a map file")
            raise MapFormatError(path, f"is {kind}, not a regular file; only regular files are read")
        if info.st_size > max_bytes:
            raise MapFormatError(path, f"file of {info.st_size:,} bytes is larger than the "
                                 f"{max_bytes:,} bytes allowed; pass a larger max_cells= to load "
                                 "bigger maps")
        chunks, left = [], max_bytes + 1
        while left > 0:
            chunk = os.read(fd, min(left, 1 << 24))
            if not chunk:
                break
            chunks.append(chunk)
            left -= len(chunk)
        data = b"".join(chunks)
    except OSError as exc:
        raise MapFormatError(path, f"cannot read the file: {exc.strerror or exc}") from None
    finally:
        os.close(fd)
    if len(data) > max_bytes:  # the file grew while being read
        raise MapFormatError(path, f"file is larger than the {max_bytes:,} bytes allowed")
    return data


def decode_text(path, data):
    """``data`` decoded as UTF-8 (an optional BOM is dropped)."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise MapFormatError(path, f"not a UTF-8 text file (byte 0x{data[exc.start]:02x} at offset "
                             f"{exc.start})", line=line) from None
    return text


def sized(path, shape, *, line=None, bytes_per_cell=None, max_cells=MAX_CELLS):
    """Refuse, with :class:`MapFormatError`, a map above the cell ceiling or this machine's memory."""
    kw = {} if bytes_per_cell is None else {"bytes_per_cell": bytes_per_cell}
    rows, cols = (int(s) for s in shape)
    if rows < 0 or cols < 0:
        raise MapFormatError(path, f"negative map size {rows} x {cols}", line=line)
    cells = rows * cols
    if cells > max_cells:
        raise MapFormatError(
            path, f"map of {_count(rows)} x {_count(cols)} = {_count(cells)} cells is above the "
            f"ceiling of {max_cells:,} cells; pass max_cells= (e.g. load_map(path, "
            f"max_cells={_ceiling_hint(cells)})) to load it anyway", line=line)
    try:
        check_size((rows, cols), what="map", **kw)
    except MapTooLargeError as exc:
        raise MapFormatError(path, str(exc), line=line) from exc
    except InvalidGridError as exc:  # pragma: no cover - negative sizes are refused above
        raise MapFormatError(path, str(exc), line=line) from exc


def _count(n):
    return f"{n:,}" if n < 10**30 else f"about 10^{len(str(n)) - 1}"


def _ceiling_hint(cells):
    return f"{cells:_}" if cells < 10**15 else "N"


def from_codes(path, codes, **kw):
    """:meth:`Grid.from_codes` with :class:`InvalidGridError` as :class:`MapFormatError`."""
    try:
        return Grid.from_codes(codes, name=path.name, **kw)
    except InvalidGridError as exc:
        raise MapFormatError(path, str(exc)) from exc


#: The package's one grid check (:func:`safenav.maps.grid.require_grid`), under the name the writers use.
check_grid = require_grid


def check_virtual(grid, path, virtual, fmt):
    """The occupied layer to write for a format that cannot hold virtual cells.

    ``virtual`` is one of :data:`VIRTUAL_POLICIES`: ``"error"`` refuses a grid
    with virtual cells, ``"free"`` drops them, ``"occupied"`` writes them as
    real obstacles.
    """
    if not isinstance(virtual, str):
        raise TypeError(f"virtual must be one of {VIRTUAL_POLICIES}, got {type(virtual).__name__}")
    if virtual not in VIRTUAL_POLICIES:
        raise InvalidOptionError(f"virtual must be one of {VIRTUAL_POLICIES}, got {show(virtual)}")
    n = int(grid.virtual.sum())
    if n and virtual == "error":
        raise MapFormatError(
            path, f"{fmt} cannot hold virtual obstacles and the grid has {n}; pass "
            "virtual='free' to write them as free cells or virtual='occupied' to write them "
            "as obstacles, or save to .txt/.codes/.npy, which keep them")
    if virtual == "occupied":
        return grid.occupied | grid.virtual
    return grid.occupied


def show(value, limit=40):
    """A short, bounded description of ``value`` for an error message.

    Never walks a container (a YAML alias bomb is a list of lists of lists)
    and never formats a huge integer in full: a container is described by its
    type and length, a scalar by at most ``limit`` characters of its repr.

    Examples
    --------
    >>> show("x" * 100)
    "'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx'... (str of 100 characters)"
    >>> show(10 ** 400)
    'an integer of 401 digits'
    >>> show([[1, 2]] * 9)
    'a list of 9 items'
    """
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, numbers.Integral):
        v = int(value)
        if v.bit_length() > 128:
            if v.bit_length() > 14_000:  # beyond Python's int-to-str limit
                return f"an integer of about {math.floor(v.bit_length() * math.log10(2)):,} digits"
            return f"an integer of {len(str(abs(v)))} digits"
        return repr(v)
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (str, bytes)):
        if len(value) <= limit:
            return repr(value)
        kind = "characters" if isinstance(value, str) else "bytes"
        return f"{value[:limit]!r}... ({type(value).__name__} of {len(value)} {kind})"
    if isinstance(value, (list, tuple, dict, set)):
        n = len(value)
        word = {"list": "list", "tuple": "tuple", "dict": "mapping", "set": "set"}[type(value).__name__]
        return f"a {word} of {n} item{'s' if n != 1 else ''}"
    return f"a {type(value).__name__}"
