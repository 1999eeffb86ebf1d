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
import os
from collections.abc import Iterable, Mapping
from concurrent.futures import Executor
from pathlib import Path

import numpy as np

from ..errors import InvalidOptionError

__all__ = ["check_axes", "check_executor", "check_flag", "check_frame", "check_int", "check_names",
           "check_number", "check_numbers", "check_params", "check_path", "check_shape"]


def _shown(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def check_int(value, name, lo=0):
    """``value`` as an int >= ``lo`` (a bool is not an int here)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an int >= {lo}, got {_shown(value)}")
    if value < lo:
        raise InvalidOptionError(f"{name} must be an int >= {lo}, got {value!r}")
    return int(value)


def check_number(value, name, *, lo=0.0, strict=False, hi=math.inf):
    """``value`` as a finite float >= ``lo`` (> with ``strict``) and <= ``hi``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {type(value).__name__} {_shown(value)}")
    v = float(value)
    if not math.isfinite(v) or v < lo or (strict and v == lo) or v > hi:
        raise InvalidOptionError(f"{name} must be a finite number {'>' if strict else '>='} {lo:g}"
                                 + (f" and <= {hi:g}" if math.isfinite(hi) else "") + f", got {value!r}")
    return v


def check_numbers(values, name, *, zero=False):
    """``values`` (finite numbers > 0, or >= 0 with ``zero``) as a sorted tuple without repeats."""
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise TypeError(f"{name} must be a sequence of numbers, got {type(values).__name__} {_shown(values)}")
    out = []
    for v in values:
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise TypeError(f"{name} must hold numbers, got {v!r}")
        if not math.isfinite(v) or v < 0 or (v == 0 and not zero):
            raise InvalidOptionError(f"{name} must hold finite numbers {'>=' if zero else '>'} 0, got {v!r}")
        out.append(float(v))
    return tuple(sorted(set(out)))


def check_flag(value, name):
    """``value`` as a bool (True, False, or an int as a truth value)."""
    if not isinstance(value, (bool, np.bool_, numbers.Integral)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__} {_shown(value)}")
    return bool(value)


def check_names(values, name):
    """``values`` (a sequence of str, not one str) as a tuple."""
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise TypeError(f"{name} must be a sequence of names (str), got {type(values).__name__} {_shown(values)}")
    out = tuple(values)
    bad = [v for v in out if not isinstance(v, str)]
    if bad:
        raise TypeError(f"{name} must hold names (str), got {_shown(bad[0])}")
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
        raise TypeError(f"{name} must be (rows, cols), two ints, got {type(shape).__name__} {_shown(shape)}")
    dims = tuple(shape)
    if len(dims) != 2:
        raise InvalidOptionError(f"{name} must be (rows, cols), two ints, got {_shown(shape)}")
    return tuple(check_int(v, name, 1) for v in dims)


def check_path(path, name):
    """``path`` (a str or os.PathLike) as a :class:`pathlib.Path`."""
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or path, got {type(path).__name__}")
    return Path(path)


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
