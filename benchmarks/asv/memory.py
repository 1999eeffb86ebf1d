"""Peak memory of one query on a 2048 x 2048 map.

asv's ``peakmem_`` reports the peak resident size of the whole benchmark
process (imports and ``setup`` included), so ``peakmem_baseline`` measures
the same process without the query: the difference is the query's own
memory (the grid, its tables, the work arrays and the path).
"""

import numpy as np

import safenav as sn

from ._grids import corners, occupancy

#: Cells per side.
SIZE = 2048


class PeakMemory:
    """``sn.shortest_path(sn.Grid(occupied), start, goal)`` once: JPS by default.

    ``setup`` makes the occupancy array and loads the compiled kernels with a
    query on an open 256 x 256 grid, which needs little memory of its own.
    """

    timeout = 120

    def setup(self):
        self.occupied = occupancy(SIZE)
        self.start, self.goal = corners(SIZE)
        sn.shortest_path(sn.Grid(np.zeros((256, 256), dtype=bool)), (0, 0), (255, 255))

    def peakmem_baseline(self):
        """The process after ``setup``, no query."""

    def peakmem_shortest_path(self):
        sn.shortest_path(sn.Grid(self.occupied), self.start, self.goal)
