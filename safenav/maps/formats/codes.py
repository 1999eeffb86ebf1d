"""Maps as text files of the paper's cell codes (``.txt``, ``.csv``, ``.codes``).

One row of the grid per line, integers separated by whitespace and/or commas:
``0`` free, ``1`` obstacle, ``2`` virtual, ``-1`` start, ``-2`` goal.  Blank
lines and ``#`` comments are ignored, except header comments
``# resolution: 0.05`` and ``# origin: x, y, yaw``, which are read back.
The format keeps everything a :class:`Grid` holds but its name; where the
start or goal lies on an obstacle or virtual cell, the code of the start or
goal is what is stored (as :meth:`Grid.codes` does).
"""

import math
import re

import numpy as np

from ...errors import InvalidGridError, MapFormatError
from ..grid import CODES, check_resolution
from ._common import (
    MAX_CELLS,
    as_path,
    check_grid,
    check_max_cells,
    decode_text,
    from_codes,
    max_bytes_for,
    read_bytes,
    show,
    sized,
)

__all__ = ["read_codes", "write_codes"]

_TOKEN = re.compile(r"[^\s,]+")
_INT = re.compile(r"[+-]?[0-9]{1,4}")
_DIGITS = re.compile(r"[+-]?[0-9]+")
_HEADER = re.compile(r"#\s*(resolution|origin)\s*:(.*)", re.IGNORECASE)
_LEGEND = "0 free, 1 obstacle, 2 virtual, -1 start, -2 goal"


def _header(path, lineno, key, value, meta):
    words = [w for w in re.split(r"[\s,]+", value.strip().strip("[]()")) if w]
    try:
        numbers = [float(w) for w in words]
    except ValueError:
        numbers = []
    if key == "resolution":
        if len(numbers) != 1 or not math.isfinite(numbers[0]) or numbers[0] <= 0:
            raise MapFormatError(path, f"header '# resolution:' must give a positive number, got "
                                 f"{show(value.strip())}", line=lineno)
        try:
            meta["resolution"] = check_resolution(numbers[0])
        except InvalidGridError as exc:
            raise MapFormatError(path, f"header '# resolution:' {exc}", line=lineno) from None
    else:
        if len(numbers) not in (2, 3) or not all(map(math.isfinite, numbers)):
            raise MapFormatError(path, f"header '# origin:' must give numbers x, y, yaw, got "
                                 f"{show(value.strip())}", line=lineno)
        meta["origin"] = tuple(numbers)


def read_codes(path, *, max_cells=MAX_CELLS):
    r"""Read a text file of paper codes.

    Parameters
    ----------
    path : str or os.PathLike
    max_cells : int
        Ceiling on the map's cells (default :data:`~safenav.maps.formats.MAX_CELLS`).

    Returns
    -------
    Grid
        With the virtual cells, start and goal of the file, and the
        resolution and origin of its header comments (default 1.0 and
        (0, 0, 0)); ``name`` is the file name.

    Raises
    ------
    MapFormatError
        For a missing or empty file, a token that is not an integer (naming
        line, column and token), a code other than -2..2, rows of different
        lengths (naming the line, the count found and the count expected),
        more than one start or goal, or a bad header comment.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "m.txt"
    ...     _ = p.write_text("# resolution: 0.5\n-1 0 1\n 0 2 -2\n")
    ...     g = read_codes(p)
    >>> g.codes().tolist(), g.resolution, g.start, g.goal
    ([[-1, 0, 1], [0, 2, -2]], 0.5, (0, 0), (1, 2))
    """
    path = as_path(path)
    max_cells = check_max_cells(max_cells)
    text = decode_text(path, read_bytes(path, max_bytes=max_bytes_for(max_cells)))
    rows, meta, width = [], {}, None
    for lineno, line in enumerate(_lines(text), start=1):
        stripped = line.strip()
        if stripped.startswith("#"):
            m = _HEADER.fullmatch(stripped)
            if m:
                _header(path, lineno, m.group(1).lower(), m.group(2), meta)
            continue
        content = line.split("#", 1)[0]
        if len(content) > 4 * max_cells + 64:
            raise MapFormatError(path, f"line of {len(content):,} characters holds more cells than "
                                 f"the ceiling of {max_cells:,}; pass max_cells= to raise it",
                                 line=lineno)
        tokens = list(_TOKEN.finditer(content))
        if not tokens:
            continue
        row = []
        for tok in tokens:
            t = tok.group()
            if _INT.fullmatch(t) and int(t) in CODES:
                row.append(int(t))
                continue
            what = "unknown code" if _DIGITS.fullmatch(t) else "non-integer token"
            show = t if len(t) <= 20 else t[:20] + "..."
            raise MapFormatError(path, f"{what} {show!r} at column {tok.start() + 1}; expected "
                                 f"one of the codes {_LEGEND}", line=lineno)
        if width is None:
            width = len(row)
        elif len(row) != width:
            raise MapFormatError(path, f"got {len(row)} values, expected {width} (as in the first "
                                 "row)", line=lineno)
        rows.append(np.array(row, dtype=np.int8))
        if len(rows) * width > max_cells:
            sized(path, (len(rows), width), max_cells=max_cells, line=lineno)
    if not rows:
        raise MapFormatError(path, f"empty: no rows of codes ({_LEGEND})")
    sized(path, (len(rows), width), max_cells=max_cells)
    return from_codes(path, np.stack(rows), **meta)


def _lines(text):
    """The lines of ``text`` one at a time (never a list of them all)."""
    start = 0
    for m in re.finditer(r"\r\n|\n|\r", text):
        yield text[start:m.start()]
        start = m.end()
    if start < len(text):
        yield text[start:]


def write_codes(grid, path):
    """Write a grid as a text file of paper codes.

    ``.csv`` files are comma-separated, others space-separated; a header
    comment stores resolution and origin.  Everything but the name
    round-trips (see the module notes on a start or goal over an obstacle).

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from safenav.maps.grid import Grid
    >>> g = Grid.from_codes([[-1, 2, 1], [0, 0, -2]], resolution=0.05)
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_codes(g, pathlib.Path(d) / "m.codes")
    ...     print(p.read_text(), end="")
    ...     same = read_codes(p) == g
    # safenav grid codes: 0 free, 1 obstacle, 2 virtual, -1 start, -2 goal
    # resolution: 0.05
    # origin: 0.0, 0.0, 0.0
    -1  2  1
     0  0 -2
    >>> same
    True
    """
    check_grid(grid)
    path = as_path(path)
    codes = grid.codes().tolist()
    if path.suffix.lower() == ".csv":
        body = [",".join(map(str, row)) for row in codes]
    else:
        body = [" ".join(f"{v:2d}" for v in row) for row in codes]
    head = [f"# safenav grid codes: {_LEGEND}", f"# resolution: {grid.resolution!r}",
            "# origin: " + ", ".join(repr(v) for v in grid.origin)]
    path.write_text("\n".join(head + body) + "\n", encoding="utf-8")
    return path
