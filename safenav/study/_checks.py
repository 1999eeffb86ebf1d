"""Argument checks of the study's public functions: one rule for counts, numbers, flags and tables.

Every check raises :class:`TypeError` for a value of the wrong type and
:class:`~safenav.errors.InvalidOptionError` for a bad value, naming the
argument and the value, and returns the value normalised (an ``int``, a
``float``, a tuple).  The public functions call them first, before any map is
drawn or any figure is made.  (:class:`~safenav.study.config.StudyConfig`
keeps its own checks, whose messages start with ``StudyConfig:``.)
"""

import math
import numbers
from collections.abc import Iterable, Mapping
from concurrent.futures import Executor
from pathlib import Path

import numpy as np

from .._shared import checks as shared
from .._shared.checks import check_flag, shown
from ..errors import InvalidOptionError

__all__ = ["check_axes", "check_executor", "check_flag", "check_frame", "check_int", "check_names",
           "check_number", "check_numbers", "check_params", "check_path", "check_shape"]


def check_int(value, name, lo=0):
    """``value`` as an int >= ``lo``: the study takes counts as ints only (``2.0`` is a TypeError),
    then the shared bound check (:func:`safenav._shared.checks.check_number`).
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an int >= {lo}, got {shown(value)}")
    return shared.check_number(value, name, low=lo, integer=True)


def check_number(value, name, *, lo=0.0, strict=False, hi=math.inf):
    """``value`` as a finite float >= ``lo`` (> with ``strict``) and <= ``hi``.

    The shared rule (:func:`safenav._shared.checks.check_number`) with the study's default bound 0.
    """
    return float(shared.check_number(value, name, low=lo, strict=strict, high=None if math.isinf(hi) else hi))


def check_numbers(values, name, *, zero=False):
    """``values`` (finite numbers > 0, or >= 0 with ``zero``) as a sorted tuple without repeats (may be empty)."""
    return tuple(sorted({float(v) for v in shared.check_numbers(values, name, low=0, strict=not zero,
                                                                allow_empty=True)}))


def check_names(values, name):
    """``values`` (a sequence of str, not one str) as a tuple."""
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise TypeError(f"{name} must be a sequence of names (str), got {type(values).__name__} {shown(values)}")
    out = tuple(values)
    bad = [v for v in out if not isinstance(v, str)]
    if bad:
        raise TypeError(f"{name} must hold names (str), got {shown(bad[0])}")
    return out


def check_frame(df, name, columns=(), *, what=""):
    """``df`` if it is a :class:`pandas.DataFrame` with every one of ``columns``.

    ``what`` says where such a table comes from (for the message).
    """
    import pandas as pd

    where = f" ({what})" if what else ""
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"{name} must be a pandas.DataFrame{where}, got {type(df).__name__}")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise InvalidOptionError(f"{name} lacks the columns {missing}: it is not a table of {what or 'this kind'}")
    return df


def check_executor(executor):
    """``executor``: None, ``"serial"`` or an executor (anything with ``submit``, e.g. dask's)."""
    if executor is None or isinstance(executor, Executor) or hasattr(executor, "submit"):
        return executor
    if isinstance(executor, str) and executor == "serial":
        return executor
    raise InvalidOptionError(f"executor must be None, 'serial' or a concurrent.futures.Executor, got {executor!r}")


def check_params(p, keys, name="p"):
    """``p`` if it is a mapping with every one of ``keys`` (a sweep's ``df.attrs["params"]``)."""
    if not isinstance(p, Mapping):
        raise TypeError(f"{name} must be a dict of sweep parameters (df.attrs['params'] of a sweep), "
                        f"got {type(p).__name__}")
    missing = [k for k in keys if k not in p]
    if missing:
        raise InvalidOptionError(f"{name} lacks the sweep parameters {missing}: pass df.attrs['params'] "
                                 "of a sweep")
    return p


def check_shape(shape, name="shape"):
    """``shape`` as ``(rows, cols)``, two ints >= 1."""
    if isinstance(shape, (str, bytes)) or not isinstance(shape, Iterable):
        raise TypeError(f"{name} must be (rows, cols), two ints, got {type(shape).__name__} {shown(shape)}")
    dims = tuple(shape)
    if len(dims) != 2:
        raise InvalidOptionError(f"{name} must be (rows, cols), two ints, got {shown(shape)}")
    return tuple(check_int(v, name, 1) for v in dims)


def check_path(path, name):
    """``path`` (a str or os.PathLike) as a :class:`pathlib.Path`."""
    return Path(shared.check_path(path, name))


def check_axes(axes, name, count=1):
    """``axes``: None, or one matplotlib Axes (``count=1``), or a sequence of ``count`` of them."""
    from matplotlib.axes import Axes

    if axes is None:
        return None
    if count == 1:
        if not isinstance(axes, Axes):
            raise TypeError(f"{name} must be a matplotlib Axes or None, got {type(axes).__name__}")
        return axes
    if isinstance(axes, Axes) or not isinstance(axes, Iterable):
        raise TypeError(f"{name} must be {count} matplotlib Axes or None, got {type(axes).__name__}")
    out = tuple(axes)
    if not all(isinstance(a, Axes) for a in out):
        raise TypeError(f"{name} must hold matplotlib Axes, got {[type(a).__name__ for a in out]}")
    if len(out) != count:
        raise InvalidOptionError(f"{name} must be {count} Axes, got {len(out)}")
    return out
