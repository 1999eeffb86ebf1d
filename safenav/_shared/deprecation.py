"""Deprecations: one rule for every renamed or moved name.

A deprecated name keeps working for two minor releases and warns with a
:class:`FutureWarning` that names its replacement and the version that
removes it (the policy in ``CONTRIBUTING.md``).

Examples
--------
>>> import warnings
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     warn_moved("safenav.old", "safenav.new", removal="0.4.0")
>>> print(caught[0].message)
safenav.old is deprecated and will be removed in safenav 0.4.0; use safenav.new instead
"""

import functools
import importlib
import importlib.abc
import importlib.util
import sys
import warnings

__all__ = ["REMOVAL", "MovedModuleFinder", "deprecate_parameter", "deprecated", "warn_moved"]

#: The version that removes every name deprecated in 0.3.
REMOVAL = "0.4.0"


def warn_moved(old, new, *, removal, stacklevel=3):
    """Warn (``FutureWarning``) that ``old`` is deprecated in favour of ``new``, removed in ``removal``."""
    warnings.warn(
        f"{old} is deprecated and will be removed in safenav {removal}; use {new} instead",
        FutureWarning,
        stacklevel=stacklevel,
    )


def deprecate_parameter(old, new, *, removal=REMOVAL):
    """Decorator: keyword ``old`` of a function is renamed ``new`` (``FutureWarning``).

    A call with ``old=`` warns, naming ``new`` and the version ``removal``
    that stops accepting it, and runs as if ``new=`` were given; a call
    with both is a :class:`TypeError`.  The function keeps its real
    signature (``inspect.signature`` and ``help()`` show ``new``).

    Parameters
    ----------
    old, new : str
        The old and the new keyword.
    removal : str
        The version that removes ``old``.

    Examples
    --------
    >>> import warnings
    >>> @deprecate_parameter("size", "size_cells")
    ... def f(*, size_cells=1):
    ...     return size_cells
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     f(size=3)
    3
    >>> print(caught[0].message)
    f(size=) is deprecated and will be removed in safenav 0.4.0; use f(size_cells=) instead
    """

    def decorate(func):
        name = func.__qualname__

        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            if old in kwargs:
                if new in kwargs:
                    raise TypeError(f"{name}() got both {old}= (deprecated) and {new}=; give only {new}=")
                warn_moved(f"{name}({old}=)", f"{name}({new}=)", removal=removal)
                kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)

        wrapper._deprecated_parameters = {**getattr(func, "_deprecated_parameters", {}), old: new}
        return wrapper

    return decorate


def deprecated(func, old_name, *, replacement=None, removal=REMOVAL):
    """An alias ``old_name`` of ``func`` that warns (``FutureWarning``) on every call.

    Parameters
    ----------
    func : callable
        The function that replaces the old name.
    old_name : str
        The deprecated name, as the user wrote it (``"safenav.foo"``).
    replacement : str, optional
        How to name the replacement in the message; default
        ``func.__module__ + "." + func.__qualname__``.
    removal : str
        The version that removes ``old_name``.

    Examples
    --------
    >>> import warnings
    >>> old = deprecated(sorted, "mylib.order", replacement="sorted")
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     old([2, 1])
    [1, 2]
    >>> print(caught[0].message)
    mylib.order is deprecated and will be removed in safenav 0.4.0; use sorted instead
    """
    new = replacement or f"{func.__module__}.{func.__qualname__}"

    @functools.wraps(func)
    def alias(*args, **kwargs):
        warn_moved(old_name, new, removal=removal)
        return func(*args, **kwargs)

    alias.__doc__ = f"Deprecated alias of :func:`{new}` (removed in safenav {removal})."
    alias.__name__ = old_name.rpartition(".")[2]
    alias.__qualname__ = alias.__name__
    return alias


class _AliasLoader(importlib.abc.Loader):
    def __init__(self, old, new, removal):
        self.old, self.new, self.removal = old, new, removal

    def create_module(self, spec):
        warn_moved(self.old, self.new, removal=self.removal, stacklevel=8)
        return importlib.import_module(self.new)

    def exec_module(self, module):
        """The module is the new one, already executed."""


class MovedModuleFinder(importlib.abc.MetaPathFinder):
    """Lets ``import safenav.<old>`` find a module that moved, with a :class:`FutureWarning`.

    Parameters
    ----------
    moved : dict
        Old full module name to new full module name.
    removal : str
        The version that removes the old names.
    """

    def __init__(self, moved, *, removal):
        self.moved = dict(moved)
        self.removal = removal

    def find_spec(self, fullname, path=None, target=None):
        """A spec that aliases ``fullname`` to its new module, if it moved."""
        new = self.moved.get(fullname)
        if new is None:
            return None
        return importlib.util.spec_from_loader(fullname, _AliasLoader(fullname, new, self.removal))

    @classmethod
    def install(cls, moved, *, removal):
        """Put one finder for ``moved`` on :data:`sys.meta_path` (once per interpreter)."""
        for finder in sys.meta_path:
            if isinstance(finder, cls) and finder.moved == dict(moved):
                return finder
        finder = cls(moved, removal=removal)
        sys.meta_path.append(finder)
        return finder
