"""Soft inflation: a Nav2-style cost that decays away from obstacles.

The paper's virtual obstacles are *hard*: a ring cell is as blocked as a
wall, so rings close every passage narrower than ``2k + 1`` cells.  ROS 2
Nav2's inflation layer instead gives each cell a cost that falls off with its
distance ``d`` to the nearest obstacle (``nav2_costmap_2d``'s
``InflationLayer::computeCost``)::

    d == 0                 254  LETHAL_OBSTACLE
    d <= inscribed_radius  253  INSCRIBED_INFLATED_OBSTACLE
    d <= inflation_radius  floor(252 * exp(-cost_scaling_factor * (d - inscribed_radius)))
    farther                0    FREE_SPACE

:func:`nav2_costs` computes these 0..254 costs (distances between cell
centres, Euclidean, in cells; give metres and the grid's resolution converts).
:func:`soft_costmap` turns them into the per-cell weights >= 1 that
:class:`safenav.Planner` multiplies step costs by::

    weight = 1 + alpha * cost / 252

so ``alpha`` is the extra price, in multiples of a free step, of entering a
cell right at the inscribed radius.  Cells within the inscribed radius get
``1 + alpha * 253 / 252`` and obstacles their own 254 (the planner never
enters them anyway).

Choice for the inscribed zone: Nav2 treats inscribed cells as lethal for a
circular robot, and so does this package, but weights must be finite, so the
*blocking* is done by hard inflation: plan on ``sn.inflate(grid, radius_m=r)``,
``r`` the inscribed radius in metres, with these weights (this is what
:func:`safenav.study.sweep` does).  With an inscribed radius below one cell
(a robot no wider than a cell) nothing but the obstacles themselves is
blocked, and the soft cost never closes a passage.

Examples
--------
>>> import safenav as sn
>>> g = sn.Grid.from_codes([[1, 0, 0, 0, 0]])
>>> nav2_costs(g, inscribed_radius=1, cost_scaling_factor=1.0).tolist()
[[254, 253, 92, 34, 12]]
>>> soft_costmap(g, inscribed_radius=1, cost_scaling_factor=1.0, alpha=2.52).round(2).tolist()
[[3.54, 3.53, 1.92, 1.34, 1.12]]
"""

import math
import numbers

import numpy as np

from ..errors import InvalidOptionError
from .grid import require_grid

__all__ = ["INSCRIBED", "LETHAL", "MAX_NON_OBSTACLE", "nav2_costs", "soft_costmap"]

LETHAL = 254
INSCRIBED = 253
MAX_NON_OBSTACLE = 252


def _nonneg(value, name, *, allow_none=False):
    if value is None and allow_none:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a finite number >= 0, got {value!r}")
    if not math.isfinite(value) or value < 0:
        raise InvalidOptionError(f"{name} must be a finite number >= 0, got {value!r}")
    return float(value)


def nav2_costs(grid, *, inscribed_radius=0.0, cost_scaling_factor=3.0, inflation_radius=None,
               units="cells", distance=None):
    """Nav2 inflation-layer costs (0..254) of every cell.

    Parameters
    ----------
    grid : Grid
    inscribed_radius : float
        Robot radius; cells whose centre is at most this far from an
        obstacle centre get 253.
    cost_scaling_factor : float
        Decay rate of the cost, per cell (per metre with ``units="m"``).
    inflation_radius : float, optional
        Beyond this distance the cost is 0.  Default: where the decayed cost
        first rounds down to 0 (``inscribed + ln(252) / factor``).
    units : {"cells", "m"}
        Unit of the radii (and the inverse unit of the factor).
    distance : ndarray, optional
        A precomputed Euclidean :func:`safenav.obstacle_distance` of ``grid``.

    Returns
    -------
    ndarray of uint8
    """
    require_grid(grid)
    if units not in ("cells", "m"):
        raise InvalidOptionError(f"units must be 'cells' or 'm', got {units!r}")
    scale = grid.resolution if units == "m" else 1.0
    ins = _nonneg(inscribed_radius, "inscribed_radius") / scale
    csf = _nonneg(cost_scaling_factor, "cost_scaling_factor") * scale
    infl = _nonneg(inflation_radius, "inflation_radius", allow_none=True)
    if infl is None:
        infl = ins + (math.log(MAX_NON_OBSTACLE) / csf if csf > 0 else math.inf)
    else:
        infl = infl / scale
    if distance is None:
        from .inflation import obstacle_distance

        distance = obstacle_distance(grid, metric="euclidean")
    elif np.shape(distance) != grid.shape:
        raise InvalidOptionError(f"distance has shape {np.shape(distance)}, the grid has {grid.shape}")
    d = np.asarray(distance, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        decay = np.floor(MAX_NON_OBSTACLE * np.exp(-csf * (d - ins)))
    cost = np.where(d <= infl + 1e-9, decay, 0.0)
    cost = np.where(d <= ins + 1e-9, INSCRIBED, cost)
    cost = np.where(grid.occupied, LETHAL, cost)
    return np.clip(cost, 0, LETHAL).astype(np.uint8)


def soft_costmap(grid, *, inscribed_radius=0.0, cost_scaling_factor=3.0, inflation_radius=None,
                 alpha=10.0, units="cells", distance=None):
    """Per-cell weights >= 1 from Nav2-style decaying inflation costs.

    Parameters
    ----------
    grid : Grid
    inscribed_radius, cost_scaling_factor, inflation_radius, units, distance
        As for :func:`nav2_costs`.
    alpha : float
        Weight added at cost 252: ``weight = 1 + alpha * cost / 252``.

    Returns
    -------
    ndarray of float64
        Finite weights >= 1, ready for ``Planner(grid, weights=...)``.  To
        block the inscribed zone as Nav2 does, plan on
        ``sn.inflate(grid, radius_m=r)`` with them, ``r`` the inscribed
        radius in metres (``inscribed_radius * grid.resolution`` when
        ``units="cells"``).

    Examples
    --------
    A soft cost keeps a one-cell gap open where one hard ring closes it:

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 1, 1, 1, 1],
    ...                         [0, 0, 1, 0, 0],
    ...                         [0, 0, 0, 0, 0],
    ...                         [0, 0, 1, 0, 0],
    ...                         [1, 1, 1, 1, 1]])
    >>> w = soft_costmap(g, inscribed_radius=0.5, cost_scaling_factor=2.0)
    >>> sn.astar(g, (2, 0), (2, 4), weights=w).found
    True
    >>> sn.astar(sn.inflate(g, layers=1), (2, 0), (2, 4), on_virtual="escape").found
    False
    """
    a = _nonneg(alpha, "alpha")
    cost = nav2_costs(grid, inscribed_radius=inscribed_radius, cost_scaling_factor=cost_scaling_factor,
                      inflation_radius=inflation_radius, units=units, distance=distance)
    return 1.0 + a * cost.astype(np.float64) / MAX_NON_OBSTACLE
