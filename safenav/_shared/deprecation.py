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

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

__all__ = ["MovedModuleFinder", "warn_moved"]


def warn_moved(old, new, *, removal, stacklevel=3):
    """Warn (``FutureWarning``) that ``old`` is deprecated in favour of ``new``, removed in ``removal``."""
    warnings.warn(
        f"{old} is deprecated and will be removed in safenav {removal}; use {new} instead",
        FutureWarning,
        stacklevel=stacklevel,
    )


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
