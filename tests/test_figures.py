"""The paper environment, every paper figure, the widget, reproduce and the command line."""

import math
from importlib import resources

import numpy as np
import pandas as pd
import pytest
from matplotlib.figure import Figure

import safenav as sn
from safenav import figures, paper
from safenav._shared.paths import data_dir, figures_dir

COLUMNS = ["layers", "found", "length", "length_m", "clear_min", "clear_min_m", "clear_mean",
           "clear_mean_m", "adjacent", "expanded", "gap"]
BODY = ["body_gap_min", "body_gap_min_m"]


@pytest.fixture(scope="module")
def grid():
    return paper.paper_grid()


@pytest.fixture(scope="module")
def plans(grid):
    return {k: sn.astar(sn.inflate(grid, layers=k)) for k in range(5)}


# ------------------------------------------------------------ the environment
def test_committed_map_is_the_generator_output(grid):
    shipped = resources.files("safenav.paper").joinpath("data", "paper_env.txt")
    assert shipped.read_text(encoding="utf-8") == paper.paper_env_text()
    assert grid == paper.paper_environment()
    assert grid.shape == (50, 50) and grid.resolution == paper.RESOLUTION == 0.1
    assert grid.start == paper.START and grid.goal == paper.GOAL
    assert not grid.virtual.any()
    codes = set(np.unique(grid.codes()).tolist())
    assert codes == {-2, -1, 0, 1}


def test_map_file_in_paper_encoding():
    lines = resources.files("safenav.paper").joinpath("data", "paper_env.txt").read_text().splitlines()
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
    for (lo, hi) in paper.GAPS.values():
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
    assert list(t.columns) == COLUMNS + BODY + ["corner_cutting"]
    # centre distance 1 / 2 cells, body gap 0.5 / 1.5 cells: three times, not twice
    assert t["body_gap_min"].tolist()[:4] == [0.5, 1.5, 2.5, 3.5]
    assert t.loc["k=1", "body_gap_min_m"] == pytest.approx(3 * t.loc["k=0", "body_gap_min_m"])
    assert t["found"].tolist() == [True, True, True, True, False, False]
    assert t["gap"].tolist() == ["A", "A", "B", "C", "-", "start/goal inside rings"]
    assert t.loc["k=0", "clear_min"] == 1.0 and t.loc["k=1", "clear_min"] == 2.0
    assert t.loc["k=0", "adjacent"] > 0 and (t["adjacent"].iloc[1:] == 0).all()
    assert t.loc["k=1", "length_m"] == pytest.approx(0.1 * t.loc["k=1", "length"])
    cmp = paper.comparison(grid)
    assert cmp.loc["k=1", "clearance_x"] == 2.0 and 0 < cmp.loc["k=1", "longer_pct"] < 10
    assert cmp.loc["k=1", "body_gap_x"] == 3.0


def test_both_corner_rules_on_the_paper_map(grid):
    both = paper.layer_table(grid, max_layers=5, corner_cutting="both")
    assert len(both) == 12 and both["corner_cutting"].tolist() == [False] * 6 + [True] * 6
    cut = both[both["corner_cutting"]]
    assert cut.index[2] == "k=2, corners cut"
    # the paper's literal rule: shorter detours (k = 2: 52.01, k = 3: 79.43 cells)
    assert cut["length"].round(2).tolist()[:4] == [42.31, 44.8, 52.01, 79.43]
    assert both.loc["k=2", "length"] == pytest.approx(53.18, abs=0.005)
    assert both.loc["k=3", "length"] == pytest.approx(81.18, abs=0.005)
    # ... and the classical path grazes a corner: body gap 0
    assert cut.loc["k=0, corners cut", "body_gap_min"] == 0.0
    assert both.loc["k=0", "body_gap_min"] == 0.5
    for k in range(4):
        p = sn.astar(sn.inflate(grid, layers=k), corner_cutting=True)
        assert cut.iloc[k]["length"] == pytest.approx(p.length)
    with pytest.raises(sn.InvalidOptionError):
        paper.layer_table(grid, corner_cutting="sometimes")


# ------------------------------------------------------------ the figures
@pytest.mark.parametrize("name", list(figures.FIGURES))
def test_each_figure_returns_a_figure_and_numbers(name):
    func, stem = figures.FIGURES[name]
    fig, numbers = func()
    assert isinstance(fig, Figure)
    assert isinstance(numbers, pd.DataFrame) and len(numbers) >= 1
    assert stem.startswith(name + "_")
    w, h = fig.get_size_inches()
    assert w == 3.5 and h <= 7                                     # single-column width


@pytest.mark.parametrize("name", ["fig3", "fig6", "fig9"])
def test_width_and_style_options(name):
    import matplotlib as mpl

    func, _ = figures.FIGURES[name]
    single, n1 = func()
    double, n2 = func(width="double")
    inches, _ = func(width=5)
    assert double.get_size_inches()[0] == 7.16 and inches.get_size_inches()[0] == 5.0
    if name == "fig6":
        ratio = single.get_size_inches()[1] / single.get_size_inches()[0]
        # the same drawing, scaled (the single column may be a little taller: fit_height)
        assert double.get_size_inches()[1] / 7.16 == pytest.approx(ratio, rel=0.03)
    pd.testing.assert_frame_equal(n1, n2)
    with mpl.rc_context({"font.size": 13.0, "axes.titlesize": 13.0}):
        own, _ = func(style=None)                                  # the user's rcParams
    house = max(t.get_fontsize() for t in single.findobj(mpl.text.Text) if t.get_text())
    if name != "fig3":                                             # flow charts set their type
        assert house == 7.5
        assert max(t.get_fontsize() for t in own.findobj(mpl.text.Text) if t.get_text()) == 13.0
    with pytest.raises(sn.InvalidOptionError):
        func(width="triple")
    with pytest.raises(sn.InvalidOptionError):
        func(style="dark")


@pytest.mark.parametrize("name", list(figures.FIGURES))
def test_double_width_stays_within_a_page(name):
    func, _ = figures.FIGURES[name]
    fig, _ = func(width="double")
    w, h = fig.get_size_inches()
    assert w == 7.16 and h <= figures.PAGE_HEIGHT, (w, h)


def test_two_panels_stacked_at_single_width_side_by_side_at_double():
    for func in (figures.fig8, figures.fig9):
        single, _ = func()
        (a, b) = single.axes[:2]
        assert a.get_position().y0 > b.get_position().y1          # stacked
        assert a.get_position().width > 0.6                       # each map a column wide
        double, _ = func(width="double")
        (a, b) = double.axes[:2]
        assert a.get_position().x1 < b.get_position().x0          # side by side


def test_any_matplotlib_style_and_no_grid_over_the_map():
    fig, _ = figures.fig4(style="ggplot")
    fig.draw_without_rendering()
    ax = fig.axes[0]
    assert ax.get_facecolor() != (1.0, 1.0, 1.0, 1.0)            # ggplot's grey did apply
    assert not any(ln.get_visible() for ln in ax.xaxis.get_gridlines() + ax.yaxis.get_gridlines())
    fig, _ = figures.fig2(style={"font.size": 9.0, "axes.titlesize": 9.0})
    assert fig.axes[0].title.get_fontsize() == 9.0


def _gap_labels(ax):
    return sorted(t.get_text() for t in ax.texts if t.get_text() in figures.GAPS)


def test_gaps_are_labelled_where_the_paper_discusses_them(grid):
    for func in (figures.fig4, figures.fig6, figures.fig7, figures.fig8):
        fig, _ = func()
        assert _gap_labels(fig.axes[0]) == ["A", "B", "C"], func.__name__
    ax = figures.fig4()[0].axes[0]
    for text in ax.texts:                                          # on the wall, above its gap
        lo, _ = paper.GAPS[text.get_text()]
        x, y = text.get_position()
        assert x == pytest.approx(2.5)
        row = grid.shape[0] - y / grid.resolution                  # the row the label sits on
        assert lo - 3 < row < lo and grid.occupied[int(row), paper.WALL_COLS[0]]


def test_fig8_no_path_box_leaves_gap_b_visible(grid):
    from matplotlib.transforms import Bbox

    fig, _ = figures.fig8()
    ax = fig.axes[1]
    (box,) = [t for t in ax.texts if "no path exists" in t.get_text()]
    fig.draw_without_rendering()
    r = fig._get_renderer()
    patch = box.get_bbox_patch().get_window_extent(r)
    for name, (lo, hi) in paper.GAPS.items():                      # no gap under the box
        y0, y1 = ((grid.shape[0] - hi - 1) * 0.1, (grid.shape[0] - lo) * 0.1)
        gap = Bbox(ax.transData.transform([(2.4, y0), (2.6, y1)]))
        assert not patch.overlaps(gap), name


def test_fig5_colour_scale_starts_at_a_free_cell_value():
    fig, _ = figures.fig5()
    heat = fig.axes[0].get_images()[0]
    grid = paper.paper_grid().with_endpoints(*paper.SECOND_QUERY)
    free = sn.obstacle_distance(grid)[~grid.occupied] * grid.resolution
    lo, hi = heat.get_clim()
    assert lo == pytest.approx(free.min()) == pytest.approx(0.1)   # a cell beside an obstacle
    assert hi == pytest.approx(free.max())


def test_flow_charts_update_the_parent():
    n1, _, _ = figures.classical_astar_chart()
    assert "smaller $G$" in n1["expand"]["text"] and n1["expand"]["text"].count("prev$(n) = S_k$") == 2
    n3, _, _ = figures.safe_astar_chart()
    assert "prev$(Q) = S_k$" in n3["s15"]["text"] and "prev$(Q) = S_k$" in n3["s16"]["text"]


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


@pytest.mark.parametrize("name", ["fig2", "fig5", "fig8", "fig9"])
def test_nothing_clipped_under_plain_matplotlib(name):
    import matplotlib as mpl

    func, _ = figures.FIGURES[name]
    with mpl.rc_context():
        mpl.rcdefaults()                                           # 10 pt type, no house style
        fig, _ = func(style=None)
        fig.draw_without_rendering()
        w, h = fig.get_size_inches()
        bb = fig.get_tightbbox()
        assert -0.01 <= bb.x0 and bb.x1 <= w + 0.01 and -0.01 <= bb.y0 and bb.y1 <= h + 0.01
        (leg,) = fig.legends
        r = fig._get_renderer()
        box = leg.get_window_extent(r)
        for ax in fig.axes[:1]:
            assert not box.overlaps(ax.get_window_extent(r))


def _ends(nodes, edge, key, side_index):
    """Which node an arrow's end touches: its name, or the node whose side a bare point is on."""
    end = edge[key]
    if isinstance(end, str):
        return end
    x, y = end
    for name, nd in nodes.items():
        on_x = abs(abs(x - nd["x"]) - nd["w"] / 2) < 1e-9 and abs(y - nd["y"]) <= nd["h"] / 2
        on_y = abs(abs(y - nd["y"]) - nd["h"] / 2) < 1e-9 and abs(x - nd["x"]) <= nd["w"] / 2
        if on_x or on_y:
            return name
    return None


@pytest.mark.parametrize("chart", ["classical_astar_chart", "safe_astar_chart"])
def test_flow_charts_have_every_exit(chart):
    nodes, edges, _ = getattr(figures, chart)()
    ends = [(_ends(nodes, e, "src", 0), _ends(nodes, e, "dst", 1)) for e in edges]
    assert all(a in nodes and b in nodes for a, b in ends), "an arrow ends in the void"
    out = {name: [b for a, b in ends if a == name] for name in nodes}
    for name, node in nodes.items():
        kind = node.get("kind", "process")
        if kind == "decision":                                     # a yes and a no
            labels = sorted(e.get("label", "")[:3] for e in edges if _ends(nodes, e, "src", 0)
                            == name)
            assert len(out[name]) == 2 and labels[0].startswith("no") \
                and labels[1].startswith("yes"), (name, labels)
        elif kind == "process":
            assert len(out[name]) == 1, f"box {name} has {len(out[name])} exits"
    # every box is reachable from the first, and a terminal from every box
    first = next(iter(nodes))
    seen, todo = {first}, [first]
    while todo:
        for b in out[todo.pop()]:
            if b not in seen:
                seen.add(b)
                todo.append(b)
    assert seen == set(nodes)
    sinks = [n for n in nodes if not out[n]]
    assert sinks and all(nodes[n].get("kind") == "terminal" for n in sinks)
    assert any("no path" in nd["text"] for nd in nodes.values())   # the open-list-empty exit


def test_fig3_states_the_diagonal_rule_and_the_loop():
    nodes, edges, _ = figures.safe_astar_chart()
    assert "diagonal" in nodes["s10"]["text"] and "corners" in nodes["s10"]["text"]
    loop = [e for e in edges if e["src"] == "s12q" and e.get("label") == "yes"]
    assert loop and loop[0]["dst"] == "s10"                        # Step 12 -> Step 10
    for step in ("s15", "s16"):
        assert [e["dst"] for e in edges if e["src"] == step] == ["s11"]   # -> Step 11


def test_citation_file():
    import yaml

    from safenav._shared.paths import project_dir

    cff = yaml.safe_load((project_dir() / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    assert cff["version"] == sn.__version__ and cff["license"] == "MIT"
    (paper_ref,) = cff["references"]
    assert paper_ref["title"] == "Safe Navigation of Mobile Robot Using A* Algorithm"
    text = (sn._shared.paths.shared_dir() / "paper" / "safe-navigation-astar.txt").read_text() \
        if sn._shared.paths.shared_dir() else None
    if text is not None:
        assert paper_ref["title"] in text


def test_map_figure_numbers(grid, plans):
    _, n4 = figures.fig4(grid)
    assert list(n4.columns) == COLUMNS + BODY + ["clear_best"]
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


_WRITE = """
import sys
from safenav import figures
figures.write_all(sys.argv[1], formats=("pdf", "png", "svg"))
"""
FORMATS = ("pdf", "png", "svg")


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """write_all once in this process (PDF, PNG and SVG)."""
    d = tmp_path_factory.mktemp("written")
    return d, figures.write_all(d, formats=FORMATS)


def test_write_all_matches_the_committed_files(written):
    _, files = written
    names = sorted(p.name for p in files)
    stems = [stem for _, stem in figures.FIGURES.values()]
    study = list(figures.study_figures())
    expected = sorted([f"{s}.{ext}" for s in stems for ext in (*FORMATS, "csv")]
                      + [f"{s}.{ext}" for s in study for ext in FORMATS] + ["layers.csv"])
    assert names == expected
    for path in files:
        if path.suffix == ".svg":                                  # not committed
            continue
        committed = (data_dir() if path.suffix == ".csv" else figures_dir()) / path.name
        assert committed.is_file(), f"{committed} is missing: run python -m safenav figures"
        assert committed.read_bytes() == path.read_bytes(), (
            f"{committed.name} is stale: run python -m safenav figures")


def test_write_all_is_byte_identical_in_another_process(written, tmp_path):
    import subprocess
    import sys

    d, files = written
    subprocess.run([sys.executable, "-c", _WRITE, str(tmp_path)], check=True, timeout=600)
    for path in files:
        again = tmp_path / path.name
        assert again.read_bytes() == path.read_bytes(), f"{path.name} differs between processes"
    svg = (d / "fig6_one_ring_safe.svg").read_text()
    assert "<dc:date>" not in svg and "safenav" not in svg.split("<metadata>")[0]


def test_write_all_options(tmp_path):
    files = figures.write_all(tmp_path, width="double", formats=["svg"], dpi=72)
    assert {p.suffix for p in files} == {".svg", ".csv"}
    with pytest.raises(sn.InvalidOptionError):
        figures.write_all(tmp_path, formats=("gif",))
    with pytest.raises(sn.InvalidOptionError):
        figures.write_all(tmp_path, width="wide")


def test_csv_tables_have_fixed_formatting(written):
    d, _ = written
    text = (d / "layers.csv").read_text()
    assert text.splitlines()[0].startswith("panel,layers,found,length,")
    assert text.splitlines()[0].endswith(",body_gap_min,body_gap_min_m,corner_cutting")
    assert "42.313708" in text and "52.012193" in text and "\r" not in text


# ------------------------------------------------------------ greyscale
def lightness(rgb):
    """CIE L* (0 black .. 100 white) of sRGB values in 0..255 (the greyscale of a print)."""
    c = np.asarray(rgb, dtype=float)[..., :3] / 255.0
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    y = lin @ np.array([0.2126, 0.7152, 0.0722])
    return np.where(y > 216 / 24389, 116 * np.cbrt(y) - 16, 24389 / 27 * y)


def _png_lightness(fig, tmp_path, name):
    """Save ``fig`` as PNG (300 dpi), read it back as L*, and a cell -> pixel function."""
    from PIL import Image

    (png,) = sn.plotting.save_figure(fig, name, directory=tmp_path, formats=("png",))
    with Image.open(png) as im:
        L = lightness(np.asarray(im.convert("RGB")))
    h, w = L.shape

    def pixel(ax, grid, cell):
        rows, res = grid.shape[0], grid.resolution
        xy = ((cell[1] + 0.5) * res, (rows - cell[0] - 0.5) * res)
        fx, fy = fig.transFigure.inverted().transform(ax.transData.transform(xy))
        return int((1 - fy) * h), int(fx * w)               # PNG rows run downwards

    return L, pixel


def _sample(L, px, r=0):
    i, j = px
    return L[i - r:i + r + 1, j - r:j + r + 1]


def measure_greyscale(tmp_path):
    """L* of every mark of Figs. 6 and 7 measured on their PNGs (a dict of name -> L*)."""
    g = paper.paper_grid()
    g1, g2 = sn.inflate(g, layers=1), sn.inflate(g, layers=2)
    p1, p2 = sn.astar(g1), sn.astar(g2)
    fig, _ = figures.fig6()
    L, pixel = _png_lightness(fig, tmp_path, "fig6")
    ax = fig.axes[0]
    dist = sn.obstacle_distance(g)
    def far_path(c, path=p1.path, cells=3):
        return np.min(np.abs(path - c).max(axis=1)) > cells

    virtual = [c for c in np.argwhere(g1.virtual) if far_path(c)][:20]
    free = [c for c in np.argwhere(~g1.blocked & (dist > 4)) if far_path(c)][:20]
    obstacle = [(45, 24), (30, 24), (8, 38)]                    # inside three blocks
    d1 = dist[p1.path[:, 0], p1.path[:, 1]]
    line = [c for c, d in zip(p1.path[3:-3], d1[3:-3], strict=False) if d > d1.min()]
    m = {"free": np.median([_sample(L, pixel(ax, g, c)) for c in free]),
         "virtual": np.median([_sample(L, pixel(ax, g, c)) for c in virtual]),
         "obstacle": np.median([_sample(L, pixel(ax, g, c)) for c in obstacle]),
         "safe path": np.median([_sample(L, pixel(ax, g, c)) for c in line]),
         "start": float(_sample(L, pixel(ax, g, g.start))[0, 0]),
         "goal": float(_sample(L, pixel(ax, g, g.goal))[0, 0])}
    ring = [c for c, d in zip(p1.path, d1, strict=False) if d == d1.min()]
    m["closest ring"] = np.median([_sample(L, pixel(ax, g, c), 9).min() for c in ring])
    fig, _ = figures.fig7()
    L, pixel = _png_lightness(fig, tmp_path, "fig7")
    ax = fig.axes[0]
    closed = [c for c in p1.path if g2.virtual[tuple(c)] and far_path(c, p2.path, 2)]
    dots = [_sample(L, pixel(ax, g, c), 3) for c in closed]
    m["closed route"] = np.median([d.min() for d in dots])
    # between the dots the closed cells show, not a white halo
    m["under closed route"] = np.median([d.max() for d in dots])
    m["virtual (fig7)"] = np.median([_sample(L, pixel(ax, g, c)) for c in np.argwhere(g2.virtual)
                                     if far_path(c) and far_path(c, p2.path)][:20])
    return {k: float(v) for k, v in m.items()}


#: Pairs of marks that overlap in the map figures; each must differ by >= 25 L*.
OVERLAPPING = [("free", "virtual"), ("virtual", "obstacle"), ("free", "obstacle"),
               ("safe path", "virtual"), ("safe path", "free"), ("start", "virtual"),
               ("start", "free"), ("goal", "virtual"), ("goal", "free"),
               ("closest ring", "safe path"), ("closest ring", "virtual"),
               ("closed route", "virtual (fig7)"), ("closed route", "free"),
               ("closed route", "safe path")]


def test_greyscale_lightness_of_overlapping_marks(tmp_path):
    m = measure_greyscale(tmp_path)
    for a, b in OVERLAPPING:
        assert abs(m[a] - m[b]) >= 25, f"{a} (L* {m[a]:.1f}) vs {b} (L* {m[b]:.1f})"
    # Fig. 7: the closed route has no white halo over the closed cells
    assert abs(m["under closed route"] - m["virtual (fig7)"]) < 5


# ------------------------------------------------------------ every figure
def _every_figure():
    """(name, kind) of every figure write_all writes, paper and study."""
    return [pytest.param(name, kind, id=stem) for name, (_func, stem, kind) in figures.select().items()]


def _make(name, kind, **options):
    func, _, _ = figures.select()[name]
    with sn.plotting.detached():
        return func(**options)[0] if kind == "paper" else func(**options)


def _colour_only_pairs(fig):
    """Pairs of legend entries told apart by colour alone (same marker, line style, hatch)."""
    from matplotlib.lines import Line2D

    entries = []
    for leg in [*fig.legends, *(ax.get_legend() for ax in fig.axes)]:
        if leg is None:
            continue
        for handle, text in zip(leg.legend_handles, leg.get_texts(), strict=True):
            if isinstance(handle, Line2D):
                marker = handle.get_marker() if handle.get_marker() not in ("", " ", "None", None) \
                    else None
                line = handle.get_linestyle() if handle.get_linestyle() not in ("None", "", " ") \
                    else None
                dashes = tuple(handle._unscaled_dash_pattern[1] or ()) if line else None
                key = ("line", marker, line, dashes)
            else:
                key = ("patch", getattr(handle, "get_hatch", lambda: None)())
            entries.append((text.get_text(), key, handle))
    return [(a, b) for i, a in enumerate(entries) for b in entries[i + 1:] if a[1] == b[1]]


def _handle_lightness(L, fig, handle, renderer):
    """Median L* of the marks of a legend handle, measured on the PNG (background excluded)."""
    bb = handle.get_window_extent(renderer).transformed(fig.transFigure.inverted())
    if not np.isfinite(bb.get_points()).all():
        return None                                                # drawn as nothing
    h, w = L.shape
    i0, i1 = int((1 - bb.y1) * h), int(np.ceil((1 - bb.y0) * h))
    j0, j1 = int(bb.x0 * w), int(np.ceil(bb.x1 * w))
    patch = L[max(i0, 0):i1 + 1, max(j0, 0):j1 + 1]
    ink = patch[patch < 90]                                        # the mark, not the white paper
    return float(np.median(ink)) if ink.size else 100.0


@pytest.mark.parametrize(("name", "kind"), _every_figure())
def test_greyscale_on_every_png_write_all_writes(name, kind, written, tmp_path):
    """Series told apart by colour alone differ by >= 25 L* in the PNG write_all wrote."""
    from PIL import Image

    _, files = written
    stem = figures.select()[name][1]
    (png,) = [p for p in files if p.name == f"{stem}.png"]
    fig = _make(name, kind)
    with sn.plotting.style_context("safenav"):                    # as write_all saves it
        again = sn.plotting.save_figure(fig, stem, directory=tmp_path, formats=FORMATS)[1]
    assert again.read_bytes() == png.read_bytes()                  # the figure measured is that file
    with Image.open(png) as im:
        L = lightness(np.asarray(im.convert("RGB")))
    fig.draw_without_rendering()
    renderer = fig._get_renderer()
    for (la, _, ha), (lb, _, hb) in _colour_only_pairs(fig):
        a, b = (_handle_lightness(L, fig, hd, renderer) for hd in (ha, hb))
        if a is None or b is None:
            continue
        assert abs(a - b) >= 25, f"{stem}: {la!r} (L* {a:.0f}) and {lb!r} (L* {b:.0f})"


@pytest.mark.parametrize(("name", "kind"), _every_figure())
def test_text_at_least_7_pt_at_its_final_width(name, kind):
    import matplotlib as mpl

    for width in ("single", "double"):
        fig = _make(name, kind, width=width)
        fig.draw_without_rendering()
        small = sorted({(t.get_fontsize(), t.get_text()) for t in fig.findobj(mpl.text.Text)
                        if t.get_visible() and t.get_text().strip() and t.get_fontsize() < 7})
        assert not small, f"{name} at {width} width: {small[:5]}"


# ------------------------------------------------------------ widget, reproduce, CLI
def test_explore_and_widget(grid):
    from safenav.interactive import widgets as widgets

    with pytest.warns(FutureWarning, match="removed in safenav 0.4.0"):
        fig, numbers = widgets.explore(grid, 2)
    assert isinstance(fig, Figure) and numbers.loc["k=2", "gap"] == "B"
    with pytest.warns(FutureWarning):
        fig, numbers = widgets.explore(grid, 6)
    assert numbers.loc["k=6", "gap"] == "start/goal inside rings"
    with pytest.warns(FutureWarning):
        _, disc = widgets.explore(grid, 1, mode="disc")
    assert disc.loc["r=1", "found"]
    with pytest.raises(sn.InvalidOptionError, match="mode"), pytest.warns(FutureWarning):
        widgets.explore(grid, 1, mode="oval")
    with pytest.warns(FutureWarning, match="explorer"):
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
    with pytest.raises(NotebookFailed, match=r"00_t\.ipynb: a cell raised ZeroDivisionError"):
        execute_notebook(path, timeout=120)
    assert path.read_bytes() == before                             # a failed run writes nothing


def test_write_all_checks_outputs_before_any_work(tmp_path, monkeypatch):
    drawn = []
    monkeypatch.setattr(figures, "fig1", lambda **kw: drawn.append(kw))
    (tmp_path / "fig6_one_ring_safe.png").mkdir()                  # a folder named like a file
    with pytest.raises(sn.InvalidOptionError, match=r"fig6_one_ring_safe\.png is a folder"):
        figures.write_all(tmp_path)
    (tmp_path / "afile").write_text("")
    with pytest.raises(sn.InvalidOptionError, match="is a file, not a folder"):
        figures.write_all(tmp_path / "afile")
    with pytest.raises(sn.InvalidOptionError, match="no_such_style"):
        figures.write_all(tmp_path / "new", style="no_such_style")
    with pytest.raises(sn.InvalidOptionError, match="unknown figure 'fig10'"):
        figures.write_all(tmp_path / "new", only="fig10")
    with pytest.raises(sn.InvalidOptionError, match="format"):
        figures.write_all(tmp_path / "new", formats="pdf,jpg")
    assert not drawn and not (tmp_path / "new").exists()


def test_write_all_only_and_a_style(tmp_path):
    files = figures.write_all(tmp_path, only="fig2,study_pareto", formats="png",
                              style="ggplot", dpi=50)
    assert [p.name for p in files] == ["fig2_virtual_obstacles.png", "fig2_virtual_obstacles.csv",
                                       "study_pareto.png"]


def test_cli_figures_only_and_style(tmp_path, capsys):
    from safenav.cli import main

    assert main(["figures", "--out", str(tmp_path), "--only", "fig6", "--style", "ggplot",
                 "--format", "png", "--dpi", "50"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig6_one_ring_safe.csv",
                                                          "fig6_one_ring_safe.png"]
    assert main(["figures", "--out", str(tmp_path), "--only", "fig6", "--style", "nope"]) == 2
    assert "style 'nope'" in capsys.readouterr().err
