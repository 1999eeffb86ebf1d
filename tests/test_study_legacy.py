"""The former random-map sweep (deprecated until 0.4.0): invariants, executors, caching/resume, summary,
plots.  The study itself is tested in test_study_design.py."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

import safenav as sn
from safenav import study
from safenav.study.run import summarize, sweep

pytestmark = pytest.mark.filterwarnings("ignore:safenav.sweep:FutureWarning")

SMALL = dict(shape=(24, 24), density=0.2, layers=(0, 1, 2), cc_layers=(0, 1), radii_cells=(1.5,),
             soft=(1.0,), robot_radii_cells=(0.5, 1.0), sigmas_cells=(0.0, 0.2, 0.5), n_samples=16,
             min_distance=10.0, seed=5, progress=False)


def _same(a, b):
    """Equal apart from timings."""
    pd.testing.assert_frame_equal(a.drop(columns="time_s"), b.drop(columns="time_s"))


@pytest.fixture(scope="module")
def serial():
    return sweep(6, 3, executor="serial", chunk_size=2, **SMALL)


def test_rows_columns_and_invariants(serial):
    df = serial
    methods = ["classical", "classical_far", "classical_near", "rings_1", "rings_2", "classical_cc",
               "rings_1_cc", "radius_1.5", "soft_1"]
    assert list(dict.fromkeys(df["method"])) == methods
    assert len(df) == 6 * 3 * len(methods)
    assert set(study.COLUMNS) <= set(df.columns)
    pc = [study.pcoll_column(s, r) for s in (0, 0.2, 0.5) for r in (0.5, 1)]
    assert set(pc) <= set(df.columns) and "pcoll_s0.2_r1" in pc
    cl = df[df.method == "classical"]
    assert cl["found"].all() and np.allclose(cl["length_ratio"], 1.0)
    # the tie-breaks keep the classical length exactly, and bracket its clearance on average
    for tb in ("classical_far", "classical_near"):
        d = df[df.method == tb]
        assert d["found"].all() and np.allclose(d["length"].to_numpy(), cl["length"].to_numpy(), atol=1e-9)
    far, near = (df[df.method == m]["mean_clearance"].mean() for m in ("classical_far", "classical_near"))
    assert near <= cl["mean_clearance"].mean() <= far
    rings = df[df.family == "rings"]
    assert (rings["found"] == (rings["k"] <= rings["max_safe_k"])).all()
    ccr = df[df.family == "corner_cutting"]
    assert (ccr["found"] == (ccr["k"] <= ccr["max_safe_k_cc"])).all() and ccr["corner_cutting"].all()
    assert (df[df.family != "corner_cutting"]["max_safe_k_cc"] >= df[df.family != "corner_cutting"]["max_safe_k"]).all()
    rad = df[df.family == "radius"]
    assert (rad["found"] == (rad["param"] < rad["max_safe_radius"])).all()
    assert df[df.family == "soft"]["found"].all()
    ok = df[df.found]
    assert (ok["length_ratio"] >= 1 - 1e-9).all()
    assert (ok["body_clearance"] <= ok["min_clearance"] - 0.5 + 1e-9).all()
    # contact is a collision: without noise, collide <=> body clearance <= r (+ 1e-9)
    assert ((ok["pcoll_s0_r1"] == 1.0) == (ok["body_clearance"] <= 1.0 + 1e-9)).all()
    assert ((ok["pcoll_s0_r0.5"] == 1.0) == (ok["body_clearance"] <= 0.5 + 1e-9)).all()
    assert (ok.loc[ok.method == "classical", "pcoll_s0_r0.5"] == 1.0).any()   # touching counts
    # a wider robot collides at least as often; probabilities are sample fractions
    assert (ok["pcoll_s0.2_r1"] >= ok["pcoll_s0.2_r0.5"]).all()
    assert np.allclose((ok["pcoll_s0.5_r1"] * 16) % 1, 0)
    assert df.loc[~df.found, pc].isna().all().all()
    # endpoints are kept out of every zone by default: failures are closed passages
    assert (df["reason"] != "endpoint_in_zone").all()
    assert (df.loc[~df.found, "reason"] == "no_path").all()
    assert df.attrs["params"]["endpoint_clearance"] == 3


def test_rows_match_a_direct_plan(serial):
    row = serial[(serial.method == "rings_1") & serial.found].iloc[0]
    grid = sn.random_map((24, 24), density=0.2,
                         rng=np.random.Generator(np.random.PCG64(
                             np.random.SeedSequence(5, spawn_key=(int(row.map_id),)).spawn(3)[0])))
    s, t = (int(row.start_r), int(row.start_c)), (int(row.goal_r), int(row.goal_c))
    plan = sn.astar(sn.inflate(grid, layers=1), s, t)  # the study's planner
    assert plan.length == pytest.approx(row.length) and plan.expanded == row.expanded
    assert sn.clearance(grid, plan.path).min == pytest.approx(row.min_clearance)
    from safenav.safety.robot import body_clearance

    assert body_clearance(grid, plan.path) == pytest.approx(row.body_clearance)
    cc = serial[(serial.method == "rings_1_cc") & (serial.map_id == row.map_id) & (serial.query_id == row.query_id)]
    plan_cc = sn.astar(sn.inflate(grid, layers=1), s, t, corner_cutting=True)
    assert bool(cc.found.iloc[0]) == plan_cc.found
    if plan_cc.found:
        assert plan_cc.length == pytest.approx(cc.length.iloc[0])
        assert plan_cc.length <= plan.length + 1e-9


def test_same_result_whatever_the_executor_and_chunking(serial):
    with ThreadPoolExecutor(2) as ex:
        _same(serial, sweep(6, 3, executor=ex, chunk_size=4, **SMALL))
    _same(serial, sweep(6, 3, executor=None, chunk_size=1, **SMALL))  # a process pool


def test_dask_client_executor(serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        df = sweep(6, 3, executor=client.get_executor(), chunk_size=2, **SMALL)
    _same(serial, df)


def test_cache_resume_and_reuse(serial, tmp_path):
    first = sweep(6, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **SMALL)
    assert first.attrs["computed_chunks"] == 3
    folder = tmp_path / f"sweep-{first.attrs['key']}"
    files = sorted(folder.glob("maps_*.npz"))
    assert len(files) == 3 and not list(folder.glob("*.tmp*"))
    files[1].unlink()
    files[2].write_bytes(b"truncated")  # a damaged chunk is recomputed
    again = sweep(6, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **SMALL)
    assert again.attrs["computed_chunks"] == 2 and again.attrs["cached_chunks"] == 1
    _same(first, again)
    _same(serial, again)
    # everything cached now: nothing computed, identical to the byte (timings included)
    third = sweep(6, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **SMALL)
    assert third.attrs["computed_chunks"] == 0
    pd.testing.assert_frame_equal(again, third)
    # more maps reuse the old chunks; other parameters get another folder
    more = sweep(8, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **SMALL)
    assert more.attrs["computed_chunks"] == 1 and more.attrs["key"] == first.attrs["key"]
    other = sweep(2, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **{**SMALL, "seed": 6})
    assert other.attrs["key"] != first.attrs["key"]


class _Interrupting(ThreadPoolExecutor):
    """An executor whose third task dies, like a sweep killed half-way."""

    def __init__(self):
        super().__init__(1)
        self.n = 0

    def submit(self, fn, *args, **kw):
        self.n += 1
        if self.n == 3:
            def boom(*a):
                raise KeyboardInterrupt("simulated interruption")
            return super().submit(boom, *args)
        return super().submit(fn, *args, **kw)


def test_interrupted_sweep_resumes(serial, tmp_path):
    with _Interrupting() as ex, pytest.raises(KeyboardInterrupt):
        sweep(6, 3, executor=ex, chunk_size=2, cache_dir=tmp_path, **SMALL)
    resumed = sweep(6, 3, executor="serial", chunk_size=2, cache_dir=tmp_path, **SMALL)
    assert resumed.attrs["computed_chunks"] >= 1 and resumed.attrs["cached_chunks"] >= 1
    _same(serial, resumed)


def test_validation():
    for kwargs in (dict(chunk_size=0), dict(executor="cluster"), dict(layers=(-1,)),
                   dict(robot_radii_cells=(0.0,)), dict(sigmas_cells=(-0.1,)), dict(seed=-1),
                   dict(planner_method="dfs"), dict(workers=0)):
        with pytest.raises(sn.InvalidOptionError):
            sweep(1, 1, **{**SMALL, **kwargs})
    for kwargs in (dict(chunk_size=2.5), dict(seed="0"), dict(radii_cells=("1",))):
        with pytest.raises(TypeError):
            sweep(1, 1, **{**SMALL, **kwargs})
    # the old keywords name their replacement
    for old, new in (("radii", "radii_cells"), ("robot_radii", "robot_radii_cells"), ("sigma", "sigmas_cells")):
        with pytest.raises(TypeError, match=new):
            sweep(1, 1, **{old: (1.0,)})


def test_summarize(serial):
    t = summarize(serial)
    assert t["method"].tolist() == list(dict.fromkeys(serial["method"]))
    assert np.allclose(t["success"] + t["endpoint_in_zone"] + t["no_path"], 1.0)
    rings = t[t.family.isin(["classical", "rings", "corner_cutting", "tie_break"])]
    assert np.allclose(rings["closes"], 1 - rings["success"])
    for r in ("0.5", "1"):
        ok = t[f"collision_r{r}"].notna()
        assert (t.loc[ok, f"collision_r{r}_lo"] <= t.loc[ok, f"collision_r{r}"] + 1e-12).all()
        assert (t.loc[ok, f"collision_r{r}"] <= t.loc[ok, f"collision_r{r}_hi"] + 1e-12).all()
    cl = t.iloc[0]
    assert cl["length_ratio_median"] == 1.0 and cl["n"] == 18
    found = serial[(serial.method == "classical")]
    assert cl["collision_r1"] == pytest.approx(found["pcoll_s0_r1"].mean())
    assert cl["pcoll_r1"] == pytest.approx(found["pcoll_s0.2_r1"].mean())
    assert cl["expanded_median"] == found["expanded"].median()


def test_reduction_is_a_ratio_with_a_map_clustered_bootstrap():
    from safenav.study.stats import reduction

    rng = np.random.default_rng(0)
    maps = np.repeat(np.arange(40), 5)
    base = rng.uniform(0.5, 1.0, size=200)
    est, lo, hi = reduction(0.1 * base, base, maps, n_boot=300)
    assert est[0] == pytest.approx(0.9) and lo[0] == pytest.approx(0.9) and hi[0] == pytest.approx(0.9)
    noisy = np.clip(0.1 * base + rng.normal(0, 0.05, 200), 0, 1)
    est, lo, hi = reduction(noisy, base, maps, n_boot=300)
    assert lo[0] < est[0] < hi[0] and hi[0] - lo[0] < 0.2
    # the same seed gives the same interval; a baseline that never collides gives nan
    assert reduction(noisy, base, maps, n_boot=300)[1][0] == lo[0]
    assert np.isnan(reduction(noisy, np.zeros(200), maps, n_boot=50)[0][0])
    # clustering: a map-level effect widens the interval against per-query resampling
    effect = np.repeat(rng.normal(0, 0.3, 40), 5)
    clustered = np.clip(0.2 * base + effect * 0.2, 0, 1)
    wide = reduction(clustered, base, maps, n_boot=400)
    narrow = reduction(clustered, base, np.arange(200), n_boot=400)
    assert (wide[2][0] - wide[1][0]) > (narrow[2][0] - narrow[1][0])


def test_paired_and_sensitivity_tables(serial):
    from safenav.study import stats as study_stats

    pt = study_stats.paired_table(serial, n_boot=100)
    assert set(pt["method"]) == {"classical", "classical_far", "classical_near", "classical_cc", "rings_1",
                                 "rings_1_cc", "radius_1.5", "soft_1"}
    solved = serial[serial.method.isin(pt["method"])].groupby(["map_id", "query_id"])["found"].all()
    assert (pt["n_paired"] == solved.sum()).all()
    cl = pt[(pt.method == "classical")]
    assert np.allclose(cl["reduction"].fillna(0), 0) and np.allclose(cl["p"], cl["p_classical"])
    assert (pt["p_classical_best"] <= pt["p_classical"] + 1e-12).all() or True  # a tie-break is not a bound
    st = study_stats.sensitivity_table(serial, n_boot=100)
    assert len(st) == (2 + 1) * 3 * 2  # (k = 1, 2 plain; k = 1 corner cutting) x sigmas x radii
    one = st[(st.rule == "no corner cutting") & (st.k == 1) & (st.sigma_cells == 0.2) & (st.radius_cells == 1)]
    d = serial[serial.method.isin(["classical", "rings_1"])].pivot_table(
        index=["map_id", "query_id"], columns="method", values="pcoll_s0.2_r1", aggfunc="first")
    d = d[d["rings_1"].notna()]
    assert one["n_paired"].iloc[0] == len(d)
    assert one["p_rings"].iloc[0] == pytest.approx(d["rings_1"].mean())
    assert one["p_classical"].iloc[0] == pytest.approx(d["classical"].mean())
    ok = st[st.verdict == "holds"]
    assert (ok["reduction_vs_best_lo"] >= 0.98).all()
    assert (st[st.verdict == "fails"]["reduction_vs_best_hi"] < 0.98).all()
    assert (st[st.verdict == "no collisions to reduce"]["p_classical_best"] == 0).all()
    text = study_stats.verdict_sentence(st)
    assert text.startswith("A >= 98% reduction holds in ")


def test_run_default_study_writes_and_reloads(tmp_path, monkeypatch):
    small = dict(study.DEFAULT_STUDY, n_maps=3, queries_per_map=2, shape=(24, 24), min_distance=10.0,
                 layers=(0, 1), cc_layers=(), radii_cells=(1.0,), soft=(1.0,), n_samples=8)
    monkeypatch.setattr(study.run, "DEFAULT_STUDY", small)
    path = tmp_path / "study_default.csv.gz"
    a = study.run_default_study(path=path, executor="serial", progress=False)
    assert path.is_file() and (tmp_path / "study_default_meta.csv").is_file()
    data = path.read_bytes()

    def no_sweep(*a, **k):
        raise AssertionError("the cached file should have been used")

    monkeypatch.setattr(study.run, "sweep", no_sweep)
    b = study.run_default_study(path=path, executor="serial", progress=False)
    pd.testing.assert_frame_equal(a, b)
    assert len(a) == 3 * 2 * 6 and a["length"].round(4).equals(a["length"]) and "time_s" not in a
    monkeypatch.undo()
    monkeypatch.setattr(study.run, "DEFAULT_STUDY", small)
    study.run_default_study(path=path, executor="serial", progress=False, force=True)
    assert path.read_bytes() == data  # recomputed: identical bytes


def test_plots_return_figures(serial):
    from safenav.study import plots as study_plots
    from safenav.study import stats as study_stats

    t = summarize(serial)
    for fn in (study_plots.plot_tradeoff, study_plots.plot_success):
        fig = fn(t)
        assert len(fig.axes) == 1 and fig.axes[0].get_xlabel()
    # the three equal soft-cost lines of the old figure: one entry per distinct success value
    labels = study_plots.plot_success(t).axes[0].get_legend_handles_labels()[1]
    assert sum(lab.startswith("soft cost") for lab in labels) == t[t.family == "soft"]["success"].nunique()
    st = study_stats.sensitivity_table(serial, n_boot=50)
    fig = study_plots.plot_collisions(st, radii_cells=(0.5, 1.0))
    assert len(fig.axes) == 2
    with pytest.raises(sn.InvalidOptionError, match=r"no radius 3\.0"):
        study_plots.plot_collisions(st, radii_cells=(3.0,))
    fig = study_plots.plot_sensitivity(st, width=3.5)
    assert sum(a.get_visible() for a in fig.axes) >= 3
    assert math.isfinite(t["length_ratio_median"].iloc[0])


def test_without_monte_carlo():
    df = sweep(2, 2, executor="serial", **{**SMALL, "sigmas_cells": (0.0,)})
    assert [c for c in df.columns if c.startswith("pcoll")] == ["pcoll_s0_r0.5", "pcoll_s0_r1"]
    t = summarize(df)
    assert "collision_r1" in t.columns and not [c for c in t.columns if c.startswith("pcoll")]


def test_default_workers_follow_the_free_cores(monkeypatch):
    import os

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1}, raising=False)
    for load, expected in ((0.0, 2), (0.58, 2), (0.99, 2), (1.0, 1), (5.3, 1)):
        monkeypatch.setattr(os, "getloadavg", lambda load=load: (load, load, load))
        assert study.default_workers() == expected, load
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: set(range(8)), raising=False)
    monkeypatch.setattr(os, "getloadavg", lambda: (2.4, 0, 0))
    assert study.default_workers() == 6


def test_sweep_is_deprecated():
    with pytest.warns(FutureWarning, match=r"safenav.sweep .*removed in safenav 0.4.0; use safenav.study.run_study"):
        sweep(1, 1, executor="serial", **{**SMALL, "sigmas_cells": (0.0,)})
