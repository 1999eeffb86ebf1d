"""Maps as images (PNG, PGM): dark pixels are obstacles.

Images are read with Pillow.  Colour images are reduced to luminance
(ITU-R 601-2, as Pillow's ``convert("L")``), 16-bit images are scaled to
0..255, and alpha is ignored.  A pixel darker than ``threshold`` is an
obstacle.  Row 0 of the grid is the top row of the image.

Written images are 8-bit grayscale: obstacles 0 (black), free cells 255
(white).  An image cannot store virtual cells, start, goal, resolution or
origin.
"""

import io

import numpy as np
from PIL import Image

from ..errors import InvalidGridError, MapFormatError
from ..grid import Grid
from ._common import as_path, check_grid, check_virtual, read_bytes, sized

__all__ = ["read_image", "write_image"]

#: Pillow format names accepted for each suffix.
FORMATS = {".png": ("PNG",), ".pgm": ("PPM",)}
#: Bytes per pixel that decoding and converting an image may need at peak.
_BYTES_PER_PIXEL = 96


def _open_image(path, data, formats=None):
    """Decode ``data`` (the bytes of ``path``) into a loaded Pillow image.

    The size in the header is checked with :func:`safenav.grid.check_size`
    before any pixel is decoded.  Every decoding failure becomes
    :class:`MapFormatError` naming ``path``.
    """
    label = "/".join(formats) if formats else "image"
    try:
        im = Image.open(io.BytesIO(data), formats=formats)
    except Image.DecompressionBombError as exc:
        raise MapFormatError(path, f"image too large to decode safely: {exc}") from exc
    except Exception as exc:  # Pillow raises many types on corrupt headers
        raise MapFormatError(path, f"not a readable {label} file ({type(exc).__name__}: {exc})") from exc
    width, height = im.size
    if width <= 0 or height <= 0:
        raise MapFormatError(path, f"image has no pixels (size {width} x {height})")
    sized(path, (height, width), bytes_per_cell=_BYTES_PER_PIXEL)
    try:
        im.load()
    except Exception as exc:  # truncated or corrupt data: OSError, SyntaxError, ValueError, ...
        raise MapFormatError(path, f"corrupt or truncated {label} data ({type(exc).__name__}: "
                             f"{exc})") from exc
    return im


def _to_array(path, im, mode):
    """``im`` as a float array scaled to 0..255, converted to ``mode`` ("L" or "RGBA")."""
    try:
        if im.mode.startswith("I") or im.mode == "F":  # 16-bit (Pillow scales to 0..65535)
            a = np.asarray(im, dtype=np.float64)
            a = np.clip(a * (255.0 / 65535.0) if im.mode != "F" else a, 0, 255)
            return a if mode == "L" else np.dstack([a, a, a, np.full_like(a, 255.0)])
        return np.asarray(im.convert(mode), dtype=np.float64)
    except Exception as exc:  # an image mode Pillow cannot convert
        raise MapFormatError(path, f"cannot convert the {im.mode} image to {mode} ({exc})") from exc


def read_image(path, *, threshold=128):
    """Read a PNG or PGM map: pixels darker than ``threshold`` are obstacles.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.png`` or ``.pgm`` file (the suffix selects the decoder).
    threshold : float
        Gray level in 0..256; a pixel with luminance below it is an obstacle.

    Returns
    -------
    Grid
        Resolution 1.0, no virtual cells, start or goal; ``name`` is the file
        name.

    Raises
    ------
    MapFormatError
        For a missing, truncated or corrupt image, or one too large to load.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from PIL import Image
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "m.png"
    ...     Image.fromarray(np.array([[0, 255], [200, 40]], np.uint8)).save(p)
    ...     g = read_image(p)
    >>> g.occupied.astype(int).tolist()
    [[1, 0], [0, 1]]
    """
    path = as_path(path)
    try:
        threshold = float(threshold)
    except (TypeError, ValueError):
        raise InvalidGridError(f"threshold must be a number in 0..256, got {threshold!r}") from None
    if not 0 <= threshold <= 256:
        raise InvalidGridError(f"threshold must be a number in 0..256, got {threshold!r}")
    formats = FORMATS.get(path.suffix.lower())
    im = _open_image(path, read_bytes(path), formats)
    gray = _to_array(path, im, "L")
    return Grid(gray < threshold, name=path.name)


def write_image(grid, path, *, virtual="error"):
    """Write a grid as an 8-bit grayscale PNG or PGM (obstacle 0, free 255).

    Virtual cells, start, goal, resolution and origin are not stored (see
    ``virtual``); :func:`read_image` reads the obstacles back exactly.

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike
        Ending in ``.png`` or ``.pgm``.
    virtual : {"error", "free", "occupied"}
        ``"error"`` (default) refuses a grid with virtual cells, ``"free"``
        writes them white, ``"occupied"`` black.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import pathlib, tempfile
    >>> g = Grid([[0, 1, 1], [0, 0, 1]])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_image(g, pathlib.Path(d) / "m.pgm")
    ...     read_image(p).occupied.tolist() == g.occupied.tolist()
    True
    """
    check_grid(grid)
    path = as_path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise MapFormatError(path, f"cannot write images with suffix {suffix!r}; use .png or .pgm")
    occupied = check_virtual(grid, path, virtual, "an image")
    pixels = np.where(occupied, 0, 255).astype(np.uint8)
    Image.fromarray(pixels).save(path, format=FORMATS[suffix][0])
    return path
