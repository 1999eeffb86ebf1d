"""Planning: the result of a search (Plan), the front doors astar / shortest_path / Planner, the
prepared search and its numba kernels, and the largest inflation that still leaves a path.

Names are loaded on first use (``lazy_loader``); ``__init__.pyi`` lists them.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach_stub(__name__, __file__)
