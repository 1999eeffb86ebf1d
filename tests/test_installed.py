"""What a user of an installed wheel does, in a folder of their own (``.ci/run`` runs this file alone).

``tools/wheel_check.sh`` builds the wheel, installs it outside the checkout
(with the pinned and with the lowest allowed versions), copies this file and
one lab to a temporary folder and runs it there, so ``import safenav`` is the
installed package and no checkout file is in reach.  In the checkout it runs
with the rest of the suite.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import safenav as sn

HERE = Path(__file__).resolve().parent
LABS = Path(os.environ.get("SAFENAV_LABS", HERE.parent / "notebooks" / "labs"))
LAB_NAMES = sorted(p.name for p in LABS.glob("0*.ipynb")) if LABS.is_dir() else []


def test_safenav_is_the_installed_package():
    expected = os.environ.get("SAFENAV_EXPECT_INSTALLED")
    if not expected:
        pytest.skip("run by tools/wheel_check.sh against an installed wheel")
    assert Path(sn.__file__).resolve().is_relative_to(Path(expected).resolve()), sn.__file__


def test_the_paper_map_is_package_data(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    grid = sn.paper.paper_grid()
    assert grid.shape == (50, 50) and grid.resolution == 0.1 and grid.start == (40, 5)
    assert grid == sn.paper.paper_environment()
    assert sn.study.read_table("study_outcomes.csv").shape[0] > 0
    assert list(tmp_path.iterdir()) == []


def test_the_quick_start_runs_in_an_empty_folder_and_writes_nothing(tmp_path):
    readme = HERE.parent / "README.md"
    code = None
    if readme.is_file():
        body = readme.read_text(encoding="utf-8").split("## Quick start", 1)[1]
        code = re.search(r"```python\n(.*?)```", body, re.DOTALL).group(1)
    else:  # installed-package run: the same calls
        code = ("import safenav as sn\ngrid = sn.paper.paper_grid()\nsafe = sn.astar(sn.inflate(grid, layers=1))\n"
                "print(len(safe.path), round(safe.length_m, 2))\nfig = sn.plot_grid(grid, [safe])\n")
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300, env=env, check=False)
    assert done.returncode == 0, done.stderr
    assert "40" in done.stdout and "4.48" in done.stdout
    assert list(tmp_path.iterdir()) == []


def test_the_explorer_constructs(tmp_path, monkeypatch):
    pytest.importorskip("ipywidgets")
    monkeypatch.chdir(tmp_path)
    app = sn.explorer()
    assert app is not None
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("n", range(1, 10))
def test_every_paper_figure_renders(n, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    monkeypatch.chdir(tmp_path)
    fig, numbers = getattr(sn.figures, f"fig{n}")()
    assert isinstance(fig, Figure) and len(fig.axes) >= 1
    fig.canvas.draw()
    assert numbers is not None
    assert list(tmp_path.iterdir()) == []


def test_write_all_writes_where_it_is_told(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    files = sn.figures.write_all("elsewhere", formats=("svg",))
    assert files and all(p.parent == Path("elsewhere") for p in files)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["elsewhere"]


def test_a_plan_in_world_metres_on_a_ros_map(tmp_path):
    occ = np.zeros((50, 80), bool)
    occ[10:40, 40] = True
    occ[5, 5] = True
    sn.save_map(sn.Grid(occ, resolution=0.05, origin=(-2.0, -1.25, 0.0)), tmp_path / "office.yaml")
    g = sn.load_map(tmp_path / "office.yaml")
    plan = sn.shortest_path(sn.inflate(g, robot_radius_m=0.1), start_m=(-1.5, 0.3), goal_m=(1.7, -0.4))
    assert plan.found and not sn.collides(g, plan.path, sn.DiscRobot(radius_m=0.1))
    assert plan.xy[0] == pytest.approx(g.to_world(*plan.start)) and (plan.xy[:, 0] > -2).all()


@pytest.mark.parametrize("name", LAB_NAMES or ["(no labs)"])
def test_every_lab_executes(name, tmp_path):
    """Each instructor notebook runs from the installed package in an empty folder and writes nothing."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    if not os.environ.get("SAFENAV_EXPECT_INSTALLED"):
        pytest.skip("in the checkout nbval executes the labs; tools/wheel_check.sh runs this on the wheel")
    if not LAB_NAMES:
        pytest.skip(f"no lab notebooks in {LABS} (set SAFENAV_LABS)")
    nb = nbformat.read(LABS / name, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", ())
              if o.get("output_type") == "error"]
    assert errors == []
    assert list(tmp_path.iterdir()) == []
