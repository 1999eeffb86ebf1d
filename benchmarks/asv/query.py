"""Queries: one corner-to-corner search on a seeded noise map (``_grids``).

Every class times the same query two ways: the one-call front door
(``sn.astar`` / ``sn.shortest_path`` on a grid made in ``setup``, so the
per-grid tables and the prepared search come from safenav's caches after
the first call) and a reused :class:`safenav.Planner` (``plan`` only).
``setup`` runs both once, so no numba compilation or cache loading is timed.

Under asv every benchmark runs in a new process, so on the 50 x 50 map (a
small grid) A* runs in the pure-Python twin of the kernel, as in a process
that has not loaded the compiled one; :class:`AStarSmallCompiled` times the
same map after a larger search has loaded it.
"""

import numpy as np

import safenav as sn

from ._grids import query

#: The map sizes (cells per side): small (A* everywhere) and large (JPS by default).
SIZES = (50, 512)


class AStar:
    """The paper's A* (``sn.astar``; ``Planner(method="astar")``) with either heuristic.

    ``track_expanded`` counts the cells the search expands, so a change in
    time can be told apart from a change in the work done.
    """

    params = (SIZES, ("euclidean", "octile"))
    param_names = ("size", "heuristic")
    timeout = 120

    def setup(self, size, heuristic):
        self.grid, self.start, self.goal = query(size)
        self.planner = sn.Planner(self.grid, heuristic=heuristic, method="astar")
        sn.astar(self.grid, self.start, self.goal, heuristic=heuristic)
        self.planner.plan(self.start, self.goal)

    def time_astar(self, size, heuristic):
        sn.astar(self.grid, self.start, self.goal, heuristic=heuristic)

    def time_planner(self, size, heuristic):
        self.planner.plan(self.start, self.goal)

    def track_expanded(self, size, heuristic):
        return self.planner.plan(self.start, self.goal).expanded

    track_expanded.unit = "cells"


class ShortestPath:
    """The front door ``sn.shortest_path`` (``method="auto"``), without and with corner cutting.

    On the 512 x 512 map the default runs jump point search; ``Plan.method``
    says which algorithm ran, ``track_expanded`` how much it expanded.
    """

    params = (SIZES, (False, True))
    param_names = ("size", "corner_cutting")
    timeout = 120

    def setup(self, size, corner_cutting):
        self.grid, self.start, self.goal = query(size)
        self.planner = sn.Planner(self.grid, corner_cutting=corner_cutting)
        sn.shortest_path(self.grid, self.start, self.goal, corner_cutting=corner_cutting)
        self.planner.plan(self.start, self.goal)

    def time_shortest_path(self, size, corner_cutting):
        sn.shortest_path(self.grid, self.start, self.goal, corner_cutting=corner_cutting)

    def time_planner(self, size, corner_cutting):
        self.planner.plan(self.start, self.goal)

    def track_expanded(self, size, corner_cutting):
        return self.planner.plan(self.start, self.goal).expanded

    track_expanded.unit = "cells"


class AStarSmallCompiled:
    """A* on the 50 x 50 map with the compiled kernel loaded.

    ``setup`` first plans on an open 200 x 200 grid (above the small-grid
    bound), which loads the compiled A* kernel; from then on small grids
    use it too.  Compare with ``AStar`` at size 50 (the pure-Python twin).
    """

    timeout = 120

    def setup(self):
        sn.astar(sn.Grid(np.zeros((200, 200), dtype=bool)), (0, 0), (199, 199))
        self.grid, self.start, self.goal = query(50)
        self.planner = sn.Planner(self.grid, method="astar")
        sn.astar(self.grid, self.start, self.goal)
        self.planner.plan(self.start, self.goal)

    def time_astar(self):
        sn.astar(self.grid, self.start, self.goal)

    def time_planner(self):
        self.planner.plan(self.start, self.goal)
