"""The study: sweep invariants, executors, caching/resume, summary, plots."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

import safenav as sn
from safenav import study
from safenav.study import summarize, sweep

SMALL = dict(shape=(24, 24), density=0.2, layers=(0, 1, 2), radii=(1.5,), soft=(1.0,),
             robot_radii=(0.5, 1.0), n_samples=16, min_distance=10.0, seed=5, progress=False)


def _same(a, b):
    """Equal apart from timings."""
    pd.testing.assert_frame_equal(a.drop(columns="time_s"), b.drop(columns="time_s"))


@pytest.fixture(scope="module")
def serial():
    return sweep(6, 3, executor="serial", chunk_size=2, **SMALL)


def test_rows_columns_and_invariants(serial):
    df = serial
    methods = ["classical", "rings_1", "rings_2", "radius_1.5", "soft_1"]
    assert list(dict.fromkeys(df["method"])) == methods
    assert len(df) == 6 * 3 * len(methods)
    assert set(study.COLUMNS) <= set(df.columns)
    assert {"collision_r0.5", "collision_r1", "pcoll_r0.5", "pcoll_r1"} <= set(df.columns)
    cl = df[df.method == "classical"]
    assert cl["found"].all() and np.allclose(cl["length_ratio"], 1.0)
    rings = df[df.family == "rings"]
    assert (rings["found"] == (rings["k"] <= rings["max_safe_k"])).all()
    rad = df[df.family == "radius"]
    assert (rad["found"] == (rad["param"] < rad["max_safe_radius"])).all()
    assert df[df.family == "soft"]["found"].all()
    ok = df[df.found]
    assert (ok["length_ratio"] >= 1 - 1e-9).all()
    assert (ok["body_clearance"] <= ok["min_clearance"] - 0.5 + 1e-9).all()
    assert ((ok["collision_r1"] == 1.0) == (ok["body_clearance"] < 1.0 - 1e-9)).all()
    assert (ok["pcoll_r1"] >= ok["pcoll_r0.5"]).all()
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
    from safenav.robot import body_clearance

    assert body_clearance(grid, plan.path) == pytest.approx(row.body_clearance)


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
                   dict(robot_radii=(0.0,)), dict(seed=-1), dict(planner_method="dfs")):
        with pytest.raises(sn.InvalidGridError):
            sweep(1, 1, **{**SMALL, **kwargs})


def test_summarize(serial):
    t = summarize(serial)
    assert t["method"].tolist() == list(dict.fromkeys(serial["method"]))
    assert np.allclose(t["success"] + t["endpoint_in_zone"] + t["no_path"], 1.0)
    rings = t[t.family.isin(["classical", "rings"])]
    assert np.allclose(rings["closes"], 1 - rings["success"])
    for r in ("0.5", "1"):
        ok = t[f"collision_r{r}"].notna()
        assert (t.loc[ok, f"collision_r{r}_lo"] <= t.loc[ok, f"collision_r{r}"] + 1e-12).all()
        assert (t.loc[ok, f"collision_r{r}"] <= t.loc[ok, f"collision_r{r}_hi"] + 1e-12).all()
    cl = t.iloc[0]
    assert cl["length_ratio_median"] == 1.0 and cl["n"] == 18
    found = serial[(serial.method == "classical")]
    assert cl["collision_r1"] == pytest.approx(found["collision_r1"].mean())
    assert cl["expanded_median"] == found["expanded"].median()


def test_run_default_study_writes_and_reloads(tmp_path, monkeypatch):
    small = dict(study.DEFAULT_STUDY, n_maps=3, queries_per_map=2, shape=(24, 24), min_distance=10.0,
                 layers=(0, 1), radii=(1.0,), soft=(1.0,), n_samples=8)
    monkeypatch.setattr(study, "DEFAULT_STUDY", small)
    path = tmp_path / "study_default.csv.gz"
    a = study.run_default_study(path=path, cache_dir=tmp_path / "cache", executor="serial", progress=False)
    assert path.is_file() and (tmp_path / "study_default_meta.csv").is_file()
    data = path.read_bytes()

    def no_sweep(*a, **k):
        raise AssertionError("the cached file should have been used")

    monkeypatch.setattr(study, "sweep", no_sweep)
    b = study.run_default_study(path=path, executor="serial", progress=False)
    pd.testing.assert_frame_equal(a, b)
    assert len(a) == 3 * 2 * 4 and a["length"].round(4).equals(a["length"])
    monkeypatch.undo()
    monkeypatch.setattr(study, "DEFAULT_STUDY", small)
    study.run_default_study(path=path, cache_dir=tmp_path / "cache", executor="serial", progress=False,
                            force=True)
    assert path.read_bytes() != b"" and len(data) > 0


def test_plots_return_figures(serial):
    from safenav import study_plots

    t = summarize(serial)
    for fn in (study_plots.plot_tradeoff, study_plots.plot_success, study_plots.plot_collisions):
        fig = fn(t)
        assert len(fig.axes) == 1 and fig.axes[0].get_xlabel()
    fig = study_plots.plot_collisions(serial, radii=(1.0,), kind="collision")
    assert len(fig.axes[0].lines) >= 1
    with pytest.raises(KeyError):
        study_plots.plot_collisions(t, radii=(2.0,))
    assert math.isfinite(t["length_ratio_median"].iloc[0])


def test_without_monte_carlo():
    df = sweep(2, 2, executor="serial", **{**SMALL, "sigma": 0.0})
    assert not [c for c in df.columns if c.startswith("pcoll")]
    t = summarize(df)
    assert "collision_r1" in t.columns and not [c for c in t.columns if c.startswith("pcoll")]
    from safenav import study_plots

    study_plots.plot_collisions(t, kind="collision")
