"""Maps as NumPy ``.npy`` arrays of the paper's codes (or booleans).

A 2-D integer array holds the codes ``0`` free, ``1`` obstacle, ``2``
virtual, ``-1`` start, ``-2`` goal; a boolean array marks obstacles.  Files
are read without pickle, and the header is checked before any data is read.
A ``.npy`` file stores only the codes: resolution and origin are not kept.
"""

import io

import numpy as np

from ...errors import MapFormatError
from ._common import (
    MAX_CELLS,
    as_path,
    check_grid,
    check_max_cells,
    from_codes,
    max_bytes_for,
    read_bytes,
    sized,
)

__all__ = ["read_npy", "write_npy"]

_READERS = {(1, 0): np.lib.format.read_array_header_1_0,
            (2, 0): np.lib.format.read_array_header_2_0}


def read_npy(path, *, max_cells=MAX_CELLS):
    """Read a ``.npy`` array of paper codes or booleans.

    Parameters
    ----------
    path : str or os.PathLike
    max_cells : int
        Ceiling on the array's cells (default :data:`~safenav.maps.formats.MAX_CELLS`).

    Returns
    -------
    Grid
        Resolution 1.0; ``name`` is the file name.

    Raises
    ------
    MapFormatError
        For a missing, corrupt or truncated file, a pickled or non-integer
        array, an array that is not 2-D, or invalid codes.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "m.npy"
    ...     np.save(p, np.array([[-1, 0], [1, -2]], np.int8))
    ...     g = read_npy(p)
    >>> g.start, g.goal, g.occupied.tolist()
    ((0, 0), (1, 1), [[False, False], [True, False]])
    """
    path = as_path(path)
    max_cells = check_max_cells(max_cells)
    data = read_bytes(path, max_bytes=max_bytes_for(max_cells))
    fp = io.BytesIO(data)
    try:
        version = np.lib.format.read_magic(fp)
        if version not in _READERS:
            raise ValueError(f"unsupported .npy format version {version}")
        shape, fortran, dtype = _READERS[version](fp)
    except Exception as exc:  # numpy's header parser raises ValueError, TokenError, ...
        raise MapFormatError(path, f"not a readable .npy file ({type(exc).__name__}: {exc})") from exc
    if dtype.hasobject or dtype.kind not in "biu" or dtype.fields is not None:
        raise MapFormatError(path, f"expected an integer or boolean array, got dtype {dtype}")
    if len(shape) != 2:
        raise MapFormatError(path, f"expected a 2-D array, got shape {shape}")
    sized(path, shape, max_cells=max_cells)
    count = shape[0] * shape[1]
    body = memoryview(data)[fp.tell():]
    if len(body) < count * dtype.itemsize:
        raise MapFormatError(path, f"truncated: the header declares {shape[0]} x {shape[1]} "
                             f"{dtype} values ({count * dtype.itemsize} bytes), the file holds "
                             f"{len(body)}")
    array = np.frombuffer(body, dtype=dtype, count=count).reshape(shape, order="F" if fortran else "C")
    if dtype.kind == "b":  # a corrupt bool byte may be any value: nonzero is True
        array = array.view(np.uint8) != 0
    return from_codes(path, array)


def write_npy(grid, path):
    """Write a grid's codes (:meth:`Grid.codes`, ``int8``) as a ``.npy`` file.

    Virtual cells, start and goal round-trip; resolution and origin are not
    stored.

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
    >>> g = Grid.from_codes([[-1, 2], [1, -2]])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_npy(g, pathlib.Path(d) / "m.npy")
    ...     read_npy(p) == g
    True
    """
    check_grid(grid)
    path = as_path(path)
    with open(path, "wb") as f:
        np.save(f, grid.codes(), allow_pickle=False)
    return path
