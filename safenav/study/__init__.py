"""The random-map study: one map's draw, settings and rows (maps), the sweep over many maps (run),
paired statistics and the verdict (stats), and its figures (plots).

Names are loaded on first use (``lazy_loader``); ``__init__.pyi`` lists them.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach_stub(__name__, __file__)
