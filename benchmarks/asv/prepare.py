"""Preparation: making a grid and a planner for a new 512 x 512 map.

The occupancy array is made in ``setup``; the timed functions build a new
:class:`safenav.Grid` from it every call, so the per-grid tables (legal-move
masks, and with JPS the jump bitsets) are computed each time, not taken from
the cache of an earlier grid.
"""

import safenav as sn

from ._grids import corners, occupancy

#: Cells per side.
SIZE = 512


class GridConstruction:
    """``sn.Grid(occupied)``: the validated, read-only copy every planner starts from."""

    def setup(self):
        self.occupied = occupancy(SIZE)
        sn.Grid(self.occupied)

    def time_grid(self):
        sn.Grid(self.occupied)


class PlannerConstruction:
    """``sn.Planner(sn.Grid(occupied), method=...)``: grid, tables and work arrays.

    ``"auto"`` is JPS on this map (masks and jump bitsets); ``"astar"``
    needs the masks only.  ``setup`` builds and plans once, so numba's
    kernels are loaded and nothing is compiled in the timed call.
    """

    params = ("auto", "astar")
    param_names = ("method",)
    timeout = 120

    def setup(self, method):
        self.occupied = occupancy(SIZE)
        sn.Planner(sn.Grid(self.occupied), method=method).plan(*corners(SIZE))

    def time_planner(self, method):
        sn.Planner(sn.Grid(self.occupied), method=method)
