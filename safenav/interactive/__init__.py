"""Interactive front ends (ipywidgets): the explorer's model and figure (view) and its widgets
(widgets).

Names are loaded on first use (``lazy_loader``); ``__init__.pyi`` lists them.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach_stub(__name__, __file__)
