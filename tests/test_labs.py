"""The nbgrader labs in notebooks/labs: their metadata, both grading modes, a simulated class graded.

The instructor notebooks (the solutions) are checked by strict nbval like every notebook::

    pytest --nbval notebooks/labs --nbval-sanitize-with notebooks/nbval_sanitize.cfg

Here (marked slow) nbgrader builds a course in a temporary directory for each mode
(``teaching.write_sources`` + ``nbgrader generate_assignment``), five simulated students hand in
(untouched stubs, the solutions, one wrong answer per exercise, library shortcuts and incomplete
answers, the solutions with ``grid`` / ``start`` / ``goal`` rebound before every test cell) and
``nbgrader autograde`` grades them (notebooks/labs/simulate_class.py builds the submissions).
"""

import importlib.util
import inspect
import json
import re
from pathlib import Path

import pytest

from safenav import teaching

REPO = Path(__file__).resolve().parents[1]
LABS_DIR = REPO / "notebooks" / "labs"
LABS = sorted(LABS_DIR.glob("[0-9][0-9]_*.ipynb"))
IDS = [p.stem for p in LABS]
_spec = importlib.util.spec_from_file_location("simulate_class", LABS_DIR / "simulate_class.py")
sim = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sim)

#: Values a student version must never display before the work is done (graded answers).
SECRETS = {"01_cost_model": ("58.86", "44.72", "36.06", "24.14"),
           "02_heuristics": ("17.57", "70.7"),
           "03_virtual_obstacles": ("layers=3", "closes_at"),
           "04_corner_cutting_and_robot_size": ("44.79", "53.18", "81.18", "extra length (%)"),
           "05_round_robots": ("78.25", "81.18", "113", "safe_k")}
#: The seed of the hidden tests' maps (simulate_class.make_course's default).
HIDDEN_SEED = inspect.signature(sim.make_course).parameters["seed"].default
#: Expected values that a summative message must not print.
EXPECTED = ("14.142", "24.142", "58.86", "44.72", "17.57", "70.7", "0.50 cells", "44.80", "81.18", "78.25",
            "113 ", "0.15 m", "expected")
SHORTCUT_CODES = {"test_h_zero": "delegation", "test_h_manhattan": "delegation", "test_h_euclidean": "delegation",
                  "test_h_octile": "delegation", "test_inflate_rings": "delegation", "test_disc_cspace": "delegation",
                  "test_picks": "incomplete", "test_admissible": "incomplete", "test_numbers": "incomplete",
                  "test_safe_k": "incomplete", "test_lengths": "incomplete",
                  "test_radius_k1_m": "no-return"}     # its solution reads numbers[1], missing: the cause is named


def _load(path):
    return json.loads(Path(path).read_text(encoding="utf-8"))


def _nbg(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def _source(cell):
    s = cell["source"]
    return "".join(s) if isinstance(s, list) else s


def test_there_are_five_labs():
    assert IDS == ["01_cost_model", "02_heuristics", "03_virtual_obstacles", "04_corner_cutting_and_robot_size",
                   "05_round_robots"]


@pytest.mark.parametrize("path", LABS, ids=IDS)
def test_instructor_notebook_metadata(path):
    nb = _load(path)
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    first = _source(nb["cells"][0])
    assert first.startswith("# Lab ") and "**Learning goal.**" in first
    assert re.search(r"\*\*Time:\*\* about \d+-\d+ minutes", first)
    assert "%xmode Minimal" in _source(nb["cells"][1]), "one-paragraph feedback, no traceback"
    ids = [_nbg(c)["grade_id"] for c in nb["cells"] if _nbg(c)]
    assert len(ids) == len(set(ids)), "grade_ids must be unique"
    graded = [c for c in nb["cells"] if _nbg(c).get("grade")]
    solutions = [c for c in nb["cells"] if _nbg(c).get("solution")]
    assert len(graded) >= 2 and len(solutions) >= 2
    editable = set()
    for c in nb["cells"]:
        if c["cell_type"] == "code" and not _nbg(c).get("locked"):
            editable |= set(re.findall(r"^(\w+)\s*=", _source(c), re.MULTILINE))
    for c in nb["cells"]:
        m = _nbg(c)
        src = _source(c)
        if m:
            assert m["schema_version"] == 3 and m["task"] is False
        if m.get("grade"):
            assert c["cell_type"] == "code" and m["locked"] and m["points"] > 0
            assert not m.get("solution"), "test cells hold no solution"
            assert re.fullmatch(r"(teaching\.check_\w+\([^\n]*\)\n?)+", src), src
            # the reference data is the check's own: no map or query read from an editable cell
            for name in ("grid", "start", "goal", "occupied"):
                assert not re.search(rf"\b{name}\b", src), (name, src)
        if m.get("solution"):
            assert "### BEGIN SOLUTION" in src and "### END SOLUTION" in src
            assert "while " not in src, "a while loop never ends when the student's function ignores k"
        elif c["cell_type"] == "code":
            assert not re.search(r"^\s*def |lambda\b", src, re.MULTILINE), src
            assert "BEGIN SOLUTION" not in src
    assert "grid" in editable or path.stem == "02_heuristics"


def test_summative_sources_hide_the_answers():
    for path in LABS:
        nb = teaching.lab_version(_load(path), "summative", seed=123)
        text = json.dumps(nb)
        assert "reveals" not in text
        for c in nb["cells"]:
            if _nbg(c).get("grade"):
                src = _source(c)
                visible, hidden = src.split("### BEGIN HIDDEN TESTS")
                assert 'mode="shape"' in visible and "seed" not in visible
                assert 'mode="summative", seed=123' in hidden


@pytest.fixture(scope="module", params=["formative", "summative"])
def graded(request, tmp_path_factory):
    """A course of the mode built, five simulated students handed in and autograded."""
    pytest.importorskip("nbgrader")
    mode = request.param
    course = tmp_path_factory.mktemp(mode) / "course"
    release = sim.make_course(course, mode=mode)
    students = {kind: kind for kind in sim.KINDS}
    sim.hand_in(course, release, students)
    done = teaching.autograde_class(course, sim.ASSIGNMENT, list(students), jobs=2)
    assert all(ok for ok, _ in done.values()), done
    return {"mode": mode, "course": course, "release": release,
            "results": {s: sim.cell_results(course, s) for s in students}}


def _points(graded):
    out = {}
    for path in LABS:
        for c in _load(path)["cells"]:
            if _nbg(c).get("grade"):
                out[path.stem, _nbg(c)["grade_id"]] = _nbg(c)["points"]
    return out


@pytest.mark.slow
def test_student_versions_hold_no_solution(graded):
    for path in LABS:
        student = _load(graded["release"] / path.name)
        text = json.dumps(student)
        # no solution, no hidden test, no hidden seed (Lab 5's visible cells seed their own random map)
        assert "BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
        assert str(HIDDEN_SEED) not in text and 'mode="summative"' not in text
        assert all(not c.get("outputs") for c in student["cells"] if c["cell_type"] == "code")
        stubs = [_source(c) for c in student["cells"] if _nbg(c).get("solution")]
        assert stubs and all("raise NotImplementedError()" in s for s in stubs)
        if graded["mode"] == "summative":
            assert "Graded after you hand it in" in text and "reveals" not in text


@pytest.mark.slow
def test_stubs_score_zero_and_right_answers_full_marks(graded):
    points = _points(graded)
    stub, right = graded["results"]["stub"], graded["results"]["right"]
    assert stub.keys() == right.keys() == points.keys()
    assert sum(p for p, _ in stub.values()) == 0, stub
    assert all(e[0] in {"NotImplementedError", "NameError", "KeyError", "FeedbackError"} for _, e in stub.values())
    assert {k: p for k, (p, _) in right.items()} == points, {k: e for k, (_, e) in right.items() if e}
    assert sum(points.values()) == 31


@pytest.mark.slow
def test_every_wrong_answer_loses_its_points(graded):
    wrong = graded["results"]["wrong"]
    assert all(p == 0 and e[0] == "FeedbackError" for p, e in wrong.values()), \
        {k: e for k, (p, e) in wrong.items() if p}
    codes = {gid: re.search(r"\[([a-z0-9-]+)\]$", e[1]).group(1) for (_, gid), (_, e) in wrong.items()}
    assert codes["test_step_cost"] == "diagonal-cost" and codes["test_inflate_rings"] == "wrap-around"
    assert codes["test_may_step"] == "corner-literal" and codes["test_numbers"] == "clearance-for-gap"
    assert codes["test_radius_k1_m"] == "diameter-for-radius" and codes["test_disc_cspace"] == "disc-centre-distance"
    if graded["mode"] == "summative":
        for (lab, gid), (_, e) in wrong.items():
            for value in EXPECTED:    # as a number of its own, not inside the student's 370.71
                assert not re.search(rf"(?<![\d.]){re.escape(value)}", e[1]), (lab, gid, value, e[1])


@pytest.mark.slow
def test_library_shortcuts_and_incomplete_answers_are_refused(graded):
    shortcut = graded["results"]["shortcut"]
    for (_, gid), (p, e) in shortcut.items():
        if gid in SHORTCUT_CODES:
            assert p == 0 and e[1].endswith(f"[{SHORTCUT_CODES[gid]}]"), (gid, e)
        else:
            assert e is None or gid == "test_extra_cost", (gid, e)    # Lab 2's Ex. 3 inherits the refused H


@pytest.mark.slow
def test_rebinding_grid_is_harmless(graded):
    rebind, points = graded["results"]["rebind"], _points(graded)
    lost = {k for k, (p, _) in rebind.items() if p < points[k]}
    assert lost == {("03_virtual_obstacles", "test_largest_k")}, lost   # k = 0 was the attack's answer


@pytest.mark.slow
def test_no_graded_value_is_printed_in_a_summative_student_version(graded):
    if graded["mode"] != "summative":
        pytest.skip("the formative mode shows the library's answers by design")
    for path in sorted((graded["course"] / "autograded" / "stub" / sim.ASSIGNMENT).glob("*.ipynb")):
        shown = json.dumps([c.get("outputs", []) for c in _load(path)["cells"]])
        for value in SECRETS[path.stem]:
            assert value not in shown, (path.stem, value)
