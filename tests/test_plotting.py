"""safenav.plotting: drawing grids and paths, and byte-reproducible figure files."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import safenav as sn
from safenav import plotting


@pytest.fixture
def grid():
    return sn.inflate(sn.Grid.from_codes([[-1, 0, 0, 0, 0, 0],
                                          [0, 0, 0, 0, 0, 0],
                                          [0, 0, 0, 1, 0, 0],
                                          [0, 0, 0, 0, 0, -2]], resolution=0.5), layers=0)


def _run(code):
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                         text=True, check=True)
    return out.stdout


def test_import_changes_no_global_style_and_opens_no_pyplot():
    out = _run("""
        import sys
        import matplotlib as mpl
        # read the raw values: rcParams["backend"] would import pyplot
        raw = lambda: {k: dict.__getitem__(mpl.rcParams, k) for k in mpl.rcParams}
        before = raw()
        import safenav as sn
        from safenav import plotting, figures
        g = sn.Grid.from_codes([[-1, 0, 1], [0, 0, -2]])
        with plotting.detached():
            fig = plotting.plot_grid(g, [sn.astar(g)])
        pyplot = "matplotlib.pyplot" in sys.modules
        after = raw()
        print([k for k in before if before[k] != after[k]], pyplot, fig.canvas.manager)
    """)
    assert out.strip() == "[] False None"


def test_figures_are_pyplot_figures_without_ax():
    out = _run("""
        import warnings
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import safenav as sn
        g = sn.Grid.from_codes([[-1, 0, 1], [0, 0, -2]])
        fig = sn.plot_grid(g, sn.astar(g))
        fig6, _ = sn.figures.fig6()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")        # Agg: "cannot be shown"
            fig.show()
            plt.show()
        print(plt.get_fignums() == [fig.number, fig6.number])
        fig2, ax = plt.subplots()
        print(sn.plot_grid(g, ax=ax) is fig2, len(plt.get_fignums()))
    """)
    assert out.split() == ["True", "True", "3"]


def test_style_is_a_context_manager():
    import matplotlib as mpl

    size = mpl.rcParams["font.size"]
    with plotting.style(**{"font.size": 5.0}):
        assert mpl.rcParams["font.size"] == 5.0
        assert mpl.rcParams["image.interpolation"] == "nearest"
    assert mpl.rcParams["font.size"] == size


def test_plot_grid_draws_cells_paths_and_markers(grid):
    plan = sn.astar(grid)
    fig = plotting.plot_grid(grid, [plan, plan.path], labels=["a", "b"], title="t")
    ax = fig.axes[0]
    assert ax.get_title() == "t"
    (legend,) = fig.legends                              # outside the axes, under them
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels == ["obstacle", "a", "b", "start", "goal"]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    xy = lines["a"].get_xydata()
    assert np.array_equal(xy, plan.path[:, ::-1])        # x = column, y = row
    assert lines["a"].get_linestyle() != lines["b"].get_linestyle()
    assert lines["a"].get_color() != lines["b"].get_color()
    img = ax.get_images()[0].get_array()
    assert img.shape == (4, 6, 3)
    assert tuple(img[2, 3]) != tuple(img[0, 1])          # obstacle differs from free
    assert ax.get_xlim() == (-0.5, 5.5) and ax.get_ylim() == (3.5, -0.5)   # row 0 on top


def test_virtual_cells_in_red_and_units_in_metres(grid):
    from matplotlib.colors import to_rgb

    g = sn.inflate(grid, layers=1)
    fig = plotting.plot_grid(g, [sn.astar(g)], units="m")
    ax = fig.axes[0]
    img = ax.get_images()[0].get_array()
    r, c = np.argwhere(g.virtual)[0]
    assert np.allclose(img[r, c], to_rgb(plotting.CELL_COLORS["virtual"]))
    assert "virtual obstacle" in [t.get_text() for t in fig.legends[0].get_texts()]
    # the map convention: origin at the bottom-left corner, y up
    assert ax.get_xlim() == (0.0, 3.0) and ax.get_ylim() == (0.0, 2.0)   # 6 x 4 cells of 0.5 m
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    line = next(ln for ln in ax.get_lines() if ln.get_label() == "path 1")
    x, y = line.get_xydata()[0]                          # the start, cell (0, 0): top left
    assert (x, y) == (0.25, 1.75)
    start = next(ln for ln in ax.get_lines() if ln.get_label() == "start")
    assert tuple(start.get_xydata()[0]) == (0.25, 1.75)
    hidden = plotting.plot_grid(g, show_virtual=False).axes[0].get_images()[0].get_array()
    assert np.allclose(hidden[r, c], to_rgb(plotting.CELL_COLORS["free"]))


def test_clearance_heat_map_and_no_path(grid):
    fig = plotting.plot_grid(grid, [sn.astar(grid)], clearance=True, legend=False)
    assert len(fig.axes) == 2                            # the map and its colour bar
    assert fig.axes[0].get_legend() is None and not fig.legends
    label = fig.axes[1].get_ylabel()
    assert "centre distance" in label and "body gap" in label
    blocked = sn.Grid.from_codes([[-1, 1, -2]])
    fig = plotting.plot_grid(blocked, [sn.astar(blocked)], labels=["A*"])
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert texts == ["A*: no path exists"]
    # nothing in the legend that is not drawn
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["obstacle", "start", "goal"]


def test_clearance_accepts_the_objects_the_library_returns(grid):
    plan = sn.astar(grid)
    c = sn.clearance(grid, plan.path)
    a = plotting.plot_grid(grid, plan, clearance=c)      # a Plan and a Clearance
    b = plotting.plot_grid(grid, [plan.path], clearance=True)
    ia, ib = a.axes[0].get_images()[0].get_array(), b.axes[0].get_images()[0].get_array()
    assert np.array_equal(ia, ib) and len(a.axes) == 2
    field = sn.obstacle_distance(grid)
    ic = plotting.plot_grid(grid, clearance=field).axes[0].get_images()[0].get_array()
    assert np.array_equal(ic, ia)
    other = sn.Grid(grid.occupied, resolution=0.1)
    with pytest.raises(sn.InvalidOptionError, match=r"0\.1 m per cell"):
        plotting.plot_grid(grid, clearance=sn.clearance(other, plan.path))
    with pytest.raises(sn.InvalidOptionError, match="shape"):
        plotting.plot_grid(grid, clearance=np.zeros((2, 2)))


def test_every_closest_cell_is_ringed_in_the_legend_colour():
    g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0], [-1, 0, 0, 0, 0, -2], [1, 1, 1, 1, 1, 1]])
    plan = sn.astar(g)
    fig = plotting.plot_grid(g, plan, mark_min=True)
    ax = fig.axes[0]
    (ring,) = [ln for ln in ax.get_lines() if ln.get_label() == "closest to an obstacle"]
    d = sn.clearance(g, plan.path).values
    ties = plan.path[d == d.min()]
    assert len(ties) == len(plan.path) == 6              # the whole path runs along the wall
    assert np.array_equal(np.sort(ring.get_xydata(), axis=0), np.sort(ties[:, ::-1], axis=0))
    (handle,) = [h for h, t in zip(fig.legends[0].legend_handles, fig.legends[0].get_texts(), strict=False)
                 if t.get_text() == "closest to an obstacle"]
    assert handle.get_markeredgecolor() == ring.get_markeredgecolor()
    assert handle.get_marker() == ring.get_marker() == "o"


@pytest.mark.parametrize("rc", ["defaults", "house", "large"])
def test_legend_outside_and_unclipped_under_plain_matplotlib(rc):
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    g = sn.inflate(sn.Grid.from_codes(np.pad([[-1, 0, 0, 1, 0, 0, 0, -2]], ((3, 3), (1, 1)))),
                   layers=1)
    with mpl.rc_context():
        mpl.rcdefaults()
        if rc == "house":
            mpl.rcParams.update(plotting.STYLE)
        if rc == "large":
            mpl.rcParams.update({"font.size": 14, "legend.fontsize": 14})
        for units in ("cells", "m"):
            fig = plotting.plot_grid(g, [sn.astar(g), sn.astar(g).path[::-1]],
                                     labels=["a long label for the first path", "second"],
                                     units=units, mark_min=True, title="t")
            canvas = FigureCanvasAgg(fig)
            canvas.draw()
            r = canvas.get_renderer()
            (leg,) = fig.legends
            box, whole = leg.get_window_extent(r), fig.bbox
            assert whole.x0 - 1 <= box.x0 and box.x1 <= whole.x1 + 1, "legend clipped"
            assert whole.y0 - 1 <= box.y0 and box.y1 <= whole.y1 + 1, "legend clipped"
            ax = fig.axes[0]
            labels = [ax.xaxis.label, ax.yaxis.label, *ax.get_xticklabels()]
            # the legend's content: its box less the (invisible, frameless) border padding
            pad = leg.borderpad * leg.get_texts()[0].get_fontsize() * fig.dpi / 72
            inner = box.padded(-pad)
            for text in labels:
                if text.get_text():
                    assert not inner.overlaps(text.get_window_extent(r)), text.get_text()
            assert not box.overlaps(ax.get_window_extent(r))


def test_plot_grid_validates(grid):
    with pytest.raises(sn.InvalidOptionError, match="labels"):
        plotting.plot_grid(grid, [sn.astar(grid)], labels=["a", "b"])
    with pytest.raises(sn.InvalidOptionError, match="units"):
        plotting.plot_grid(grid, units="inch")
    with pytest.raises(TypeError):
        plotting.plot_grid(np.zeros((3, 3)))


def test_annotate_and_existing_axes(grid):
    fig, axes = plotting.new_figure(3.5, 2, ncols=2)
    out = plotting.plot_grid(grid, ax=axes[1], annotate=True, legend=False)
    assert out is fig
    assert len(axes[1].texts) == grid.shape[0] * grid.shape[1]
    assert {t.get_text() for t in axes[1].texts} == {"-1", "-2", "0", "1"}
    leg = plotting.figure_legend(fig)
    assert [t.get_text() for t in leg.get_texts()] == ["obstacle", "start", "goal"]


def test_flowchart():
    nodes = {"a": {"x": 1, "y": 1.5, "w": 1, "h": 0.3, "text": "A", "kind": "terminal"},
             "b": {"x": 1, "y": 0.5, "w": 1, "h": 0.4, "text": "B?", "kind": "decision",
                   "highlight": True}}
    fig = plotting.plot_flowchart(nodes, [{"src": "a", "dst": "b", "label": "go"}], size=(2, 2))
    ax = fig.axes[0]
    assert {t.get_text() for t in ax.texts} == {"A", "B?", "go"}
    assert len(ax.patches) == 3                          # two nodes and one arrow


def _figure():
    with plotting.style():
        g = sn.inflate(sn.Grid.from_codes([[-1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 0, -2]]), layers=0)
        return plotting.plot_grid(g, [sn.astar(g)], labels=["A*"], clearance=True, title="tiny")


_SAVE = """
    import sys
    import safenav as sn
    from safenav import plotting
    with plotting.style():
        g = sn.Grid.from_codes([[-1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 0, -2]])
        fig = plotting.plot_grid(g, [sn.astar(g)], labels=["A*"], clearance=True, title="tiny")
    plotting.save_figure(fig, "tiny", directory=sys.argv[1], formats=("pdf", "png", "svg"))
"""


def test_save_figure_is_byte_reproducible(tmp_path):
    a, b, c, d = (tmp_path / x for x in "abcd")
    fig = _figure()
    three = ("pdf", "png", "svg")
    files_a = plotting.save_figure(fig, "tiny", directory=a, formats=three)
    files_b = plotting.save_figure(_figure(), "tiny", directory=b, formats=three)
    assert [p.name for p in files_a] == ["tiny.pdf", "tiny.png", "tiny.svg"]
    for pa, pb in zip(files_a, files_b, strict=False):
        assert pa.read_bytes() == pb.read_bytes(), pa.name
    for directory in (c, d):   # two fresh processes
        subprocess.run([sys.executable, "-c", textwrap.dedent(_SAVE), str(directory)], check=True)
    for name in ("tiny.pdf", "tiny.png", "tiny.svg"):
        assert (c / name).read_bytes() == (d / name).read_bytes() == (a / name).read_bytes()


def test_saved_files_hold_no_varying_metadata(tmp_path):
    from PIL import Image

    pdf, png = plotting.save_figure(_figure(), "meta", directory=tmp_path, dpi=150)
    data = pdf.read_bytes()
    for key in (b"/CreationDate", b"/ModDate", b"/Producer", b"/Creator"):
        assert key not in data
    with Image.open(png) as im:
        assert im.size == (525, 585)                     # 3.5 x 3.9 in at 150 dpi
        assert "Software" not in im.info and "Creation Time" not in im.info
    (svg,) = plotting.save_figure(_figure(), "meta", directory=tmp_path, formats=("svg",))
    assert b"<dc:date>" not in svg.read_bytes()


def test_save_figure_writes_where_the_user_is(tmp_path, monkeypatch):
    fig = _figure()
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("SAFENAV_PROJECT_DIR", str(tmp_path / "checkout"))
    assert [p.name for p in plotting.save_figure(fig, "here")] == ["here.pdf", "here.png"]
    assert (tmp_path / "here.pdf").is_file() and (tmp_path / "here.png").is_file()
    assert not (tmp_path / "checkout").exists()          # never the checkout's figures/
    (png,) = plotting.save_figure(fig, "sub/name.png")   # a path; the suffix picks the format
    assert png == tmp_path / "sub" / "name.png" and png.is_file()
    (svg,) = plotting.save_figure(fig, "x", directory=tmp_path / "out", formats=["svg"])
    assert svg == tmp_path / "out" / "x.svg"
    with pytest.raises(sn.InvalidOptionError, match="format"):
        plotting.save_figure(fig, "x", formats=("gif",))
    with pytest.raises(sn.InvalidOptionError, match="dpi"):
        plotting.save_figure(fig, "x", dpi=0)
    with pytest.raises(sn.InvalidOptionError):
        plotting.save_figure(fig, "..")
    with pytest.raises(TypeError):
        plotting.save_figure(fig, 3)


def test_figure_width_and_style_options():
    import matplotlib as mpl

    assert plotting.figure_width("single") == 3.5 and plotting.figure_width("double") == 7.16
    assert plotting.figure_width(4) == 4.0
    with pytest.raises(sn.InvalidOptionError, match="width"):
        plotting.figure_width("triple")
    with pytest.raises(sn.InvalidOptionError):
        plotting.figure_width(-1)
    with pytest.raises(TypeError):
        plotting.figure_width([3.5])
    with plotting.style_context("safenav"):
        assert mpl.rcParams["font.size"] == 7.5
    size = mpl.rcParams["font.size"]
    with plotting.style_context(None):
        assert mpl.rcParams["font.size"] == size
    with plotting.style_context("ggplot"):
        assert mpl.rcParams["axes.grid"]
    with plotting.style_context({"font.size": 9.0}):
        assert mpl.rcParams["font.size"] == 9.0
    with plotting.style_context(["ggplot", "safenav"]):
        assert mpl.rcParams["font.size"] == 7.5 and mpl.rcParams["axes.grid"]
    assert mpl.rcParams["font.size"] == size
    with pytest.raises(sn.InvalidOptionError, match="no_such_style"), \
            plotting.style_context("no_such_style"):
        pass
    with pytest.raises(sn.InvalidOptionError, match="rc parameter"):
        plotting.style_context({"font.sise": 9})
    with pytest.raises(TypeError):
        plotting.style_context(1)


def test_a_style_file(tmp_path):
    import matplotlib as mpl

    path = tmp_path / "mine.mplstyle"
    path.write_text("font.size: 11\naxes.grid: True\n")
    with plotting.style_context(path):
        assert mpl.rcParams["font.size"] == 11.0
    with pytest.raises(sn.InvalidOptionError, match="missing"), \
            plotting.style_context(str(tmp_path / "missing.mplstyle")):
        pass


def test_start_and_goal_drawn_from_the_plan():
    g = sn.Grid.from_codes(np.zeros((4, 5), dtype=int))          # no -1 / -2 cells
    plan = sn.astar(g, start=(0, 0), goal=(3, 4))
    ax = plotting.plot_grid(g, plan).axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert tuple(lines["start"].get_xydata()[0]) == (0.0, 0.0)    # x = col, y = row
    assert tuple(lines["goal"].get_xydata()[0]) == (4.0, 3.0)
    ax = plotting.plot_grid(g, np.array([[1, 1], [2, 2]])).axes[0]  # a bare path: its ends
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert tuple(lines["start"].get_xydata()[0]) == (1.0, 1.0)
    assert tuple(lines["goal"].get_xydata()[0]) == (2.0, 2.0)
    blocked = sn.Grid.from_codes([[0, 1, 0]])
    ax = plotting.plot_grid(blocked, sn.astar(blocked, start=(0, 0), goal=(0, 2))).axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}        # no path: still its query
    assert tuple(lines["goal"].get_xydata()[0]) == (2.0, 0.0)


def test_metres_are_world_coordinates_from_the_origin():
    g = sn.Grid(np.zeros((50, 80), dtype=bool), resolution=0.05, origin=(-2.0, -1.25, 0.0))
    plan = sn.astar(g, start=(49, 0), goal=(0, 79))
    ax = plotting.plot_grid(g, plan, units="m").axes[0]
    assert ax.get_xlim() == (-2.0, 2.0) and ax.get_ylim() == (-1.25, 1.25)
    assert ax.get_images()[0].get_extent() == [-2.0, 2.0, -1.25, 1.25]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert np.allclose(lines["start"].get_xydata()[0], (-1.975, -1.225))  # lower-left cell
    assert np.allclose(lines["goal"].get_xydata()[0], (1.975, 1.225))     # upper-right cell


@pytest.mark.parametrize("rc", ["ggplot", {"axes.grid": True, "axes.grid.which": "both"}])
def test_map_axes_are_never_gridded(rc):
    big = sn.Grid.from_codes(np.pad([[-1] + [0] * 30 + [-2]], ((15, 15), (0, 0))))
    small = sn.Grid.from_codes([[-1, 0, 1], [0, 0, -2]])
    with plotting.style_context(rc):
        fig = plotting.plot_grid(big, clearance=True)
        fig_s, _ = sn.figures.fig6(style=rc)
        small_ax = plotting.plot_grid(small).axes[0]
    fig.draw_without_rendering()
    for ax in (*fig.axes, fig_s.axes[0]):                        # map and colour bar
        for axis in (ax.xaxis, ax.yaxis):
            assert not any(ln.get_visible() for ln in axis.get_gridlines()), ax
            assert not any(t.gridline.get_visible() for t in axis.get_minor_ticks())
    # a small map keeps its line around every cell, on the cell edges only
    for axis in (small_ax.xaxis, small_ax.yaxis):
        assert not any(t.gridline.get_visible() for t in axis.get_major_ticks())
    assert list(small_ax.xaxis.get_minorticklocs()) == [-0.5, 0.5, 1.5, 2.5]


def test_save_figure_refuses_bad_names_before_drawing(tmp_path, monkeypatch):
    fig = _figure()
    monkeypatch.chdir(tmp_path)
    drawn = []
    monkeypatch.setattr(fig, "savefig", lambda *a, **k: drawn.append(a))
    with pytest.raises(sn.InvalidOptionError, match=r"x\.jpg: unknown figure suffix '\.jpg'"):
        plotting.save_figure(fig, "x.jpg")
    (tmp_path / "existing_dir").mkdir()
    with pytest.raises(sn.InvalidOptionError, match="existing_dir is a folder"):
        plotting.save_figure(fig, "existing_dir")
    (tmp_path / "figs.png").mkdir()                              # a folder named like a file
    with pytest.raises(sn.InvalidOptionError, match=r"figs\.png is a folder"):
        plotting.save_figure(fig, "figs", formats="pdf,png")
    (tmp_path / "afile").write_text("")
    with pytest.raises(sn.InvalidOptionError, match="afile is a file, not a folder"):
        plotting.save_figure(fig, "afile/x.png")
    with pytest.raises(sn.InvalidOptionError, match="format"):
        plotting.save_figure(fig, "x", formats="pdf,gif")
    assert drawn == [] and sorted(p.name for p in tmp_path.iterdir()) == [
        "afile", "existing_dir", "figs.png"]
    monkeypatch.undo()
    names = [p.name for p in plotting.save_figure(fig, "one", directory=tmp_path, formats="pdf")]
    assert names == ["one.pdf"]                                  # not the letters p, d, f
    names = [p.name for p in plotting.save_figure(fig, "two", directory=tmp_path,
                                                  formats="svg, PNG")]
    assert names == ["two.svg", "two.png"]
