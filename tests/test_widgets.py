"""The explorer without a browser: its model, its figure, its controls and synthetic clicks.

The real-browser checks (JupyterLab and Voilà) are in ``test_browser.py``.
"""

import math

import numpy as np
import pytest
from matplotlib.backend_bases import MouseButton, MouseEvent

import safenav as sn
from safenav.interactive import widgets as widgets
from safenav.interactive.view import (
    ExplorerModel,
    ExplorerPlot,
    axes_rect,
    inflation_limit,
)

pytest.importorskip("ipywidgets")
pytest.importorskip("ipympl")


@pytest.fixture(scope="module")
def paper():
    return sn.paper.paper_grid()


def click(ex, cell, button=MouseButton.LEFT):
    """A synthetic mouse press on the centre of ``cell``, through the canvas like a real one."""
    ax = ex.view.ax
    ex.view.fig.canvas.draw()
    x, y = ax.transData.transform((cell[1], cell[0]))
    event = MouseEvent("button_press_event", ex.view.fig.canvas, x, y, button=button)
    ex.view.fig.canvas.callbacks.process("button_press_event", event)


# ---------------------------------------------------------------- model
def test_model_numbers_come_from_the_library(paper):
    m = ExplorerModel(paper)
    for k in range(4):
        snap = m.compute(layers=k)
        plan = sn.astar(sn.inflate(paper, layers=k))
        assert snap.found and snap.plan.length == plan.length
        assert np.array_equal(snap.plan.path, plan.path)
        row = sn.paper.path_numbers(paper, plan, label=f"k={k}", layers=k)
        assert snap.numbers == row
        assert snap.body == sn.body_clearance(paper, plan.path)
    assert m.compute(layers=1).numbers["gap"] == "A"
    assert m.compute(layers=3).numbers["gap"] == "C"


def test_model_limits_and_closing(paper):
    m = ExplorerModel(paper)
    snap = m.compute(layers=4)
    assert not snap.found and snap.plan.reason == "no_path"
    assert snap.limit == (3, 4)
    limit = sn.planning.bottleneck.max_safe_radius(paper, paper.start, paper.goal)
    assert snap.radius_limit_m == pytest.approx(limit.radius_m)
    text = snap.text()
    assert "no path (no_path)" in text and "k = 3 rings (k = 4 closes the way)" in text
    inside = m.compute(layers=5)
    assert inside.plan is None and "virtual obstacle" in inside.note
    assert "no path searched" in inside.text()


def test_inflation_limit_cases():
    assert inflation_limit(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2)) == (None, 0)
    assert inflation_limit(sn.Grid.from_codes([[0, 0, 0]]), (0, 0), (0, 2)) == (math.inf, None)


def test_disc_and_soft_shapes(paper):
    m = ExplorerModel(paper)
    disc = m.compute(radius_cells=2)
    expected = sn.astar(sn.inflate(paper, radius_m=0.2, metric="euclidean"))
    assert disc.plan.length == expected.length and disc.label == "r=0.2 m"
    soft = m.compute(shape="soft", radius_cells=6, robot_radius_m=0.1)
    assert soft.weights is not None and soft.weights.min() >= 1.0
    w = sn.soft_costmap(paper, inscribed_radius_m=0.1, inflation_radius_m=0.6, cost_scaling_factor=3.0 / 0.5,
                        alpha=10.0)
    assert np.allclose(soft.weights, w)
    assert soft.found and soft.plan.length >= m.classical(paper.start, paper.goal).length


def test_robot_collision_readout(paper):
    m = ExplorerModel(paper)
    classical = m.compute(layers=0, robot_radius_m=0.1)
    assert classical.collides is True and "COLLIDES" in classical.text()   # 0.5 cells from an edge
    safe = m.compute(layers=1, robot_radius_m=0.1)
    assert safe.collides is False and "does not collide" in safe.text()


def test_bad_options_raise(paper):
    m = ExplorerModel(paper)
    with pytest.raises(sn.InvalidOptionError, match="shape"):
        m.compute(shape="oval")
    with pytest.raises(sn.InvalidOptionError, match="layers"):
        m.compute(layers=-1)
    with pytest.raises(sn.InvalidOptionError, match="radius_cells"):
        m.compute(radius_cells=-1)
    with pytest.raises(TypeError, match="layers"):
        m.compute(layers=1.5)
    # one amount, named by its unit: never a radius for rings or rings for a disc
    with pytest.raises(sn.InvalidOptionError, match="rings"):
        m.compute(shape="rings", radius_m=0.2)
    with pytest.raises(sn.InvalidOptionError, match="layers"):
        m.compute(shape="disc", layers=2)
    with pytest.raises(sn.InvalidOptionError, match="not both"):
        m.compute(radius_m=0.2, radius_cells=2)
    with pytest.raises(sn.InvalidOptionError, match="robot_radius_m"):
        m.compute(robot_radius_m=float("nan"))
    with pytest.raises(sn.InvalidQueryError, match="real obstacle"):
        m.compute(start=(0, 0))


# ---------------------------------------------------------------- figure
def test_plot_updates_artists_in_place(paper):
    m = ExplorerModel(paper)
    view = ExplorerPlot()
    view.show(m.compute(layers=1), m)
    ids = {k: id(v) for k, v in view.artists.items()}
    n_artists = len(view.ax.get_children())
    before = view.artists["path"].get_xydata().copy()
    view.show(m.compute(layers=2), m)
    assert {k: id(v) for k, v in view.artists.items()} == ids
    assert len(view.ax.get_children()) == n_artists
    assert not np.array_equal(before, view.artists["path"].get_xydata())
    view.show(m.compute(layers=4), m)
    assert len(view.artists["path"].get_xydata()) == 0
    assert view.artists["message"].get_visible()


def test_axes_rect_keeps_cells_square():
    for shape in ((50, 50), (20, 80), (512, 512), (300, 100)):
        x, y, w, h = axes_rect(shape)
        fw, fh = sn.interactive.view.FIGSIZE
        assert (w * fw) / (h * fh) == pytest.approx(shape[1] / shape[0])
        assert 0 <= x and x + w <= 1 and 0 <= y and y + h <= 1


def test_static_explorer_is_the_widget_code_path(paper):
    static = sn.explorer(layers=2, interactive=False)
    ex = widgets.explorer(layers=2)
    assert static.snapshot.text() in ex.readout_text() == static.readout_text()
    assert static.figure.get_size_inches().tolist() == ex.figure.get_size_inches().tolist()
    assert static.numbers().loc["k=2", "gap"] == "B"
    with pytest.warns(FutureWarning, match=r"explorer_figure is deprecated .* 0\.4\.0; use "
                      r"safenav\.explorer"):
        _, text = widgets.explorer_figure(amount=2)
    assert text == static.snapshot.text()


def test_amount_is_deprecated_for_layers_and_radius(paper):
    m = ExplorerModel(paper)
    with pytest.warns(FutureWarning, match="layers="):
        old = m.compute(shape="disc", amount=2)
    assert old.plan.length == m.compute(radius_cells=2).plan.length
    assert old.radius_m == pytest.approx(0.2) and old.layers is None
    with pytest.warns(FutureWarning, match="Snapshot.layers"):
        assert m.compute(layers=3).amount == 3
    with pytest.warns(FutureWarning, match=r"explorer\(amount=\) is deprecated"):
        ex = widgets.explorer(amount=2, interactive=False)
    assert ex.controls["inflation"].value == 2 and ex.snapshot.layers == 2
    disc = widgets.explorer(radius_m=0.3, interactive=False)
    assert disc.controls["shape"].value == "disc" and disc.controls["inflation"].value == 3
    assert disc.controls["inflation"].description == "radius cells"


# ---------------------------------------------------------------- widget
def test_widget_parts_and_classes():
    ex = widgets.explorer()
    c = ex.controls
    assert "safenav-inflation" in c["inflation"]._dom_classes
    assert "safenav-readout" in c["readout"]._dom_classes
    assert "safenav-plot" in c["plot"]._dom_classes
    assert c["plot"] is ex.view.fig.canvas                     # the ipympl canvas itself
    assert c["inflation"].continuous_update is False
    assert c["inflation"].max == ex.model.max_amount >= 4
    assert c["plot"].toolbar_visible is False and c["plot"].resizable is False
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_slider_redraws_and_closes(paper):
    ex = widgets.explorer()
    first = ex.readout_text()
    path1 = ex.view.artists["path"].get_xydata().copy()
    ex.controls["inflation"].value = 2
    assert ex.readout_text() != first and "k=2" in ex.readout_text()
    assert not np.array_equal(path1, ex.view.artists["path"].get_xydata())
    ex.controls["inflation"].value = 4
    assert "no path" in ex.readout_text()
    ex.controls["shape"].value = "soft"
    assert "path found" in ex.readout_text()                   # a soft cost never closes a gap


def test_click_places_start_and_goal(paper):
    ex = widgets.explorer()
    click(ex, (30, 10))
    assert ex.start == (30, 10) and "start (30, 10)" in ex.readout_text()
    assert ex.controls["start"].value == "30, 10"
    assert ex.snapshot.plan.start == (30, 10)
    click(ex, (10, 40), button=MouseButton.RIGHT)
    assert ex.goal == (10, 40) and "goal (10, 40)" in ex.readout_text()
    ex.controls["click"].value = "goal"
    click(ex, (12, 42))
    assert ex.goal == (12, 42) and ex.start == (30, 10)


def test_click_on_an_obstacle_changes_nothing(paper):
    ex = widgets.explorer()
    before = ex.start
    click(ex, (0, 0))
    assert ex.start == before
    assert "(0, 0) is a real obstacle: the start stays at (40, 5)" in ex.readout_text()


def test_typed_endpoints_and_errors():
    ex = widgets.explorer()
    ex.controls["start"].value = "20, 10"
    assert ex.start == (20, 10)
    ex.controls["goal"].value = "oops"
    assert ex.goal == (36, 44) and "goal must be two whole numbers" in ex.readout_text()
    ex.controls["goal"].value = "99, 99"
    assert ex.goal == (36, 44) and "outside" in ex.readout_text()


def test_map_choice_random_and_file(tmp_path):
    ex = widgets.explorer()
    ex.controls["map"].value = "random"
    g = ex.model.grid
    s, t = sn.random_queries(sn.random_map((50, 50), density=0.2, seed=0, resolution=0.1), 1,
                             min_distance_cells=25, seed=0)[0]
    assert (ex.start, ex.goal) == (s, t) and g.shape == (50, 50)
    ex.controls["seed"].value = 3
    assert ex.model.grid != g
    ex.controls["map"].value = "file"
    ex.controls["path"].value = str(tmp_path / "missing.map")
    assert "could not load the map" in ex.readout_text() and "file not found" in ex.readout_text()
    bad = tmp_path / "bad.csv"
    bad.write_text("0,0,x\n")
    ex.controls["path"].value = str(bad)
    assert "could not load the map" in ex.readout_text()
    good = tmp_path / "room.csv"
    good.write_text("-1,0,0,0\n0,1,1,0\n0,0,0,-2\n")
    ex.controls["path"].value = str(good)
    assert ex.model.grid.shape == (3, 4) and (ex.start, ex.goal) == ((0, 0), (2, 3))
    assert "loaded" in ex.readout_text() and "could not" not in ex.readout_text()
    ex.controls["inflation"].value = 0
    assert "path found: length 5.00 cells" in ex.readout_text()
    ex.controls["map"].value = "paper"
    assert ex.model.grid.shape == (50, 50)


def test_map_without_endpoints_gets_a_seeded_pair():
    g = sn.random_map((30, 30), density=0.1, seed=5)
    ex = widgets.explorer(g)
    assert ex.controls["map"].value == "given"
    assert "has no start/goal" in ex.readout_text()
    assert (ex.start, ex.goal) == tuple(sn.random_queries(g, 1, min_distance_cells=7.5, seed=0)[0])


def test_image_fallback_without_canvas():
    ex = widgets.explorer(interactive=False)
    assert ex.canvas is None and len(ex.controls["plot"].outputs) == 1
    ex.controls["inflation"].value = 2
    assert len(ex.controls["plot"].outputs) == 1


def test_toggles_change_the_image(paper):
    ex = widgets.explorer()
    img = ex.view.artists["image"].get_array().copy()
    ex.controls["heat"].value = True
    assert not np.array_equal(img, ex.view.artists["image"].get_array())
    ex.controls["classical"].value = False
    assert len(ex.view.artists["classical"].get_xydata()) == 0
    ex.controls["virtual"].value = False
    red = np.array([213, 94, 0])
    assert not (ex.view.artists["image"].get_array() == red).all(axis=-1).any()


def test_old_static_view_still_works_and_warns(paper):
    with pytest.warns(FutureWarning, match=r"safenav\.explore is deprecated and will be removed in "
                      r"safenav 0\.4\.0; use safenav\.explorer\(grid, layers=k\)"):
        _, numbers = widgets.explore(paper, 2)
    assert numbers.loc["k=2", "gap"] == "B"
    with pytest.warns(FutureWarning, match=r"inflation_explorer is deprecated .*explorer\(grid\)"):
        box = widgets.inflation_explorer(paper, max_layers=3)
    assert box.children[0].children[0].max == 3


def test_building_an_explorer_keeps_the_users_pyplot_backend(paper):
    """ipympl's first import switches pyplot's backend; the explorer puts the user's back."""
    import subprocess
    import sys

    code = ("import matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt; "
            "import safenav as sn; sn.explorer(); print(matplotlib.get_backend(), "
            "type(plt.figure().canvas).__name__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["Agg", "FigureCanvasAgg"], out.stdout + out.stderr
    with pytest.warns(FutureWarning):
        sn.explore(paper, 1)


# ---------------------------------------------------------------- editing and stepping
def test_clicks_draw_and_erase_walls():
    g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, -2]])
    ex = widgets.explorer(g, layers=0)
    assert ex.snapshot.plan.length == pytest.approx(2 * math.sqrt(2) + 2)
    ex.controls["click"].value = "wall"
    for cell in ((0, 2), (1, 2)):
        click(ex, cell)
    assert ex.model.grid.occupied[0, 2] and ex.model.grid.occupied[1, 2]
    assert "wall drawn at (1, 2)" in ex.readout_text()
    plan = ex.snapshot.plan
    assert plan.length == sn.astar(ex.model.grid, (0, 0), (2, 4)).length
    assert (2, 2) in map(tuple, plan.path.tolist())          # around the new wall's end
    assert (ex.start, ex.goal) == ((0, 0), (2, 4))
    click(ex, (2, 4))                                         # a wall on the goal is refused
    assert not ex.model.grid.occupied[2, 4] and "is the goal" in ex.readout_text()
    ex.controls["click"].value = "erase"
    click(ex, (1, 2))
    assert not ex.model.grid.occupied[1, 2] and "wall erased at (1, 2)" in ex.readout_text()
    with pytest.raises(sn.InvalidQueryError, match="outside"):
        ex.edit((9, 9))


def test_step_through_button_opens_the_step_view():
    g = sn.Grid.from_codes([[-1, 0, 0, 0], [0, 1, 1, 0], [0, 0, 0, -2]])
    ex = widgets.explorer(g, layers=0)
    ex.controls["algorithm"].value = "dijkstra"
    ex.controls["step"].click()
    out = ex.controls["stepview"]
    assert len(out.outputs) == 1 and "step-through: Dijkstra" in ex.readout_text()
    box = ex.stepview
    picks = len(sn.teaching.PaperSearch(g, algorithm="dijkstra").history())
    assert box.slider.max == picks
    ex.controls["diagonal"].value = "never"
    assert ex.snapshot.plan.length == sn.astar(g, diagonal="never").length
    ex.controls["start"].value = "0, 3"
    ex.controls["inflation"].value = 1                        # the start is now virtual
    ex.step_through()
    assert "no step-through" in ex.readout_text() and len(out.outputs) == 0
