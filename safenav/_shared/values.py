"""Value semantics for the frozen result dataclasses that hold arrays.

A dataclass's generated ``==`` compares its fields as a tuple, which raises
``ValueError`` on an ndarray field ("the truth value of an array ... is
ambiguous"), and its generated hash raises ``TypeError``.  :func:`fields_equal`
and :func:`fields_hash` compare and hash field by field instead, arrays by
value (:func:`numpy.array_equal`; the hash from the array's shape and
elements, so two equal results hash alike whatever their dtypes).
"""

import dataclasses

import numpy as np

__all__ = ["fields_equal", "fields_hash"]


def _compared(obj):
    return [f.name for f in dataclasses.fields(obj) if f.compare]


def fields_equal(a, b):
    """``a == b`` for dataclass instances of the same class, arrays compared by value.

    Returns ``NotImplemented`` when ``b`` is not of ``a``'s class.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> import numpy as np
    >>> @dataclass(frozen=True, eq=False)
    ... class R:
    ...     path: np.ndarray
    ...     n: int
    >>> fields_equal(R(np.arange(3), 1), R(np.arange(3.0), 1)), fields_equal(R(np.arange(3), 1), R(np.arange(2), 1))
    (True, False)
    """
    if type(a) is not type(b):
        return NotImplemented
    for name in _compared(a):
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            if not np.array_equal(x, y):
                return False
        elif x is not y and x != y:
            return False
    return True


def fields_hash(obj):
    """A hash of ``obj``'s compared fields, consistent with :func:`fields_equal`.

    Raises
    ------
    TypeError
        When a field holds something unhashable (a list, say), naming it.
    """
    parts = [type(obj).__qualname__]
    for name in _compared(obj):
        v = getattr(obj, name)
        if isinstance(v, np.ndarray):
            v = (v.shape, tuple(v.ravel().tolist()))
        try:
            hash(v)
        except TypeError:
            raise TypeError(f"unhashable {type(obj).__name__}: its field {name!r} is a "
                            f"{type(v).__name__}") from None
        parts.append(v)
    return hash(tuple(parts))
