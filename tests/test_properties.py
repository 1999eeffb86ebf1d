"""Property tests (hypothesis) of the search and the inflation."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import safenav as sn
from conftest import assert_valid_path

SQ2 = np.sqrt(2.0)


@st.composite
def queries(draw, max_side=16):
    rows = draw(st.integers(1, max_side))
    cols = draw(st.integers(1, max_side))
    occ = draw(arrays(bool, (rows, cols), elements=st.sampled_from([False, False, True])))
    free = np.argwhere(~occ)
    if len(free) == 0:
        occ[0, 0] = False
        free = np.argwhere(~occ)
    i = draw(st.integers(0, len(free) - 1))
    j = draw(st.integers(0, len(free) - 1))
    return occ, tuple(int(x) for x in free[i]), tuple(int(x) for x in free[j])


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(queries(), st.booleans(), st.sampled_from(["auto", "astar"]))
def test_paths_are_valid(q, corner_cutting, method):
    occ, s, t = q
    g = sn.Grid(occ)
    plan = sn.shortest_path(g, s, t, corner_cutting=corner_cutting,
                    method="astar" if corner_cutting else method)
    assert_valid_path(g, plan, corner_cutting=corner_cutting)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(queries(max_side=20), st.integers(1, 3))
def test_rings_keep_distance_and_never_shorten(q, kmax):
    occ, s, t = q
    g = sn.Grid(occ)
    pts = np.argwhere(occ)
    last = 0.0
    for k in range(0, kmax + 1):
        safe = sn.inflate(g, layers=k)
        if safe.virtual[s] or safe.virtual[t]:
            break
        plan = sn.astar(safe, s, t)
        assert_valid_path(safe, plan)
        if not plan.found:
            # once the passage closes it stays closed
            for k2 in range(k + 1, kmax + 1):
                more = sn.inflate(g, layers=k2)
                if not (more.virtual[s] or more.virtual[t]):
                    assert not sn.astar(more, s, t).found
            break
        if len(pts) and k > 0:
            d = np.sqrt(((plan.path[:, None, :] - pts[None, :, :]) ** 2).sum(-1)).min()
            assert d >= k + 1 - 1e-12
        assert plan.length >= last - 1e-9
        last = plan.length


@settings(max_examples=100, deadline=None)
@given(queries(max_side=12))
def test_escape_paths_use_virtual_cells_only_at_the_ends(q):
    occ, s, t = q
    g = sn.inflate(sn.Grid(occ), layers=1)
    plan = sn.astar(g, s, t, on_virtual="escape")
    if not plan.found:
        return
    inside = g.virtual[plan.path[:, 0], plan.path[:, 1]]
    # the virtual cells on the path form a prefix and/or a suffix
    n = len(inside)
    i = 0
    while i < n and inside[i]:
        i += 1
    j = n
    while j > i and inside[j - 1]:
        j -= 1
    assert not inside[i:j].any()
    assert not g.occupied[plan.path[:, 0], plan.path[:, 1]].any()


@settings(max_examples=150, deadline=None)
@given(queries(max_side=14), st.integers(1, 3))
def test_escape_climbs_out_and_descends_in(q, k):
    """Virtual stretches move strictly away from obstacles after the start, towards them before the goal."""
    occ, s, t = q
    g = sn.inflate(sn.Grid(occ), layers=k)
    plan = sn.astar(g, s, t, on_virtual="escape")
    if not plan.found:
        return
    p = plan.path
    dist = sn.obstacle_distance(sn.Grid(occ))[p[:, 0], p[:, 1]]
    inside = g.virtual[p[:, 0], p[:, 1]]
    if inside.all():
        return  # start and goal in one zone: climb then descend, checked by the run test
    a = int(np.argmin(inside))  # first free cell
    b = len(inside) - int(np.argmin(inside[::-1]))  # one past the last free cell
    assert not inside[a:b].any()
    # the climb: after the first step strictly increasing distance
    assert (np.diff(dist[1:a]) > 0).all() if a > 2 else True
    # the descent: strictly decreasing until the step into the goal
    assert (np.diff(dist[b:len(p) - 1]) < 0).all() if len(p) - 1 - b > 1 else True
