"""Argument checks of the explorer's public functions: amounts, counts and flags.

Each raises :class:`TypeError` for a value of the wrong type and
:class:`~safenav.errors.InvalidOptionError` for a bad value, naming the
argument and the value, before a figure or a widget is made.
"""

import math
import numbers

import numpy as np

from ..errors import InvalidOptionError

__all__ = ["check_count", "check_flag", "check_number"]


def check_number(value, name):
    """``value`` if it is a finite number >= 0 (a bool is not a number here)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    if not (math.isfinite(value) and value >= 0):
        raise InvalidOptionError(f"{name} must be a finite number >= 0, got {value!r}")
    return value


def check_count(value, name, lo=0):
    """``value`` as an int >= ``lo``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a whole number, got {type(value).__name__} {value!r}")
    if value < lo:
        raise InvalidOptionError(f"{name} must be >= {lo}, got {value!r}")
    return int(value)


def check_flag(value, name):
    """``value`` as a bool (True, False, or an int as a truth value)."""
    if not isinstance(value, (bool, np.bool_, numbers.Integral)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__}")
    return bool(value)
