"""Inflation: the rings of virtual obstacles around every real one, on a 512 x 512 map."""

import safenav as sn

from ._grids import query

#: Cells per side.
SIZE = 512


class Inflate:
    """``sn.inflate(grid, layers=k)``: ``k`` square (Chebyshev) rings around the obstacles.

    A new grid each call (the result), from the same input grid made in ``setup``.
    """

    params = (1, 3)
    param_names = ("layers",)
    timeout = 60

    def setup(self, layers):
        self.grid = query(SIZE)[0]
        sn.inflate(self.grid, layers=layers)

    def time_inflate(self, layers):
        sn.inflate(self.grid, layers=layers)
