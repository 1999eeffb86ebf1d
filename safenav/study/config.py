"""The design of a safety-method study: one frozen, validated, serialisable :class:`StudyConfig`.

A configuration says which map families are drawn (:class:`MapFamily`), how
many maps and queries, which endpoint regimes, which safety methods over which
parameter ranges, which robots, which noise models and levels, and the seed.
Everything that determines the rows is in it, so :meth:`StudyConfig.key`
names a table and :meth:`StudyConfig.to_dict` is written into its metadata.

Examples
--------
>>> from safenav.study.config import StudyConfig, MapFamily
>>> c = StudyConfig(families=(MapFamily("random", 30, 0.2),), maps_per_family=2)
>>> c.families[0].name, c.maps_per_family
('random-30-0.2', 2)
>>> StudyConfig.from_dict(c.to_dict()) == c
True
>>> StudyConfig(maps_per_family=0)
Traceback (most recent call last):
...
safenav.errors.InvalidOptionError: StudyConfig: maps_per_family must be an int >= 1, got 0
"""

import dataclasses
import hashlib
import json
import math
import numbers

from ..errors import InvalidOptionError, check_choice

__all__ = ["DEFAULT_CONFIG", "FAMILY_KINDS", "NOISE_MODELS", "REGIMES", "MapFamily", "StudyConfig"]

#: Kinds of map family: random obstacles (:func:`safenav.random_map`) and building-like floor plans.
FAMILY_KINDS = ("random", "building")
#: Endpoint regimes: ``"open"`` (both endpoints at least ``open_clearance_cells`` king moves from any
#: obstacle) and ``"anywhere"`` (any free cell).
REGIMES = ("open", "anywhere")
#: Noise models: lateral offsets independent at every vertex, or AR(1) along the path.
NOISE_MODELS = ("independent", "ar1")
_CONFIG_FORMAT = 1


def _fail(msg):
    raise InvalidOptionError(f"StudyConfig: {msg}")


def _int(v, name, lo):
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise TypeError(f"StudyConfig: {name} must be an int >= {lo}, got {v!r}")
    if v < lo:
        _fail(f"{name} must be an int >= {lo}, got {v!r}")
    return int(v)


def _real(v, name, *, lo=0.0, strict=False, hi=math.inf):
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"StudyConfig: {name} must be a number, got {v!r}")
    v = float(v)
    if not math.isfinite(v) or v < lo or (strict and v == lo) or v > hi:
        _fail(f"{name} must be a finite number {'>' if strict else '>='} {lo:g}"
              + (f" and <= {hi:g}" if math.isfinite(hi) else "") + f", got {v!r}")
    return v


def _reals(values, name, **kw):
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"StudyConfig: {name} must be a sequence of numbers, got {values!r}")
    return tuple(sorted({_real(v, name, **kw) for v in values}))


def _choices(values, name, allowed):
    if isinstance(values, str):
        values = (values,)
    if isinstance(values, bytes) or not hasattr(values, "__iter__"):
        raise TypeError(f"StudyConfig: {name} must be a sequence of str from {allowed}, got {values!r}")
    values = tuple(values)
    for v in values:  # a non-str is a TypeError, an unknown name an InvalidOptionError
        check_choice(v, allowed, f"StudyConfig: {name}")
    out = tuple(dict.fromkeys(values))
    if not out:
        _fail(f"{name} must be a non-empty subset of {allowed}, got {values!r}")
    return out


@dataclasses.dataclass(frozen=True)
class MapFamily:
    """One map family: ``kind`` (:data:`FAMILY_KINDS`), square size in cells, obstacle density.

    ``density`` is the target share of occupied interior cells for
    ``"random"`` and is ignored (0) for ``"building"``.

    Parameters
    ----------
    kind : {"random", "building"}
        :data:`FAMILY_KINDS`.
    size_cells : int
        Side of the square maps (>= 20).
    density : float
        ``"random"``: in (0, 0.5]; ``"building"``: a number, ignored.

    Raises
    ------
    TypeError
        For a kind that is not a str, a size that is not an int, a density that is not a number.
    InvalidOptionError
        For an unknown kind, a size below 20 or a density out of range.

    Examples
    --------
    >>> MapFamily("building", 60).name
    'building-60'
    >>> MapFamily("random", 50, 0.2).name
    'random-50-0.2'
    >>> MapFamily("cave", 50)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: StudyConfig: a map family's kind must be one of (...), got 'cave'
    """

    kind: str
    size_cells: int
    density: float = 0.0

    def __post_init__(self):
        check_choice(self.kind, FAMILY_KINDS, "StudyConfig: a map family's kind")
        object.__setattr__(self, "size_cells", _int(self.size_cells, "size_cells", 20))
        if self.kind == "random":
            object.__setattr__(self, "density", _real(self.density, "density", strict=True, hi=0.5))
        else:
            if isinstance(self.density, bool) or not isinstance(self.density, numbers.Real):
                raise TypeError(f"StudyConfig: density must be a number (ignored for buildings), "
                                f"got {self.density!r}")
            object.__setattr__(self, "density", 0.0)

    @property
    def name(self):
        """``random-<size>-<density>`` or ``building-<size>``."""
        if self.kind == "random":
            return f"random-{self.size_cells}-{self.density:g}"
        return f"building-{self.size_cells}"


def _family(v):
    if isinstance(v, MapFamily):
        return v
    if isinstance(v, dict):
        return MapFamily(**v)
    if isinstance(v, (tuple, list)):
        return MapFamily(*v)
    raise TypeError(f"StudyConfig: a family must be a MapFamily, dict or tuple, got {v!r}")


@dataclasses.dataclass(frozen=True)
class StudyConfig:
    """Everything that determines a study's rows (validated on creation; immutable).

    Parameters
    ----------
    families : sequence of MapFamily
        Map families drawn, ``maps_per_family`` maps each.
    maps_per_family, queries_per_map : int
        Queries are distinct start/goal pairs per map and regime (duplicates dropped).
    regimes : sequence of str
        Endpoint regimes, :data:`REGIMES`.
    open_clearance_cells : int
        King moves from each endpoint to the nearest obstacle in the ``"open"`` regime.
    min_distance_fraction : float
        Least start-goal distance, as a fraction of the map size.
    rings_layers, rings_cc_layers : sequence of int
        Ring counts k of the paper's virtual obstacles, with the safe corner rule (no
        diagonal step past an obstacle corner) and with the paper's literal rule
        (corner cutting).
    disc_radii_cells : sequence of float
        Euclidean discs (centre distance <= radius) around every obstacle cell.
    cspace_margins_cells : sequence of float
        A* on the robot's configuration space grown by each margin (one setting per
        robot radius and margin).
    nav2_scaling : sequence of float
        Nav2 inflation ``cost_scaling_factor`` values, per cell (inscribed radius =
        robot radius, lethal inside it).
    nav2_alpha : float
        Travel weight ``1 + nav2_alpha * cost / 252``.
    inverse_alpha : sequence of float
        Distance-weighted cost ``1 + alpha / d`` (d centre distance in cells).
    voronoi_alpha, voronoi_dmax_cells : sequence of float
        Voronoi field parameters alpha and d_O^max; every pair is one setting.
    voronoi_weight : float
        Travel weight ``1 + voronoi_weight * rho_V``.
    robot_radii_cells, sigmas_cells : sequence of float
        Disc robots and lateral noise levels (``0``: geometry only).
    noise_models : sequence of str
        :data:`NOISE_MODELS`.
    ar1_length_cells : float
        Correlation length of the AR(1) noise: vertices ``s`` cells apart along the path
        have correlation ``exp(-s / ar1_length_cells)``.
    n_samples : int
        Noisy runs per path, sigma and noise model.
    seed : int

    Raises
    ------
    TypeError
        For a field of the wrong type (a count that is not an int, a regime that is not a str, ...).
    InvalidOptionError
        For a value out of range, an unknown regime or noise model, an empty sequence.

    Examples
    --------
    >>> c = StudyConfig(families=(MapFamily("random", 30, 0.2),), maps_per_family=2, sigmas_cells=(0.2, 0))
    >>> c.n_maps, c.sigmas_cells, c.replace(seed=1).seed
    (2, (0.0, 0.2), 1)
    >>> StudyConfig.from_dict(c.to_dict()) == c, len(c.key("0.3.0"))
    (True, 16)
    >>> StudyConfig(regimes=("somewhere",))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: StudyConfig: regimes must be one of ('open', 'anywhere'), got 'somewhere'
    """

    families: tuple = (MapFamily("random", 50, 0.2),)
    maps_per_family: int = 20
    queries_per_map: int = 4
    regimes: tuple = REGIMES
    open_clearance_cells: int = 4
    min_distance_fraction: float = 0.5
    rings_layers: tuple = (1, 2, 3)
    rings_cc_layers: tuple = (1, 2)
    disc_radii_cells: tuple = (1.0, 2.0, 2.5)
    cspace_margins_cells: tuple = (0.0, 0.5)
    nav2_scaling: tuple = (0.5, 1.0, 2.0)
    nav2_alpha: float = 2.0
    inverse_alpha: tuple = (1.0, 4.0)
    voronoi_alpha: tuple = (1.0,)
    voronoi_dmax_cells: tuple = (3.0, 6.0)
    voronoi_weight: float = 10.0
    robot_radii_cells: tuple = (0.5, 1.0)
    sigmas_cells: tuple = (0.0, 0.1, 0.2, 0.5)
    noise_models: tuple = NOISE_MODELS
    ar1_length_cells: float = 10.0
    n_samples: int = 16
    seed: int = 0

    def __post_init__(self):
        s = object.__setattr__
        fams = self.families
        if isinstance(fams, (MapFamily, dict)) or not hasattr(fams, "__iter__"):
            raise TypeError(f"StudyConfig: families must be a sequence of MapFamily, got {fams!r}")
        fams = tuple(dict.fromkeys(_family(f) for f in fams))
        if not fams:
            _fail("families must not be empty")
        s(self, "families", fams)
        for name, lo in (("maps_per_family", 1), ("queries_per_map", 1), ("open_clearance_cells", 0),
                         ("n_samples", 1), ("seed", 0)):
            s(self, name, _int(getattr(self, name), name, lo))
        s(self, "regimes", _choices(self.regimes, "regimes", REGIMES))
        s(self, "noise_models", _choices(self.noise_models, "noise_models", NOISE_MODELS))
        s(self, "min_distance_fraction", _real(self.min_distance_fraction, "min_distance_fraction",
                                               strict=True, hi=1.0))
        for name in ("rings_layers", "rings_cc_layers"):
            v = getattr(self, name)
            if isinstance(v, (str, bytes)) or not hasattr(v, "__iter__"):
                raise TypeError(f"StudyConfig: {name} must be a sequence of ints, got {v!r}")
            s(self, name, tuple(sorted({_int(k, name, 1) for k in v})))
        for name in ("disc_radii_cells", "nav2_scaling", "inverse_alpha", "voronoi_alpha",
                     "voronoi_dmax_cells", "robot_radii_cells"):
            s(self, name, _reals(getattr(self, name), name, strict=True))
        s(self, "cspace_margins_cells", _reals(self.cspace_margins_cells, "cspace_margins_cells"))
        s(self, "sigmas_cells", _reals(self.sigmas_cells, "sigmas_cells"))
        if not self.robot_radii_cells:
            _fail("robot_radii_cells must not be empty")
        for name in ("nav2_alpha", "voronoi_weight", "ar1_length_cells"):
            s(self, name, _real(getattr(self, name), name, strict=True))

    @property
    def n_maps(self):
        """Maps in the study: ``len(families) * maps_per_family``."""
        return len(self.families) * self.maps_per_family

    def to_dict(self):
        """Plain JSON-ready dict (families as dicts); :meth:`from_dict` inverts it."""
        out = dataclasses.asdict(self)
        out["families"] = [dataclasses.asdict(f) for f in self.families]
        return {k: list(v) if isinstance(v, tuple) else v for k, v in out.items()}

    @classmethod
    def from_dict(cls, d):
        """The configuration of :meth:`to_dict` (unknown keys are an error)."""
        if not isinstance(d, dict):
            raise TypeError(f"StudyConfig.from_dict needs a dict (of to_dict), got {type(d).__name__}")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            _fail(f"unknown fields {unknown}")
        kw = {k: tuple(v) if isinstance(v, list) else v for k, v in d.items()}
        return cls(**kw)

    def replace(self, **changes):
        """A validated copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    def key(self, version):
        """16 hex digits naming these rows under safenav ``version``."""
        blob = json.dumps([self.to_dict(), version, _CONFIG_FORMAT], sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]


#: The default study, recomputed by ``python -m safenav reproduce``.
DEFAULT_CONFIG = StudyConfig(
    families=(MapFamily("random", 50, 0.1), MapFamily("random", 50, 0.2), MapFamily("random", 50, 0.3),
              MapFamily("random", 100, 0.1), MapFamily("random", 100, 0.2), MapFamily("random", 100, 0.3),
              MapFamily("random", 200, 0.2), MapFamily("building", 60), MapFamily("building", 100)),
    maps_per_family=30,
)
