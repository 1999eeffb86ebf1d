"""Maps as images (PNG, PGM): dark pixels are obstacles.

Images are decoded with Pillow, after the size the header declares has been
checked against the cell ceiling (``max_cells``, default
:data:`~safenav.maps.formats.MAX_CELLS`) and the machine's memory, so a small file
declaring a huge image is refused before a pixel is decoded.

One conversion to 8-bit samples, for every bit depth and colour mode
(:func:`image_samples`):

* a 16-bit sample ``s`` (0..65535) becomes its high byte ``s >> 8``
  (``floor(s / 256)``), the rule of libpng's ``png_set_strip_16``, which ROS 1
  map_server's image loader uses, and of Pillow's own 16-bit colour decoding;
  grey, grey + alpha, RGB and RGBA are treated alike.  A PGM whose maximum
  value is not 255 or 65535 is first scaled to the full range by Pillow.
* 1-bit images give 0 and 255; palette images are looked up in their palette
  (with alpha from the palette's transparency, if any); a grey or RGB image
  with a colour-key transparency (PNG ``tRNS``) gets an alpha channel.

A plain image map (:func:`read_image`) reduces colour to luminance with
ITU-R 601-2 weights, exactly as Pillow's ``convert("L")`` does
(``L = (19595 R + 38470 G + 7471 B + 32768) >> 16``), ignores alpha, and calls
a pixel whose luminance is below ``threshold`` an obstacle.  Row 0 of the grid
is the top row of the image.

Written images are 8-bit grayscale: obstacles 0 (black), free cells 255
(white).  An image cannot store virtual cells, start, goal, resolution or
origin.
"""

import io
import numbers
import warnings

import numpy as np
from PIL import Image

from ...errors import InvalidOptionError, MapFormatError
from ..grid import Grid
from ._common import (
    MAX_CELLS,
    as_path,
    check_grid,
    check_max_cells,
    check_virtual,
    max_bytes_for,
    read_bytes,
    show,
    sized,
)

__all__ = ["FORMATS", "WRITABLE", "image_samples", "luminance", "open_image", "read_image",
           "write_image"]

#: Pillow format names accepted for each suffix :func:`read_image` reads (map_server reads any
#: image format its library decodes; these are the common ones Pillow decodes).
FORMATS = {".png": ("PNG",), ".pgm": ("PPM",), ".ppm": ("PPM",), ".jpg": ("JPEG",),
           ".jpeg": ("JPEG",), ".bmp": ("BMP",), ".tif": ("TIFF",), ".tiff": ("TIFF",),
           ".gif": ("GIF",), ".webp": ("WEBP",)}
#: The suffixes :func:`write_image` writes: lossless formats only (JPEG would alter the pixels).
WRITABLE = (".png", ".pgm", ".bmp")
#: Bytes per pixel that decoding and converting an image may need at peak.
_BYTES_PER_PIXEL = 24
_SIXTEEN_BIT = ("I;16", "I;16B", "I;16L", "I;16N", "I")


def _scrub(exc):
    """Pillow's message without the repr of the in-memory buffer it was given."""
    text = " ".join(str(exc).split())
    return text.replace(" <_io.BytesIO object", "").split(" at 0x")[0] if "BytesIO" in text else text


def open_image(path, data, *, formats=None, max_cells=MAX_CELLS):
    r"""Decode ``data`` (the bytes of the file ``path``) into a loaded Pillow image.

    The size in the header is checked with the cell ceiling and the
    machine's memory before any pixel is decoded.  Every decoding failure
    becomes :class:`~safenav.errors.MapFormatError` naming ``path``.

    Parameters
    ----------
    path : pathlib.Path
        The file the bytes came from (for messages).
    data : bytes
    formats : tuple of str, optional
        Pillow format names to accept (``("PNG",)``); default any.
    max_cells : int
        Ceiling on width x height.

    Returns
    -------
    PIL.Image.Image

    Examples
    --------
    >>> import pathlib
    >>> open_image(pathlib.Path("m.pgm"), b"P5 2 1 255\n\x00\xff").size
    (2, 1)
    >>> open_image(pathlib.Path("bomb.pgm"), b"P5 10000 10000 255\n")
    Traceback (most recent call last):
    ...
    safenav.errors.MapFormatError: bomb.pgm: map of 10,000 x 10,000 = 100,000,000 cells is above the ...
    """
    label = "/".join(formats) if formats else "image"
    try:
        with warnings.catch_warnings():  # the size is checked below, against max_cells
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data), formats=formats)
    except Image.DecompressionBombError:
        raise MapFormatError(path, f"image declares more than {2 * Image.MAX_IMAGE_PIXELS:,} "
                             f"pixels (Pillow's decompression-bomb limit), above the ceiling of "
                             f"{max_cells:,} cells") from None
    except Exception as exc:  # Pillow raises many types on corrupt headers
        raise MapFormatError(path, f"not a readable {label} file ({type(exc).__name__}: "
                             f"{_scrub(exc)})") from None
    width, height = im.size
    if width <= 0 or height <= 0:
        raise MapFormatError(path, f"image has no pixels (size {width} x {height})")
    sized(path, (height, width), bytes_per_cell=_BYTES_PER_PIXEL, max_cells=max_cells)
    if getattr(im, "n_frames", 1) > 1:
        raise MapFormatError(path, f"image has {im.n_frames} frames; a map image has one")
    try:
        im.load()
    except Exception as exc:  # truncated or corrupt data: OSError, SyntaxError, ValueError, ...
        raise MapFormatError(path, f"corrupt or truncated {label} data ({type(exc).__name__}: "
                             f"{_scrub(exc)})") from None
    return im


def image_samples(path, im):
    """The pixels of ``im`` as 8-bit samples: ``(array, bands)``.

    ``bands`` is ``"L"`` (grey, shape ``(h, w)``), ``"LA"``, ``"RGB"`` or
    ``"RGBA"`` (shape ``(h, w, len(bands))``); ``array`` is ``uint8``.  The
    conversion is the module's single rule: 16-bit samples keep their high
    byte, 1-bit images give 0/255, palette images go through their palette, and a
    colour-key transparency (PNG ``tRNS``) becomes an alpha channel.

    Examples
    --------
    >>> import pathlib
    >>> im = Image.fromarray(np.array([[0, 0x12ff, 0xffff]], np.uint16))
    >>> a, bands = image_samples(pathlib.Path("m.png"), im)
    >>> bands, a.tolist()
    ('L', [[0, 18, 255]])
    """
    mode = im.mode
    try:
        if mode in _SIXTEEN_BIT:
            a = np.asarray(im)
            return (np.clip(a, 0, 65535).astype(np.uint32) >> 8).astype(np.uint8), "L"
        if mode in ("L", "RGB") and "transparency" in im.info:  # a tRNS colour key
            target = "LA" if mode == "L" else "RGBA"
            return np.asarray(im.convert(target), dtype=np.uint8), target
        if mode in ("L", "LA", "RGB", "RGBA"):
            return np.asarray(im, dtype=np.uint8), mode
        if mode == "1":
            return np.asarray(im.convert("L"), dtype=np.uint8), "L"
        if mode in ("P", "PA"):
            alpha = mode == "PA" or "transparency" in im.info
            target = "RGBA" if alpha else "RGB"
            return np.asarray(im.convert(target), dtype=np.uint8), target
        if mode == "F":
            raise MapFormatError(path, "floating-point images are not map images")
        return np.asarray(im.convert("RGBA"), dtype=np.uint8), "RGBA"
    except MapFormatError:
        raise
    except Exception as exc:  # a mode Pillow cannot convert
        raise MapFormatError(path, f"cannot convert the {mode} image to 8-bit samples "
                             f"({type(exc).__name__}: {_scrub(exc)})") from None


def luminance(samples, bands):
    """ITU-R 601-2 luminance of 8-bit samples, bit-exact with Pillow's ``convert("L")``.

    Examples
    --------
    >>> luminance(np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255]]], np.uint8), "RGB").tolist()
    [[76, 150, 29]]
    """
    if bands == "L":
        return samples
    if bands == "LA":
        return samples[..., 0]
    rgb = samples[..., :3].astype(np.uint32)
    out = rgb[..., 0] * 19595
    out += rgb[..., 1] * 38470
    out += rgb[..., 2] * 7471
    out += 32768
    return (out >> 16).astype(np.uint8)


def read_image(path, *, threshold=128, max_cells=MAX_CELLS):
    """Read an image map (PNG, PGM, JPEG, BMP, TIFF, ...): pixels darker than ``threshold`` are obstacles.

    Parameters
    ----------
    path : str or os.PathLike
        A file with one of the suffixes of :data:`FORMATS` (the suffix
        selects the decoder).
    threshold : float
        Gray level in 0..256; a pixel with luminance (8-bit, see the module
        notes) below it is an obstacle.
    max_cells : int
        Ceiling on the pixels of the image (default
        :data:`~safenav.maps.formats.MAX_CELLS`).

    Returns
    -------
    Grid
        Resolution 1.0, no virtual cells, start or goal; ``name`` is the file
        name.

    Raises
    ------
    MapFormatError
        For a missing, truncated or corrupt image, one above the ceiling, or
        a path that is not a regular file.
    InvalidOptionError
        For a threshold outside 0..256 (:class:`TypeError` for a non-number).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "m.png"
    ...     Image.fromarray(np.array([[0, 255], [200, 40]], np.uint8)).save(p)
    ...     g = read_image(p)
    >>> g.occupied.astype(int).tolist()
    [[1, 0], [0, 1]]
    """
    path = as_path(path)
    max_cells = check_max_cells(max_cells)
    if isinstance(threshold, bool) or not isinstance(threshold, numbers.Real):
        raise TypeError(f"threshold must be a number in 0..256, got {type(threshold).__name__}")
    threshold = float(threshold)
    if not 0 <= threshold <= 256:
        raise InvalidOptionError(f"threshold must be a number in 0..256, got {show(threshold)}")
    formats = FORMATS.get(path.suffix.lower())
    im = open_image(path, read_bytes(path, max_bytes=max_bytes_for(max_cells)), formats=formats,
                    max_cells=max_cells)
    if im.mode in _SIXTEEN_BIT:
        gray = image_samples(path, im)[0]
    else:  # Pillow's own conversion: the formula of luminance(), in C, without a copy per band
        try:
            gray = np.asarray(im if im.mode == "L" else im.convert("L"), dtype=np.uint8)
        except Exception as exc:
            raise MapFormatError(path, f"cannot convert the {im.mode} image to grey "
                                 f"({type(exc).__name__}: {_scrub(exc)})") from None
    im.close()
    return Grid(gray < threshold, name=path.name)


def write_image(grid, path, *, virtual="error"):
    """Write a grid as an 8-bit grayscale PNG, PGM or BMP (obstacle 0, free 255).

    Virtual cells, start, goal, resolution and origin are not stored (see
    ``virtual``); :func:`read_image` reads the obstacles back exactly.

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike
        Ending in ``.png``, ``.pgm`` or ``.bmp`` (:data:`WRITABLE`).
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
    if suffix not in WRITABLE:
        why = " (lossy: the pixels would change)" if suffix in (".jpg", ".jpeg", ".webp") else ""
        raise MapFormatError(path, f"cannot write images with suffix {suffix!r}{why}; use "
                             + ", ".join(WRITABLE))
    occupied = check_virtual(grid, path, virtual, "an image")
    pixels = np.where(occupied, 0, 255).astype(np.uint8)
    Image.fromarray(pixels).save(path, format=FORMATS[suffix][0])
    return path
