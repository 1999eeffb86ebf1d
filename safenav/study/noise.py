"""Noise models of the study: lateral offsets independent at every vertex, or AR(1) along the path.

Both models move each interior vertex of a path by ``sigma * e_i`` along its
normal with ``e_i`` standard normal (so both have the same lateral spread).
``"independent"``: the ``e_i`` are independent.  ``"ar1"``: ``e_i = rho_i *
e_{i-1} + sqrt(1 - rho_i**2) * z_i`` with ``rho_i = exp(-s_i / L)``, ``s_i``
the path length between the two vertices and ``L`` the correlation length,
so the correlation is per unit length, not per vertex.  :func:`ar1_normals`
turns the independent draws of :func:`safenav.safety.montecarlo.path_statistics`
into AR(1) draws in place of them (the same ``z``: common random numbers).

A lateral error changes the heading of a segment of length ``s`` by about
``(e_{i+1} - e_i) * sigma / s``; :func:`heading_noise_deg` gives its rms on a
straight step (``s = 1`` cell): ``sigma * sqrt(2 * (1 - rho))`` radians.

Examples
--------
>>> round(heading_noise_deg(0.2, "independent"), 1), round(heading_noise_deg(0.2, "ar1", length_cells=10.0), 1)
(15.8, 5.0)
"""

import math

import numpy as np
from numba import njit

from ..errors import InvalidOptionError, check_choice
from ._checks import check_number

__all__ = ["ar1_normals", "heading_noise_deg"]


def heading_noise_deg(sigma_cells, model, *, length_cells=None):
    """Rms heading error (degrees) that lateral noise ``sigma_cells`` implies on a 1-cell step.

    Parameters
    ----------
    sigma_cells : float
        Lateral noise, cells (>= 0).
    model : {"independent", "ar1"}
        The noise model (:data:`safenav.study.config.NOISE_MODELS`).
    length_cells : float, optional
        The AR(1) correlation length, cells (> 0; required for ``"ar1"``).

    Returns
    -------
    float

    Examples
    --------
    >>> round(heading_noise_deg(0.1, "independent"), 2), round(heading_noise_deg(0.1, "ar1", length_cells=5.0), 2)
    (8.05, 3.45)
    >>> heading_noise_deg(0.1, "ar1")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: heading_noise_deg: the ar1 model needs length_cells=
    """
    from .config import NOISE_MODELS

    check_choice(model, NOISE_MODELS, "heading_noise_deg: model")
    sigma = check_number(sigma_cells, "sigma_cells")
    if length_cells is not None:
        length_cells = check_number(length_cells, "length_cells", strict=True)
    if model == "independent":
        rho = 0.0
    else:
        if length_cells is None:
            raise InvalidOptionError("heading_noise_deg: the ar1 model needs length_cells=")
        rho = math.exp(-1.0 / float(length_cells))
    return math.degrees(math.atan(sigma * math.sqrt(2.0 * (1.0 - rho))))


@njit(cache=True, nogil=True)
def _ar1(z, bounds, cells, n_samples, length):
    out = np.empty_like(z)
    pos = 0
    for p in range(bounds.shape[0] - 1):
        lo = bounds[p]
        n = bounds[p + 1] - lo
        m = max(n - 2, 0)
        for k in range(n_samples):
            prev = 0.0
            for j in range(m):
                x = z[pos + k * m + j]
                if j == 0:
                    e = x
                else:
                    a = cells[lo + j + 1, 0] - cells[lo + j, 0]
                    b = cells[lo + j + 1, 1] - cells[lo + j, 1]
                    rho = math.exp(-math.sqrt(a * a + b * b) / length)
                    e = rho * prev + math.sqrt(1.0 - rho * rho) * x
                out[pos + k * m + j] = e
                prev = e
        pos += n_samples * m
    return out


def ar1_normals(z, paths, *, n_samples, length_cells):
    """AR(1) draws with unit variance from the independent normals ``z`` laid out as
    :func:`safenav.safety.montecarlo.path_statistics` reads them (per path, ``(n_samples, n - 2)``).

    Examples
    --------
    >>> import numpy as np
    >>> path = np.array([[0, i] for i in range(2002)])
    >>> e = ar1_normals(np.random.default_rng(0).standard_normal(2000), [path], n_samples=1, length_cells=10.0)
    >>> round(float(np.corrcoef(e[:-1], e[1:])[0, 1]), 2), round(float(e.std()), 1)
    (0.91, 1.0)
    >>> ar1_normals(np.zeros(10), [path], n_samples=1, length_cells=10.0)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: z must hold n_samples * (len(path) - 2) = 2000 normals for these paths, got 10
    """
    from ._checks import check_int

    n_samples = check_int(n_samples, "n_samples", 1)
    length_cells = check_number(length_cells, "length_cells", strict=True)
    paths = list(paths)
    lengths = np.fromiter((len(p) for p in paths), dtype=np.int64, count=len(paths))
    z = np.asarray(z)
    need = int(n_samples * np.maximum(lengths - 2, 0).sum())
    if z.ndim != 1 or z.size != need:  # the kernel writes one value per normal: never past the end
        raise InvalidOptionError(f"z must hold n_samples * (len(path) - 2) = {need} normals for these paths, "
                                 f"got {z.size}")
    bounds = np.zeros(len(paths) + 1, np.int64)
    np.cumsum(lengths, out=bounds[1:])
    cells = np.concatenate(paths).astype(np.int64) if len(paths) else np.zeros((0, 2), np.int64)
    return _ar1(np.ascontiguousarray(z, dtype=np.float64), bounds, cells, int(n_samples), float(length_cells))
