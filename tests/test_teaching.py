"""safenav.teaching: every check passes the right answer and names the mistake in wrong ones."""

import itertools
import math
import re

import numpy as np
import pytest

import safenav as sn
from safenav import teaching
from safenav.errors import InvalidOptionError
from safenav.teaching.checks import FeedbackError


def stub(*args):
    raise NotImplementedError()


def _fails(call, pattern):
    with pytest.raises(FeedbackError) as info:
        call()
    assert isinstance(info.value, AssertionError)      # what nbgrader's autograder counts
    assert re.search(pattern, str(info.value)), str(info.value)
    return info.value


def test_feedback_error_is_an_assertion_error():
    assert issubclass(FeedbackError, AssertionError)
    assert FeedbackError("x", cell=(1, 2)).cell == (1, 2)


# ------------------------------------------------------------------ lab 1
def test_check_step_cost():
    teaching.check_step_cost(lambda a, b: 10 * math.dist(a, b))
    _fails(lambda: teaching.check_step_cost(lambda a, b: 10.0),
           r"step_cost\(\(2, 2\), \(1, 3\)\) returned 10\.0, but a diagonal step costs 10 x sqrt 2")
    _fails(lambda: teaching.check_step_cost(lambda a, b: math.dist(a, b)),
           r"returned 1\.0, but a straight step costs 10 \(the paper's costs are ten times")
    _fails(lambda: teaching.check_step_cost(lambda a, b: 10 * (abs(a[0] - b[0]) + abs(a[1] - b[1]))),
           r"returned 20\.0, but a diagonal step")
    _fails(lambda: teaching.check_step_cost(lambda a, b: None), "forget the `return`")
    with pytest.raises(NotImplementedError):
        teaching.check_step_cost(stub)


def test_check_path_cost():
    teaching.check_path_cost(lambda p: sum(10 * math.dist(a, b) for a, b in itertools.pairwise(p)))
    _fails(lambda: teaching.check_path_cost(lambda p: 10 * (len(p) - 1)),
           r"path_cost\(\[\(0, 0\), \(1, 1\), \(1, 2\)\]\) returned 20\.0, but G = 24\.142 "
           r"\(a path of 1 straight and 1 diagonal steps\)")
    _fails(lambda: teaching.check_path_cost(lambda p: 0.0), r"returned 0\.0, but G = 10\.000")
    _fails(lambda: teaching.check_path_cost(lambda p: p[5]), r"raised IndexError")
    with pytest.raises(NotImplementedError):
        teaching.check_path_cost(stub)


RIGHT = [((3, 0), 0.0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86),
         ((3, 1), 10.0, 50.0, 60.0), ((2, 2), 24.14, 36.06, 60.20)]


def test_check_costs():
    teaching.check_costs(RIGHT)
    # the wrong order: (3, 1) has F 60, (2, 1) 58.86
    _fails(lambda: teaching.check_costs([RIGHT[0], RIGHT[2], RIGHT[1], RIGHT[3]]),
           r"pick 2: you picked \(3, 1\), but Step 7 picks \(2, 1\): its F = 58\.86 is the "
           r"smallest on the open list \(yours has F = 60\.00\)")
    # H in cells, not in the paper's units
    bad = [RIGHT[0], ((2, 1), 14.14, 4.47, 18.61), *RIGHT[2:]]
    _fails(lambda: teaching.check_costs(bad),
           r"pick 2, node \(2, 1\): your H = 4\.47, but H = 44\.72 \(10 x the distance 4\.472 "
           r"to the goal \(0, 5\)\)")
    # a diagonal counted as a straight step
    bad = [RIGHT[0], ((2, 1), 10.0, 44.72, 54.72), *RIGHT[2:]]
    _fails(lambda: teaching.check_costs(bad), r"your G = 10\.0, but G = 14\.14 \(G of prev \(3, 0\)")
    bad = [*RIGHT[:3], ((2, 2), 24.14, 36.06, 70.0)]
    _fails(lambda: teaching.check_costs(bad), r"pick 4, node \(2, 2\): your F = 70\.0 is not G \+ H")
    _fails(lambda: teaching.check_costs([]), r"you gave 0 picks; give the first 4")
    _fails(lambda: teaching.check_costs([((9, 9), 0, 0, 0)] * 4), r"pick 1: you picked \(9, 9\)")


# ------------------------------------------------------------------ lab 2
def test_check_heuristic_names_the_overestimate():
    for name in ("zero", "manhattan", "euclidean", "octile"):
        teaching.check_heuristic(teaching.reference_heuristic(name), name)
    manhattan = teaching.reference_heuristic("manhattan")
    _fails(lambda: teaching.check_heuristic(manhattan, "euclidean"),
           r"^your H overestimates at \(5, 5\): 100\.0 > true remaining cost 70\.7 — an "
           r"inadmissible heuristic; the euclidean H is 10 x sqrt")
    # squares without the root: inadmissible too
    _fails(lambda: teaching.check_heuristic(lambda c, g: 10 * ((c[0] - g[0]) ** 2 + (c[1] - g[1]) ** 2),
                                            "octile"), r"your H overestimates at \(5, 5\)")
    # in cells instead of the paper's units: admissible, but not the heuristic asked for
    _fails(lambda: teaching.check_heuristic(lambda c, g: math.dist(c, g), "euclidean"),
           r"your euclidean H at \(3, 4\) with the goal at \(0, 0\) is 5\.0, expected 50\.000 .*"
           r"ten times the cells")
    _fails(lambda: teaching.check_heuristic(lambda c, g: 0.0, "octile"),
           r"your octile H at \(3, 4\) .* is 0\.0, expected 52\.426")
    _fails(lambda: teaching.check_heuristic(lambda c, g: 30.0, "manhattan"), r"is 30\.0, expected 70\.000")
    _fails(lambda: teaching.check_heuristic(lambda c, g: "far", "zero"), r"returned 'far', not a number")
    with pytest.raises(NotImplementedError):
        teaching.check_heuristic(stub, "euclidean")
    with pytest.raises(InvalidOptionError, match="heuristic"):
        teaching.check_heuristic(manhattan, "chebyshev")


def test_check_admissible_and_admissibility():
    teaching.check_admissible(teaching.reference_heuristic("euclidean"))
    _fails(lambda: teaching.check_admissible(lambda c, g: 1.5 * 10 * math.dist(c, g)),
           r"^your H overestimates at \(5, 5\): 106\.1 > true remaining cost 70\.7 — an inadmissible")
    # on a map with obstacles the true remaining cost is the real path's
    grid = teaching.lab_grid(teaching.LAB_HEURISTIC_MAP)
    report = teaching.admissibility(teaching.reference_heuristic("octile"), grid, (10, 5))
    assert report["admissible"]
    report = teaching.admissibility(teaching.reference_heuristic("manhattan"), grid, (10, 5))
    assert not report["admissible"] and report["h"] > report["true"]
    right = {"zero": True, "manhattan": False, "euclidean": True, "octile": True}
    teaching.check_admissibility(right)
    _fails(lambda: teaching.check_admissibility({**right, "manhattan": True}),
           r"you marked 'manhattan' admissible, but on an 8-connected grid it overestimates at "
           r"\(5, 5\): 100\.0 > true remaining cost 70\.7")
    _fails(lambda: teaching.check_admissibility({**right, "octile": False}),
           r"you marked 'octile' inadmissible, but it never overestimates: it is the exact cost")
    _fails(lambda: teaching.check_admissibility(dict.fromkeys(right, True)), "'manhattan' admissible")
    _fails(lambda: teaching.check_admissibility(dict.fromkeys(right, False)), "'zero' inadmissible")
    _fails(lambda: teaching.check_admissibility({"zero": True}), r"no answer for 'manhattan'")
    _fails(lambda: teaching.check_admissibility({**right, "zero": "yes"}), r"give True or False")


def test_compare_heuristics_shows_the_longer_path():
    t = teaching.compare_heuristics({"zero": "zero", "euclidean": "euclidean", "manhattan": "manhattan"})
    assert t["optimal"].to_dict() == {"zero": True, "euclidean": True, "manhattan": False}
    assert t.loc["manhattan", "cost"] > t.loc["euclidean", "cost"] + 10
    assert t.loc["zero", "expanded"] > t.loc["euclidean", "expanded"] > t.loc["manhattan", "expanded"]


# ------------------------------------------------------------------ lab 3
def _library_rings(codes, k):
    return sn.inflate(sn.Grid(np.asarray(codes) == 1), layers=k).codes()


def test_check_inflation():
    teaching.check_inflation(_library_rings)
    _fails(lambda: teaching.check_inflation(lambda codes, k: codes.copy()),
           r"with k = 1 on the map 'one block', cell \(1, 2\) should be virtual \(2\): it is 1 cell "
           r"\(Chebyshev\) from the obstacle at \(2, 3\), but your result has 0")
    # k + 1 rings: too many
    _fails(lambda: teaching.check_inflation(lambda codes, k: _library_rings(codes, k + 1)),
           r"with k = 0 on the map 'one block', cell \(1, 2\) should stay free \(0\): its nearest "
           r"obstacle, at \(2, 3\), is 1 cells away")

    def manhattan_rings(codes, k):     # diamonds instead of squares
        from scipy import ndimage
        d = ndimage.distance_transform_cdt(codes != 1, metric="taxicab")
        out = codes.copy()
        out[(d <= k) & (codes == 0)] = 2
        return out

    _fails(lambda: teaching.check_inflation(manhattan_rings),
           r"with k = 1 .* should be virtual \(2\): it is 1 cell \(Chebyshev\)")

    def overwrites(codes, k):
        out = _library_rings(codes, k)
        out[out == 1] = 2 if k else 1
        return out

    _fails(lambda: teaching.check_inflation(overwrites), r"is a real obstacle \(1\) but your result has 2")

    def in_place(codes, k):
        codes[:] = _library_rings(codes, k)
        return codes

    _fails(lambda: teaching.check_inflation(in_place), r"changed the array it was given")
    _fails(lambda: teaching.check_inflation(lambda codes, k: codes[1:]), r"your result has shape")
    _fails(lambda: teaching.check_inflation(lambda codes, k: None), r"forget the `return`")
    with pytest.raises(NotImplementedError):
        teaching.check_inflation(stub)
    with pytest.raises(InvalidOptionError):
        teaching.check_inflation(_library_rings, layers=(-1,))


def test_check_max_layers():
    teaching.check_max_layers(3)
    _fails(lambda: teaching.check_max_layers(4),
           r"with k = 4 rings there is no path from \(40, 5\) to \(36, 44\)")
    _fails(lambda: teaching.check_max_layers(2), r"with k = 2 rings there is still a path \(length \d")
    _fails(lambda: teaching.check_max_layers(None), "whole number")
    g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0, 0], [-1, 0, 0, 1, 0, 0, -2], [0, 0, 0, 0, 0, 0, 0]])
    teaching.check_max_layers(0, g)
    _fails(lambda: teaching.check_max_layers(1, g), "no path")


# ------------------------------------------------------------------ lab 4
def _rule(blocked, cell, move):
    rows, cols = blocked.shape
    r, c = cell[0] + move[0], cell[1] + move[1]
    if not (0 <= r < rows and 0 <= c < cols) or blocked[r, c]:
        return False
    return not (move[0] and move[1]) or not (blocked[r, cell[1]] or blocked[cell[0], c])


def test_check_corner_rule():
    teaching.check_corner_rule(_rule)

    def literal(blocked, cell, move):          # the paper's literal rule: corners may be cut
        r, c = cell[0] + move[0], cell[1] + move[1]
        inside = 0 <= r < blocked.shape[0] and 0 <= c < blocked.shape[1]
        return bool(inside and not blocked[r, c])

    e = _fails(lambda: teaching.check_corner_rule(literal),
               r"from \(1, 1\) the step \(-1, 1\) to \(0, 2\) passes the corner of the obstacle at "
               r"\(0, 1\): with corner_cutting=False it is refused, but your function allowed it")
    assert ". # *\n    . S ." in str(e)
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: True), r"ends on an obstacle, but your "
           r"function allowed it")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: False), r"is free .* but your function "
           r"refused it")

    def no_bounds(blocked, cell, move):
        r, c = (cell[0] + move[0]) % blocked.shape[0], (cell[1] + move[1]) % blocked.shape[1]
        return _rule(blocked, cell, move) if 1 <= cell[0] else not blocked[r, c]

    _fails(lambda: teaching.check_corner_rule(no_bounds), r"leaves the map, but your function allowed it")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: 1), r"return True or False")
    with pytest.raises(NotImplementedError):
        teaching.check_corner_rule(stub)


def test_check_tradeoff_and_value():
    t = teaching.tradeoff_table(layers=(0, 1, 2))
    assert list(t.columns) == ["found", "length", "clearance", "body_gap"]
    assert (t["body_gap"] == t["clearance"] - 0.5).all() and t["length"].is_monotonic_increasing
    right = {k: tuple(float(v) for v in t.loc[k, ["length", "clearance", "body_gap"]]) for k in t.index}
    teaching.check_tradeoff(right)
    # the centre-to-centre clearance given as the body gap
    swapped = {k: (v[0], v[1], v[1]) for k, v in right.items()}
    _fails(lambda: teaching.check_tradeoff(swapped),
           r"k = 0: your body_gap is 1\.0 cells, but a disc robot following the path with 0 rings "
           r"has a gap of 0\.50 cells")
    # the length in metres instead of cells
    metres = {k: (v[0] * 0.1, v[1], v[2]) for k, v in right.items()}
    _fails(lambda: teaching.check_tradeoff(metres), r"k = 0: your length is 4\.23\d* cells, but the A\* "
           r"path with 0 rings has length 42\.31 cells")
    _fails(lambda: teaching.check_tradeoff({0: (1.0, 1.0, 1.0)}), "k = 0: your length")
    _fails(lambda: teaching.check_tradeoff({}), "give a dict")
    _fails(lambda: teaching.check_tradeoff({0: (1.0, 2.0)}), r"give \(length, clearance, body_gap\)")
    teaching.check_value("r", 0.151, 0.15, tol=0.005)
    _fails(lambda: teaching.check_value("the radius", 1.5, 0.15, unit=" m"),
           r"the radius: you have 1\.5 m, the library measures 0\.15 m")
    _fails(lambda: teaching.check_value("the radius", None, 0.15), r"give a number, not None")


def test_lab_grid():
    g = teaching.lab_grid(teaching.LAB_COSTS_MAP)
    assert g.shape == (4, 6) and g.start == (3, 0) and g.goal == (0, 5) and g.occupied.sum() == 4
