"""Map files in and out: Moving AI, ROS map_server, images, codes, NumPy.

:func:`load_map` and :func:`save_map` choose the format by the file's suffix
(case-insensitive):

=====================  ========================================  ============
suffix                 format                                    keeps
=====================  ========================================  ============
``.map``               Moving AI benchmark map                   obstacles
``.yaml``, ``.yml``    ROS map_server YAML + image (PGM)         obstacles, resolution, origin
``.png``, ``.pgm``,    image, dark = obstacle (read: also        obstacles
``.bmp``               ``.jpg``/``.jpeg``, ``.ppm``, ``.tif``/
                       ``.tiff``, ``.gif``, ``.webp``)
``.txt``, ``.csv``,    text of paper codes                       everything but the name
``.codes``
``.npy``               NumPy array of paper codes or booleans    obstacles, virtual, start, goal
=====================  ========================================  ============

Every loader raises :class:`~safenav.errors.MapFormatError` (naming the file
and, where it applies, the key and the line) for a missing or malformed file.

Hostile files are refused quickly and in bounded memory: only regular files
are read (a FIFO, ``/dev/zero`` or a directory is refused before a byte is
read, so nothing hangs), a map may have at most :data:`MAX_CELLS` cells
(50,000,000 by default; ``load_map(path, max_cells=...)`` raises it), which is
checked on the size a header declares before anything is decoded, a map file
may have at most ``8 * max_cells`` bytes + 1 MiB (a ROS YAML 1 MiB), and
error messages show a bounded excerpt of a bad value, never its full repr.  A writer
whose format cannot hold virtual cells refuses a grid that has some unless
``virtual="free"`` (or ``"occupied"``) is passed.
"""

from ...errors import MapFormatError
from ._common import MAX_CELLS, as_path, check_grid, check_max_cells
from .codes import read_codes, write_codes
from .image import FORMATS as _IMAGE_SUFFIXES
from .image import read_image, write_image
from .movingai import (
    Scenario,
    load_scenarios,
    read_movingai,
    save_scenarios,
    write_movingai,
)
from .npy import read_npy, write_npy
from .ros import read_ros, write_ros

__all__ = [
    "MAX_CELLS",
    "SUFFIXES",
    "Scenario",
    "load_map",
    "load_scenarios",
    "save_map",
    "save_scenarios",
]

_FORMATS = {
    ".map": (read_movingai, write_movingai),
    ".yaml": (read_ros, write_ros),
    ".yml": (read_ros, write_ros),
    **{suffix: (read_image, write_image) for suffix in _IMAGE_SUFFIXES},
    ".npy": (read_npy, write_npy),
    ".txt": (read_codes, write_codes),
    ".csv": (read_codes, write_codes),
    ".codes": (read_codes, write_codes),
}
#: The suffixes :func:`load_map` and :func:`save_map` accept.
SUFFIXES = tuple(_FORMATS)


def _format(path):
    suffix = path.suffix.lower()
    if suffix not in _FORMATS:
        got = f"suffix {path.suffix!r}" if path.suffix else "no suffix"
        raise MapFormatError(path, f"unknown map format ({got}); expected one of "
                             + ", ".join(SUFFIXES))
    return _FORMATS[suffix]


def load_map(path, *, resolution=None, max_cells=MAX_CELLS, **opts):
    r"""Load a map file into a :class:`~safenav.maps.grid.Grid`, choosing the format by suffix.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.map``, ``.yaml``/``.yml``, ``.png``/``.pgm``, ``.npy`` or
        ``.txt``/``.csv``/``.codes`` file.  A relative path is relative to
        the working directory; a ROS YAML's image is relative to the YAML.
    resolution : float, optional
        Metres per cell, overriding what the file says (or the default 1.0).
    max_cells : int
        Ceiling on the map's cells (default :data:`MAX_CELLS`, 50,000,000),
        checked on the size the file declares before anything is decoded.
    **opts
        Passed to the format's reader: ``unknown="occupied"|"free"`` and
        ``rule="ros1"|"nav2"`` for ROS maps, ``threshold=128`` for images.

    Returns
    -------
    Grid
        ``name`` is the file name.

    Raises
    ------
    MapFormatError
        For an unknown suffix, a missing file ("file not found"), a path that
        is not a regular file, a map above the ceiling, or a malformed file.
    TypeError
        For a path that is not a str or os.PathLike (a BytesIO, say).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "m.csv"
    ...     _ = p.write_text("-1,0,1\n0,0,-2\n")
    ...     g = load_map(p, resolution=0.1)
    >>> g
    Grid(2x3, 1 obstacle, 0 virtual, start=(0, 0), goal=(1, 2), resolution=0.1 m, name='m.csv')
    >>> load_map("nowhere.map")
    Traceback (most recent call last):
    ...
    safenav.errors.MapFormatError: nowhere.map: file not found
    """
    path = as_path(path)
    max_cells = check_max_cells(max_cells)
    reader, _ = _format(path)
    grid = reader(path, max_cells=max_cells, **opts)
    if resolution is not None:
        grid = grid.replace(resolution=resolution)
    return grid


def save_map(grid, path, **opts):
    """Save a grid, choosing the format by the suffix of ``path``.

    What each format keeps is in the module's table: ``.txt``/``.csv``/
    ``.codes`` keep everything but the name; ``.npy`` drops resolution and
    origin; ``.yaml`` (which also writes a ``.pgm`` beside it) keeps
    obstacles, resolution and origin; ``.map``, ``.png`` and ``.pgm`` keep
    only the obstacles.  Formats without virtual cells refuse a grid that
    has some unless ``virtual="free"`` or ``virtual="occupied"`` is passed.

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike
    **opts
        Passed to the format's writer (``virtual=`` where it applies).

    Returns
    -------
    pathlib.Path
        The file written (for ROS, the YAML).

    Raises
    ------
    MapFormatError
        For an unknown suffix, or virtual cells a format cannot hold.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from safenav.maps.grid import Grid
    >>> g = Grid.from_codes([[-1, 2, 1], [0, 0, -2]])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     d = pathlib.Path(d)
    ...     same = load_map(save_map(g, d / "m.txt")) == g
    ...     obstacles = load_map(save_map(g, d / "m.map", virtual="free")).occupied
    ...     save_map(g, d / "m.png")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    safenav.errors.MapFormatError: ...
    >>> same, obstacles.tolist() == g.occupied.tolist()
    (True, True)
    """
    check_grid(grid)
    path = as_path(path)
    _, writer = _format(path)
    return writer(grid, path, **opts)
