"""safenav.teaching: every check passes the right answer and names the mistake in wrong ones, in both modes."""

import itertools
import json
import math
import re

import nbformat
import numpy as np
import pytest

import safenav as sn
from safenav import teaching
from safenav.errors import InvalidOptionError
from safenav.teaching.checks import FeedbackError


def stub(*args):
    raise NotImplementedError()


def _fails(call, pattern, code=None):
    with pytest.raises(FeedbackError) as info:
        call()
    assert isinstance(info.value, AssertionError)      # what nbgrader's autograder counts
    assert re.search(pattern, str(info.value), re.DOTALL), str(info.value)
    if code is not None:
        assert info.value.code == code, (info.value.code, str(info.value))
        assert str(info.value).endswith(f"[{code}]")
    return info.value


def _both(call, pattern, code, *, secret=()):
    """Fails formatively with ``pattern`` and summatively with the same code, printing none of ``secret``."""
    _fails(lambda: call("formative"), pattern, code)
    err = _fails(lambda: call("summative"), ".", code)
    for s in secret:
        assert s not in str(err), (s, str(err))
    return err


def test_feedback_error_is_an_assertion_error_with_a_code():
    assert issubclass(FeedbackError, AssertionError)
    err = FeedbackError("x", code="units-x10", cell=(1, 2))
    assert err.cell == (1, 2) and err.code == "units-x10" and str(err) == "x [units-x10]"
    assert set(teaching.MISCONCEPTIONS) >= {"delegation", "incomplete", "wrap-around", "diamond"}
    with pytest.raises(InvalidOptionError, match="mode"):
        teaching.check_step_cost(lambda a, b: 10.0, mode="strict")


# ------------------------------------------------------------------ lab 1
def right_step(a, b):
    return 10 * math.dist(a, b)


def test_check_step_cost():
    teaching.check_step_cost(right_step)
    teaching.check_step_cost(right_step, mode="summative", seed=3)
    _both(lambda m: teaching.check_step_cost(lambda a, b: 10.0, mode=m, seed=3),
          r"step_cost\(\(2, 2\), \(1, 3\)\) returned 10\.0, but a diagonal step costs 10 x sqrt 2",
          "diagonal-cost", secret=("14.14",))
    _both(lambda m: teaching.check_step_cost(lambda a, b: math.dist(a, b), mode=m, seed=3),
          r"returned 1\.0, but a straight step costs 10 .* units", "units-x10")
    _fails(lambda: teaching.check_step_cost(lambda a, b: 10 * (abs(a[0] - b[0]) + abs(a[1] - b[1]))),
           r"returned 20\.0, .* two straight steps \(Manhattan\)", "diagonal-cost")
    _fails(lambda: teaching.check_step_cost(lambda a, b: None), "forget the `return`", "no-return")
    # the shape test checks only that a number comes back
    teaching.check_step_cost(lambda a, b: 10.0, mode="shape")
    _fails(lambda: teaching.check_step_cost(lambda a, b: "ten", mode="shape"), "not a number", "not-a-number")
    for mode in ("formative", "shape", "summative"):
        with pytest.raises(NotImplementedError):
            teaching.check_step_cost(stub, mode=mode, seed=1)


def test_hidden_probes_depend_on_the_seed():
    # a function right only at the visible probes passes the formative check but not the hidden one
    visible = {(2, 2), (0, 5)}

    def memorised(a, b):
        return right_step(a, b) if tuple(a) in visible else 10.0

    teaching.check_step_cost(memorised)
    _fails(lambda: teaching.check_step_cost(memorised, mode="summative", seed=11), "diagonal step")


def test_delegation_to_the_library_is_refused():
    octile = teaching.reference_heuristic("octile")
    _fails(lambda: teaching.check_heuristic(octile, "octile"), r"calls safenav's own `h`", "delegation")
    _fails(lambda: teaching.check_heuristic(lambda c, g: octile(c, g), "octile", mode="summative", seed=1),
           "delegation", "delegation")
    alias = sn.inflate      # an alias or a wrapper is caught too: the call is watched, not the name

    def wrapper(codes, k):
        return alias(sn.Grid(codes == 1), layers=k).codes()

    _fails(lambda: teaching.check_inflation(wrapper), r"calls safenav's own `inflate`", "delegation")
    _fails(lambda: teaching.check_inflation(wrapper, mode="shape"), "delegation", "delegation")


def test_check_path_cost():
    right = lambda p: sum(10 * math.dist(a, b) for a, b in itertools.pairwise(p))  # noqa: E731
    teaching.check_path_cost(right)
    teaching.check_path_cost(right, mode="summative", seed=2)
    _both(lambda m: teaching.check_path_cost(lambda p: 10 * (len(p) - 1), mode=m, seed=2),
          r"path_cost\(\[\(0, 0\), \(1, 1\), \(1, 2\)\]\) returned 20\.0, but G = 24\.142 .*every step priced 10",
          "diagonal-cost", secret=("24.142",))
    _fails(lambda: teaching.check_path_cost(lambda p: 10 * len(p)), "counted cells, not steps", "path-cost")
    _fails(lambda: teaching.check_path_cost(lambda p: p[5]), r"raised IndexError", "raised")
    with pytest.raises(NotImplementedError):
        teaching.check_path_cost(stub)


def test_path_cost_inheriting_a_wrong_step_cost_is_not_charged_twice():
    wrong_step = lambda a, b: 10.0  # noqa: E731
    adds_it_up = lambda p: sum(wrong_step(a, b) for a, b in itertools.pairwise(p))  # noqa: E731
    _fails(lambda: teaching.check_step_cost(wrong_step), "diagonal", "diagonal-cost")
    teaching.check_path_cost(adds_it_up, step_cost=wrong_step)
    teaching.check_path_cost(adds_it_up, step_cost=wrong_step, mode="summative", seed=5)
    _fails(lambda: teaching.check_path_cost(adds_it_up), "diagonal", "diagonal-cost")


RIGHT = [((3, 0), 0.0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86),
         ((3, 1), 10.0, 50.0, 60.0), ((2, 2), 24.14, 36.06, 60.20)]


def test_check_costs():
    teaching.check_costs(RIGHT)
    teaching.check_costs(RIGHT, mode="summative", seed=1)
    # F rounded from its exact value (60.20) or as the sum of the rounded G and H (60.20 too here)
    teaching.check_costs([*RIGHT[:3], ((2, 2), 24.14, 36.06, 60.2)])
    teaching.check_costs([((3, 0), 0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86),
                          ((3, 1), 10, 50, 60), ((2, 2), 24.142, 36.056, 60.198)])
    _both(lambda m: teaching.check_costs([RIGHT[0], RIGHT[2], RIGHT[1], RIGHT[3]], mode=m),
          r"pick 2: you picked \(3, 1\), but Step 7 picks \(2, 1\): its F = 58\.86 is the smallest",
          "pick-order", secret=("(2, 1)", "58.86"))
    bad = [RIGHT[0], ((2, 1), 14.14, 4.47, 18.61), *RIGHT[2:]]
    _both(lambda m: teaching.check_costs(bad, mode=m),
          r"pick 2, node \(2, 1\): your H = 4\.47, but H = 44\.72 .* units", "units-x10", secret=("44.72",))
    bad = [RIGHT[0], ((2, 1), 10.0, 44.72, 54.72), *RIGHT[2:]]
    _fails(lambda: teaching.check_costs(bad), r"your G = 10\.0, but G = 14\.14 \(G of its parent \(3, 0\)",
           "g-value")
    _fails(lambda: teaching.check_costs([*RIGHT[:3], ((2, 2), 24.14, 36.06, 70.0)]),
           r"pick 4, node \(2, 2\): your F = 70\.0 is not G \+ H", "f-value")
    _fails(lambda: teaching.check_costs([((0, 3), 0.0, 58.31, 58.31), *RIGHT[1:]], mode="summative"),
           r"\(x, y\)", "xy-for-rowcol")
    _fails(lambda: teaching.check_costs([]), r"you gave 0 picks; give the first 4", "incomplete")
    _fails(lambda: teaching.check_costs(RIGHT[:1], mode="shape"), "1 pick;", "incomplete")
    _fails(lambda: teaching.check_costs([((9, 9), 0, 0, 0)] * 4), r"pick 1: you picked \(9, 9\)", "pick-order")
    teaching.check_costs([((9, 9), 0, 0, 0)] * 4, mode="shape")     # the shape test says nothing of values


def test_check_costs_ignores_a_rebound_grid():
    # the locked test cell calls check_costs(picks): its own map, whatever the notebook's `grid` is
    teaching.check_costs(RIGHT)
    _fails(lambda: teaching.check_costs(RIGHT, sn.Grid.from_codes([[-1, 0, -2]])), "pick 1")


# ------------------------------------------------------------------ lab 2
def test_check_heuristic():
    own = {"zero": lambda c, g: 0.0,
           "manhattan": lambda c, g: 10.0 * (abs(c[0] - g[0]) + abs(c[1] - g[1])),
           "euclidean": lambda c, g: 10 * math.dist(c, g),
           "octile": lambda c, g: 10 * max(abs(c[0] - g[0]), abs(c[1] - g[1]))
           + 10 * (math.sqrt(2) - 1) * min(abs(c[0] - g[0]), abs(c[1] - g[1]))}
    for name, h in own.items():
        teaching.check_heuristic(h, name)
        teaching.check_heuristic(h, name, mode="summative", seed=4)
    _fails(lambda: teaching.check_heuristic(own["manhattan"], "euclidean"),
           r"^your H overestimates at \(5, 5\): 100\.0 > true remaining cost 70\.7 — an "
           r"inadmissible heuristic; the euclidean H is 10 x sqrt", "inadmissible")
    no_minus_one = lambda c, g: 10 * max(abs(c[0] - g[0]), abs(c[1] - g[1])) + 10 * math.sqrt(2) * min(  # noqa: E731
        abs(c[0] - g[0]), abs(c[1] - g[1]))
    _fails(lambda: teaching.check_heuristic(no_minus_one, "octile", mode="summative", seed=4),
           "octile without the -1", "heuristic-formula")
    _both(lambda m: teaching.check_heuristic(lambda c, g: math.dist(c, g), "euclidean", mode=m, seed=4),
          r"is 5\.0, expected 50\.000 .*units", "units-x10")
    _fails(lambda: teaching.check_heuristic(lambda c, g: 30.0, "manhattan"), r"is 30\.0, expected 70\.000")
    _fails(lambda: teaching.check_heuristic(lambda c, g: "far", "zero"), r"gave 'far', not a number")
    with pytest.raises(NotImplementedError):
        teaching.check_heuristic(stub, "euclidean")
    with pytest.raises(InvalidOptionError, match="heuristic"):
        teaching.check_heuristic(own["manhattan"], "chebyshev")


RIGHT_ADMISSIBLE = {"zero": True, "manhattan": False, "euclidean": True, "octile": True}


def test_check_admissible_and_admissibility():
    teaching.check_admissible(teaching.reference_heuristic("euclidean"))
    _fails(lambda: teaching.check_admissible(lambda c, g: 1.5 * 10 * math.dist(c, g)),
           r"^your H overestimates at \(5, 5\): 106\.1 > true remaining cost 70\.7", "inadmissible")
    grid = teaching.lab_grid(teaching.LAB_HEURISTIC_MAP)
    assert teaching.admissibility(teaching.reference_heuristic("octile"), grid, (10, 5))["admissible"]
    report = teaching.admissibility(teaching.reference_heuristic("manhattan"), grid, (10, 5))
    assert not report["admissible"] and report["h"] > report["true"]
    right = RIGHT_ADMISSIBLE
    teaching.check_admissibility(right)
    teaching.check_admissibility({"zero": 1, "manhattan": 0, "euclidean": np.True_, "octile": 1.0})
    _both(lambda m: teaching.check_admissibility({**right, "manhattan": True}, mode=m),
          r"you marked 'manhattan' admissible, but on an 8-connected grid it overestimates at "
          r"\(5, 5\): 100\.0 > true remaining cost 70\.7", "admissibility", secret=("70.7",))
    _fails(lambda: teaching.check_admissibility({**right, "octile": False}),
           r"you marked 'octile' inadmissible, but it never overestimates: it is the exact cost")
    _fails(lambda: teaching.check_admissibility({"zero": True}), r"no answer for 'manhattan'", "incomplete")
    _fails(lambda: teaching.check_admissibility({"zero": True}, mode="shape"), "no answer", "incomplete")
    _fails(lambda: teaching.check_admissibility({**right, "zero": "yes"}), r"give True or False", "wrong-type")
    _fails(lambda: teaching.check_admissibility({**right, "zero": 2}), r"give True or False", "wrong-type")


def test_check_extra_cost_points_at_the_root_cause():
    teaching.check_extra_cost(17.57)
    teaching.check_extra_cost(17.573593, mode="summative")
    _both(lambda m: teaching.check_extra_cost(1.757, mode=m), "units", "units-x10", secret=("17.57",))
    _fails(lambda: teaching.check_extra_cost(-17.57), "wrong way round", "extra-cost")
    # a wrong h_manhattan (the zero H) makes the Manhattan path optimal: the extra cost 0 comes from it
    zero = lambda c, g: 0.0  # noqa: E731
    euclid = lambda c, g: 10 * math.dist(c, g)  # noqa: E731
    _both(lambda m: teaching.check_extra_cost(0.0, h_manhattan=zero, h_euclidean=euclid, mode=m),
          r"comes from your h_manhattan, which is wrong \(Exercise 1\)", "inherited")
    _fails(lambda: teaching.check_extra_cost(None), "forget", "no-return")


def test_compare_heuristics_shows_the_longer_path():
    t = teaching.compare_heuristics({"zero": "zero", "euclidean": "euclidean", "manhattan": "manhattan"})
    assert t["optimal"].to_dict() == {"zero": True, "euclidean": True, "manhattan": False}
    assert t.loc["manhattan", "cost"] > t.loc["euclidean", "cost"] + 10
    assert t.loc["zero", "expanded"] > t.loc["euclidean", "expanded"] > t.loc["manhattan", "expanded"]


# ------------------------------------------------------------------ lab 3
def own_rings(codes, k):
    obstacle = np.asarray(codes) == 1
    rows, cols = obstacle.shape
    near = np.zeros_like(obstacle)
    for dr in range(-k, k + 1):
        for dc in range(-k, k + 1):
            near[max(dr, 0):rows + min(dr, 0), max(dc, 0):cols + min(dc, 0)] |= \
                obstacle[max(-dr, 0):rows + min(-dr, 0), max(-dc, 0):cols + min(-dc, 0)]
    out = np.array(codes, copy=True)
    out[near & (out == 0)] = 2
    return out


def test_check_inflation():
    teaching.check_inflation(own_rings)
    teaching.check_inflation(own_rings, mode="summative", seed=9)
    err = _fails(lambda: teaching.check_inflation(lambda codes, k: codes.copy()),
                 r"with k = 1 on this map .*\n.*cell \(1, 2\) should be virtual \(2\): it is 1 cell "
                 r"\(Chebyshev\) from the obstacle at \(2, 3\), but your result has 0", "off-by-one-rings")
    assert ". . X . . . . ." in str(err)     # the map is shown, not named
    _both(lambda m: teaching.check_inflation(lambda codes, k: own_rings(codes, k + 1), mode=m, seed=9),
          r"with k = 0 on this map .* should stay free \(0\): its nearest obstacle, at \(\d, \d\), is 1 cell away",
          "off-by-one-rings")

    def diamond(codes, k):
        from scipy import ndimage
        d = ndimage.distance_transform_cdt(codes != 1, metric="taxicab")
        out = codes.copy()
        out[(d <= k) & (codes == 0)] = 2
        return out

    _both(lambda m: teaching.check_inflation(diamond, mode=m, seed=9), "diamond", "diamond")

    def rolled(codes, k):
        obstacle = codes == 1
        near = np.zeros_like(obstacle)
        for dr in range(-k, k + 1):
            for dc in range(-k, k + 1):
                near |= np.roll(obstacle, (dr, dc), axis=(0, 1))
        out = codes.copy()
        out[near & (codes == 0)] = 2
        return out

    _both(lambda m: teaching.check_inflation(rolled, mode=m, seed=9), "np.roll wraps around", "wrap-around")

    def overwrites(codes, k):
        out = own_rings(codes, k)
        out[out == 1] = 2 if k else 1
        return out

    _fails(lambda: teaching.check_inflation(overwrites), r"is a real obstacle \(1\) but your result has 2",
           "obstacle-overwritten")

    def in_place(codes, k):
        codes[:] = own_rings(codes, k)
        return codes

    _fails(lambda: teaching.check_inflation(in_place), r"changed the array it was given", "mutates-input")
    _fails(lambda: teaching.check_inflation(lambda codes, k: codes[1:]), r"shape", "wrong-type")
    _fails(lambda: teaching.check_inflation(lambda codes, k: None), r"forget the `return`", "no-return")
    teaching.check_inflation(lambda codes, k: codes.copy(), mode="shape")
    with pytest.raises(NotImplementedError):
        teaching.check_inflation(stub)
    with pytest.raises(InvalidOptionError):
        teaching.check_inflation(own_rings, layers=(-1,))


def test_check_max_layers():
    teaching.check_max_layers(3)
    teaching.check_max_layers(3.0, mode="summative")
    teaching.check_max_layers(np.int64(3))
    _both(lambda m: teaching.check_max_layers(4, mode=m), r"with k = 4 rings there is no path from \(40, 5\)",
          "max-layers-high")
    _both(lambda m: teaching.check_max_layers(2, mode=m), r"with 3 rings there is still a path", "max-layers-low",
          secret=("3 rings",))
    _fails(lambda: teaching.check_max_layers(1), r"with 2 rings there is still")
    _fails(lambda: teaching.check_max_layers(None), "whole number", "not-a-number")
    _fails(lambda: teaching.check_max_layers(2.5), "whole number", "not-a-number")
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
    teaching.check_corner_rule(_rule, mode="summative", seed=2)
    teaching.check_corner_rule(lambda b, c, m: int(_rule(b, c, m)))       # 1/0 count as True/False

    def literal(blocked, cell, move):          # the paper's literal rule: corners may be cut
        r, c = cell[0] + move[0], cell[1] + move[1]
        inside = 0 <= r < blocked.shape[0] and 0 <= c < blocked.shape[1]
        return bool(inside and not blocked[r, c])

    e = _fails(lambda: teaching.check_corner_rule(literal),
               r"from \(1, 1\) the step \(-1, 1\) to \(0, 2\) passes the corner of the obstacle at "
               r"\(0, 1\): with corner_cutting=False it is refused .*, but your function allowed it", "corner-literal")
    assert ". # *\n    . S ." in str(e)
    _fails(lambda: teaching.check_corner_rule(literal, mode="summative", seed=2), "literal rule", "corner-literal")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: True), r"ends on an obstacle, but your "
           r"function allowed it", "on-obstacle")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: False), r"is free .* but your function "
           r"refused it", "corner-too-strict")

    def no_bounds(blocked, cell, move):
        r, c = (cell[0] + move[0]) % blocked.shape[0], (cell[1] + move[1]) % blocked.shape[1]
        return _rule(blocked, cell, move) if 1 <= cell[0] else not blocked[r, c]

    _both(lambda m: teaching.check_corner_rule(no_bounds, mode=m, seed=2), r"leaves the map", "off-map")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: "yes"), r"give True or False", "wrong-type")
    _fails(lambda: teaching.check_corner_rule(lambda b, c, m: 2, mode="shape"), r"give True or False")
    with pytest.raises(NotImplementedError):
        teaching.check_corner_rule(stub)


def test_check_tradeoff_is_complete_and_names_the_cause():
    t = teaching.tradeoff_table()
    assert list(t.columns) == ["found", "length", "clearance", "body_gap"]
    assert (t["body_gap"] == t["clearance"] - 0.5).all() and t["length"].is_monotonic_increasing
    right = {k: tuple(float(v) for v in t.loc[k, ["length", "clearance", "body_gap"]]) for k in t.index}
    teaching.check_tradeoff(right)
    teaching.check_tradeoff(right, mode="summative", seed=1)
    # an answer for k = 3 alone is incomplete (the issue's {3: (81.18, 4.0, 3.5)})
    for mode in ("formative", "shape", "summative"):
        _fails(lambda m=mode: teaching.check_tradeoff({3: (81.18, 4.0, 3.5)}, mode=m), r"no numbers for k = 0, 1, 2",
               "incomplete")
    swapped = {k: (v[0], v[1], v[1]) for k, v in right.items()}
    _both(lambda m: teaching.check_tradeoff(swapped, mode=m),
          r"k = 0: your body_gap is 1\.0 cells, but a disc robot following the path with 0 rings "
          r"has a gap of 0\.50 cells", "clearance-for-gap", secret=("0.50",))
    metres = {k: (v[0] * 0.1, v[1], v[2]) for k, v in right.items()}
    _fails(lambda: teaching.check_tradeoff(metres), r"k = 0: your length is 4\.23\d* cells, .* metres for cells",
           "metres-for-cells")
    one = {**right, 1: (44.8, 2.0, 1.5), 2: (1.0, 1.0, 1.0)}
    _fails(lambda: teaching.check_tradeoff(one), r"k = 2: your length is 1\.0 cells, but the A\* path with 2 rings",
           "length")
    _fails(lambda: teaching.check_tradeoff([]), "give a dict", "wrong-type")
    _fails(lambda: teaching.check_tradeoff({**right, 0: (1.0, 2.0)}), r"give \(length, clearance, body_gap\)")
    teaching.check_tradeoff(dict.fromkeys(range(4), (1, 1, 1)), mode="shape")


def test_check_robot_radius():
    teaching.check_robot_radius(0.15)
    teaching.check_robot_radius(0.151, mode="summative")
    _both(lambda m: teaching.check_robot_radius(0.3, mode=m), "diameter", "diameter-for-radius",
          secret=("0.15",))
    _fails(lambda: teaching.check_robot_radius(1.5), "cells given for metres", "metres-for-cells")
    _fails(lambda: teaching.check_robot_radius(0.2), "clearance", "clearance-for-gap")
    _fails(lambda: teaching.check_robot_radius("0.15"), "not a number", "not-a-number")


def test_check_value():
    teaching.check_value("r", 0.151, 0.15, tol=0.005)
    _fails(lambda: teaching.check_value("the radius", 1.5, 0.15, unit=" m"),
           r"the radius: you have 1\.5 m, the library measures 0\.15 m")
    _fails(lambda: teaching.check_value("the radius", None, 0.15), r"None")


def test_grammar():
    codes = np.zeros((7, 9), int)
    codes[3, 4], codes[3, 0], codes[3, 8] = 1, -1, -2
    _fails(lambda: teaching.check_max_layers(0, sn.Grid.from_codes(codes)), r"with 1 ring there is still a path")
    err = _fails(lambda: teaching.check_inflation(lambda codes, k: own_rings(codes, k + 1)), "is 1 cell away")
    assert "1 cells" not in str(err) and "1 rings" not in str(err)


# ------------------------------------------------------------------ lab 5
def own_disc(codes, r):
    codes = np.asarray(codes)
    out = codes.copy()
    rows, cols = np.indices(codes.shape)
    for a, b in np.argwhere(codes == 1):
        gap = np.hypot(np.maximum(np.abs(rows - a) - 0.5, 0.0), np.maximum(np.abs(cols - b) - 0.5, 0.0))
        out[(gap <= r) & (codes == 0)] = 2
    return out


def test_check_disc_cspace():
    teaching.check_disc_cspace(own_disc)
    teaching.check_disc_cspace(own_disc, mode="summative", seed=4)

    def centres(codes, r):
        out = codes.copy()
        rows, cols = np.indices(codes.shape)
        for a, b in np.argwhere(codes == 1):
            out[(np.hypot(rows - a, cols - b) <= r) & (codes == 0)] = 2
        return out

    _both(lambda m: teaching.check_disc_cspace(centres, mode=m, seed=4), "obstacle centres", "disc-centre-distance")

    def strict(codes, r):
        out = codes.copy()
        rows, cols = np.indices(codes.shape)
        for a, b in np.argwhere(codes == 1):
            gap = np.hypot(np.maximum(np.abs(rows - a) - 0.5, 0), np.maximum(np.abs(cols - b) - 0.5, 0))
            out[(gap < r) & (codes == 0)] = 2
        return out

    _fails(lambda: teaching.check_disc_cspace(strict), "touching counts", "disc-contact")
    _fails(lambda: teaching.check_disc_cspace(lambda codes, r: sn.inflate(sn.Grid(codes == 1),
                                                                          robot_radius_cells=r).codes()),
           "delegation", "delegation")
    with pytest.raises(NotImplementedError):
        teaching.check_disc_cspace(stub)


def test_lab5_answers():
    right = {0.05: 1, 0.1: 1, 0.15: 2, 0.2: 2, 0.25: 3}
    teaching.check_safe_k(right)
    teaching.check_safe_k({r: float(k) for r, k in right.items()}, mode="summative")
    _both(lambda m: teaching.check_safe_k({**right, 0.25: 2}, mode=m), "half cell", "safe-k", secret=("3",))
    _fails(lambda: teaching.check_safe_k({**right, 0.1: 2}), "fewer suffice", "safe-k")
    _fails(lambda: teaching.check_safe_k({0.25: 3}, mode="shape"), "no k for the radii", "incomplete")
    t = teaching.ring_disc_table(radii_m=(0.25,))
    assert t.loc[0.25, "rings"] > t.loc[0.25, "disc"] and t.loc[0.25, "euclidean_collides"]
    teaching.check_disc_lengths({"rings": t.loc[0.25, "rings"], "disc": t.loc[0.25, "disc"]})
    _both(lambda m: teaching.check_disc_lengths({"rings": t.loc[0.25, "rings"], "disc": t.loc[0.25, "euclidean"]},
                                                mode=m), "Euclidean disc between cell centres", "cost-of-rings")
    _fails(lambda: teaching.check_disc_lengths({"disc": 1.0}), "no length for 'rings'", "incomplete")
    teaching.check_wasted_cells(int(t.loc[0.25, "wasted"]))
    _both(lambda m: teaching.check_wasted_cells(1, mode=m), "1 cell,|1 cell is", "wasteful-cells",
          secret=(str(int(t.loc[0.25, "wasted"])),))


# ------------------------------------------------------------------ the modes and the class summary
def _lab(cells):
    return {"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}


def test_lab_version_makes_the_summative_cells():
    test = {"cell_type": "code", "id": "t", "outputs": [], "metadata": {"nbgrader": {"grade": True, "points": 1}},
            "source": "teaching.check_costs(picks)\nteaching.check_path_cost(path_cost, step_cost=step_cost)"}
    shows = {"cell_type": "code", "id": "r", "outputs": [], "metadata": {"safenav": {"reveals": True}},
             "source": "sn.teaching.paper_astar(grid).table()"}
    nb = _lab([{"cell_type": "markdown", "id": "m", "metadata": {}, "source": "# Lab"}, test, shows])
    assert teaching.lab_version(nb, "formative") == nb
    out = teaching.lab_version(nb, "summative", seed=42)
    assert [c["id"] for c in out["cells"]] == ["m", "safenav-summative-note", "t"]
    assert out["cells"][2]["source"] == (
        'teaching.check_costs(picks, mode="shape")\n'
        'teaching.check_path_cost(path_cost, step_cost=step_cost, mode="shape")\n'
        "### BEGIN HIDDEN TESTS\n"
        'teaching.check_costs(picks, mode="summative", seed=42)\n'
        'teaching.check_path_cost(path_cost, step_cost=step_cost, mode="summative", seed=42)\n'
        "### END HIDDEN TESTS")
    with pytest.raises(TypeError):
        teaching.lab_version(nb, "summative")
    with pytest.raises(InvalidOptionError):
        teaching.lab_version(nb, "exam", seed=1)
    bad = _lab([{**test, "source": "x = 1"}])
    with pytest.raises(InvalidOptionError, match=r"only teaching\.check_"):
        teaching.lab_version(bad, "summative", seed=1)


def test_feedback_codes_counts_the_class(tmp_path):
    for student, evalue in (("ann", "no [diagonal-cost]"), ("bob", "no [diagonal-cost]"), ("cy", "no [units-x10]")):
        nb = nbformat.v4.new_notebook()
        cell = nbformat.v4.new_code_cell("teaching.check_step_cost(step_cost)")
        cell.metadata["nbgrader"] = {"grade": True, "grade_id": "test_step_cost", "points": 1}
        cell.outputs = [nbformat.v4.new_output("error", ename="FeedbackError", evalue=evalue, traceback=[])]
        nb.cells = [cell]
        folder = tmp_path / student / "labs"
        folder.mkdir(parents=True)
        nbformat.write(nb, folder / "01_cost_model.ipynb")
    t = teaching.feedback_codes(tmp_path).reset_index()
    assert t[["code", "students"]].values.tolist() == [["diagonal-cost", 2], ["units-x10", 1]]
    assert t.loc[0, "meaning"] == teaching.MISCONCEPTIONS["diagonal-cost"]
    assert json.loads((tmp_path / "ann/labs/01_cost_model.ipynb").read_text())["cells"]


def test_lab_grid():
    g = teaching.lab_grid(teaching.LAB_COSTS_MAP)
    assert g.shape == (4, 6) and g.start == (3, 0) and g.goal == (0, 5) and g.occupied.sum() == 4
    with pytest.raises(TypeError):
        teaching.lab_grid("S.G")                          # one str is not rows (it was a column)
    for bad in (["S.G", ".."], [], ["S.x"]):
        with pytest.raises(sn.InvalidGridError):
            teaching.lab_grid(bad)


def test_the_instructors_options_are_errors_not_feedback(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    octile = teaching.reference_heuristic("octile")
    with pytest.raises(TypeError):
        teaching.check_step_cost(octile, mode="shape", seed="x")
    with pytest.raises(InvalidOptionError):
        teaching.check_costs([], tol=float("nan"))
    with pytest.raises(TypeError):
        teaching.compare_heuristics({"mine": 3})
    with pytest.raises(TypeError):
        teaching.check_value(3, 1.0, 1.0)
    walled = sn.Grid.from_codes([[-1, 1, -2]])
    with pytest.raises(sn.InvalidQueryError, match="even without rings"):   # no path at all: not the student's
        teaching.check_max_layers(0, walled)
    with pytest.raises(sn.InvalidQueryError):
        teaching.admissibility(octile, sn.Grid.from_codes([[0, 1]]), (0, 1))
    nb = {"cells": [{"cell_type": "code", "source": "teaching.check_x(", "outputs": [],
                     "metadata": {"nbgrader": {"grade": True}}}]}
    with pytest.raises(InvalidOptionError, match="not valid Python"):
        teaching.lab_version(nb, "summative", seed=1)
    with pytest.raises(InvalidOptionError):
        teaching.lab_version(nb, "summative", seed=-1)
    with pytest.raises(InvalidOptionError):
        teaching.lab_version({}, "formative")
    (tmp_path / "not.ipynb").write_text("no json")
    with pytest.raises(InvalidOptionError, match="not a notebook"):
        teaching.feedback_codes(tmp_path / "not.ipynb")
    with pytest.raises(TypeError):
        teaching.autograde_class(tmp_path, "labs", "ann")
    with pytest.raises(TypeError):
        teaching.autograde_class(tmp_path, 3, ["ann"])
    for kwargs in ({"course_dir": tmp_path / "none"}, {"students": ["ann", "ann"]}, {"assignment": "../x"},
                   {"timeout_s": 0}):
        with pytest.raises(InvalidOptionError):
            teaching.autograde_class(**{"course_dir": tmp_path, "assignment": "labs", "students": ["ann"], **kwargs})
    for kwargs in ({"mode": "exam"}, {"mode": "summative"}, {"mode": "formative", "assignment": ""},
                   {"mode": "formative", "course_dir": tmp_path / "a" / "b"}):
        with pytest.raises((TypeError, InvalidOptionError)):
            teaching.write_sources(tmp_path, **{"course_dir": tmp_path / "course", **kwargs})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["not.ipynb"]     # nothing written


def test_moved_checks_warn():
    from safenav.teaching import checks

    with pytest.warns(FutureWarning, match=r"safenav\.teaching\.checks\.check_inflation is deprecated .* 0\.4\.0; use "
                      r"safenav\.teaching\.check_inflation"):
        assert checks.check_inflation is teaching.check_inflation
    with pytest.raises(AttributeError):
        checks.no_such_check  # noqa: B018
