"""When may a search step diagonally?  The one definition of the diagonal policies.

A diagonal step from ``(r, c)`` to ``(r + dr, c + dc)`` passes between the
two *side* cells ``(r + dr, c)`` and ``(r, c + dc)``.  The policies (the
names PathFinding.js students know, as ``diagonal=`` of :func:`safenav.astar`,
:func:`safenav.shortest_path`, :class:`safenav.Planner`,
:class:`safenav.PaperSearch` and :func:`safenav.animate_search`):

==================  ==========================================================
``"if_both_free"``  both side cells free: no corner is cut (the default; a
                    robot that is not a point cannot squeeze past a corner)
``"if_one_free"``   at least one side cell free: the step may cut one corner,
                    never pass between two obstacles touching at a corner
``"always"``        only the target cell is checked (the paper's literal
                    Step 10, ``corner_cutting=True``)
``"never"``         no diagonal steps: the 4-connected grid
                    (``connectivity=4``)
==================  ==========================================================

The compiled kernels read the policy through their precomputed legal-move
masks (built in :mod:`safenav.planning._kernel` from :data:`POLICY_CODES`);
the step-through of :mod:`safenav.teaching.stepwise` calls
:func:`diagonal_allowed` directly.

Examples
--------
>>> [diagonal_allowed(p, True, False) for p in DIAGONALS]
[True, True, False, False]
>>> resolve_diagonal(corner_cutting=True), resolve_diagonal(connectivity=4)
('always', 'never')
"""

import numpy as np

from ..errors import InvalidOptionError, check_choice

__all__ = ["DIAGONALS", "POLICY_CODES", "diagonal_allowed", "resolve_diagonal"]

#: The diagonal policies, from the most permissive to none.
DIAGONALS = ("always", "if_one_free", "if_both_free", "never")
#: Integer code of each policy, as the compiled mask builder reads it.
POLICY_CODES = {"never": 0, "always": 1, "if_one_free": 2, "if_both_free": 3}
#: The policy when no option is given.
DEFAULT = "if_both_free"


def diagonal_allowed(policy, side_a_free, side_b_free):
    """Whether ``policy`` lets a diagonal step pass between two side cells.

    The target cell itself must be free in every policy (checked elsewhere).

    Parameters
    ----------
    policy : {"always", "if_one_free", "if_both_free", "never"}
    side_a_free, side_b_free : bool
        Whether the two cells beside the step are free.

    Returns
    -------
    bool

    Examples
    --------
    >>> diagonal_allowed("if_one_free", False, True), diagonal_allowed("if_one_free", False, False)
    (True, False)
    """
    if policy == "if_both_free":
        return bool(side_a_free and side_b_free)
    if policy == "if_one_free":
        return bool(side_a_free or side_b_free)
    if policy == "always":
        return True
    if policy == "never":
        return False
    check_choice(policy, DIAGONALS, "diagonal")  # raises: TypeError for a non-str, else InvalidOptionError


def _legacy(connectivity, corner_cutting):
    if connectivity is not None:
        if isinstance(connectivity, bool) or not isinstance(connectivity, (int, np.integer)):
            raise TypeError(f"connectivity must be the int 4 or 8, got {connectivity!r}")
        if connectivity not in (4, 8):
            raise InvalidOptionError(f"connectivity must be 4 or 8, got {connectivity!r}")
    if corner_cutting is not None and not isinstance(corner_cutting, (bool, int)):
        raise TypeError(f"corner_cutting must be True or False, got {type(corner_cutting).__name__}")


def resolve_diagonal(diagonal=None, *, connectivity=None, corner_cutting=None):
    """The policy named by ``diagonal=``, or by the older ``connectivity=``/``corner_cutting=``.

    ``connectivity=4`` is ``"never"``; with 8 (or none), ``corner_cutting=True``
    is ``"always"`` and ``False`` (or none) ``"if_both_free"``.  When
    ``diagonal`` is given with either older option they must agree.

    Returns
    -------
    str
        One of :data:`DIAGONALS`.

    Raises
    ------
    InvalidOptionError
        For an unknown policy, a connectivity other than 4 or 8, or options
        that contradict each other.

    Examples
    --------
    >>> resolve_diagonal("if_one_free"), resolve_diagonal()
    ('if_one_free', 'if_both_free')
    >>> resolve_diagonal("never", connectivity=8)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: diagonal='never' contradicts connectivity=8; give diagonal= alone
    """
    _legacy(connectivity, corner_cutting)
    if connectivity == 4:
        implied = "never"
    elif corner_cutting:
        implied = "always"
    else:
        implied = DEFAULT
    if diagonal is None:
        return implied
    check_choice(diagonal, DIAGONALS, "diagonal")
    if connectivity is not None and (connectivity == 4) != (diagonal == "never"):
        raise InvalidOptionError(f"diagonal={diagonal!r} contradicts connectivity={connectivity}; "
                                 "give diagonal= alone")
    if corner_cutting is not None and diagonal != "never" and (
            bool(corner_cutting) != (diagonal in ("always", "if_one_free"))):
        raise InvalidOptionError(f"diagonal={diagonal!r} contradicts corner_cutting={corner_cutting}; "
                                 "give diagonal= alone")
    return diagonal
