"""The argument checks the wings share: numbers, sequences of numbers, flags, seeds and paths.

One rule for every option a caller passes: a value of the wrong *type* is a
:class:`TypeError`, a value out of range an
:class:`~safenav.errors.InvalidOptionError`, and both name the option and the
value.  (The teaching checks judge the students' *answers* with
:class:`~safenav.teaching.feedback.FeedbackError`; these checks are for the
options around them, and for the study's and the explorer's arguments.)

Examples
--------
>>> from safenav._shared.checks import check_number, check_numbers
>>> check_number(0.05, "tol", low=0)
0.05
>>> check_numbers((0, 1, 2), "layers", low=0, integer=True)
(0, 1, 2)
>>> check_number("0.05", "tol", low=0)
Traceback (most recent call last):
...
TypeError: tol must be a number, got str '0.05'
"""

import math
import numbers
import os
from collections.abc import Iterable, Mapping

import numpy as np

from ..errors import InvalidOptionError
from .rng import as_rng

__all__ = ["check_flag", "check_number", "check_numbers", "check_path", "check_seed", "shown"]


def shown(value):
    """``repr(value)``, cut to 60 characters for a message."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def check_number(value, name, *, low=None, strict=False, integer=False, finite=True, high=None):
    """``value`` if it is a number (an int for ``integer``) ``>= low`` (``> low`` if ``strict``), ``<= high``.

    A bool, a string or any non-number is a :class:`TypeError`; NaN, an
    infinity (unless ``finite=False``), a fraction where a whole number is
    asked or a value below ``low`` an :class:`~safenav.errors.InvalidOptionError`.
    A whole float (``3.0``) counts as the int ``3``.

    Examples
    --------
    >>> check_number(3.0, "max_frames", low=1, integer=True)
    3
    >>> check_number(0, "interval", low=1, integer=True)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: interval must be a whole number >= 1, got 0
    """
    kind = "a whole number" if integer else "a number"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be {kind}, got {type(value).__name__} {shown(value)}")
    bound = ("" if low is None else f" {'>' if strict else '>='} {low:g}")
    bound += "" if high is None else f" and <= {high:g}"
    if not isinstance(value, numbers.Integral) and (math.isnan(value) or (finite and math.isinf(value))):
        raise InvalidOptionError(f"{name} must be {'a finite' if finite else 'a'} number{bound}, got {value!r}")
    if integer:
        if not isinstance(value, numbers.Integral) and not float(value).is_integer():
            raise InvalidOptionError(f"{name} must be {kind}{bound}, got {value!r}")
        value = int(value)
    if (low is not None and (value <= low if strict else value < low)) or (high is not None and value > high):
        raise InvalidOptionError(f"{name} must be {kind}{bound}, got {value!r}")
    return value


def check_numbers(values, name, *, low=None, strict=False, integer=False, allow_empty=False):
    """``values`` as a non-empty tuple of numbers, each as :func:`check_number` wants it.

    A string, a mapping or a single number is a :class:`TypeError`; an empty
    sequence an :class:`~safenav.errors.InvalidOptionError` unless ``allow_empty``.  The entries
    come back as given (a whole float stays a float).

    Examples
    --------
    >>> check_numbers([0.05, 0.1], "radii_m", low=0, strict=True)
    (0.05, 0.1)
    >>> check_numbers((), "layers", low=0, integer=True)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: layers must be a non-empty sequence of whole numbers, got ()
    """
    kind = "whole numbers" if integer else "numbers"
    if isinstance(values, (str, bytes, Mapping)) or not isinstance(values, Iterable):
        raise TypeError(f"{name} must be a sequence of {kind}, got {type(values).__name__} {shown(values)}")
    values = tuple(values)
    if not values and not allow_empty:
        raise InvalidOptionError(f"{name} must be a non-empty sequence of {kind}, got ()")
    for v in values:
        check_number(v, f"each of {name}", low=low, strict=strict, integer=integer)
    return values


def check_seed(seed):
    """``seed`` if it is None or a seed :func:`numpy.random.default_rng` takes (an int >= 0).

    The rule of every ``seed=`` of safenav (``safenav._shared.rng.as_rng``).

    Examples
    --------
    >>> check_seed(7), check_seed(None)
    (7, None)
    >>> check_seed("x")
    Traceback (most recent call last):
    ...
    TypeError: seed must be a non-negative int or a SeedSequence, got 'x'
    """
    if seed is not None:
        as_rng(seed)
    return seed


def check_path(path, name):
    """``path`` if it is a str or path-like (not bytes), else a :class:`TypeError` naming ``name``.

    Examples
    --------
    >>> check_path("labs", "labs_dir")
    'labs'
    >>> check_path(3, "labs_dir")
    Traceback (most recent call last):
    ...
    TypeError: labs_dir must be a str or path, got int
    """
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or path, got {type(path).__name__}")
    return path


def check_flag(value, name):
    """``value`` as a bool (True, False, or an int as a truth value).

    Examples
    --------
    >>> check_flag(1, "progress")
    True
    >>> check_flag("no", "progress")
    Traceback (most recent call last):
    ...
    TypeError: progress must be True or False, got str 'no'
    """
    if not isinstance(value, (bool, np.bool_, numbers.Integral)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__} {shown(value)}")
    return bool(value)
