"""The seeded maps the asv benchmarks plan on (not benchmarks themselves).

Every map is uniform noise: each cell blocked with probability ``DENSITY``
from ``np.random.default_rng(seed)``, the two corner cells freed, and the
query runs from the top-left corner to the bottom-right one.  Seed 0 at
every size the suite uses (50, 512, 2048) has a path.
"""

import numpy as np

import safenav as sn

#: The share of blocked cells.
DENSITY = 0.2

#: The seed of every map.
SEED = 0


def occupancy(size, *, density=DENSITY, seed=SEED):
    """A ``size`` x ``size`` boolean array of real obstacles with both corners free."""
    occupied = np.random.default_rng(seed).random((size, size)) < density
    occupied[0, 0] = occupied[-1, -1] = False
    return occupied


def corners(size):
    """The query: ``(start, goal)``, top-left to bottom-right corner."""
    return (0, 0), (size - 1, size - 1)


def query(size, *, density=DENSITY, seed=SEED):
    """``(grid, start, goal)``: a :class:`safenav.Grid` of :func:`occupancy` and :func:`corners`."""
    return (sn.Grid(occupancy(size, density=density, seed=seed)), *corners(size))
