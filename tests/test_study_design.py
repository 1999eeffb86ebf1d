"""The safety-method study: configuration, methods, noise, statistics on known cases, reproducibility."""

import itertools
import math

import numpy as np
import pandas as pd
import pytest

import safenav as sn
from safenav.study import compute, config, execute, methods, noise, outcomes
from safenav.study.config import MapFamily, StudyConfig

TINY = StudyConfig(families=(MapFamily("random", 24, 0.2), MapFamily("building", 24)), maps_per_family=2,
                   queries_per_map=2, n_samples=8, sigmas_cells=(0.0, 0.2), seed=3)


@pytest.fixture(scope="module")
def tiny():
    return execute.run_study(TINY, executor="serial")


# ------------------------------------------------------------- configuration
def test_config_validates_and_round_trips():
    c = StudyConfig(rings_layers=(2, 1, 2), sigmas_cells=(0.2, 0))
    assert c.rings_layers == (1, 2) and c.sigmas_cells == (0.0, 0.2)
    assert StudyConfig.from_dict(c.to_dict()) == c
    assert c.key("0.3.0") != c.replace(seed=1).key("0.3.0")
    with pytest.raises(AttributeError):
        c.seed = 2  # frozen
    for bad in (dict(maps_per_family=0), dict(regimes=("somewhere",)), dict(sigmas_cells=(-0.1,)),
                dict(families=()), dict(noise_models=("pink",)), dict(robot_radii_cells=())):
        with pytest.raises(sn.InvalidOptionError, match="StudyConfig"):
            StudyConfig(**bad)
    with pytest.raises(TypeError):
        StudyConfig(maps_per_family=2.5)
    with pytest.raises(sn.InvalidOptionError, match="unknown fields"):
        StudyConfig.from_dict({"n_maps": 3})
    with pytest.raises(sn.InvalidOptionError, match="kind"):
        MapFamily("cave", 50)
    assert isinstance(sn.InvalidOptionError("x"), ValueError)


# ------------------------------------------------------------- methods
def test_blocking_settings_are_sn_inflate_and_equal_the_definitions():
    from safenav.maps.inflation import obstacle_distance, obstacle_square_distance

    grid = sn.random_map((30, 30), density=0.25, seed=4)
    free = ~grid.occupied
    d_cheb = obstacle_distance(grid, metric="chebyshev")
    d_euc = obstacle_distance(grid, metric="euclidean")
    d_sq = obstacle_square_distance(grid)
    sets = {s.name: s for s in methods.settings(StudyConfig())[0]}
    for name, expected in (("rings_2", (d_cheb <= 2) & free), ("rings_cc_1", (d_cheb <= 1) & free),
                           ("disc_2.5", (d_euc <= 2.5) & free), ("nav2_r1_c1", (d_euc <= 1.0) & free),
                           ("cspace_r0.5_m0.5", (d_sq <= 1.0 + 1e-9) & free),
                           ("cspace_r1_m0", (d_sq <= 1.0 + 1e-9) & free)):
        g, _ = methods.planning_inputs(grid, sets[name], StudyConfig(), d_euc)
        assert np.array_equal(g.virtual, expected), name


def test_settings_blocking_identical_cells_are_merged_or_named():
    sets, merged = methods.settings(StudyConfig(disc_radii_cells=(1.0, 1.5, 2.0)))
    names = [s.name for s in sets]
    assert merged == {"disc_1.5": "rings_1"} and "disc_1.5" not in names and "disc_2" in names
    eq = methods.equivalences(StudyConfig())
    assert eq["rings_1"] == ["cspace_r0.5_m0.5", "cspace_r1_m0"] and eq["disc_1"] == ["cspace_r0.5_m0"]


def test_widest_shortest_path_is_shortest_and_widest():
    """Against an independent construction: the largest threshold c whose cells (clearance >= c) still
    hold a path of the shortest length."""
    for seed in range(6):
        grid = sn.random_map((22, 22), density=0.2, seed=seed)
        d = sn.obstacle_distance(grid)
        (s, t), = sn.random_queries(grid, 1, min_distance_cells=10, seed=seed)
        path, length, worst = methods.widest_shortest_path(grid, s, t, clearance=d)
        plan = sn.astar(grid, s, t)
        assert length == pytest.approx(plan.length, abs=1e-9)
        assert sn.path_length(path) == pytest.approx(length, abs=1e-9)
        assert all(max(abs(a - c), abs(b - e)) == 1 for (a, b), (c, e) in itertools.pairwise(path))
        assert worst >= d[tuple(plan.path.T)].min() - 1e-12
        best = -1.0
        for c in sorted(set(np.round(d[~grid.occupied], 9))):
            low = (d < c - 1e-9) & ~grid.occupied
            low[s] = low[t] = False
            if d[s] < c - 1e-9 or d[t] < c - 1e-9:
                break
            p = sn.astar(grid.replace(virtual=low), s, t)
            if p.found and abs(p.length - length) < 1e-9:
                best = c
        assert worst == pytest.approx(best, abs=1e-9), seed


def test_voronoi_field_is_zero_on_the_diagram_and_beyond_dmax():
    g = sn.Grid.from_codes([[1] + [0] * 11 + [1]] * 3)
    rho = methods.voronoi_field(g, alpha=1.0, dmax_cells=3.0)
    assert rho[1, 0] == 1.0 and rho[1, 6] == 0.0 and (rho[:, 4:9] == 0).all()
    assert (np.diff(rho[1, 1:4]) < 0).all()


# ------------------------------------------------------------- noise
def test_ar1_noise_keeps_the_spread_and_adds_correlation():
    path = np.array([[0, i] for i in range(402)])
    z = np.random.default_rng(1).standard_normal(400 * 50)
    e = noise.ar1_normals(z, [path], n_samples=50, length_cells=5.0).reshape(50, 400)
    assert e.std() == pytest.approx(1.0, abs=0.03)
    lag1 = np.mean([np.corrcoef(r[:-1], r[1:])[0, 1] for r in e])
    assert lag1 == pytest.approx(math.exp(-1 / 5), abs=0.03)
    assert noise.heading_noise_deg(0.2, "independent") > 3 * noise.heading_noise_deg(0.2, "ar1", length_cells=10)
    with pytest.raises(sn.InvalidOptionError):
        noise.heading_noise_deg(0.2, "ar1")


# ------------------------------------------------------------- statistics on known cases
def test_zero_events_get_an_exact_bound_and_clustering_a_design_effect():
    assert outcomes.clopper_pearson_lower(0, 100, 0.05) == pytest.approx(0.05 ** (1 / 100))
    assert outcomes.clopper_pearson_lower(3, 100, 0.05) < outcomes.clopper_pearson_lower(0, 100, 0.05)
    clusters = np.repeat(np.arange(40), 5)
    y = np.repeat(np.tile([0.0, 1.0], 20), 5)  # every map all-safe or all-unsafe
    assert outcomes.design_effect(y, clusters) == pytest.approx(5 * 40 / 39)
    rng = np.random.default_rng(0)
    assert outcomes.design_effect(rng.integers(0, 2, 2000).astype(float), np.repeat(np.arange(400), 5)) < 1.3
    assert math.isnan(outcomes.design_effect(np.ones(10), np.arange(10)))


def _rows(safe_by_map, queries=4):
    """Synthetic study rows: one family, one setting, robot 0.5, sigma 0.2: p = 1 - safe."""
    rows = []
    for m, safe in enumerate(safe_by_map):
        for q in range(queries):
            rows.append(dict(family="f", regime="open", map_id=m, query_id=q, setting="classical",
                             method="classical", param=0.0, param2=np.nan, robot_cells=np.nan, found=True,
                             length_ratio=1.0, body_clearance=1.0, p_s0_r0_5=0.0, **{
                                 "p_independent_s0.2_r0.5": 1.0 - safe[q]}))
    return pd.DataFrame(rows).drop(columns="p_s0_r0_5")


def test_outcome_intervals_on_known_cases():
    all_safe = outcomes.outcome_table(_rows([[1, 1, 1, 1]] * 50))
    row = all_safe.iloc[0]
    assert row["safe_arrival"] == 1.0 and row["interval"].startswith("clopper-pearson")
    # no measured design effect in the family: the queries of a map count as one trial
    assert row["lo"] == pytest.approx(round(0.025 ** (1 / 50), 4))
    clustered = outcomes.outcome_table(_rows([[1, 1, 1, 1]] * 25 + [[0, 0, 0, 0]] * 25)).iloc[0]
    spread = outcomes.outcome_table(_rows([[1, 0, 1, 0]] * 50)).iloc[0]
    assert clustered["deff"] == pytest.approx(4 * 50 / 49) and spread["deff"] == 1.0
    assert clustered["hi"] - clustered["lo"] > 1.8 * (spread["hi"] - spread["lo"])


def test_comparisons_need_enough_baseline_failures(tiny):
    cmp = outcomes.compare_table(tiny)
    few = cmp["baseline_failures"] < outcomes.MIN_BASELINE_FAILURES
    assert few.any() and (cmp.loc[few, "verdict"] == "too few failures to judge").all()
    assert set(cmp["verdict"]) <= {"safer", "less safe", "no difference shown", "too few failures to judge"}
    assert (cmp["p_holm"] >= cmp["p_value"] - 1e-15).all()
    assert set(cmp["baseline"]) == {"classical", "cspace"}


# ------------------------------------------------------------- rows
def test_rows_invariants(tiny):
    df = tiny
    assert len(df) == 4 * 2 * 2 * len(methods.settings(TINY)[0])
    cl = df[df["setting"] == "classical"]
    assert cl["found"].all() and np.allclose(cl["length_ratio"], 1.0)
    ws = df[df["setting"] == "widest_shortest"]
    assert np.allclose(ws["length_ratio"], 1.0) and (ws["min_clearance"].to_numpy()
                                                     >= cl["min_clearance"].to_numpy() - 1e-12).all()
    # the C-space never collides without noise (B's guarantee, through the study's own Monte Carlo)
    for r in TINY.robot_radii_cells:
        cs = df[(df["method"] == "cspace") & np.isclose(df["robot_cells"], r) & df["found"]]
        assert (cs[compute.p_column(0, r)] == 0).all()
    # common random numbers: settings returning the same path have the same noisy runs
    a = df[df["setting"] == "rings_1"].reset_index(drop=True)
    b = df[df["setting"] == "cspace_r1_m0"].reset_index(drop=True)  # same blocked cells
    assert a["length"].equals(b["length"])
    col = compute.p_column(0.2, 1.0, "independent")
    assert np.array_equal(a[col].to_numpy(), b[col].to_numpy(), equal_nan=True)
    open_ = df[(df["regime"] == "open") & (df["method"] == "rings")]
    assert (open_["reason"] != "endpoint_in_zone").all()


def test_serial_and_dask_give_the_same_rows(tiny):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        df = execute.run_study(TINY, executor=client.get_executor(), chunk_size=1)
    pd.testing.assert_frame_equal(df, tiny)


def test_tables_are_byte_reproducible(tiny, tmp_path):
    a = execute.write_study(tiny, tmp_path / "a")
    b = execute.write_study(execute.run_study(TINY, executor="serial", chunk_size=3), tmp_path / "b")
    assert [p.name for p in a] == list(execute.STUDY_TABLES)
    for x, y in zip(a, b, strict=True):
        assert x.read_bytes() == y.read_bytes(), x.name
    back = execute.read_study(tmp_path / "a")
    assert back.attrs["key"] == TINY.key(back.attrs["version"])


def test_committed_rows_are_what_the_code_computes():
    """A sample of maps of the committed study, recomputed from scratch, gives the committed rows."""
    committed = execute.read_study()
    cfg = StudyConfig.from_dict(committed.attrs["config"])
    assert cfg == config.DEFAULT_CONFIG
    for f, m in ((0, 0), (4, 7), (len(cfg.families) - 1, cfg.maps_per_family - 1)):
        fresh = pd.DataFrame(compute.map_rows(cfg, f, m))
        old = committed[(committed["family_index"] == f) & (committed["map_id"] == m)].reset_index(drop=True)
        assert len(old) == len(fresh)
        for col in fresh.columns:
            x, y = fresh[col].to_numpy(), old[col].to_numpy()
            if x.dtype.kind == "f":
                assert np.array_equal(x, y.astype(float), equal_nan=True), col
            else:
                assert (x.astype(str) == y.astype(str)).all(), col


def test_study_figures_from_the_committed_tables():
    import matplotlib as mpl
    import matplotlib.pyplot as plt

    from safenav.study import plots

    assert set(plots.STUDY_FIGURES) == {"study_pareto", "study_noise", "study_families"}
    for stem, fn in plots.STUDY_FIGURES.items():
        fig = fn()
        assert fig.get_figwidth() == pytest.approx(3.5), stem
        sizes = [t.get_fontsize() for t in fig.findobj(mpl.text.Text) if t.get_text()]
        assert min(sizes) >= 7, stem
        letters = [t.get_text() for t in fig.findobj(mpl.text.Text) if t.get_text() in ("(a)", "(b)")]
        assert sorted(letters) == ["(a)", "(b)"], stem
        legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
        assert legends and all(len(lg.get_texts()) >= 6 for lg in legends), stem
        plt.close(fig)
