"""The batched Monte Carlo kernel gives, bit for bit, what the per-path robot functions give."""

import numpy as np
import pytest

import safenav as sn
from safenav.safety._geometry import noisy_polyline_clearances, pairwise_sum, polyline_body_clearance
from safenav.safety.montecarlo import normals_needed, path_statistics
from safenav.safety.robot import CONTACT_TOL


def test_pairwise_sum_is_numpys_summation():
    rng = np.random.default_rng(3)
    for n in [*list(range(0, 300)), 511, 1000, 4097]:
        a = rng.standard_normal(n) * 10 ** rng.uniform(-3, 3, n)
        assert pairwise_sum(a) == np.add.reduce(a), n  # exactly, not approximately
        if n:
            assert pairwise_sum(a) / n == a.mean(), n


def test_one_draw_equals_one_draw_per_path():
    """What the study relies on: one standard_normal(total) is the per-path blocks in order."""
    sizes = np.random.default_rng(0).integers(0, 60, size=40)
    a = np.random.default_rng(7)
    b = np.random.default_rng(7)
    blocks = np.concatenate([a.standard_normal((32, int(m))).ravel() for m in sizes])
    assert np.array_equal(blocks, b.standard_normal(int(32 * sizes.sum())))
    assert a.standard_normal() == b.standard_normal()  # and the generators stay in step


def _per_path(occ, dist, path, z, sigmas, limits, n_samples):
    """The study's former per-path computation (robot's functions one path at a time)."""
    dv = dist[path[:, 0], path[:, 1]]
    body = polyline_body_clearance(occ, path, dv)
    noisy = [s for s in sigmas if s > 0]
    pc = np.empty((len(sigmas), len(limits)))
    if noisy:
        offsets = (np.asarray(noisy)[:, None, None] * z[None]).reshape(len(noisy) * n_samples, -1)
        c = noisy_polyline_clearances(occ, path, offsets, float(limits.max()) + CONTACT_TOL,
                                      float(limits.min())).reshape(len(noisy), n_samples)
        hit = (c[:, :, None] <= limits[None, None, :]).mean(axis=1)
    j = 0
    for i, s in enumerate(sigmas):
        if s == 0:
            pc[i] = body <= limits
        else:
            pc[i] = hit[j]
            j += 1
    return float(dv.min()), float(dv.mean()), body, pc.ravel()


@pytest.mark.parametrize("seed", range(6))
def test_path_statistics_equals_the_per_path_functions(seed):
    grid = sn.random_map((30, 30), density=0.25, seed=seed)
    dist = sn.obstacle_distance(grid, metric="euclidean")
    paths = []
    for s, t in sn.random_queries(grid, 4, min_distance_cells=8, seed=seed):
        for k in (0, 1, 2):
            plan = sn.astar(sn.inflate(grid, layers=k), s, t, on_virtual="escape")
            if plan.found:
                paths.append(plan.path)
    paths += [np.array([[1, 1]]), np.array([[1, 1], [1, 2]])]  # no vertex to move
    sigmas = (0.0, 0.05, 0.3, 0.8)
    limits = np.array([0.3, 0.5, 1.0, 2.0]) + CONTACT_TOL
    ns = 16
    need = normals_needed([len(p) for p in paths], sigmas_cells=sigmas, n_radii=len(limits), n_samples=ns)
    z = np.random.default_rng(seed).standard_normal(need)
    st = path_statistics(grid.occupied, dist, paths, z, sigmas_cells=sigmas, limits=limits, n_samples=ns,
                         contact_tol=CONTACT_TOL)
    rng = np.random.default_rng(seed)
    for i, path in enumerate(paths):
        zi = rng.standard_normal((ns, max(len(path) - 2, 0)))
        mn, mean, body, pc = _per_path(grid.occupied, dist, path, zi, sigmas, limits, ns)
        assert (st.min_clearance[i], st.mean_clearance[i], st.body[i]) == (mn, mean, body)
        assert np.array_equal(st.collided[i], pc)
    assert 0 < st.collided[:, 4:].mean() < 1  # the noise makes a difference somewhere


def test_path_statistics_edge_cases():
    occ = np.zeros((4, 4), bool)
    occ[3] = True
    dist = sn.obstacle_distance(sn.Grid(occ.astype(int)), metric="euclidean")
    path = np.array([[0, 0], [0, 1], [0, 2], [0, 3]])
    st = path_statistics(occ, dist, [], np.zeros(0), sigmas_cells=[0.0, 0.1], limits=[1.0], n_samples=4)
    assert st.body.shape == (0,) and st.collided.shape == (0, 2)
    st = path_statistics(occ, dist, [path], np.zeros(0), sigmas_cells=[0.2], limits=[], n_samples=4)
    assert st.body.tolist() == [2.5] and st.collided.shape == (1, 0)  # no radius: no draw needed
    with pytest.raises(ValueError, match="needs 8 normals"):
        path_statistics(occ, dist, [path], np.zeros(3), sigmas_cells=[0.2], limits=[1.0], n_samples=4)


@pytest.mark.parametrize("seed", range(4))
def test_noisy_copies_equal_a_scan_of_every_square(seed):
    """The segment and square skips of the Monte Carlo kernel change no value (compared exactly)."""
    from safenav.safety._geometry import noisy_sorted_clearances, polyline_clearance, segment_clearances, unit_normals

    grid = sn.random_map((30, 30), density=0.3, seed=seed)
    rng = np.random.default_rng(seed)
    for s, t in sn.random_queries(grid, 3, min_distance_cells=8, seed=seed):
        for k in (0, 1):
            plan = sn.astar(sn.inflate(grid, layers=k), s, t, on_virtual="escape")
            if not plan.found or len(plan.path) < 3:
                continue
            xs, ys = plan.path[:, 0].astype(float), plan.path[:, 1].astype(float)
            offsets = rng.standard_normal((40, len(xs) - 2)) * rng.choice([0.05, 0.3, 1.0])
            for reach, stop in ((2.5, 0.0), (1.7, 0.4)):
                seg = segment_clearances(xs, ys, grid.occupied, reach + np.abs(offsets).max())
                fast = noisy_sorted_clearances(xs, ys, seg, np.argsort(seg, kind="stable"), offsets,
                                               grid.occupied, reach, stop)
                nx, ny = unit_normals(xs, ys)
                for j in range(len(offsets)):
                    qx, qy = xs.copy(), ys.copy()
                    qx[1:-1] += offsets[j] * nx[1:-1]
                    qy[1:-1] += offsets[j] * ny[1:-1]
                    slow = polyline_clearance(qx, qy, grid.occupied, reach, 0.0)
                    if slow >= stop:
                        assert fast[j] == slow          # exact in [stop, reach]
                    else:
                        assert fast[j] < stop           # below stop: some value below stop


def test_stable_argsort_is_numpys_stable_order():
    from safenav.safety._geometry import stable_argsort

    rng = np.random.default_rng(5)
    for n in [*list(range(0, 70)), 127, 128, 129, 1000]:
        for v in (rng.random(n), rng.integers(0, 4, n).astype(float)):  # many ties in the second
            assert np.array_equal(stable_argsort(v), np.argsort(v, kind="stable")), n
