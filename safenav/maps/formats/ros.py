"""ROS ``map_server`` maps: a YAML file and the image it names, read as map_server reads them.

The YAML holds ``image``, ``resolution``, ``origin: [x, y, yaw]``, ``negate``,
``occupied_thresh``, ``free_thresh`` and optionally ``mode`` (``trinary``,
``scale`` or ``raw``).  A relative ``image`` is resolved against the YAML
file's directory.  Numbers may be written as YAML numbers or as numeric
strings (``resolution: "0.05"``, ``resolution: 5e-2``, which YAML 1.1 reads as
a string), as map_server's yaml-cpp reader converts both.  ``negate`` is read
as map_server reads it, as an integer (yaml-cpp ``as<int>``; ROS 1 and Nav2
alike): ``0``, ``1`` or any whole number (non-zero negates), also quoted
(``'1'``); ``true``, ``yes`` or ``0.0`` are refused, as map_server refuses them.

Each pixel gets the occupancy value map_server publishes (:attr:`Grid.occupancy`,
``int8``): ``100`` occupied, ``0`` free, ``-1`` unknown and, in ``scale`` and
``raw`` modes, graded values in between.  The grid's obstacles are the cells
of occupancy 100 (lethal, as the costmap's static layer reads a map with its
default ``lethal_cost_threshold``); unknown cells become obstacles unless
``unknown="free"``; every other cell is free, and a planner can price the
graded ones with ``grid.occupancy_weights(alpha=...)``.

Two rules, chosen with ``rule=`` (:func:`map_server_occupancy` applies them):

``rule="ros1"`` (default): ROS 1 ``map_server``, navigation 1.17 (Noetic),
``map_server/src/image_loader.cpp`` as changed by ros-planning/navigation
PR #1006 (2020).  With ``S`` the sum and ``n`` the number of averaged 8-bit
channels (grey: 1; RGB: 3; with an alpha channel, alpha is averaged in in
trinary mode and left out in scale and raw modes)::

    v = S / n                       (double)
    v = 255 - v           if negate
    occ = (255 - v) / 255.0
    occ > occupied_thresh  -> 100
    occ < free_thresh      -> 0
    trinary                -> -1
    scale, alpha == 0      -> -1     (alpha is the last channel: for an RGB
                                      image without alpha that is blue)
    scale                  -> int(1 + 98 * (occ - free_thresh)
                                       / (occupied_thresh - free_thresh))  (truncated: 1..99)
    raw                    -> int(v) if int(v) <= 100 else -1

``rule="nav2"``: Nav2 ``nav2_map_server/src/map_io.cpp`` as in the
GraphicsMagick releases (Humble to Jazzy, Q16 build).  Samples are quantums
``257 * s``; ``shade = (sum / n) / 65535.0`` over R, G, B (and, in trinary
mode only, alpha); ``occ = shade if negate else 1.0 - shade``; then in trinary
and scale modes ``occupied_thresh < occ -> 100``, ``occ < free_thresh -> 0``;
in scale mode any pixel with alpha < 255 is unknown and the in-between value
is ``rint((occ - free_thresh) / (occupied_thresh - free_thresh) * 100)``; in
raw mode ``round(shade * 255)`` if it is 0..100, else unknown (negate is
ignored).  The two rules put a pixel exactly on a threshold on different
sides: grey 204 with ``free_thresh: 0.2`` has ``occ`` exactly 0.2 under ROS 1
(not free: unknown) and 0.19999999999999996 under Nav2 (free).

Not reproduced (documented differences): 16-bit samples keep their high byte
under both rules (as ROS 1's libpng does; Nav2's Q16 build keeps all 16 bits);
palette images are read through their palette (ROS 1 averages the palette
*indices*).  The newer Nav2 loader (OpenCV/Eigen, 2025: luma, inclusive
thresholds) is not offered.  Where ``occupied_thresh == free_thresh`` the
in-between ratio is 0/0, undefined in both; safenav gives the lowest
in-between value.

Row 0 of the grid is the top row of the image; ``origin`` is kept in
:attr:`Grid.origin`.
"""

import math
import numbers
import re

import numpy as np
import yaml
from PIL import Image

from ...errors import InvalidGridError, InvalidOptionError, MapFormatError
from ..grid import Grid, check_resolution
from ._common import (
    MAX_CELLS,
    as_path,
    check_grid,
    check_max_cells,
    check_virtual,
    decode_text,
    max_bytes_for,
    read_bytes,
    show,
)
from .image import image_samples, open_image

__all__ = ["MAX_YAML_BYTES", "MODES", "RULES", "map_server_occupancy", "read_ros", "write_ros"]

REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
MODES = ("trinary", "scale", "raw")
#: The map_server versions whose reading :func:`read_ros` can follow.
RULES = ("ros1", "nav2")
#: Ceiling on the size of a map YAML (a real one is a few hundred bytes).
MAX_YAML_BYTES = 1 << 20

_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_INTEGER = re.compile(r"[+-]?[0-9]+")
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _yaml(path, text):
    """The YAML document and the line of each top-level key (one parse)."""
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        doc = None if node is None else loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        line = mark.line + 1 if mark is not None else None
        what = " ".join(str(exc).split())
        what = what if len(what) <= 300 else what[:300] + "..."
        raise MapFormatError(path, f"not valid YAML for the safe loader: {what}", line=line) from None
    except (ValueError, TypeError, OverflowError, RecursionError, MemoryError) as exc:
        what = str(exc) if len(str(exc)) <= 200 else str(exc)[:200] + "..."
        raise MapFormatError(path, f"not valid YAML: {type(exc).__name__}: {what}") from None
    finally:
        loader.dispose()
    if not isinstance(doc, dict):
        kind = "empty" if doc is None else show(doc)
        raise MapFormatError(path, f"a map YAML must be a mapping of keys ({', '.join(REQUIRED)}), "
                             f"got {kind}", line=1)
    lines = {}
    if isinstance(node, yaml.MappingNode):
        lines = {k.value: k.start_mark.line + 1 for k, _ in node.value
                 if isinstance(k, yaml.ScalarNode)}
    return doc, lines


def _float(value):
    """``value`` as a float the way yaml-cpp's ``as<double>`` reads it, or None."""
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, numbers.Integral):
        try:
            return float(value)
        except OverflowError:
            return math.inf
    if isinstance(value, float):
        return value
    if isinstance(value, str) and _NUMBER.fullmatch(value.rstrip()):
        return float(value)  # a 400-digit string is inf, refused as non-finite
    return None


def _params(path, doc, lines):
    """The checked parameters of a map YAML, each error naming its key and line."""
    def fail(key, msg):
        raise MapFormatError(path, f"key {key!r} {msg}", line=lines.get(key))

    for key in REQUIRED:
        if key not in doc:
            fail(key, "is missing; a map_server YAML needs " + ", ".join(REQUIRED))
    image = doc["image"]
    if not isinstance(image, str) or not image.strip():
        fail("image", f"must be a file name, got {show(image)}")
    if "\x00" in image:
        fail("image", f"contains a NUL byte, which no file name can: {show(image)}")
    if len(image) > 4096:
        fail("image", f"is a file name of {len(image)} characters; at most 4096 are allowed")
    out = {"image": image}
    res = _float(doc["resolution"])
    if res is None or not math.isfinite(res) or res <= 0:
        fail("resolution", f"must be a positive number of metres per cell, got {show(doc['resolution'])}")
    try:
        out["resolution"] = check_resolution(res)
    except InvalidGridError as exc:
        fail("resolution", str(exc).replace("resolution ", "", 1))
    origin = doc["origin"]
    values = [_float(v) for v in origin] if isinstance(origin, list) and len(origin) == 3 else None
    if values is None or not all(v is not None and math.isfinite(v) for v in values):
        fail("origin", f"must be a list of three numbers [x, y, yaw], got {show(origin)}")
    out["origin"] = tuple(values)
    negate = doc["negate"]
    as_int = None
    if isinstance(negate, numbers.Integral) and not isinstance(negate, bool):
        as_int = int(negate)
    elif isinstance(negate, str) and _INTEGER.fullmatch(negate.strip()) and len(negate.strip()) < 30:
        as_int = int(negate.strip())
    if as_int is not None and -2**31 <= as_int < 2**31:  # yaml-cpp as<int>: a 32-bit int
        out["negate"] = as_int != 0
    else:
        fail("negate", f"must be an integer (0 or 1), as map_server reads it (yaml-cpp as<int>), "
             f"got {show(negate)}")
    for key in ("occupied_thresh", "free_thresh"):
        v = _float(doc[key])
        if v is None or not 0 <= v <= 1:  # also refuses nan
            fail(key, f"must be a number in [0, 1], got {show(doc[key])}")
        out[key] = v
    mode = doc.get("mode", "trinary")
    if not isinstance(mode, str) or mode not in MODES:
        fail("mode", f"must be one of {', '.join(MODES)}, got {show(mode)}")
    out["mode"] = mode
    return out


def _lut_ros1(n, *, negate, mode, occ_t, free_t):
    """ROS 1 occupancy for every channel sum 0..255n (int16: -1, 0..100, or 101 = 'in between')."""
    v = np.arange(255 * n + 1, dtype=np.float64) / float(n)
    if negate:
        v = 255.0 - v
    if mode == "raw":
        value = np.trunc(v)
        return np.where(value <= 100, value, -1).astype(np.int16)
    occ = (255.0 - v) / 255.0
    out = np.full(v.shape, -1, dtype=np.int16)
    if mode == "scale":
        span = occ_t - free_t
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = (occ - free_t) / span if span != 0 else np.zeros_like(occ)
        out[:] = np.trunc(1.0 + 98.0 * np.nan_to_num(ratio, nan=0.0, posinf=0.0, neginf=0.0))
    out[occ < free_t] = 0
    out[occ > occ_t] = 100
    return out


def _lut_nav2(n, *, negate, mode, occ_t, free_t):
    """Nav2 (GraphicsMagick Q16) occupancy for every channel sum 0..255n."""
    shade = (np.arange(255 * n + 1, dtype=np.float64) * 257.0 / float(n)) / 65535.0
    if mode == "raw":
        percent = np.floor(shade * 255.0 + 0.5)  # std::round: halves away from zero
        return np.where(percent <= 100, percent, -1).astype(np.int16)
    occ = shade if negate else 1.0 - shade
    out = np.full(shade.shape, -1, dtype=np.int16)
    if mode == "scale":
        span = occ_t - free_t
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = (occ - free_t) / span if span != 0 else np.zeros_like(occ)
        out[:] = np.rint(np.nan_to_num(ratio, nan=0.0, posinf=0.0, neginf=0.0) * 100.0)
    out[occ < free_t] = 0
    out[occ_t < occ] = 100
    return out


def map_server_occupancy(samples, bands, *, mode="trinary", negate=False, occupied_thresh=0.65,
                         free_thresh=0.196, rule="ros1"):
    """The occupancy map_server gives each pixel: ``int8`` -1 (unknown) or 0..100.

    Parameters
    ----------
    samples : ndarray of uint8
        8-bit samples, shape ``(h, w)`` for ``"L"`` or ``(h, w, len(bands))``
        (see :func:`safenav.maps.formats.image.image_samples`).
    bands : {"L", "LA", "RGB", "RGBA"}
    mode : {"trinary", "scale", "raw"}
    negate : bool
    occupied_thresh, free_thresh : float
    rule : {"ros1", "nav2"}
        Whose arithmetic to follow (module notes).

    Returns
    -------
    ndarray of int8, shape ``(h, w)``
        Row 0 is the top row of the image (map_server's message stores the
        rows bottom-up; the values are the same).

    Examples
    --------
    Grey levels under the ROS 1 rule with thresholds 0.65 / 0.196: 0 is
    occupied, 254 free, 204 exactly on a threshold of 0.2 (unknown in
    trinary mode), and in scale mode grey 150 gets
    ``int(1 + 98 * ((105/255) - 0.196) / (0.65 - 0.196))`` = 47.

    >>> g = np.array([[0, 254, 204, 150]], np.uint8)
    >>> map_server_occupancy(g, "L").tolist()
    [[100, 0, -1, -1]]
    >>> map_server_occupancy(g, "L", mode="scale").tolist()
    [[100, 0, 1, 47]]
    >>> map_server_occupancy(g, "L", free_thresh=0.2).tolist()
    [[100, 0, -1, -1]]
    >>> map_server_occupancy(g, "L", free_thresh=0.2, rule="nav2").tolist()
    [[100, 0, 0, -1]]
    """
    if mode not in MODES:
        raise InvalidOptionError(f"mode must be one of {MODES}, got {show(mode)}")
    if rule not in RULES:
        raise InvalidOptionError(f"rule must be one of {RULES}, got {show(rule)}")
    a = np.asarray(samples)
    if a.dtype != np.uint8:
        raise TypeError(f"samples must be uint8, got {a.dtype}")
    if bands == "L":
        colour, n_colour, alpha = a.astype(np.uint16), 1, None
    elif bands in ("LA", "RGB", "RGBA") and a.ndim == 3 and a.shape[2] == len(bands):
        if bands == "LA":
            colour, n_colour = a[..., 0].astype(np.uint16) * 3, 3
        else:
            colour = a[..., 0].astype(np.uint16)
            colour += a[..., 1]
            colour += a[..., 2]
            n_colour = 3
        alpha = a[..., -1] if bands != "RGB" else None
    else:
        raise InvalidOptionError(f"bands must be L, LA, RGB or RGBA matching the samples' shape "
                                 f"{a.shape}, got {show(bands)}")
    if mode == "trinary" and alpha is not None:  # both rules average alpha in, trinary only
        colour += alpha
        n_colour += 1
    lut = (_lut_ros1 if rule == "ros1" else _lut_nav2)(
        n_colour, negate=bool(negate), mode=mode, occ_t=float(occupied_thresh),
        free_t=float(free_thresh))
    out = lut.astype(np.int8)[colour]
    del colour
    if mode == "scale":
        if rule == "ros1":
            if bands != "L":  # ROS 1 reads the last channel as alpha (blue for RGB)
                out[(a[..., -1] == 0) & (out != 0) & (out != 100)] = -1
        elif alpha is not None:
            out[alpha < 255] = -1
    return out


def read_ros(path, *, unknown="occupied", rule="ros1", max_cells=MAX_CELLS):
    r"""Read a ROS map_server map (YAML plus image) as map_server reads it.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.yaml`` / ``.yml`` file.
    unknown : {"occupied", "free"}
        What cells of unknown occupancy (map_server's -1) become.
    rule : {"ros1", "nav2"}
        ``"ros1"`` (default) follows ROS 1 map_server (navigation 1.17,
        Noetic) exactly; ``"nav2"`` the Nav2 GraphicsMagick loader (module
        notes).
    max_cells : int
        Ceiling on the image's pixels (default
        :data:`~safenav.maps.formats.MAX_CELLS`); the error for a larger image
        says how to raise it.

    Returns
    -------
    Grid
        With the YAML's resolution and origin, obstacles where the occupancy
        is 100 (and unknown cells, by default), and the occupancy layer in
        :attr:`Grid.occupancy`; ``name`` is the YAML's file name.

    Raises
    ------
    MapFormatError
        For a missing or unsafe/invalid YAML, a document that is not a
        mapping, a missing or mistyped key (named, with its line), a missing
        image (naming the resolved path), a path that is not a regular file,
        or an unreadable or too large image.
    InvalidOptionError
        For a bad ``unknown`` or ``rule`` (:class:`TypeError` for a non-string).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     d = pathlib.Path(d)
    ...     Image.fromarray(np.array([[0, 254, 205, 150]], np.uint8)).save(d / "m.pgm")
    ...     text = ("image: m.pgm\nresolution: '0.05'\norigin: [-1.5, 2.0, 0.0]\nnegate: 0\n"
    ...             "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    ...     _ = (d / "m.yaml").write_text(text)
    ...     g = read_ros(d / "m.yaml")
    ...     h = read_ros(d / "m.yaml", unknown="free")
    ...     _ = (d / "s.yaml").write_text(text + "mode: scale\n")
    ...     s = read_ros(d / "s.yaml")
    >>> g.occupied.tolist(), h.occupied.tolist(), g.resolution, g.origin
    ([[True, False, True, True]], [[True, False, False, False]], 0.05, (-1.5, 2.0, 0.0))
    >>> s.occupied.tolist(), s.occupancy.tolist()
    ([[True, False, False, False]], [[100, 0, 1, 47]])
    """
    for name, value, options in (("unknown", unknown, ("occupied", "free")), ("rule", rule, RULES)):
        if not isinstance(value, str):
            raise TypeError(f"{name} must be one of {options}, got {type(value).__name__}")
        if value not in options:
            raise InvalidOptionError(f"{name} must be one of {options}, got {show(value)}")
    max_cells = check_max_cells(max_cells)
    path = as_path(path)
    doc, lines = _yaml(path, decode_text(path, read_bytes(path, max_bytes=MAX_YAML_BYTES)))
    p = _params(path, doc, lines)
    image = as_path(p["image"])
    image = image if image.is_absolute() else path.parent / image
    try:
        im = open_image(image, read_bytes(image, max_bytes=max_bytes_for(max_cells)),
                        max_cells=max_cells)
        samples, bands = image_samples(image, im)
        im.close()
    except MapFormatError as exc:
        raise MapFormatError(path, f"image {show(str(image), 200)} (key 'image'): {exc.reason}",
                             line=lines.get("image")) from None
    occupancy = map_server_occupancy(samples, bands, mode=p["mode"], negate=p["negate"],
                                     occupied_thresh=p["occupied_thresh"],
                                     free_thresh=p["free_thresh"], rule=rule)
    del samples
    occupied = occupancy == 100
    if unknown == "occupied":
        occupied |= occupancy < 0
    return Grid(occupied, resolution=p["resolution"], origin=p["origin"], name=path.name,
                occupancy=occupancy)


def write_ros(grid, path, *, virtual="error"):
    """Write a grid as a map_server YAML and a PGM beside it (as ``map_saver``).

    ``x.yaml`` names ``x.pgm`` (relative), in which obstacles are 0, free
    cells 254 and cells of unknown occupancy (:attr:`Grid.occupancy` -1)
    205, as map_saver writes them (so reading the file back gives the same
    grid and the same unknown cells); resolution and origin come from the
    grid, thresholds are map_saver's (0.65, 0.196).  Graded occupancies
    (scale mode) are written by the grid's own obstacles (0 or 254), so the
    grid survives the round trip.  Start and goal are not stored; virtual
    cells are handled as ``virtual`` says.

    Parameters
    ----------
    grid : Grid
    path : str or os.PathLike
        The ``.yaml`` / ``.yml`` file; the image gets the same stem.
    virtual : {"error", "free", "occupied"}
        ``"error"`` (default) refuses a grid with virtual cells.

    Returns
    -------
    pathlib.Path
        The YAML file.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> g = Grid([[1, 0], [0, 0]], resolution=0.05, origin=(-1.5, 2.0, 0.0))
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = write_ros(g, pathlib.Path(d) / "m.yaml")
    ...     print(p.read_text(), end="")
    ...     back = read_ros(p)
    image: m.pgm
    resolution: 0.05
    origin: [-1.5, 2.0, 0.0]
    negate: 0
    occupied_thresh: 0.65
    free_thresh: 0.196
    >>> back == g
    True

    Unknown cells stay unknown:

    >>> u = Grid([[1, 1, 0]], occupancy=[[100, -1, 0]])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     again = read_ros(write_ros(u, pathlib.Path(d) / "u.yaml"))
    >>> again.occupancy.tolist(), again == u
    ([[100, -1, 0]], True)
    """
    check_grid(grid)
    path = as_path(path)
    occupied = check_virtual(grid, path, virtual, "a ROS map")
    image = path.with_suffix(".pgm")
    pixels = np.where(occupied, 0, 254).astype(np.uint8)
    if grid.occupancy is not None:
        pixels[grid.occupancy < 0] = 205          # map_saver's unknown
    Image.fromarray(pixels).save(image, format="PPM")
    doc = {"image": image.name, "resolution": grid.resolution, "origin": list(grid.origin),
           "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}
    path.write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None), encoding="utf-8")
    return path
