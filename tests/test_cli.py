"""The command line (safenav.cli): arguments, messages, outputs, exit status."""

import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

import safenav as sn
from conftest import MOVINGAI_MAPS, REPO
from safenav import cli
from safenav.cli import main

PAPER = REPO / "safenav" / "paper" / "data" / "paper_env.txt"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def write_codes(path, rows):
    path.write_text("\n".join(",".join(str(v) for v in r) for r in rows) + "\n")
    return path


def wall_map(tmp_path, door):
    """A 7 x 9 map: a wall in column 4 with the rows ``door`` open; start left, goal right."""
    rows = [[0] * 9 for _ in range(7)]
    for r in range(7):
        if r not in door:
            rows[r][4] = 1
    rows[3][0], rows[3][8] = -1, -2
    return write_codes(tmp_path / "wall.csv", rows)


@pytest.fixture(autouse=True)
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)


# --------------------------------------------------------------- help texts
def test_plan_help_lists_every_suffix_the_loader_takes(capsys):
    from safenav.maps.formats import SUFFIXES

    code, out, _ = run(capsys, "plan", "--help")
    assert code == 0
    text = " ".join(out.split())
    for suffix in SUFFIXES:
        assert suffix in text, suffix
    for flag in ("--scenario", "--row", "--radius-m", "--robot-radius-m", "--method", "--resolution",
                 "--path-out", "--on-virtual", "--no-figure"):
        assert flag in text


def test_figures_help_says_what_it_writes(capsys):
    code, out, _ = run(capsys, "figures", "--help")
    text = " ".join(out.split())
    assert code == 0 and "every figure" not in text
    import safenav.figures

    assert "safenav.figures.FIGURES" in text and "(fig1 ... fig9," in text
    assert ("study_figures" in text) == hasattr(safenav.figures, "study_figures")
    for flag in ("--width single|double|INCHES", "--format pdf,svg,png", "--dpi N", "--out DIR"):
        assert flag in text


def test_console_script_and_module_both_run():
    exe = shutil.which("safenav")
    if exe is None:
        pytest.skip("the safenav console script is not on PATH (safenav not installed with pip)")
    for cmd in ([exe, "--help"], [sys.executable, "-m", "safenav", "--help"]):
        done = subprocess.run(cmd, check=False, capture_output=True, text=True, timeout=120)
        assert done.returncode == 0 and "plan" in done.stdout and not done.stderr


# --------------------------------------------------------------- bad input
BAD = [
    (["plan", PAPER, "--out", "x.jpg"], "--out x.jpg: unknown figure format '.jpg'"),
    (["plan", PAPER, "--path-out", "p.txt"], "--path-out p.txt: expected a .csv or .json"),
    (["plan", PAPER, "--out", "nowhere/x.png"], "folder nowhere does not exist"),
    (["plan", "missing.txt"], "missing.txt: file not found"),
    (["plan", "map.xyz"], "unknown format (suffix '.xyz'); expected one of .map"),
    (["plan", PAPER, "--layers", "-1"], "argument --layers: expected a whole number >= 0"),
    (["plan", PAPER, "--layers", "two"], "argument --layers"),
    (["plan", PAPER, "--layers", "1", "--radius-m", "0.2"], "give --layers or --radius-m, not both"),
    (["plan", PAPER, "--radius-m", "-0.2"], "argument --radius-m: expected a finite number > 0"),
    (["plan", PAPER, "--radius-m", "nan"], "argument --radius-m"),
    (["plan", PAPER, "--resolution", "0"], "argument --resolution: expected a finite number > 0"),
    (["plan", PAPER, "--robot-radius-m", "inf"], "argument --robot-radius-m"),
    (["plan", PAPER, "--method", "dijkstra"], "argument --method: invalid choice: 'dijkstra'"),
    (["plan", PAPER, "--on-virtual", "ignore"], "argument --on-virtual: invalid choice"),
    (["plan", PAPER, "--start", "1,x"], "argument --start: expected ROW,COL"),
    (["plan", PAPER, "--start", "-3,5"], "start (-3, 5) is outside the grid of 50 rows x 50 columns"),
    (["plan", PAPER, "--start", "0,0"], "start (0, 0) is on a real obstacle"),
    (["plan", PAPER, "--row", "3"], "--row needs --scenario FILE"),
    (["plan", PAPER, "--scenario", "none.scen", "--row", "1"], "--scenario none.scen: file not found"),
    (["plan", PAPER, "--out", "a.png", "--no-figure"], "give --out or --no-figure, not both"),
    (["plan", PAPER, "--layers", "8"], "start (40, 5) is on a virtual obstacle"),
    (["plan"], "the following arguments are required: map"),
    ([], "the following arguments are required"),
    (["plot"], "argument {plan,figures,reproduce}: invalid choice: 'plot'"),
    (["figures", "--format", "pdf,gif"], "argument --format: expected a comma-separated list"),
    (["figures", "--width", "triple"], "argument --width: expected single, double or a width"),
    (["figures", "--dpi", "0"], "argument --dpi: expected a whole number > 0"),
    (["reproduce", "--timeout", "-5"], "argument --timeout"),
]


@pytest.mark.parametrize(("argv", "words"), BAD, ids=[" ".join(map(str, a[0]))[-40:] for a in BAD])
def test_every_user_error_is_one_line_with_status_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert err.startswith("safenav") and ": error: " in err and "Traceback" not in err
    assert words in err
    assert out == "", "a user error must be found before any work is done"


@pytest.mark.parametrize(("name", "text", "words"), [
    ("bad.yaml", "image: nothere.pgm\nresolution: 0.05\n", "bad.yaml: key 'origin' is missing"),
    ("bad.csv", "1,2,x\n", "bad.csv, line 1: non-integer token 'x'"),
    ("empty.map", "", "empty.map"),
])
def test_malformed_map_files_are_one_line_errors(capsys, tmp_path, name, text, words):
    (tmp_path / name).write_text(text)
    code, out, err = run(capsys, "plan", name)
    assert code == 2 and out == "" and err.count("\n") == 1 and words in err


def test_a_folder_is_not_a_map(capsys, tmp_path):
    (tmp_path / "rooms.map").mkdir()
    code, _, err = run(capsys, "plan", "rooms.map")
    assert code == 2 and "map rooms.map: is a folder, not a map file" in err


def test_a_bad_output_suffix_fails_before_planning(capsys, tmp_path):
    code, out, _ = run(capsys, "plan", PAPER, "--out", "x.jpg", "--path-out", "p.csv")
    assert code == 2 and out == "" and not list(tmp_path.iterdir())


def test_the_scenario_must_belong_to_the_map(capsys, tmp_path):
    scen = tmp_path / "other.map.scen"
    scen.write_text("version 1\n0\tother.map\t50\t50\t5\t40\t44\t36\t45.0\n")
    code, _, err = run(capsys, "plan", PAPER, "--scenario", scen, "--row", 0)
    assert code == 2 and "row 0 is for map other.map, not paper_env.txt" in err
    code, _, err = run(capsys, "plan", PAPER, "--scenario", scen, "--row", 1)
    assert code == 2 and "--row 1: other.map.scen has 1 rows (0..0)" in err


def test_a_map_without_start_says_which_flag_to_pass(capsys, tmp_path):
    path = write_codes(tmp_path / "free.csv", [[0, 0, 0], [0, 0, 0]])
    code, _, err = run(capsys, "plan", path, "--goal", "1,2")
    assert code == 2 and "free.csv has no start cell (code -1): pass --start ROW,COL" in err


# --------------------------------------------------------------- messages
def test_messages_name_the_flag_not_the_python_keyword(capsys, tmp_path):
    path = wall_map(tmp_path, door={2, 3, 4})
    code, _, err = run(capsys, "plan", path, "--goal", "1,5", "--layers", "1")
    assert code == 2 and "goal (1, 5) is on a virtual obstacle" in err and "the goal lies" in err
    assert "--on-virtual escape" in err and "on_virtual" not in err
    assert "--layers" in err and "--radius-m" in err
    code, out, _ = run(capsys, "plan", path, "--goal", "1,5", "--layers", "1", "--on-virtual", "escape",
                       "--no-figure")
    assert code == 0 and "on_virtual" not in out


def test_version(capsys):
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out == f"safenav {sn.__version__}\n"


def test_cli_words():
    assert cli.cli_words("or on_virtual='escape'.") == "or --on-virtual escape."
    assert cli.cli_words('with on_virtual="raise"') == "with --on-virtual raise"


@pytest.mark.parametrize(("door", "layers", "opens"), [({3}, 1, 0), ({2, 3, 4}, 2, 1), ({1, 2, 3, 4, 5}, 3, 2)])
def test_no_path_says_the_rings_closed_it_and_which_k_opens_it(capsys, tmp_path, door, layers, opens):
    path = wall_map(tmp_path, door)
    grid = sn.load_map(path)
    assert sn.astar(sn.inflate(grid, layers=opens)).found          # the k the message names opens it
    assert not sn.astar(sn.inflate(grid, layers=opens + 1)).found  # and it is the largest
    assert sn.max_safe_inflation(grid, grid.start, grid.goal).layers == opens
    code, out, err = run(capsys, "plan", path, "--layers", layers, "--no-figure")
    ring = "ring of virtual obstacles closes" if layers == 1 else "rings of virtual obstacles close"
    assert code == 1 and err == ""
    assert f"no path: the {layers} {ring} every way from start to goal" in out
    assert f"--layers {opens} is the most that leaves one" in out


def test_no_path_without_rings_blames_the_walls(capsys, tmp_path):
    path = wall_map(tmp_path, door=set())
    grid = sn.load_map(path)
    assert sn.max_safe_inflation(grid, grid.start, grid.goal).layers is None
    code, out, _ = run(capsys, "plan", path, "--layers", 1, "--no-figure")
    assert code == 1 and "no path, even without virtual obstacles" in out
    code, out, _ = run(capsys, "plan", path, "--layers", 0, "--no-figure")
    assert code == 1 and "the real obstacles separate start and goal" in out


def test_no_path_with_a_radius_names_the_critical_radius(capsys, tmp_path):
    path = wall_map(tmp_path, door={2, 3, 4})
    grid = sn.load_map(path, resolution=0.1)
    crit = sn.max_safe_radius(grid, grid.start, grid.goal).radius_m
    code, out, _ = run(capsys, "plan", path, "--resolution", 0.1, "--radius-m", 0.25, "--no-figure")
    assert code == 1 and f"any --radius-m below {crit:.4g} leaves one" in out
    code, out, _ = run(capsys, "plan", path, "--resolution", 0.1, "--radius-m", 0.9 * crit, "--no-figure")
    assert code == 0 and "path of" in out


def test_merge_scaffolding_is_gone():
    # the command line calls sn.max_safe_inflation and sn.inflate itself: one implementation each
    assert not hasattr(cli, "safe_layers") and not hasattr(cli, "inflate_radius_m")


# --------------------------------------------------------------- results
def test_plan_prints_writes_the_figure_and_the_path(capsys, tmp_path):
    code, out, err = run(capsys, "plan", PAPER, "--layers", 2, "--out", "k2.png",
                         "--path-out", "path.csv", "--method", "astar")
    assert code == 0 and err == ""
    grid = sn.load_map(PAPER)
    plan = sn.astar(sn.inflate(grid, layers=2))
    c = sn.clearance(grid, plan)
    lines = out.splitlines()
    assert lines[0] == "paper_env.txt: 50 x 50 cells of 0.1 m, 2 rings, 787 virtual cells"
    assert lines[1] == plan.message + " [astar]"
    assert lines[2].startswith(f"clearance from real obstacles: min {c.min:.4g} cells ({c.min_m:.4g} m)")
    assert lines[-2:] == ["wrote path.csv", "wrote k2.png"]
    assert (tmp_path / "k2.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.DictReader((tmp_path / "path.csv").read_text().splitlines()))
    assert [(int(r["row"]), int(r["col"])) for r in rows] == [tuple(p) for p in plan.path.tolist()]
    assert float(rows[-1]["s_m"]) == pytest.approx(plan.length_m, abs=1e-6)


def test_path_out_json_and_method_auto(capsys, tmp_path):
    code, out, _ = run(capsys, "plan", PAPER, "--no-figure", "--path-out", "p.json")
    assert code == 0 and "[astar]" in out and not (tmp_path / "paper_env_k1.png").exists()
    doc = json.loads((tmp_path / "p.json").read_text())
    plan = sn.astar(sn.inflate(sn.load_map(PAPER), layers=1))
    assert doc["found"] and doc["layers"] == 1 and doc["resolution_m"] == 0.1
    assert doc["length_cells"] == pytest.approx(plan.length)       # JPS: the same optimal length
    assert doc["length_m"] == pytest.approx(plan.length_m)
    assert len(doc["cells"]) == len(doc["s_m"]) and doc["cells"][0] == list(plan.start)


def test_default_figure_name_and_both_formats(capsys, tmp_path):
    assert run(capsys, "plan", PAPER, "--layers", 0)[0] == 0
    assert (tmp_path / "paper_env_k0.png").is_file()
    assert run(capsys, "plan", PAPER, "--out", "both")[0] == 0
    assert (tmp_path / "both.pdf").is_file() and (tmp_path / "both.png").is_file()


def test_resolution_override_changes_the_metres(capsys):
    code, out, _ = run(capsys, "plan", PAPER, "--resolution", 0.5, "--no-figure")
    plan = sn.astar(sn.inflate(sn.load_map(PAPER), layers=1))
    assert code == 0 and "cells of 0.5 m" in out and f"({plan.length * 0.5:.4g} m)" in out


def test_robot_radius_collision_and_body_clearance(capsys):
    grid = sn.load_map(PAPER)
    plan = sn.astar(sn.inflate(grid, layers=2))
    body_m = sn.body_clearance(grid, plan) * grid.resolution
    code, out, _ = run(capsys, "plan", PAPER, "--layers", 2, "--no-figure", "--robot-radius-m", 0.9 * body_m)
    assert code == 0 and f"no collision (body clearance {body_m:.4g} m," in out
    code, out, _ = run(capsys, "plan", PAPER, "--layers", 2, "--no-figure", "--robot-radius-m", 1.1 * body_m)
    assert code == 1 and "COLLIDES" in out


def test_negative_looking_cells_are_accepted_as_values():
    assert cli._join_negative_cells(["plan", "m.txt", "--start", "-3,5", "--goal", "-1,-1"]) == \
        ["plan", "m.txt", "--start=-3,5", "--goal=-1,-1"]


# --------------------------------------------------------------- Moving AI
@pytest.mark.parametrize("name", sorted(MOVINGAI_MAPS))
def test_scenario_rows_reproduce_the_benchmark_optimum(capsys, tmp_path, movingai_dir, name):
    """The last (longest) row and a middle row of each map: the .scen optimum, x,y converted."""
    scen = movingai_dir / f"{name}.scen"
    rows = sn.load_scenarios(scen)
    for row in (len(rows) - 1, len(rows) // 2):
        code, out, err = run(capsys, "plan", movingai_dir / name, "--scenario", scen, "--row", row,
                             "--layers", 0, "--no-figure", "--path-out", "p.json")
        assert code == 0 and err == "", err
        s = rows[row]
        doc = json.loads((tmp_path / "p.json").read_text())
        assert doc["start"] == list(s.start) and doc["goal"] == list(s.goal)
        assert doc["length_cells"] == pytest.approx(s.optimal_length, abs=1e-4)
        assert f"Moving AI optimum (no rings): {s.optimal_length:.8g} cells" in out
        assert "(equal to it)" in out
        assert f"x,y = {s.start[1]},{s.start[0]}" in out


def test_one_ring_closes_the_room_doors_and_the_message_says_so(capsys, movingai_dir):
    """The newcomer's first try on 8room_000: one ring closes every 1-cell door."""
    name = "room/8room_000.map"
    scen = movingai_dir / f"{name}.scen"
    grid = sn.load_map(movingai_dir / name)
    ringed = sn.inflate(grid, layers=1)
    rows = sn.load_scenarios(scen)
    row = next(i for i in range(len(rows) - 1, 0, -1)
               if not ringed.virtual[rows[i].start] and not ringed.virtual[rows[i].goal])
    s = rows[row]
    assert not sn.shortest_path(ringed, s.start, s.goal).found
    assert sn.shortest_path(grid, s.start, s.goal).found
    code, out, err = run(capsys, "plan", movingai_dir / name, "--scenario", scen, "--row", row, "--no-figure")
    assert code == 1 and err == ""
    assert "no path: the 1 ring of virtual obstacles closes every way from start to goal" in out
    assert "--layers 0 is the most that leaves one" in out


# --------------------------------------------------------------- figures
def test_figures_passes_only_the_options_given(capsys, monkeypatch, tmp_path):
    import safenav.figures

    calls = []

    def write_all_new(directory=None, *, width="single", formats=("pdf", "png"), dpi=300, style=None):
        calls.append((directory, width, formats, dpi))
        return []

    monkeypatch.setattr(safenav.figures, "write_all", write_all_new)
    code, out, _ = run(capsys, "figures", "--out", tmp_path, "--dpi", 72)
    assert code == 0 and calls == [(tmp_path, "single", ("pdf", "png"), 72)] and out == ""
    calls.clear()
    assert run(capsys, "figures", "--width", "double", "--format", "svg,PDF,svg")[0] == 0
    assert run(capsys, "figures", "--width", "4.5")[0] == 0
    # without --out: figures/ in the current folder (a temporary folder here), never the checkout
    assert calls == [(Path("figures"), "double", ("svg", "pdf"), 300), (Path("figures"), 4.5, ("pdf", "png"), 300)]


@pytest.mark.parametrize(("argv", "fragment"), [
    (["figures", "--out", "no/such/dir"], "--out no/such/dir: folder no/such does not exist"),
    (["figures", "--out", "figs.png"], "--out figs.png: a folder is expected, but the name ends in '.png'"),
    (["figures", "--out", "a_file"], "--out a_file: is a file, not a folder"),
    (["plan", PAPER, "--out", "a_folder"], "--out a_folder: is a folder"),
    (["plan", PAPER, "--out", "nodir/x.png"], "--out nodir/x.png: folder nodir does not exist"),
    (["plan", PAPER, "--path-out", "a_folder.csv"], "--path-out a_folder.csv: is a folder"),
])
def test_output_paths_are_refused_before_any_work(capsys, tmp_path, monkeypatch, argv, fragment):
    import safenav.figures

    (tmp_path / "a_file").write_text("x")
    (tmp_path / "a_folder").mkdir()
    (tmp_path / "a_folder.csv").mkdir()
    monkeypatch.setattr(safenav.figures, "write_all", lambda *a, **k: pytest.fail("work was done"))
    before = sorted(p.name for p in tmp_path.iterdir())
    code, _, err = run(capsys, *argv)
    assert code == 2 and fragment in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before       # nothing created


def test_figures_out_dir_writes_into_it_and_nothing_else(capsys, tmp_path, monkeypatch):
    import safenav.figures

    monkeypatch.setattr(safenav.figures, "FIGURES", dict(list(safenav.figures.FIGURES.items())[:1]))
    monkeypatch.setattr(safenav.figures, "study_figures", dict)
    code, _, err = run(capsys, "figures", "--out", "mine", "--format", "svg")
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine"]
    assert sorted(p.name for p in (tmp_path / "mine").iterdir()) == [
        "fig1_classical_astar_flow.csv", "fig1_classical_astar_flow.svg", "layers.csv"]


# --------------------------------------------------------------- reproduce
def tiny_notebooks(folder):
    folder.mkdir()
    (folder / "labs").mkdir()
    for name in ("01_b.ipynb", "00_a.ipynb", "labs/00_lab.ipynb"):
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("print(6 * 7)"),
                                             nbformat.v4.new_code_cell("x = 1")])
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, folder / name)
    return folder


def test_reproduce_bars_no_kernel_warning_study_first(capfd, monkeypatch, tmp_path):
    from safenav import reproduce, study

    folder = tiny_notebooks(tmp_path / "nbs")
    events = []
    monkeypatch.setattr(study.run, "reproduce_tables",
                        lambda *, progress, directory: events.append(("study", progress)) or [],
                        raising=False)
    result = reproduce.reproduce(directory=folder, figures=False, bars=True,
                                 progress=lambda m: events.append(m))
    _, err = capfd.readouterr()
    assert events[0].startswith("reproducing in the checkout ") and "rewrites" in events[0]
    assert events[1].startswith("recomputing the study's tables") and events[2] == ("study", True)
    assert [r.path.relative_to(folder).as_posix() for r in result["notebooks"]] == [
        "00_a.ipynb", "01_b.ipynb", "labs/00_lab.ipynb"]              # the labs' instructor versions last
    assert "without encryption" not in err and "Kernel is running over TCP" not in err
    assert "00_a.ipynb: 100%" in err and "2/2" in err and "01_b.ipynb: 100%" in err
    ran = nbformat.read(folder / "00_a.ipynb", as_version=4)
    assert ran.cells[0].outputs[0]["text"] == "42\n"
    assert nbformat.read(folder / "labs/00_lab.ipynb", as_version=4).cells[0].outputs[0]["text"] == "42\n"


def test_reproduce_command_passes_its_flags(capsys, monkeypatch, tmp_path):
    import safenav.reproduce

    seen = {}

    def fake(**options):
        seen.update(options)
        return {"study": None, "notebooks": [], "files": [tmp_path / "a.pdf"]}

    monkeypatch.setattr(safenav.reproduce, "reproduce", fake)
    code, out, _ = run(capsys, "reproduce", "--no-study", "--no-figures", "--timeout", 30, "--no-progress")
    assert code == 0 and out == f"wrote {tmp_path / 'a.pdf'}\n"
    assert (seen["study"], seen["figures"], seen["timeout"], seen["bars"]) == (False, False, 30.0, False)
    run(capsys, "reproduce")
    assert (seen["study"], seen["figures"], seen["timeout"], seen["bars"]) == (True, True, 600, True)


def test_reproduce_without_study_tables_says_so(monkeypatch, tmp_path):
    from safenav import reproduce, study

    monkeypatch.delattr(study.run, "reproduce_tables", raising=False)
    events = []
    result = reproduce.reproduce(directory=tiny_notebooks(tmp_path / "nbs"), notebooks=False,
                                 figures=False, progress=events.append)
    assert result["study"] is None and "no reproduce_tables" in events[2]
