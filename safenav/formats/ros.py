"""ROS ``map_server`` maps: a YAML file and the image it names.

The YAML holds ``image``, ``resolution``, ``origin: [x, y, yaw]``, ``negate``,
``occupied_thresh``, ``free_thresh`` and optionally ``mode`` (``trinary``,
``scale`` or ``raw``).  A relative ``image`` is resolved against the YAML
file's directory.  As in map_server, a pixel's value is the mean of its colour
channels (in trinary mode an alpha channel is averaged in too), its
occupancy is ``p = (255 - value) / 255`` (``value / 255`` when ``negate`` is
1), and the cell is occupied if ``p > occupied_thresh``, free if
``p < free_thresh`` and unknown otherwise.  In ``scale`` mode a pixel that is
not opaque is unknown; in ``raw`` mode the value is the occupancy in percent
(values above 100 are unknown).  Unknown cells become obstacles unless
``unknown="free"``.

Row 0 of the grid is the top row of the image; ``origin`` is kept in
:attr:`Grid.origin`.
"""

import math

import numpy as np
import yaml
from PIL import Image

from ..errors import InvalidGridError, MapFormatError
from ..grid import Grid
from ._common import as_path, check_grid, check_virtual, decode_text, read_bytes
from .image import _open_image, _to_array

__all__ = ["read_ros", "write_ros"]

REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
MODES = ("trinary", "scale", "raw")


def _yaml(path, text):
    """The YAML document and the line of each top-level key."""
    try:
        doc = yaml.safe_load(text)
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        line = mark.line + 1 if mark is not None else None
        what = " ".join(str(exc).split())
        raise MapFormatError(path, f"not valid YAML for the safe loader: {what}", line=line) from exc
    except (ValueError, TypeError, OverflowError, RecursionError) as exc:  # e.g. a bad timestamp
        raise MapFormatError(path, f"not valid YAML: {exc}") from exc
    if not isinstance(doc, dict):
        kind = "empty" if doc is None else f"a {type(doc).__name__}"
        raise MapFormatError(path, f"a map YAML must be a mapping of keys ({', '.join(REQUIRED)}), "
                             f"got {kind}", line=1)
    lines = {}
    if isinstance(node, yaml.MappingNode):
        lines = {k.value: k.start_mark.line + 1 for k, _ in node.value
                 if isinstance(k, yaml.ScalarNode)}
    return doc, lines


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _params(path, doc, lines):
    def fail(key, msg):
        raise MapFormatError(path, f"key {key!r} {msg}", line=lines.get(key))

    for key in REQUIRED:
        if key not in doc:
            fail(key, "is missing; a map_server YAML needs " + ", ".join(REQUIRED))
    if not isinstance(doc["image"], str) or not doc["image"].strip():
        fail("image", f"must be a file name, got {doc['image']!r}")
    if not _number(doc["resolution"]) or doc["resolution"] <= 0:
        fail("resolution", f"must be a positive number of metres per cell, got {doc['resolution']!r}")
    origin = doc["origin"]
    if not isinstance(origin, list) or len(origin) != 3 or not all(map(_number, origin)):
        fail("origin", f"must be a list of three numbers [x, y, yaw], got {origin!r}")
    if doc["negate"] not in (0, 1) or not isinstance(doc["negate"], (int, bool)):
        fail("negate", f"must be 0 or 1, got {doc['negate']!r}")
    for key in ("occupied_thresh", "free_thresh"):
        if not _number(doc[key]) or not 0 <= doc[key] <= 1:
            fail(key, f"must be a number in [0, 1], got {doc[key]!r}")
    mode = doc.get("mode", "trinary")
    if mode not in MODES:
        fail("mode", f"must be one of {', '.join(MODES)}, got {mode!r}")
    return mode


def read_ros(path, *, unknown="occupied"):
    """Read a ROS map_server map (YAML plus image).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.yaml`` / ``.yml`` file.
    unknown : {"occupied", "free"}
        What cells between the two thresholds (map_server's unknown, -1)
        become.

    Returns
    -------
    Grid
        With the YAML's resolution and origin; ``name`` is the YAML's file name.

    Raises
    ------
    MapFormatError
        For a missing or unsafe/invalid YAML, a document that is not a
        mapping, a missing or mistyped key (named, with its line), a missing
        image (naming the resolved path) or an unreadable image.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from PIL import Image
    >>> with tempfile.TemporaryDirectory() as d:
    ...     d = pathlib.Path(d)
    ...     Image.fromarray(np.array([[0, 254, 205]], np.uint8)).save(d / "m.pgm")
    ...     _ = (d / "m.yaml").write_text("image: m.pgm\\nresolution: 0.05\\n"
    ...         "origin: [-1.5, 2.0, 0.0]\\nnegate: 0\\noccupied_thresh: 0.65\\nfree_thresh: 0.196\\n")
    ...     g = read_ros(d / "m.yaml")
    ...     h = read_ros(d / "m.yaml", unknown="free")
    >>> g.occupied.tolist(), h.occupied.tolist(), g.resolution, g.origin
    ([[True, False, True]], [[True, False, False]], 0.05, (-1.5, 2.0, 0.0))
    """
    if unknown not in ("occupied", "free"):
        raise InvalidGridError(f"unknown must be 'occupied' or 'free', got {unknown!r}")
    path = as_path(path)
    doc, lines = _yaml(path, decode_text(path, read_bytes(path)))
    mode = _params(path, doc, lines)
    image = as_path(doc["image"])
    image = image if image.is_absolute() else path.parent / image
    try:
        im = _open_image(image, read_bytes(image))
    except MapFormatError as exc:
        raise MapFormatError(path, f"image {str(image)!r} (key 'image'): {exc.reason}",
                             line=lines.get("image")) from exc
    rgba = _to_array(image, im, "RGBA")
    has_alpha = "A" in im.getbands() or "transparency" in im.info
    channels = 4 if mode == "trinary" and has_alpha else 3
    value = rgba[..., :channels].mean(axis=2)
    occ_t, free_t = float(doc["occupied_thresh"]), float(doc["free_thresh"])
    if mode == "raw":
        percent = np.round(value)
        occupied = (percent <= 100) & (percent / 100 > occ_t)
        free = (percent / 100 < free_t) & ~occupied
    else:
        p = value / 255.0 if doc["negate"] else (255.0 - value) / 255.0
        occupied = p > occ_t
        free = (p < free_t) & ~occupied
        if mode == "scale" and has_alpha:
            opaque = rgba[..., 3] >= 255
            occupied &= opaque
            free &= opaque
    if unknown == "occupied":
        occupied = ~free
    return Grid(occupied, resolution=float(doc["resolution"]),
                origin=tuple(float(v) for v in doc["origin"]), name=path.name)


def write_ros(grid, path, *, virtual="error"):
    """Write a grid as a map_server YAML and a PGM beside it (as ``map_saver``).

    ``x.yaml`` names ``x.pgm`` (relative), in which obstacles are 0 and free
    cells 254; resolution and origin come from the grid, thresholds are
    map_saver's (0.65, 0.196).  Start and goal are not stored; virtual cells
    are handled as ``virtual`` says.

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
    """
    check_grid(grid)
    path = as_path(path)
    occupied = check_virtual(grid, path, virtual, "a ROS map")
    image = path.with_suffix(".pgm")
    Image.fromarray(np.where(occupied, 0, 254).astype(np.uint8)).save(image, format="PPM")
    doc = {"image": image.name, "resolution": grid.resolution, "origin": list(grid.origin),
           "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}
    path.write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None), encoding="utf-8")
    return path
