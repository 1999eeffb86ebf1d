"""Soft inflation: a Nav2-style cost that decays away from obstacles.

The paper's virtual obstacles are *hard*: a ring cell is as blocked as a
wall, so rings close every passage narrower than ``2k + 1`` cells.  ROS 2
Nav2's inflation layer instead gives each cell a cost that falls off with its
distance ``d`` to the nearest obstacle (``nav2_costmap_2d``'s
``InflationLayer::computeCost``)::

    d == 0                 254  LETHAL_OBSTACLE
    d <= inscribed         253  INSCRIBED_INFLATED_OBSTACLE
    d <= inflation         floor(252 * exp(-cost_scaling_factor * (d - inscribed)))
    farther                0    FREE_SPACE

:func:`nav2_costs` computes these 0..254 costs (distances between cell
centres, Euclidean, in cells; give the radii in metres (``inscribed_radius_m=``,
``inflation_radius_m=``) or in cells (``inscribed_radius_cells=``,
``inflation_radius_cells=``), and ``cost_scaling_factor`` per unit of that length).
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
>>> nav2_costs(g, inscribed_radius_cells=1, cost_scaling_factor=1.0).tolist()
[[254, 253, 92, 34, 12]]
>>> soft_costmap(g, inscribed_radius_cells=1, cost_scaling_factor=1.0, alpha=2.52).round(2).tolist()
[[3.54, 3.53, 1.92, 1.34, 1.12]]
"""

import functools
import math
import numbers

import numpy as np

from .._shared.deprecation import REMOVAL, warn_moved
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


def _legacy_radii(func):
    """Accept 0.2's ``inscribed_radius=``, ``inflation_radius=`` and ``units=`` with a FutureWarning."""
    name = func.__name__

    @functools.wraps(func)
    def wrapper(grid, **kwargs):
        old = [k for k in ("inscribed_radius", "inflation_radius", "units") if k in kwargs]
        if old:
            units = kwargs.pop("units", "cells")
            if units not in ("cells", "m"):
                raise InvalidOptionError(f"units must be 'cells' or 'm', got {units!r}")
            suffix = "_m" if units == "m" else "_cells"
            for k in ("inscribed_radius", "inflation_radius"):
                if k in kwargs:
                    if k + suffix in kwargs:
                        raise TypeError(f"{name}() got both {k}= (deprecated) and {k}{suffix}=")
                    kwargs[k + suffix] = kwargs.pop(k)
            warn_moved(f"{name}({'=, '.join(old)}=)",
                       f"{name}(inscribed_radius_m= | inscribed_radius_cells=, inflation_radius_m= | "
                       "inflation_radius_cells=) (the suffix gives the unit)", removal=REMOVAL)
        return func(grid, **kwargs)

    return wrapper


def _radii(grid, inscribed_radius_m, inscribed_radius_cells, inflation_radius_m, inflation_radius_cells):
    """``(inscribed, inflation, scale)``: the radii in cells and the length of the factor's unit in cells."""
    pairs = {"inscribed_radius": (inscribed_radius_m, inscribed_radius_cells),
             "inflation_radius": (inflation_radius_m, inflation_radius_cells)}
    units = set()
    out = {}
    for name, (in_m, in_cells) in pairs.items():
        if in_m is not None and in_cells is not None:
            raise InvalidOptionError(f"give at most one of {name}_m= and {name}_cells=")
        if in_m is not None:
            units.add("m")
            out[name] = _nonneg(in_m, name + "_m") / grid.resolution
        elif in_cells is not None:
            units.add("cells")
            out[name] = _nonneg(in_cells, name + "_cells")
        else:
            out[name] = None
    if len(units) > 1:
        raise InvalidOptionError("give both radii in metres (_m) or both in cells (_cells): "
                                 "cost_scaling_factor is per unit of that length")
    scale = grid.resolution if units == {"m"} else 1.0
    return out["inscribed_radius"] or 0.0, out["inflation_radius"], scale


@_legacy_radii
def nav2_costs(grid, *, inscribed_radius_m=None, inscribed_radius_cells=None, cost_scaling_factor=3.0,
               inflation_radius_m=None, inflation_radius_cells=None, distance=None):
    """Nav2 inflation-layer costs (0..254) of every cell.

    Parameters
    ----------
    grid : Grid
    inscribed_radius_m, inscribed_radius_cells : float, optional
        Robot radius in metres or in cells (at most one; default 0); cells
        whose centre is at most this far from an obstacle centre get 253.
    cost_scaling_factor : float
        Decay rate of the cost, per metre when the radii are given in
        metres (Nav2's unit), per cell otherwise.
    inflation_radius_m, inflation_radius_cells : float, optional
        Beyond this distance the cost is 0 (at most one, in the unit of the
        inscribed radius).  Default: where the decayed cost first rounds
        down to 0 (``inscribed + ln(252) / factor``).
    distance : ndarray, optional
        A precomputed Euclidean :func:`safenav.obstacle_distance` of ``grid``.

    Returns
    -------
    ndarray of uint8

    Raises
    ------
    TypeError
        ``grid`` is not a :class:`Grid`, or a radius or factor is not a number.
    InvalidOptionError
        A negative or infinite radius or factor, both spellings of one
        radius, radii in two units, or a ``distance`` of the wrong shape.

    Examples
    --------
    A 0.1 m robot on a 0.05 m grid: the cells within 2 cells (0.1 m) of the
    wall are inscribed.

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0, 0]], resolution=0.05)
    >>> nav2_costs(g, inscribed_radius_m=0.1, cost_scaling_factor=10.0).tolist()
    [[254, 253, 253, 152, 92]]
    >>> nav2_costs(g, inscribed_radius_cells=2, cost_scaling_factor=0.5).tolist()
    [[254, 253, 253, 152, 92]]
    """
    require_grid(grid)
    ins, infl, scale = _radii(grid, inscribed_radius_m, inscribed_radius_cells, inflation_radius_m,
                              inflation_radius_cells)
    csf = _nonneg(cost_scaling_factor, "cost_scaling_factor") * scale
    if infl is None:
        infl = ins + (math.log(MAX_NON_OBSTACLE) / csf if csf > 0 else math.inf)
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


@_legacy_radii
def soft_costmap(grid, *, inscribed_radius_m=None, inscribed_radius_cells=None, cost_scaling_factor=3.0,
                 inflation_radius_m=None, inflation_radius_cells=None, alpha=10.0, distance=None):
    """Per-cell weights >= 1 from Nav2-style decaying inflation costs.

    Parameters
    ----------
    grid : Grid
    inscribed_radius_m, inscribed_radius_cells, cost_scaling_factor
        As for :func:`nav2_costs`.
    inflation_radius_m, inflation_radius_cells, distance
        As for :func:`nav2_costs`.
    alpha : float
        Weight added at cost 252: ``weight = 1 + alpha * cost / 252``.

    Returns
    -------
    ndarray of float64
        Finite weights >= 1, ready for ``Planner(grid, weights=...)``.  To
        block the inscribed zone as Nav2 does, plan on
        ``sn.inflate(grid, radius_m=r)`` with them, ``r`` the inscribed
        radius in metres (``inscribed_radius_cells * grid.resolution``).

    Examples
    --------
    A soft cost keeps a one-cell gap open where one hard ring closes it:

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 1, 1, 1, 1],
    ...                         [0, 0, 1, 0, 0],
    ...                         [0, 0, 0, 0, 0],
    ...                         [0, 0, 1, 0, 0],
    ...                         [1, 1, 1, 1, 1]])
    >>> w = soft_costmap(g, inscribed_radius_cells=0.5, cost_scaling_factor=2.0)
    >>> sn.astar(g, (2, 0), (2, 4), weights=w).found
    True
    >>> sn.astar(sn.inflate(g, layers=1), (2, 0), (2, 4), on_virtual="escape").found
    False
    """
    a = _nonneg(alpha, "alpha")
    cost = nav2_costs(grid, inscribed_radius_m=inscribed_radius_m, inscribed_radius_cells=inscribed_radius_cells,
                      cost_scaling_factor=cost_scaling_factor, inflation_radius_m=inflation_radius_m,
                      inflation_radius_cells=inflation_radius_cells, distance=distance)
    return 1.0 + a * cost.astype(np.float64) / MAX_NON_OBSTACLE
