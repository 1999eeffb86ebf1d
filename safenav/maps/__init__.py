"""Maps: the occupancy grid and its codes, map files in and out, virtual obstacles (hard rings) and
soft costs, random maps.

Names are loaded on first use (``lazy_loader``); ``__init__.pyi`` lists them.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach_stub(__name__, __file__)
