"""The machinery of the lab checks: the error they raise, its stable codes, the two grading modes.

Every check of :mod:`safenav.teaching.checks` and :mod:`safenav.teaching.checks_maps`
takes ``mode=``:

``"formative"`` (the default)
    practice: the check runs on maps the student can see and its message
    names the cell, the value given, the value expected and the likely cause;
``"shape"``
    the visible test of a summative lab: only the type and shape of the
    answer are checked (a number, a dict with every key ...), nothing about
    its value;
``"summative"``
    the hidden test of a summative lab (between ``### BEGIN HIDDEN TESTS``
    and ``### END HIDDEN TESTS``): the full check, on maps drawn from
    ``seed=`` (a number written only in the hidden cell), and a message that
    says what is wrong and the likely cause without printing the expected value.

A wrong answer raises :class:`FeedbackError`, an :class:`AssertionError` (what
nbgrader's autograder counts) carrying a stable :attr:`~FeedbackError.code`; the
message ends with the code in brackets, so :func:`feedback_codes` can count the
misconceptions of a whole class from nbgrader's autograded notebooks.
"""

import json
import math
import re
import sys
import sysconfig
from pathlib import Path

import numpy as np

from .._shared.checks import check_path, check_seed
from ..errors import InvalidOptionError, check_choice

__all__ = ["MISCONCEPTIONS", "MODES", "FeedbackError", "check_mode", "feedback_codes"]

#: The grading modes of the checks.
MODES = ("formative", "shape", "summative")

#: Every code a check can give, with the misconception it stands for (one line each).
MISCONCEPTIONS = {
    "no-return": "the function or cell gives None: a missing `return` or an unassigned answer",
    "not-a-number": "the answer is not a number (a string, a tuple, None ...)",
    "wrong-type": "the answer has the wrong type or shape (not a dict / list / array as asked)",
    "incomplete": "keys, picks or k values missing from the answer (only part of the question done)",
    "raised": "the student's function raised an exception on a valid input",
    "delegation": "the implementation calls safenav's own answer instead of computing it",
    "mutates-input": "the function changes the array it is given instead of working on a copy",
    "units-x10": "a factor of 10 off: cells where the paper's units (10 per cell) are asked, or back",
    "diagonal-cost": "a diagonal step priced as a straight one (10) or as two (20) instead of 10 sqrt 2",
    "step-cost": "a step cost that is wrong in another way",
    "path-cost": "G along a path is not the sum of its step costs (off by one step, counts cells ...)",
    "inherited": "the answer is consistent with an earlier wrong answer: fix that one first",
    "pick-order": "a Step-7 pick that is not the open node of smallest F (ties: larger G first)",
    "xy-for-rowcol": "a cell written (x, y) = (col, row) instead of (row, col)",
    "g-value": "G of a pick wrong: not G of its parent plus the step cost",
    "h-value": "H of a pick wrong: not ten times the straight-line distance to the goal",
    "f-value": "F of a pick is not G + H",
    "heuristic-formula": "a heuristic that is not the formula asked (octile without the -1 ...)",
    "inadmissible": "a heuristic that overestimates the true remaining cost somewhere",
    "admissibility": "a heuristic marked admissible / inadmissible the wrong way round",
    "extra-cost": "the extra cost of the Manhattan path measured wrong",
    "chebyshev": "rings that are not squares: the wrong cells within Chebyshev distance k",
    "diamond": "rings grown as diamonds (|d_row| + |d_col| <= k, Manhattan) instead of squares",
    "wrap-around": "rings that wrap around the map's edges (np.roll)",
    "off-by-one-rings": "one ring too many or too few (k - 1 or k + 1 rings)",
    "obstacle-overwritten": "real obstacles (1) changed into virtual ones (2) or freed",
    "max-layers-high": "too many rings: with that k the start and goal are cut apart",
    "max-layers-low": "too few rings: one more ring still leaves a path",
    "corner-literal": "the paper's literal rule: a diagonal step allowed past an obstacle's corner",
    "corner-too-strict": "a step refused although the target and both cells beside it are free",
    "on-obstacle": "a step allowed onto an obstacle",
    "off-map": "a step allowed off the map, or the map's edge wrapped around",
    "length": "the path length (cells) measured wrong",
    "clearance": "the clearance (centre to centre, cells) measured wrong",
    "body-gap": "the body gap (path line to obstacle square, cells) measured wrong",
    "clearance-for-gap": "clearance and body gap swapped (they differ by half a cell here)",
    "metres-for-cells": "metres where cells are asked, or cells where metres are asked",
    "diameter-for-radius": "the robot's diameter given where its radius is asked (a factor 2)",
    "radius": "the largest robot radius measured wrong in another way",
    "disc": "a disc configuration space with wrong cells",
    "disc-centre-distance": "distances measured to obstacle centres instead of to the obstacle squares",
    "disc-contact": "touching counted as safe (< instead of <=) or the other way round",
    "safe-k": "the smallest k whose rings keep a round robot safe measured wrong",
    "cost-of-rings": "the extra length of the rings over the exact disc measured wrong",
    "wasteful-cells": "the cells the rings block but the disc does not counted wrong",
    "wrong": "a number different from the library's (check_value, formative use only: it prints the value)",
}


class FeedbackError(AssertionError):
    """A lab answer is wrong; the message says what is wrong, where, and the likely cause.

    Attributes
    ----------
    code : str
        A stable name of the misconception (a key of :data:`MISCONCEPTIONS`);
        the message ends with it in brackets.
    cell : tuple or None
        The cell (or pick, or key) where the first mistake was found.

    Examples
    --------
    >>> err = FeedbackError("your H overestimates", code="inadmissible", cell=(5, 5))
    >>> err.code, err.cell, str(err)
    ('inadmissible', (5, 5), 'your H overestimates [inadmissible]')
    """

    def __init__(self, message, *, code="wrong", cell=None):
        super().__init__(f"{message} [{code}]")
        self.code = code
        self.cell = cell


def check_mode(mode, seed=None):
    """``mode`` if it is one of :data:`MODES` and ``seed`` a valid seed (None or an int >= 0).

    The two options every check takes; they are the instructor's, not the
    student's, so a bad one is an error (:class:`TypeError` or
    :class:`~safenav.errors.InvalidOptionError`), not feedback.

    Examples
    --------
    >>> check_mode("summative", 7)
    'summative'
    >>> check_mode("exam")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: mode must be one of ('formative', 'shape', 'summative'), got 'exam'
    >>> check_mode(3)
    Traceback (most recent call last):
    ...
    TypeError: mode must be a str, one of ('formative', 'shape', 'summative'), got int 3
    """
    check_choice(mode, MODES, "mode")
    check_seed(seed)
    return mode


def _wrong(mode, code, told, hidden=None, *, cell=None):
    """The FeedbackError of a failed check: ``told`` in formative mode, ``hidden`` in summative mode."""
    return FeedbackError(told if mode == "formative" or hidden is None else hidden, code=code, cell=cell)


def _plural(n, word):
    """``1 cell``, ``2 cells``, ``1 ring``, ``0 rings``."""
    return f"{n:g} {word}" if n == 1 else f"{n:g} {word}s"


def _fmt(value):
    """A number as Python writes it (``10.0``, ``14.142135623730951``)."""
    return repr(float(value))


def _dict_with(answers, keys, *, form, missing):
    """``answers`` if it is a dict holding every one of ``keys``; else the ``wrong-type`` or the
    ``incomplete`` feedback (``form`` shows the dict asked for, ``missing(keys)`` says what is absent).
    """
    if not isinstance(answers, dict):
        raise FeedbackError(f"give a dict {form}, not {type(answers).__name__}", code="wrong-type")
    absent = [k for k in keys if k not in answers]
    if absent:
        raise FeedbackError(missing(absent), code="incomplete", cell=absent[0])
    return answers


def _number(value, call):
    """``value`` as a float; None, a string, a bool or an inf is feedback."""
    if value is None:
        raise FeedbackError(f"{call} gave None: did you forget the `return`, or to assign the answer?",
                            code="no-return")
    if isinstance(value, (str, bytes, bool, np.bool_)):
        raise FeedbackError(f"{call} gave {value!r}, not a number", code="not-a-number")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise FeedbackError(f"{call} gave {value!r}, not a number", code="not-a-number") from None
    if not math.isfinite(out):
        raise FeedbackError(f"{call} gave {out}, expected a finite number", code="not-a-number")
    return out


def _truth(value, call):
    """True/False, also from 1/0, 1.0/0.0 and numpy booleans; anything else is feedback."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, float, np.integer, np.floating)) and value in (0, 1):
        return bool(value)
    raise FeedbackError(f"{call} gave {value!r}; give True or False", code="wrong-type")


def _whole(value, call):
    """A whole number, also from 3.0 or numpy integers; anything else is feedback."""
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise FeedbackError(f"{call}: give a whole number, not {value!r}", code="not-a-number")
    number = _number(value, call)
    if number != int(number):
        raise FeedbackError(f"{call}: give a whole number, not {value!r}", code="not-a-number")
    return int(number)


_PACKAGE = str(Path(__file__).resolve().parents[1])
_LIBRARIES = tuple({sysconfig.get_paths()[key] for key in ("stdlib", "platstdlib", "purelib", "platlib")})


def _is_user_code(filename):
    """Whether code of ``filename`` is the student's (a notebook cell, a script), not a library's."""
    return not (filename.startswith("<frozen") or filename.startswith(_PACKAGE)
                or filename.startswith(_LIBRARIES))


_SHARED = str(Path(_PACKAGE) / "_shared")


def _called_by_student(caller, here):
    """Whether ``caller`` (a frame) is the student's code, directly or through one of safenav's
    own decorators (a deprecation wrapper in ``safenav._shared`` between the two).
    """
    if caller.f_code.co_filename.startswith(_SHARED) and caller.f_back is not None:
        caller = caller.f_back
    return caller is here or _is_user_code(caller.f_code.co_filename)


def _call(fn, *args, name=None, guard=True):
    """``fn(*args)``, refusing a function that calls into safenav (the library's own answer).

    A stub's NotImplementedError passes unchanged (nbgrader reports the
    exercise as unanswered); any other exception becomes feedback naming the
    call.  While ``fn`` runs, a profile hook watches for a call into the
    safenav package: an implementation exercise asks for the student's own
    code, so ``sn.inflate``, ``teaching.reference_heuristic(...)`` or any
    wrapper around them is refused with the code ``delegation``.
    """
    name = name or getattr(fn, "__name__", "your function")
    if not callable(fn):
        raise FeedbackError(f"{name} is {fn!r}, not a function", code="wrong-type")
    shown = ", ".join(_short(a) for a in args)
    seen = []

    def watch(frame, event, arg):
        # a call into safenav made by the student's code itself (not by the import system, numpy,
        # or a finaliser the garbage collector happens to run there)
        if (event == "call" and len(seen) < 50 and frame.f_code.co_name != "__del__"
                and frame.f_code.co_filename.startswith(_PACKAGE) and frame.f_back is not None
                and _called_by_student(frame.f_back, here)):
            seen.append((frame.f_code.co_name, frame.f_code.co_filename))

    here = sys._getframe()
    previous = sys.getprofile()
    if guard:
        sys.setprofile(watch)
    try:
        out = fn(*args)
    except NotImplementedError:
        raise
    except FeedbackError:
        raise
    except Exception as exc:
        raise FeedbackError(f"{name}({shown}) raised {type(exc).__name__}: {exc}", code="raised") from None
    finally:
        if guard:
            sys.setprofile(previous)
    if seen:
        # name the first call that is not a lazy attribute look-up or a constructor
        # (a decorator's wrapper in safenav._shared is named by the function it wraps)
        where, path = next((s for s in seen if not s[0].startswith("__")
                            and not s[1].startswith(_SHARED)), seen[0])
        module = "safenav." + ".".join(Path(path).resolve().relative_to(_PACKAGE).with_suffix("").parts)
        raise FeedbackError(f"{name} calls safenav's own `{where}` ({module}): this exercise asks for "
                            "your implementation, in plain Python or numpy, and the library's answer "
                            "earns no points", code="delegation")
    return out


def _short(value):
    if isinstance(value, np.ndarray):
        return f"<array {value.shape[0]} x {value.shape[1]}>" if value.ndim == 2 else "<array>"
    return repr(value)


def _board(codes, mark=None, symbols=".#+"):
    """A small map as text, ``mark`` (a cell) shown as ``X``; for messages."""
    rows = []
    for r, line in enumerate(np.asarray(codes)):
        rows.append(" ".join("X" if (r, c) == mark else symbols[int(v)] for c, v in enumerate(line)))
    return "\n    " + "\n    ".join(rows)


def _read_notebook(path):
    """A notebook file as a dict; a file that is not one is an :class:`InvalidOptionError` naming it."""
    try:
        nb = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InvalidOptionError(f"{str(path)!r} is not a notebook (JSON): {exc}") from None
    if not isinstance(nb, dict):
        raise InvalidOptionError(f"{str(path)!r} is not a notebook: its JSON is a {type(nb).__name__}, "
                                 "not an object with 'cells'")
    return nb


_CODE = re.compile(r"\[([a-z0-9-]+)\]\s*$")


def feedback_codes(autograded):
    """Count the feedback codes in nbgrader's autograded notebooks: the misconceptions of a class.

    Parameters
    ----------
    autograded : path-like
        nbgrader's ``autograded/`` folder (``<student>/<assignment>/<lab>.ipynb``
        below it) or a single notebook.

    Returns
    -------
    pandas.DataFrame
        One row per (lab, test cell, code): ``students`` (how many students
        got it) and ``meaning`` (:data:`MISCONCEPTIONS`), most frequent first.
        Join with ``nbgrader export``'s ``grades.csv`` for scores.

    Examples
    --------
    >>> import nbformat, tempfile, pathlib
    >>> nb = nbformat.v4.new_notebook()
    >>> cell = nbformat.v4.new_code_cell("teaching.check_step_cost(step_cost)")
    >>> cell.metadata["nbgrader"] = {"grade": True, "grade_id": "test_step_cost", "points": 1}
    >>> cell.outputs = [nbformat.v4.new_output("error", ename="FeedbackError", traceback=[],
    ...                 evalue="a diagonal step costs 10.0 [diagonal-cost]")]
    >>> nb.cells = [cell]
    >>> with tempfile.TemporaryDirectory() as d:
    ...     nbformat.write(nb, pathlib.Path(d) / "01_cost_model.ipynb")
    ...     feedback_codes(d).reset_index().loc[0, ["lab", "grade_id", "code"]].tolist()
    ['01_cost_model', 'test_step_cost', 'diagonal-cost']
    """
    import pandas as pd

    root = Path(check_path(autograded, "autograded"))
    if not root.exists():
        raise InvalidOptionError(f"autograded {str(root)!r}: no such folder or notebook")
    paths = [root] if root.is_file() else sorted(root.rglob("*.ipynb"))
    rows = []
    for path in paths:
        if ".ipynb_checkpoints" in path.parts:
            continue
        nb = _read_notebook(path)
        student = path.parent.parent.name if root.is_dir() and path.parent != root else path.stem
        for cell in nb.get("cells", []):
            meta = cell.get("metadata", {}).get("nbgrader", {})
            if not meta.get("grade"):
                continue
            for out in cell.get("outputs", []):
                if out.get("output_type") == "error" and out.get("ename") == "FeedbackError":
                    m = _CODE.search(out.get("evalue", ""))
                    rows.append({"lab": path.stem, "grade_id": meta.get("grade_id"),
                                 "code": m.group(1) if m else "wrong", "student": student})
    frame = pd.DataFrame(rows, columns=["lab", "grade_id", "code", "student"])
    table = (frame.groupby(["lab", "grade_id", "code"])["student"].nunique().rename("students")
             .to_frame())
    table["meaning"] = [MISCONCEPTIONS.get(code, "") for code in table.index.get_level_values("code")]
    return table.sort_values("students", ascending=False, kind="stable")
