"""The committed notebooks: executed, in order, without errors, on the python3 kernel.

Their outputs are checked against a fresh run by nbval::

    pytest --nbval notebooks/ --nbval-sanitize-with notebooks/nbval_sanitize.cfg

The source rules (no ``def``/``lambda`` outside nbgrader solution cells, no
global style change in a setup cell) hold for every notebook under
``notebooks/``, the labs included.
"""

import ast
import configparser
import json
import re

import pytest

from safenav._shared.paths import notebooks_dir
from safenav.reproduce import numbered_notebooks

NOTEBOOKS = numbered_notebooks()
IDS = [p.name for p in NOTEBOOKS]
MINE = [p for p in NOTEBOOKS if p.name[:2] in {"00", "01", "02", "03", "04", "05"}]
#: Every notebook under notebooks/, the labs in sub-folders included (not checkpoints).
ALL = sorted(p for p in notebooks_dir().rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)
ALL_IDS = [p.relative_to(notebooks_dir()).as_posix() for p in ALL]


def _load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def _code(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def test_the_six_paper_notebooks_exist():
    assert [p.name[:3] for p in MINE] == ["00_", "01_", "02_", "03_", "04_", "05_"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_kernelspec_is_python3(path):
    nb = _load(path)
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert nb["nbformat"] == 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_executed_in_order_without_errors(path):
    cells = _code(_load(path))
    assert cells, "no code cells"
    counts = [c["execution_count"] for c in cells]
    missing = [i for i, n in enumerate(counts) if n is None]
    assert not missing, f"unexecuted code cells: {missing}"
    assert counts == list(range(1, len(cells) + 1)), f"not executed top to bottom: {counts}"
    for i, c in enumerate(cells):
        for out in c["outputs"]:
            assert out["output_type"] != "error", f"cell {i} raised {out.get('ename')}"
            if out["output_type"] == "stream":
                assert out["name"] == "stdout", f"cell {i} wrote to stderr: {out['text'][:200]}"


@pytest.mark.parametrize("path", MINE, ids=[p.name for p in MINE])
def test_paper_notebook_conventions(path):
    nb = _load(path)
    cells = _code(nb)
    setup = "".join(cells[0]["source"])
    assert "import safenav" in setup and "SEED" in setup and "rng" in setup
    later = ["".join(c["source"]) for c in cells[1:]]
    assert not any(re.search(r"^\s*(import|from \S+ import)\s", s, re.MULTILINE) for s in later), \
        "imports belong in the setup cell"
    text = json.dumps(nb)
    assert not re.search(r"\b\d+(\.\d+)?\s*(ms|seconds)\b|Wall time|CPU times", text), "timings"
    for source in later:
        if "inflation_explorer" in source:
            assert source.startswith("# NBVAL_IGNORE_OUTPUT")
    assert len(path.read_bytes()) < 400_000, "outputs too large"
    images = [o for c in cells for o in c["outputs"] if "image/png" in o.get("data", {})]
    for o in images:                                   # stable text stand-ins for figures
        plain = "".join(o["data"]["text/plain"])
        assert re.fullmatch(r"<Figure size \d+x\d+ with \d Axes>", plain)


def sanitize_problems(text, notebook_stems):
    """What is wrong with an nbval sanitize file (an empty list when nothing is).

    Every section must hold ``regex`` and ``replace`` (and nothing else), its
    regex must compile, and the comment line just above it must name a
    notebook that exists (one of ``notebook_stems``).
    """
    parser = configparser.ConfigParser(interpolation=None)
    try:
        parser.read_string(text)
    except configparser.Error as exc:
        return [f"not a valid config file: {exc}"]
    problems = []
    lines = text.splitlines()
    for section in parser.sections():
        options = set(parser.options(section))
        if options != {"regex", "replace"}:
            problems.append(f"[{section}] has options {sorted(options)}, needs exactly regex and replace")
            continue
        try:
            re.compile(parser.get(section, "regex"))
        except re.error as exc:
            problems.append(f"[{section}] regex does not compile: {exc}")
        at = next(i for i, line in enumerate(lines) if line.strip() == f"[{section}]")
        comment = lines[at - 1].strip() if at else ""
        if not comment.startswith("#"):
            problems.append(f"[{section}] needs a comment line just above it naming the notebook")
        elif not any(re.search(rf"\b{re.escape(stem)}\b", comment) for stem in notebook_stems):
            problems.append(f"[{section}]: its comment {comment!r} names no existing notebook")
    return problems


STEMS = [p.stem for p in ALL]


def test_sanitize_file_documents_every_regex():
    text = (notebooks_dir() / "nbval_sanitize.cfg").read_text(encoding="utf-8")
    assert sanitize_problems(text, STEMS) == []


GOOD_CFG = """
# 06_random_map_study: the dask dashboard port varies
[regex1]
regex: :\\d{4,5}/status
replace: :PORT/status
"""

BAD_CFGS = {
    "no comment": "[regex1]\nregex: a\nreplace: b\n",
    "comment names no notebook": "# some notebook needs it\n[regex1]\nregex: a\nreplace: b\n",
    "names a missing notebook": "# 99_nowhere: why\n[regex1]\nregex: a\nreplace: b\n",
    "comment not just above": "# 00_overview: why\n\n[regex1]\nregex: a\nreplace: b\n",
    "no replace": "# 00_overview: why\n[regex1]\nregex: a\n",
    "bad regex": "# 00_overview: why\n[regex1]\nregex: (unclosed\nreplace: b\n",
    "second section undocumented": GOOD_CFG + "[regex2]\nregex: a\nreplace: b\n",
    "not a config file": "regex: a\n",
}


def test_the_sanitize_checker_accepts_a_documented_section():
    assert sanitize_problems(GOOD_CFG, ["06_random_map_study", "00_overview"]) == []


@pytest.mark.parametrize("name", sorted(BAD_CFGS))
def test_the_sanitize_checker_rejects_bad_files(name):
    assert sanitize_problems(BAD_CFGS[name], ["06_random_map_study", "00_overview"]), name


# ------------------------------------------------------------ source rules
def python_source(cell):
    """A code cell's source as Python: IPython magics and shell lines blanked out."""
    lines = "".join(cell["source"]).splitlines()
    return "\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in lines)


def is_solution(cell):
    """An nbgrader solution cell (where a lab asks the student to write code)."""
    return bool(cell.get("metadata", {}).get("nbgrader", {}).get("solution", False))


def helper_code(nb):
    """``(cell index, line, what)`` for every def, class or lambda outside nbgrader solution cells."""
    found = []
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "code" or is_solution(cell):
            continue
        for node in ast.walk(ast.parse(python_source(cell))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                found.append((i, node.lineno, f"def {node.name}"))
            elif isinstance(node, ast.ClassDef):
                found.append((i, node.lineno, f"class {node.name}"))
            elif isinstance(node, ast.Lambda):
                found.append((i, node.lineno, "lambda"))
    return found


def global_style_changes(source):
    """Calls in ``source`` that change matplotlib's style for the whole session."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            f = node.func
            owner = f.value
            name = owner.attr if isinstance(owner, ast.Attribute) else getattr(owner, "id", "")
            if name == "rcParams" and f.attr == "update":
                found.append("rcParams.update(...)")
            elif name == "style" and f.attr == "use":
                found.append("style.use(...)")
            elif name in ("matplotlib", "mpl", "plt", "pyplot") and f.attr in ("rc", "rcdefaults"):
                found.append(f"{name}.{f.attr}(...)")
        elif isinstance(node, (ast.Assign, ast.AugAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for t in targets:
                owner = getattr(t, "value", None)
                owner_name = getattr(owner, "attr", getattr(owner, "id", ""))
                if isinstance(t, ast.Subscript) and owner_name == "rcParams":
                    found.append("rcParams[...] = ...")
    return found


def test_the_source_checkers_catch_what_they_should():
    nb = {"cells": [
        {"cell_type": "code", "metadata": {}, "source": ["%matplotlib inline\n", "f = lambda x: x\n"]},
        {"cell_type": "code", "metadata": {}, "source": "def helper():\n    pass\n"},
        {"cell_type": "code", "metadata": {"nbgrader": {"solution": True, "grade_id": "a"}},
         "source": "def answer():\n    return 42\n"},
        {"cell_type": "markdown", "metadata": {}, "source": "def in prose is fine"},
        {"cell_type": "code", "metadata": {}, "source": "sn.plot_grid(g, style='paper')"},
    ]}
    assert helper_code(nb) == [(0, 2, "lambda"), (1, 1, "def helper")]
    assert global_style_changes("import matplotlib\nmatplotlib.rcParams.update(plotting.STYLE)") == \
        ["rcParams.update(...)"]
    assert sorted(global_style_changes("plt.rcParams['font.size'] = 7\nplt.style.use('ggplot')")) == \
        ["rcParams[...] = ...", "style.use(...)"]
    assert global_style_changes("import matplotlib as mpl\nmpl.rc('font', size=7)") == ["mpl.rc(...)"]
    assert global_style_changes("with sn.style():\n    fig = sn.plot_grid(g)") == []


def test_there_are_notebooks_to_check():
    assert len(ALL) >= len(NOTEBOOKS) >= 7


@pytest.mark.parametrize("path", ALL, ids=ALL_IDS)
def test_no_helper_code_outside_solution_cells(path):
    """Notebooks hold narrative and calls; helpers live in the package (labs: in solution cells)."""
    assert helper_code(_load(path)) == []


@pytest.mark.parametrize("path", ALL, ids=ALL_IDS)
def test_setup_cell_changes_no_global_style(path):
    """Style is explicit: ``with sn.style():`` or a plot function's ``style=``, never rcParams."""
    setup = _code(_load(path))[0]
    assert global_style_changes(python_source(setup)) == []


@pytest.mark.parametrize("path", ALL, ids=ALL_IDS)
def test_a_version_print_is_ignored_by_nbval(path):
    """The setup cell's version print changes with every upgrade: nbval must not compare it."""
    for cell in _code(_load(path)):
        source = "".join(cell["source"])
        if "__version__" in source and "print" in source:
            assert source.startswith("# NBVAL_IGNORE_OUTPUT"), "first line must be # NBVAL_IGNORE_OUTPUT"
