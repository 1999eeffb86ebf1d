"""The data files shipped inside the package, read with :mod:`importlib.resources`.

The files a wing needs at run time live in a ``data/`` folder next to its
modules (``safenav/paper/data/paper_env.txt``, ``safenav/study/data/*.csv``)
and are installed with the wheel, so nothing depends on a source checkout or
on the current folder.  Library code only reads them;
:func:`safenav.reproduce.reproduce` (run in a checkout) is the one writer.
"""

import contextlib
from importlib import resources
from pathlib import Path

from ..errors import SafenavError

__all__ = ["data_file", "data_folder", "read_data_bytes"]


def _resource(package, name):
    res = resources.files(package).joinpath("data", name)
    if not res.is_file():
        raise SafenavError(f"{package} has no data file {name!r}: the installed safenav is incomplete "
                           "(reinstall it)")
    return res


@contextlib.contextmanager
def data_file(package, name):
    """A real file path of the data file ``name`` of ``package``, while the context lasts.

    An installed wheel's files are on disk, so this is their own path; a
    zipped install gets a temporary copy, removed afterwards.

    Examples
    --------
    >>> with data_file("safenav.paper", "paper_env.txt") as path:
    ...     path.name, path.is_file()
    ('paper_env.txt', True)
    """
    with resources.as_file(_resource(package, name)) as path:
        yield Path(path)


def read_data_bytes(package, name):
    """The bytes of the data file ``name`` of ``package``."""
    return _resource(package, name).read_bytes()


def data_folder(package):
    """The ``data/`` folder of ``package`` on disk (where :func:`safenav.reproduce.reproduce` writes).

    Raises
    ------
    SafenavError
        When the package is not installed as plain files (a zip).
    """
    folder = resources.files(package).joinpath("data")
    if not isinstance(folder, Path):
        raise SafenavError(f"{package} is not installed as files on disk; its data cannot be rewritten")
    return folder
