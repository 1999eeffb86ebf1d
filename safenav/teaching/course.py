"""The labs' two grading modes, made from one instructor notebook, and a class graded in parallel.

The instructor notebooks in ``notebooks/labs/`` are written once, in the
formative mode: each autograded cell calls a ``teaching.check_*`` function with
its default ``mode="formative"``.  :func:`lab_version` makes the nbgrader source
of either mode from it:

* ``"formative"``: the notebook as it is (visible checks with rich messages);
* ``"summative"``: every call ``teaching.check_x(...)`` of an autograded cell
  becomes a visible ``teaching.check_x(..., mode="shape")`` (type and shape
  only) and, between ``### BEGIN HIDDEN TESTS`` and ``### END HIDDEN TESTS``,
  ``teaching.check_x(..., mode="summative", seed=<seed>)``, the full check on
  maps drawn from the instructor's seed, with messages that print no expected
  value; the cells marked ``{"safenav": {"reveals": true}}`` in their metadata
  (they display graded answers, e.g. the step-through of Lab 1) are left out,
  and a note says how the lab is graded.

:func:`write_sources` writes one mode of every lab into a course directory's
``source/<assignment>/`` for ``nbgrader generate_assignment``, and
:func:`autograde_class` autogrades many students, several at once.
"""

import ast
import copy
import json
import math
import os
import subprocess
import sys
import time
from collections.abc import Iterable, Mapping
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .._shared.checks import check_number, check_path, check_seed
from .._shared.output import check_output_path
from ..errors import InvalidOptionError, check_choice

__all__ = ["autograde_class", "lab_version", "write_sources"]

_NOTE = ("**Graded after you hand it in.** The test cells below check only the form of your answers "
         "(a number, a dict with every key, a function that runs); the autograder checks their values "
         "on maps you do not see. Test your functions yourself before handing in.")


def _summative_source(source, seed):
    try:
        tree = ast.parse(source)
    except SyntaxError as exc:
        raise InvalidOptionError(f"an autograded cell is not valid Python ({exc.msg}, line {exc.lineno}): "
                                 f"{source!r}") from None
    visible, hidden = [], []
    for node in tree.body:
        call = node.value if isinstance(node, ast.Expr) else None
        if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Attribute)
                and call.func.attr.startswith("check_")):
            raise InvalidOptionError(f"an autograded cell must hold only teaching.check_* calls, not {source!r}")
        text = ast.get_source_segment(source, call)
        head = text[:text.rstrip().rindex(")")].rstrip().rstrip(",")
        visible.append(f'{head}, mode="shape")')
        hidden.append(f'{head}, mode="summative", seed={seed})')
    return "\n".join([*visible, "### BEGIN HIDDEN TESTS", *hidden, "### END HIDDEN TESTS"])


def _check_version_options(mode, seed):
    """``mode`` one of the two versions; ``seed`` None or an int >= 0, and an int in the summative mode."""
    check_choice(mode, ("formative", "summative"), "mode")
    check_seed(seed)
    if mode == "summative" and (isinstance(seed, bool) or not isinstance(seed, int)):
        raise TypeError(f"seed must be an int in the summative mode, got {seed!r}")


def lab_version(nb, mode, *, seed=None):
    """The nbgrader source notebook of one grading mode, from an instructor notebook (a dict).

    Parameters
    ----------
    nb : dict
        The instructor notebook as read by :func:`json.load` or nbformat.
    mode : {"formative", "summative"}
    seed : int, optional
        The seed of the hidden maps (summative mode; required there).  Keep it
        out of the students' sight: it is written only into the hidden tests.

    Examples
    --------
    >>> cell = {"cell_type": "code", "source": "teaching.check_step_cost(step_cost)", "outputs": [],
    ...         "metadata": {"nbgrader": {"grade": True, "grade_id": "t", "locked": True, "points": 1}}}
    >>> nb = {"cells": [{"cell_type": "markdown", "source": "# Lab", "metadata": {}}, cell]}
    >>> print(lab_version(nb, "summative", seed=7)["cells"][2]["source"])
    teaching.check_step_cost(step_cost, mode="shape")
    ### BEGIN HIDDEN TESTS
    teaching.check_step_cost(step_cost, mode="summative", seed=7)
    ### END HIDDEN TESTS
    """
    if not isinstance(nb, Mapping):
        raise TypeError(f"nb must be a notebook as a dict (json.load or nbformat.read), got {type(nb).__name__}")
    _check_version_options(mode, seed)
    if not isinstance(nb.get("cells"), list):
        raise InvalidOptionError("nb is not a notebook: it has no list of 'cells'")
    out = copy.deepcopy(nb)
    if mode == "formative":
        return out
    cells = []
    for cell in out["cells"]:
        if cell.get("metadata", {}).get("safenav", {}).get("reveals"):
            continue
        if cell.get("metadata", {}).get("nbgrader", {}).get("grade"):
            src = cell["source"]
            cell["source"] = _summative_source("".join(src) if isinstance(src, list) else src, seed)
            cell["outputs"] = []
        cells.append(cell)
    cells.insert(1, {"cell_type": "markdown", "id": "safenav-summative-note", "metadata": {}, "source": _NOTE})
    out["cells"] = cells
    return out


def _check_name(name, what):
    """An nbgrader name (assignment, student): a non-empty str that is one folder name."""
    if not isinstance(name, str):
        raise TypeError(f"{what} must be a str, got {type(name).__name__}")
    if not name or name in (".", "..") or "/" in name or "\\" in name or name != name.strip():
        raise InvalidOptionError(f"{what} must be a folder name (no '/', not empty), got {name!r}")
    return name


def write_sources(labs_dir, course_dir, *, mode, seed=None, assignment="labs"):
    """Write ``mode``'s version of every ``NN_*.ipynb`` in ``labs_dir`` to ``course_dir/source/assignment``.

    Returns the list of paths written.  Then, in ``course_dir``:
    ``nbgrader generate_assignment <assignment> --force``.  Every argument
    is checked before a file is read or a folder made: ``course_dir`` must
    exist or be a new folder in an existing one.

    Examples
    --------
    >>> import json, pathlib, tempfile
    >>> cell = {"cell_type": "code", "source": "teaching.check_step_cost(step_cost)", "outputs": [],
    ...         "metadata": {"nbgrader": {"grade": True, "grade_id": "t", "locked": True, "points": 1}}}
    >>> nb = {"cells": [{"cell_type": "markdown", "source": "# Lab", "metadata": {}}, cell]}
    >>> with tempfile.TemporaryDirectory() as d:
    ...     labs = pathlib.Path(d) / "labs"
    ...     labs.mkdir()
    ...     _ = (labs / "01_costs.ipynb").write_text(json.dumps(nb))
    ...     [p.name for p in write_sources(labs, pathlib.Path(d) / "course", mode="summative", seed=7)]
    ['01_costs.ipynb']
    """
    _check_version_options(mode, seed)
    labs_dir = Path(check_path(labs_dir, "labs_dir"))
    course_dir = check_output_path(course_dir, folder=True, what="course_dir")
    _check_name(assignment, "assignment")
    labs = sorted(labs_dir.glob("[0-9][0-9]_*.ipynb"))
    if not labs:
        raise InvalidOptionError(f"no lab notebooks NN_*.ipynb in {labs_dir}")
    target = course_dir / "source" / assignment
    target.mkdir(parents=True, exist_ok=True)
    written = []
    for path in labs:
        nb = json.loads(path.read_text(encoding="utf-8"))
        (target / path.name).write_text(json.dumps(lab_version(nb, mode, seed=seed), indent=1) + "\n",
                                        encoding="utf-8")
        written.append(target / path.name)
    return written


def autograde_class(course_dir, assignment, students, *, jobs=2, timeout_s=3600):
    """Autograde ``assignment`` for every student, in ``jobs`` worker processes.

    Each worker starts nbgrader once and grades its share of the students
    in turn (nbgrader's ``NbGraderAPI.autograde``, as ``nbgrader autograde
    --force`` would, students created in the gradebook as needed): the 4 s
    start-up of nbgrader is paid once per worker, not once per student.

    Every argument is checked before nbgrader starts: ``course_dir`` must be
    an existing folder, ``students`` a list of ids.

    Returns
    -------
    dict
        ``{student: (ok, seconds)}``.

    Examples
    --------
    >>> autograde_class(".", "labs", [], jobs=1)          # no students: nothing to grade
    {}
    >>> autograde_class(".", "labs", "alice")
    Traceback (most recent call last):
    ...
    TypeError: students must be a list of student ids, got the str 'alice'
    """
    jobs = check_number(jobs, "jobs", low=1, integer=True)
    check_number(timeout_s, "timeout_s", low=0, strict=True)
    if not Path(check_path(course_dir, "course_dir")).is_dir():
        raise InvalidOptionError(f"course_dir {str(course_dir)!r} is not a folder (the nbgrader course)")
    _check_name(assignment, "assignment")
    if isinstance(students, (str, bytes)):
        raise TypeError(f"students must be a list of student ids, got the str {students!r}")
    if not isinstance(students, Iterable):
        raise TypeError(f"students must be a list of student ids, got {type(students).__name__}")
    students = [_check_name(s, "each student id") for s in students]
    if len(set(students)) != len(students):
        raise InvalidOptionError(f"students has duplicates: {sorted({s for s in students if students.count(s) > 1})}")
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))

    def worker(share):
        run = subprocess.run([sys.executable, "-m", "safenav.teaching.course", str(Path(course_dir).resolve()),
                              assignment, *share], cwd=course_dir, env=env, capture_output=True, text=True,
                             timeout=timeout_s, check=False)
        done = {}
        for line in run.stdout.splitlines():
            if line.startswith("{"):
                row = json.loads(line)
                done[row["student"]] = (row["ok"], row["seconds"])
        return {s: done.get(s, (False, math.nan)) for s in share}

    shares = [students[i::jobs] for i in range(jobs) if students[i::jobs]]
    out = {}
    with ThreadPoolExecutor(max_workers=len(shares) or 1) as pool:
        for part in pool.map(worker, shares):
            out.update(part)
    return {s: out[s] for s in students}


def _grade(course_dir, assignment, students):
    """The worker of :func:`autograde_class`: one JSON line per student on stdout."""
    from nbgrader.apps import NbGraderAPI
    from traitlets.config import Config

    config = Config()
    config.CourseDirectory.root = course_dir
    api = NbGraderAPI(config=config)
    for student in students:
        t0 = time.perf_counter()
        result = api.autograde(assignment, student, force=True, create=True)
        sys.stdout.write(json.dumps({"student": student, "ok": bool(result.get("success")),
                                     "seconds": time.perf_counter() - t0}) + "\n")
        sys.stdout.flush()
        if not result.get("success"):
            sys.stderr.write(str(result.get("error", "")) + "\n")


if __name__ == "__main__":
    _grade(sys.argv[1], sys.argv[2], sys.argv[3:])
