"""safenav.plotting: drawing grids and paths, and byte-reproducible figure files."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import safenav as sn
from safenav import plotting


@pytest.fixture()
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
        fig = plotting.plot_grid(g, [sn.astar(g)])
        pyplot = "matplotlib.pyplot" in sys.modules
        after = raw()
        print([k for k in before if before[k] != after[k]], pyplot)
    """)
    assert out.strip() == "[] False"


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
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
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
    assert "virtual obstacle" in [t.get_text() for t in ax.get_legend().get_texts()]
    assert ax.get_xlim() == (-0.25, 2.75)                # 6 cells of 0.5 m
    assert ax.get_xlabel() == "x (m)"
    hidden = plotting.plot_grid(g, show_virtual=False).axes[0].get_images()[0].get_array()
    assert np.allclose(hidden[r, c], to_rgb(plotting.CELL_COLORS["free"]))


def test_clearance_heat_map_and_no_path(grid):
    fig = plotting.plot_grid(grid, [sn.astar(grid)], clearance=True, legend=False)
    assert len(fig.axes) == 2                            # the map and its colour bar
    assert fig.axes[0].get_legend() is None
    blocked = sn.Grid.from_codes([[-1, 1, -2]])
    fig = plotting.plot_grid(blocked, [sn.astar(blocked)], labels=["A*"])
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert "no path exists" in texts
    assert "A*: no path" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]


def test_plot_grid_validates(grid):
    with pytest.raises(ValueError, match="labels"):
        plotting.plot_grid(grid, [sn.astar(grid)], labels=["a", "b"])
    with pytest.raises(ValueError, match="units"):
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
    plotting.save_figure(fig, "tiny", directory=sys.argv[1])
"""


def test_save_figure_is_byte_reproducible(tmp_path):
    a, b, c, d = (tmp_path / x for x in "abcd")
    fig = _figure()
    files_a = plotting.save_figure(fig, "tiny", directory=a)
    files_b = plotting.save_figure(_figure(), "tiny", directory=b)
    assert [p.name for p in files_a] == ["tiny.pdf", "tiny.png"]
    for pa, pb in zip(files_a, files_b):
        assert pa.read_bytes() == pb.read_bytes(), pa.name
    for directory in (c, d):   # two fresh processes
        subprocess.run([sys.executable, "-c", textwrap.dedent(_SAVE), str(directory)], check=True)
    for name in ("tiny.pdf", "tiny.png"):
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


def test_save_figure_names_and_default_directory(tmp_path, monkeypatch):
    fig = _figure()
    with pytest.raises(ValueError):
        plotting.save_figure(fig, "sub/name", directory=tmp_path)
    with pytest.raises(ValueError):
        plotting.save_figure(fig, "x", directory=tmp_path, formats=("gif",))
    monkeypatch.setenv("SAFENAV_PROJECT_DIR", str(tmp_path))
    (path,) = plotting.save_figure(fig, "here", formats=("png",))
    assert path == tmp_path / "figures" / "here.png"
