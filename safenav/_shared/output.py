"""Where output goes: one check of an output path, before any work, for the API and the CLI.

``check_output_path(path, suffixes=...)`` checks a file to be written,
``check_output_path(path, folder=True)`` a folder to write into.  Both refuse,
naming the argument (``what``) and the problem, before anything is computed:

* a file whose name is an existing folder, or whose suffix is not one of
  ``suffixes``;
* a folder whose name is an existing file, or that does not exist yet and is
  named like a file (``figs.png``): surely a mistake;
* a missing or unwritable parent folder (nothing creates a chain of folders
  silently; a missing *last* folder of ``folder=True`` is created by the
  writer).
"""

import os
from pathlib import Path

from ..errors import InvalidOptionError

__all__ = ["FILE_SUFFIXES", "check_output_path"]

#: Suffixes that name files, not folders: a new output folder named with one is refused.
FILE_SUFFIXES = (".pdf", ".png", ".svg", ".jpg", ".jpeg", ".bmp", ".gif", ".tif", ".tiff", ".eps",
                 ".ps", ".csv", ".json", ".txt", ".yaml", ".yml", ".pgm", ".npy", ".gz", ".map",
                 ".scen", ".codes", ".ipynb", ".mp4", ".html")


def _parent_ok(target, what):
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.exists():
        raise InvalidOptionError(f"{what} {target}: folder {parent} does not exist")
    if not parent.is_dir():
        raise InvalidOptionError(f"{what} {target}: {parent} is not a folder")
    if not os.access(parent, os.W_OK):
        raise InvalidOptionError(f"{what} {target}: folder {parent} is not writable")


def check_output_path(path, *, suffixes=None, folder=False, allow_no_suffix=False, what="path"):
    """Validate an output path before any work; return it as a :class:`pathlib.Path`.

    Parameters
    ----------
    path : str or os.PathLike
        The file (or, with ``folder=True``, the folder) to write.
    suffixes : sequence of str, optional
        The suffixes a file may have (``(".png", ".pdf")``, case-insensitive);
        ``None`` accepts any.  Ignored for folders.
    folder : bool
        ``path`` is a folder to write into (created by the writer when only
        its last part is missing).
    allow_no_suffix : bool
        A file without a suffix is accepted (a stem the writer completes).
    what : str
        How to name the argument in messages (``"--out"``, ``"directory"``).

    Raises
    ------
    TypeError
        For a path that is not a str or path-like.
    InvalidOptionError
        For the problems in the module notes.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     check_output_path(pathlib.Path(d) / "map.png", suffixes=(".png", ".pdf")).name
    ...     check_output_path(pathlib.Path(d) / "figs", folder=True).name
    'map.png'
    'figs'
    >>> check_output_path("map.jpg", suffixes=(".png", ".pdf"), what="--out")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: --out map.jpg: unknown suffix '.jpg'; expected .png, .pdf
    """
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"{what} must be a str or path, got {type(path).__name__}")
    target = Path(path)
    if not str(path) or not target.name:
        if folder and str(path) in (".", "./"):
            return target
        raise InvalidOptionError(f"{what} must name a {'folder' if folder else 'file'}, got {str(path)!r}")
    if folder:
        if target.exists():
            if not target.is_dir():
                raise InvalidOptionError(f"{what} {target}: is a file, not a folder")
            if not os.access(target, os.W_OK):
                raise InvalidOptionError(f"{what} {target}: folder is not writable")
            return target
        if target.suffix.lower() in FILE_SUFFIXES:
            raise InvalidOptionError(f"{what} {target}: a folder is expected, but the name ends in "
                                     f"{target.suffix!r} like a file; give a folder")
        _parent_ok(target, what)
        return target
    if target.is_dir():
        raise InvalidOptionError(f"{what} {target}: is a folder; give a file name (e.g. {target / 'out'})")
    suffix = target.suffix.lower()
    if suffixes is not None:
        allowed = tuple(s.lower() for s in suffixes)
        if not suffix and not allow_no_suffix:
            raise InvalidOptionError(f"{what} {target}: no suffix; expected {', '.join(allowed)}")
        if suffix and suffix not in allowed:
            raise InvalidOptionError(f"{what} {target}: unknown suffix {target.suffix!r}; expected "
                                     f"{', '.join(allowed)}")
    _parent_ok(target, what)
    return target
