"""Result objects compare by value: two independently computed results are ==."""

import numpy as np
import pytest

import safenav as sn
from safenav.paper import paper_grid


def _twice(compute):
    return compute(), compute()


def test_plans_compare_and_hash_by_value():
    a, b = _twice(lambda: sn.astar(sn.inflate(paper_grid(), layers=1)))
    assert a is not b and a.path is not b.path
    assert a == b and not (a != b) and hash(a) == hash(b) and len({a, b}) == 1
    assert a != sn.astar(paper_grid())                               # another path
    jps = sn.shortest_path(sn.inflate(paper_grid(), layers=1), method="jps")
    assert jps.length == pytest.approx(a.length) and jps != a       # same length, another method
    assert (a == "a plan") is False
    none1, none2 = _twice(lambda: sn.astar(sn.Grid.from_codes([[-1, 1, -2]])))
    assert not none1.found and none1 == none2 and hash(none1) == hash(none2)


def test_plan_path_dtype_does_not_change_equality():
    a = sn.astar(sn.Grid.from_codes([[-1, 0, -2]]))
    b = sn.Plan(**{f: getattr(a, f) for f in a.__dataclass_fields__} | {"path": a.path.astype(np.int32)})
    assert a == b and hash(a) == hash(b)


def test_clearances_compare_and_hash_by_value():
    g = paper_grid()
    plan = sn.astar(sn.inflate(g, layers=1))
    c1, c2 = _twice(lambda: sn.clearance(g, plan))
    assert c1 == c2 and hash(c1) == hash(c2)
    assert c1 != sn.clearance(g, sn.astar(g))
    assert c1 != sn.safety.Clearance(c1.values, resolution=c1.resolution * 2)


def test_paper_results_compare_by_value_and_say_why_they_do_not_hash():
    p1, p2 = _twice(lambda: sn.teaching.paper_astar(sn.inflate(paper_grid(), layers=1)))
    assert p1 == p2
    assert p1 != sn.teaching.paper_astar(paper_grid())
    with pytest.raises(TypeError, match="trace"):
        hash(p1)
