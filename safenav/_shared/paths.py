"""Where the project's folders are, independent of the working directory.

``figures/``, ``data/`` and ``notebooks/`` belong to a source checkout of
safenav (the package is installed from it in editable mode).  The checkout is
found from this file's location, never from the current directory; the
environment variable ``SAFENAV_PROJECT_DIR`` overrides it.
"""

import os
from pathlib import Path

from ..errors import SafenavError

__all__ = ["data_dir", "figures_dir", "notebooks_dir", "project_dir", "shared_dir"]


def project_dir():
    """The root of the safenav checkout (the folder holding ``pyproject.toml``)."""
    env = os.environ.get("SAFENAV_PROJECT_DIR")
    if env:
        return Path(env).resolve()
    root = Path(__file__).resolve().parents[2]
    if not (root / "pyproject.toml").is_file():
        raise SafenavError(
            f"safenav is not running from a source checkout ({root} has no pyproject.toml); "
            "set SAFENAV_PROJECT_DIR or pass an explicit directory"
        )
    return root


def figures_dir():
    """``figures/`` of the checkout."""
    return project_dir() / "figures"


def data_dir():
    """``data/`` of the checkout."""
    return project_dir() / "data"


def notebooks_dir():
    """``notebooks/`` of the checkout."""
    return project_dir() / "notebooks"


def shared_dir(*, existing=True):
    """``$SAFENAV_SHARED_DIR``, else ``../shared`` beside the checkout (the paper and benchmark maps).

    Only tests and benchmarks use it; nothing in the library depends on it.

    Parameters
    ----------
    existing : bool
        Return None when the folder does not exist (default); with
        ``existing=False``, the place it is looked for in any case (for
        messages that say where to put it).

    Examples
    --------
    >>> from unittest import mock
    >>> with mock.patch.dict("os.environ", {"SAFENAV_SHARED_DIR": "/no/such/folder"}):
    ...     shared_dir() is None, str(shared_dir(existing=False))
    (True, '/no/such/folder')
    """
    env = os.environ.get("SAFENAV_SHARED_DIR")
    path = (Path(env) if env else project_dir().parent / "shared").resolve()
    return path if path.is_dir() or not existing else None
