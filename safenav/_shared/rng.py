"""Seeded random generators: one rule for every ``seed=`` / ``rng=`` option.

This module sits at the bottom of the package (it imports only
:mod:`safenav.errors`), so that both :mod:`safenav.maps.generators` and
:mod:`safenav.safety.robot` can use it without importing each other.

Examples
--------
>>> from safenav._shared.rng import as_rng
>>> int(as_rng(1).integers(100)) == int(as_rng(1).integers(100))
True
"""

import numbers

import numpy as np

from ..errors import InvalidOptionError

__all__ = ["as_rng"]


def as_rng(seed=None, rng=None):
    """A PCG64 :class:`numpy.random.Generator` from ``seed`` or ``rng`` (not both).

    ``seed`` may be an int >= 0, a :class:`numpy.random.SeedSequence` or None
    (fresh entropy); ``rng`` an existing Generator, used as is.

    Raises
    ------
    InvalidOptionError
        Both given, or a negative seed.
    TypeError
        A seed or rng of the wrong type.
    """
    if rng is not None:
        if seed is not None:
            raise InvalidOptionError("give seed= or rng=, not both")
        if not isinstance(rng, np.random.Generator):
            raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        return rng
    if seed is not None and not isinstance(seed, np.random.SeedSequence):
        if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, numbers.Integral):
            raise TypeError(f"seed must be a non-negative int or a SeedSequence, got {seed!r}")
        if seed < 0:
            raise InvalidOptionError(f"seed must be a non-negative int or a SeedSequence, got {seed!r}")
        seed = int(seed)
    return np.random.Generator(np.random.PCG64(seed))
