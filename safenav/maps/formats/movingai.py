"""Moving AI grid benchmarks: ``.map`` maps and ``.scen`` scenario files.

A ``.map`` file is a four-line header followed by the rows of the map::

    type octile
    height 3
    width 4
    map
    ....
    .@@.
    ..T.

``.``, ``G`` and ``S`` are passable; ``@``, ``O``, ``T`` and ``W`` are blocked.
Row 0 is the top row.  LF or CRLF line endings are accepted, with or without a
final newline.  The format has no start, goal, resolution or virtual cells.

A ``.scen`` file starts with ``version 1``; each further line holds nine
tab-separated fields ``bucket map width height start_x start_y goal_x goal_y
optimal_length`` with x the column and y the row.
"""

import math
import re
from dataclasses import dataclass

import numpy as np

from ...errors import MapFormatError
from ..grid import Grid
from ._common import (
    MAX_CELLS,
    MAX_TEXT_BYTES,
    as_path,
    check_grid,
    check_max_cells,
    check_virtual,
    decode_text,
    max_bytes_for,
    read_bytes,
    sized,
)

__all__ = ["Scenario", "load_scenarios", "read_movingai", "save_scenarios", "write_movingai"]

PASSABLE = b".GS"
BLOCKED = b"@OTW"
_UNKNOWN = 2
_LUT = np.full(256, _UNKNOWN, dtype=np.uint8)
_LUT[list(PASSABLE)] = 0
_LUT[list(BLOCKED)] = 1
_INT = re.compile(r"[+-]?[0-9]+")


def _int(text):
    """``text`` as an int, or None (also for more digits than Python will parse)."""
    if not _INT.fullmatch(text):
        return None
    try:
        return int(text)
    except ValueError:
        return None


def _show(raw, limit=40):
    text = raw.decode("latin-1")
    return repr(text if len(text) <= limit else text[:limit] + "...")


def _header(path, lines, max_cells=MAX_CELLS):
    """Parse the header; return ``(height, width, index of the first row)``."""
    def line_at(i, expected):
        if i >= len(lines):
            where = "the file is empty" if not lines else "the file ends in the header"
            raise MapFormatError(path, f"{where}; expected {expected}", line=i + 1)
        return lines[i].split()

    words = line_at(0, "'type octile'")
    if [w.lower() for w in words] != [b"type", b"octile"]:
        raise MapFormatError(path, f"expected 'type octile', got {_show(lines[0])}", line=1)
    dims = {}
    for i in (1, 2):
        words = line_at(i, "'height N' or 'width N'")
        key = words[0].lower().decode("latin-1") if words else ""
        if len(words) != 2 or key not in ("height", "width") or key in dims:
            want = " or ".join(f"'{k} N'" for k in ("height", "width") if k not in dims)
            raise MapFormatError(path, f"expected {want}, got {_show(lines[i])}", line=i + 1)
        value = _int(words[1].decode("latin-1"))
        if value is None or value <= 0:
            raise MapFormatError(path, f"{key} must be a positive integer, got "
                                 f"{_show(words[1])}", line=i + 1)
        dims[key] = value
    words = line_at(3, "'map'")
    if [w.lower() for w in words] != [b"map"]:
        raise MapFormatError(path, f"expected 'map', got {_show(lines[3])}", line=4)
    sized(path, (dims["height"], dims["width"]), line=3, max_cells=max_cells)
    return dims["height"], dims["width"], 4


def read_movingai(path, *, max_cells=MAX_CELLS):
    r"""Read a Moving AI ``.map`` file.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.map`` file.
    max_cells : int
        Ceiling on height x width (default :data:`~safenav.maps.formats.MAX_CELLS`).

    Returns
    -------
    Grid
        ``occupied`` is True on ``@ O T W``; no virtual cells, start or goal;
        resolution 1.0; ``name`` is the file name.

    Raises
    ------
    MapFormatError
        For a missing file, a bad header, a too large declared size, a row of
        the wrong width, an unknown character, a truncated file or extra rows,
        naming the file and the 1-based line.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "tiny.map"
    ...     _ = p.write_text("type octile\nheight 2\nwidth 3\nmap\n.@.\n..T\n")
    ...     g = read_movingai(p)
    >>> g.occupied.astype(int).tolist(), g.name
    ([[0, 1, 0], [0, 0, 1]], 'tiny.map')
    """
    path = as_path(path)
    max_cells = check_max_cells(max_cells)
    data = read_bytes(path, max_bytes=max_bytes_for(max_cells))
    head = data[:1 << 16].split(b"\n", 4)  # the header, before the body is split into rows
    if len(head) <= 4 and head[-1] == b"":
        head.pop()  # the final newline
    head = [ln[:-1] if ln.endswith(b"\r") else ln for ln in head[:4]]
    height, width, _ = _header(path, head, max_cells)
    if len(data) > height * (width + 2) + (1 << 16):
        raise MapFormatError(path, f"file of {len(data):,} bytes is far longer than the {height} "
                             f"rows of {width} cells its header declares")
    lines = data.split(b"\n")
    del data
    if lines[-1] == b"":
        lines.pop()  # the final newline
    lines = [ln[:-1] if ln.endswith(b"\r") else ln for ln in lines]
    height, width, first = _header(path, lines, max_cells)
    body = lines[first:]
    while body and not body[-1].strip():
        body.pop()
    for i in range(height):
        lineno = first + i + 1
        if i >= len(body):
            raise MapFormatError(path, f"file ends after {i} of the {height} rows the header "
                                 "declares (truncated?)", line=lineno)
        if len(body[i]) != width:
            raise MapFormatError(path, f"row {i} has {len(body[i])} characters, expected "
                                 f"{width} (the header's width)", line=lineno)
    for i in range(height, len(body)):
        if body[i].strip():
            raise MapFormatError(path, f"extra row after the {height} rows the header declares",
                                 line=first + i + 1)
    cells = _LUT[np.frombuffer(b"".join(body[:height]), dtype=np.uint8)].reshape(height, width)
    bad = np.argwhere(cells == _UNKNOWN)
    if len(bad):
        r, c = (int(v) for v in bad[0])
        char = bytes([body[r][c]]).decode("latin-1")
        raise MapFormatError(path, f"unknown character {char!r} at column {c + 1}; expected one "
                             "of '.', 'G', 'S' (passable) or '@', 'O', 'T', 'W' (blocked)",
                             line=first + r + 1)
    return Grid(cells == 1, name=path.name)


def write_movingai(grid, path, *, virtual="error"):
    """Write a grid as a Moving AI ``.map`` file (``@`` obstacle, ``.`` free).

    The format cannot store virtual cells, start, goal, resolution or origin:
    start, goal, resolution and origin are dropped; virtual cells are handled
    as ``virtual`` says.

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike
    virtual : {"error", "free", "occupied"}
        ``"error"`` (default) refuses a grid with virtual cells, ``"free"``
        writes them as ``.``, ``"occupied"`` as ``@``.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> g = Grid([[0, 1], [0, 0]])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_movingai(g, pathlib.Path(d) / "out.map")
    ...     print(p.read_text(), end="")
    ...     same = read_movingai(p).occupied.tolist() == g.occupied.tolist()
    type octile
    height 2
    width 2
    map
    .@
    ..
    >>> same
    True
    """
    check_grid(grid)
    path = as_path(path)
    occupied = check_virtual(grid, path, virtual, "a Moving AI .map file")
    chars = np.where(occupied, ord("@"), ord(".")).astype(np.uint8)
    rows = b"\n".join(row.tobytes() for row in chars)
    head = f"type octile\nheight {grid.shape[0]}\nwidth {grid.shape[1]}\nmap\n".encode()
    path.write_bytes(head + rows + b"\n")
    return path


@dataclass(frozen=True)
class Scenario:
    """One query of a Moving AI ``.scen`` file.

    Attributes
    ----------
    bucket : int
    map : str
        The map file named in the row (as written there).
    width, height : int
        The map's size, as the row states it.
    start, goal : (int, int)
        ``(row, col)`` cells (the file's ``(x, y)`` swapped).
    optimal_length : float
        Octile length without corner cutting, in cells.

    Examples
    --------
    >>> s = Scenario(0, "arena2.map", 281, 209, (159, 99), (162, 101), 3.82842712)
    >>> s.start, s.goal
    ((159, 99), (162, 101))
    """

    bucket: int
    map: str
    width: int
    height: int
    start: tuple
    goal: tuple
    optimal_length: float


_SCEN_FIELDS = ("bucket", "map", "width", "height", "start_x", "start_y", "goal_x", "goal_y",
                "optimal_length")


def _scenario(path, lineno, line):
    fields = line.split("\t")
    if len(fields) != 9:
        fields = line.split()
    if len(fields) != 9:
        raise MapFormatError(path, f"expected 9 tab-separated fields ({' '.join(_SCEN_FIELDS)}), "
                             f"got {len(fields)}", line=lineno)
    values = {}
    for name, text in zip(_SCEN_FIELDS, fields, strict=True):
        if name == "map":
            continue
        text = text.strip()
        if name == "optimal_length":
            value, kind = _length(text), "a finite number >= 0"
        else:
            value, kind = _int(text), "an integer"
        if value is None:
            raise MapFormatError(path, f"{name} must be {kind}, got {text!r}", line=lineno)
        values[name] = value
    w, h = values["width"], values["height"]
    if w <= 0 or h <= 0 or values["bucket"] < 0:
        raise MapFormatError(path, f"bucket must be >= 0 and width, height > 0; got bucket "
                             f"{values['bucket']}, width {w}, height {h}", line=lineno)
    for end in ("start", "goal"):
        x, y = values[f"{end}_x"], values[f"{end}_y"]
        if not (0 <= x < w and 0 <= y < h):
            raise MapFormatError(path, f"{end} (x={x}, y={y}) is outside the {w} x {h} map",
                                 line=lineno)
    return Scenario(values["bucket"], fields[1].strip(), w, h,
                    (values["start_y"], values["start_x"]), (values["goal_y"], values["goal_x"]),
                    values["optimal_length"])


def _length(text):
    """``text`` as a finite float >= 0, or None."""
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) and value >= 0 else None


def load_scenarios(path):
    r"""Read a Moving AI ``.scen`` scenario file.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    list of Scenario
        In file order; start and goal as ``(row, col)``.

    Raises
    ------
    MapFormatError
        For a missing file, a first line other than ``version 1`` (or
        ``version 1.0``), or a malformed row (wrong field count, non-integer
        field, coordinates outside the stated map size), naming the line.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "a.scen"
    ...     _ = p.write_text("version 1\n0\ta.map\t281\t209\t99\t159\t101\t162\t3.82842712\n")
    ...     (s,) = load_scenarios(p)
    >>> s.start, s.goal, s.optimal_length
    ((159, 99), (162, 101), 3.82842712)
    """
    path = as_path(path)
    lines = decode_text(path, read_bytes(path, max_bytes=MAX_TEXT_BYTES)).splitlines()
    if not lines or lines[0].split() not in (["version", "1"], ["version", "1.0"]):
        got = repr(lines[0][:40]) if lines else "an empty file"
        raise MapFormatError(path, f"expected 'version 1' on the first line, got {got}", line=1)
    return [_scenario(path, i, line) for i, line in enumerate(lines[1:], start=2) if line.strip()]


def save_scenarios(scenarios, path):
    """Write scenarios as a Moving AI ``.scen`` file (``version 1``).

    Lengths are written with 8 decimals, as in the benchmark files.

    Parameters
    ----------
    scenarios : iterable of Scenario
    path : str or os.PathLike

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import pathlib, tempfile
    >>> s = Scenario(0, "a.map", 4, 3, (0, 0), (2, 3), 3.41421356)
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = save_scenarios([s], pathlib.Path(d) / "a.scen")
    ...     load_scenarios(p) == [s]
    True
    """
    path = as_path(path)
    out = ["version 1"]
    for s in scenarios:
        if not isinstance(s, Scenario):
            raise TypeError(f"expected Scenario objects, got {type(s).__name__}")
        if any(ch in s.map for ch in "\t\r\n"):
            raise MapFormatError(path, f"map name {s.map!r} contains a tab or newline")
        (sr, sc), (gr, gc) = s.start, s.goal
        out.append("\t".join(str(v) for v in (s.bucket, s.map, s.width, s.height, sc, sr, gc, gr))
                   + f"\t{s.optimal_length:.8f}")
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path
