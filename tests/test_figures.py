"""The paper environment, every paper figure, the widget, reproduce and the command line."""

import math

import numpy as np
import pandas as pd
import pytest
from matplotlib.figure import Figure

import safenav as sn
from safenav import figures, paper
from safenav.paths import data_dir, figures_dir

COLUMNS = ["layers", "found", "length", "length_m", "clear_min", "clear_min_m", "clear_mean",
           "clear_mean_m", "adjacent", "expanded", "gap"]


@pytest.fixture(scope="module")
def grid():
    return paper.paper_grid()


@pytest.fixture(scope="module")
def plans(grid):
    return {k: sn.astar(sn.inflate(grid, layers=k)) for k in range(5)}


# ------------------------------------------------------------ the environment
def test_committed_map_is_the_generator_output(grid):
    assert (data_dir() / "paper_env.txt").read_text(encoding="utf-8") == paper.paper_env_text()
    assert grid == paper.paper_environment()
    assert grid.shape == (50, 50) and grid.resolution == paper.RESOLUTION == 0.1
    assert grid.start == paper.START and grid.goal == paper.GOAL
    assert not grid.virtual.any()
    codes = set(np.unique(grid.codes()).tolist())
    assert codes == {-2, -1, 0, 1}


def test_map_file_in_paper_encoding():
    lines = (data_dir() / "paper_env.txt").read_text().splitlines()
    body = [ln for ln in lines if not ln.startswith("#")]
    assert len(body) == 50
    rows = np.array([[int(v) for v in ln.split()] for ln in body])
    assert rows.shape == (50, 50)
    assert np.array_equal(rows, paper.paper_environment().codes())
    assert sum(ln.startswith("#") for ln in lines) >= 10          # the design is described


def test_border_walls_and_shapes(grid):
    occ = grid.occupied
    assert occ[0].all() and occ[-1].all() and occ[:, 0].all() and occ[:, -1].all()
    # the disc: round, not square
    disc = occ[37:46, 9:18]
    assert disc[4].sum() == 7 and disc[1].sum() == 3 and not disc[0].any()
    # the diagonal wall: two cells per row, shifting one column per row
    for i in range(8):
        assert occ[43 - i, 31 + i] and occ[43 - i, 32 + i] and not occ[43 - i, 30 + i]
    # the L: upright and foot
    assert occ[13:21, 24:26].all() and occ[19:21, 26:34].all() and not occ[13:19, 26:34].any()
    # rectangles
    assert occ[26:38, 23:27].all() and occ[41:49, 22:28].all() and occ[6:10, 36:42].all()


def test_gaps_close_one_after_another(grid):
    table = paper.gap_table(grid)
    assert table["width"].tolist() == [3, 5, 7]
    assert table["closes_at"].tolist() == [2, 3, 4]                # open while 2k + 1 <= width
    for name, (lo, hi) in paper.GAPS.items():
        assert not grid.occupied[lo:hi + 1, 24:26].any()
        assert grid.occupied[lo - 1, 24:26].all() and grid.occupied[hi + 1, 24:26].all()


def test_classical_path_touches_and_squeezes(grid, plans):
    p = plans[0]
    assert p.found
    c = sn.clearance(grid, p.path)
    assert c.min == 1.0                                            # touching an obstacle
    assert paper.route_of(p) == "A"                              # the 3-cell gap
    touching = p.path[c.values <= 1.0]
    # it touches the disc, a jamb of gap A and the diagonal wall
    assert any(c_ < 20 for _, c_ in touching) and any(22 <= c_ <= 27 for _, c_ in touching)
    assert any(c_ > 30 for _, c_ in touching)


def test_one_ring_is_safe_on_the_same_route(grid, plans):
    p0, p1 = plans[0], plans[1]
    c1 = sn.clearance(grid, p1.path)
    assert p1.found and c1.min >= 2.0
    assert paper.route_of(p1) == "A"
    assert p0.length < p1.length < 1.1 * p0.length


def test_two_rings_change_route_three_detour_four_block(grid, plans):
    assert paper.route_of(plans[2]) == "B" and paper.route_of(plans[3]) == "C"
    lengths = [plans[k].length for k in range(4)]
    assert lengths == sorted(lengths) and len(set(lengths)) == 4
    for k in (2, 3):
        assert sn.clearance(grid, plans[k].path).min >= k + 1
    p4 = plans[4]
    assert not p4.found and p4.reason == "no_path"
    g4 = sn.inflate(grid, layers=4)
    assert not g4.virtual[grid.start] and not g4.virtual[grid.goal]  # a real "no path"
    with pytest.raises(sn.InvalidQueryError):
        sn.astar(sn.inflate(grid, layers=5))                       # start inside the rings


def test_second_query_slides_along_the_l(grid):
    g = grid.with_endpoints(*paper.SECOND_QUERY)
    for method in ("astar", "auto"):
        p = sn.shortest_path(g, method=method)
        c = sn.clearance(g, p.path)
        assert c.min == 1.0 and int((c.values < 1.5).sum()) >= 8
        under_foot = [(r, c_) for r, c_ in p.path.tolist() if r == 21 and 26 <= c_ <= 33]
        assert len(under_foot) >= 6 and paper.route_of(p) == "B"


def test_touching_is_forced_not_a_tie_break(grid):
    # no path of the same length keeps more than one cell of clearance
    assert paper.best_clearance(grid) == 1.0
    assert paper.best_clearance(grid.with_endpoints(*paper.SECOND_QUERY)) == 1.0
    one = sn.inflate(grid, layers=1)
    assert paper.best_clearance(one) >= 2.0


def test_layer_table(grid):
    t = paper.layer_table(grid, max_layers=5)
    assert list(t.columns) == COLUMNS
    assert t["found"].tolist() == [True, True, True, True, False, False]
    assert t["gap"].tolist() == ["A", "A", "B", "C", "-", "start/goal inside rings"]
    assert t.loc["k=0", "clear_min"] == 1.0 and t.loc["k=1", "clear_min"] == 2.0
    assert t.loc["k=0", "adjacent"] > 0 and (t["adjacent"].iloc[1:] == 0).all()
    assert t.loc["k=1", "length_m"] == pytest.approx(0.1 * t.loc["k=1", "length"])
    cmp = paper.comparison(grid)
    assert cmp.loc["k=1", "clearance_x"] == 2.0 and 0 < cmp.loc["k=1", "longer_pct"] < 10


# ------------------------------------------------------------ the figures
@pytest.mark.parametrize("name", list(figures.FIGURES))
def test_each_figure_returns_a_figure_and_numbers(name):
    func, stem = figures.FIGURES[name]
    fig, numbers = func()
    assert isinstance(fig, Figure)
    assert isinstance(numbers, pd.DataFrame) and len(numbers) >= 1
    assert stem.startswith(name + "_")
    w, h = fig.get_size_inches()
    assert w == 3.5 and h <= 5.5                                   # single-column width


def test_fig1_steps_and_fig2_paper_cells():
    _, steps = figures.fig1()
    assert steps.iloc[0]["node"] == (3, 1) and steps.iloc[-1]["node"] == (3, 5)
    assert steps.iloc[-1]["G"] == pytest.approx(20 + 20 * math.sqrt(2))
    _, cells = figures.fig2()
    assert cells["equals paper Fig. 2"].all()
    assert cells.loc["one ring"].tolist()[:3] == [12, 10, 13]
    ring = sn.inflate(sn.Grid.from_codes(np.where(np.array(paper.PAPER_FIG2) == 2, 0,
                                                  paper.PAPER_FIG2)), layers=1)
    assert ring.codes().tolist() == [list(r) for r in paper.PAPER_FIG2]


def test_fig3_stepwise_agrees(grid):
    _, t = figures.fig3(grid)
    assert t["same_cost"].all()
    assert t["found"].tolist() == [True, True, True, True, False]


def test_map_figure_numbers(grid, plans):
    _, n4 = figures.fig4(grid)
    assert list(n4.columns) == COLUMNS + ["clear_best"]
    row = n4.iloc[0]
    assert row["length"] == pytest.approx(plans[0].length) and row["clear_min"] == 1.0
    assert row["clear_min_m"] == pytest.approx(0.1) and row["expanded"] == plans[0].expanded
    _, n6 = figures.fig6(grid)
    assert n6.iloc[0]["clear_min"] == 2.0 and n6.iloc[0]["gap"] == "A"
    _, n7 = figures.fig7(grid)
    assert n7["gap"].tolist() == ["A", "B"]
    _, n8 = figures.fig8(grid)
    assert n8["found"].tolist() == [True, False] and n8.iloc[0]["gap"] == "C"
    assert math.isinf(n8.iloc[1]["length"])
    fig9, n9 = figures.fig9(grid)
    assert n9["layers"].tolist() == [0, 1] and len(fig9.axes) == 2
    assert n9.iloc[1]["clear_min"] > n9.iloc[0]["clear_min"]


def test_write_all_matches_the_committed_files(tmp_path):
    written = figures.write_all(tmp_path)
    names = sorted(p.name for p in written)
    stems = [stem for _, stem in figures.FIGURES.values()]
    expected = sorted([f"{s}.{ext}" for s in stems for ext in ("pdf", "png", "csv")]
                      + ["layers.csv"])
    assert names == expected
    for path in written:
        committed = (data_dir() if path.suffix == ".csv" else figures_dir()) / path.name
        assert committed.is_file(), f"{committed} is missing: run python -m safenav figures"
        assert committed.read_bytes() == path.read_bytes(), (
            f"{committed.name} is stale: run python -m safenav figures")


def test_csv_tables_have_fixed_formatting(tmp_path):
    (path,) = [p for p in figures.write_all(tmp_path) if p.name == "layers.csv"]
    text = path.read_text()
    assert text.splitlines()[0].startswith("panel,layers,found,length,")
    assert "42.313708" in text and "\r" not in text


# ------------------------------------------------------------ widget, reproduce, CLI
def test_explore_and_widget(grid):
    from safenav import widgets

    fig, numbers = widgets.explore(grid, 2)
    assert isinstance(fig, Figure) and numbers.loc["k=2", "gap"] == "B"
    fig, numbers = widgets.explore(grid, 6)
    assert numbers.loc["k=6", "gap"] == "start/goal inside rings"
    _, disc = widgets.explore(grid, 1, mode="disc")
    assert disc.loc["r=1", "found"]
    with pytest.raises(ValueError):
        widgets.explore(grid, 1, mode="oval")
    box = widgets.inflation_explorer(grid, max_layers=4)
    (slider, toggle), out = box.children[0].children, box.children[-1]
    assert slider.max == 4 and slider.value == 1 and len(out.outputs) == 2
    slider.value = 4
    assert len(out.outputs) == 2 and "k=4" in out.outputs[1]["data"]["text/plain"]
    toggle.value = "disc"
    assert len(out.outputs) == 2 and "r=4" in out.outputs[1]["data"]["text/plain"]


def test_numbered_notebooks_include_every_number(tmp_path):
    from safenav.reproduce import numbered_notebooks

    for name in ("00_overview.ipynb", "06_random_map_study.ipynb", "10_more.ipynb",
                 "notes.ipynb", "6_bad.ipynb", "07_x.txt"):
        (tmp_path / name).write_text("{}")
    assert [p.name for p in numbered_notebooks(tmp_path)] == [
        "00_overview.ipynb", "06_random_map_study.ipynb", "10_more.ipynb"]
    assert all(p.name[:2].isdigit() for p in numbered_notebooks())


def test_execute_notebook(tmp_path):
    import nbformat

    from safenav.reproduce import NotebookFailed, execute_notebook

    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.cells = [nbformat.v4.new_code_cell("import os\nprint(os.path.basename(os.getcwd()))"),
                nbformat.v4.new_code_cell("1 + 1")]
    (tmp_path / "here").mkdir()
    path = tmp_path / "here" / "00_t.ipynb"
    nbformat.write(nb, path)
    run = execute_notebook(path, timeout=120)
    assert run.cells == 2 and run.outputs == 2
    done = nbformat.read(path, as_version=4)
    assert done.cells[0].outputs[0]["text"] == "here\n"            # cwd = the notebook's folder
    assert [c.execution_count for c in done.cells] == [1, 2]
    assert "execution" not in done.cells[0].metadata               # no timings recorded
    nb.cells.append(nbformat.v4.new_code_cell("1 / 0"))
    nbformat.write(nb, path)
    before = path.read_bytes()
    with pytest.raises(NotebookFailed, match="00_t.ipynb: a cell raised ZeroDivisionError"):
        execute_notebook(path, timeout=120)
    assert path.read_bytes() == before                             # a failed run writes nothing


def test_cli_plan(tmp_path, capsys):
    from safenav.__main__ import main

    out = tmp_path / "k2.png"
    assert main(["plan", str(data_dir() / "paper_env.txt"), "--layers", "2",
                 "--out", str(out)]) == 0
    assert out.is_file()
    text = capsys.readouterr().out
    assert "length 53.18 cells" in text and "clearance: min 3 cells" in text
    assert main(["plan", str(data_dir() / "paper_env.txt"), "--layers", "4",
                 "--out", str(tmp_path / "k4")]) == 1
    assert (tmp_path / "k4.pdf").is_file() and (tmp_path / "k4.png").is_file()
    assert main(["plan", str(data_dir() / "paper_env.txt"), "--layers", "5",
                 "--out", str(tmp_path / "k5.png")]) == 2
    assert "virtual obstacle" in capsys.readouterr().err
    assert main(["plan", str(tmp_path / "missing.txt")]) == 2


def test_cli_parser():
    from safenav.__main__ import build_parser

    p = build_parser()
    assert p.parse_args(["reproduce"]).timeout == 600
    assert p.parse_args(["plan", "m.txt", "--start", "1,2"]).start == (1, 2)
    with pytest.raises(SystemExit):
        p.parse_args(["plan", "m.txt", "--start", "1"])
