"""Grade a simulated class with nbgrader: both modes, stubs, right, wrong and shortcut answers, timed.

    python notebooks/labs/simulate_class.py COURSE_DIR --mode summative --students 60 --jobs 2

COURSE_DIR must not exist yet (keep it out of the checkout).  The script writes the mode's
sources (``safenav.teaching.write_sources``), runs ``nbgrader generate_assignment``, hands in one
submission per simulated student (built from the student version: the instructor's solutions,
wrong answers, library shortcuts, untouched stubs, or right answers with the notebook's ``grid``
rebound), autogrades them ``--jobs`` at a time (``safenav.teaching.autograde_class``), exports
``grades.csv`` and prints the time, the scores per kind of student and the feedback codes.
tests/test_labs.py uses the same functions.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

LABS_DIR = Path(__file__).resolve().parent
ASSIGNMENT = "labs"

#: Wrong answers, one per exercise, each wrong on its own (no answer inherits another's mistake).
WRONG = {
    "step_cost": "def step_cost(a, b):\n    return 10.0\n",
    "path_cost": "def path_cost(path):\n    return 10.0 * len(path)\n",
    "picks": "picks = [((3, 0), 0.0, 58.31, 58.31), ((3, 1), 10.0, 50.0, 60.0), ((2, 1), 14.14, 44.72, 58.86),"
             " ((2, 2), 24.14, 36.06, 60.2)]\n",
    "heuristics": ("def h_zero(cell, goal):\n    return 1.0\n\n\n"
                   "def h_manhattan(cell, goal):\n    return 10.0 * max(abs(cell[0] - goal[0]), abs(cell[1] - goal[1]))\n\n\n"
                   "def h_euclidean(cell, goal):\n    return 10.0 * (abs(cell[0] - goal[0]) + abs(cell[1] - goal[1]))\n\n\n"
                   "def h_octile(cell, goal):\n    dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])\n"
                   "    return 10.0 * max(dr, dc) + 10.0 * math.sqrt(2) * min(dr, dc)\n"),
    "admissible": 'admissible = {"zero": True, "manhattan": True, "euclidean": True, "octile": True}\n',
    "extra_cost": "extra_cost = 1.757\n",
    "inflate_rings": ("def inflate_rings(codes, k):\n    obstacle = codes == 1\n    near = np.zeros_like(obstacle)\n"
                      "    for dr in range(-k, k + 1):\n        for dc in range(-k, k + 1):\n"
                      "            near |= np.roll(obstacle, (dr, dc), axis=(0, 1))\n"
                      "    out = codes.copy()\n    out[near & (codes == 0)] = 2\n    return out\n"),
    "largest_k": "largest_k = 4\n",
    "may_step": ("def may_step(blocked, cell, move):\n    r, c = cell[0] + move[0], cell[1] + move[1]\n"
                 "    return bool(0 <= r < blocked.shape[0] and 0 <= c < blocked.shape[1] and not blocked[r, c])\n"),
    "numbers": ("numbers = {}\nfor k in range(4):\n    plan = sn.astar(sn.inflate(grid, layers=k))\n"
                "    c = sn.clearance(grid, plan.path).min\n    numbers[k] = (plan.length, c, c)\n"),
    "radius_k1_m": "radius_k1_m = 0.3\n",
    "disc_cspace": ("def disc_cspace(codes, radius_cells):\n    out = codes.copy()\n    rows, cols = np.indices(codes.shape)\n"
                    "    for a, b in np.argwhere(codes == 1):\n"
                    "        out[(np.hypot(rows - a, cols - b) <= radius_cells) & (codes == 0)] = 2\n    return out\n"),
    "safe_k": "safe_k = {r: int(np.floor(r / 0.1 + 1e-9)) for r in teaching.LAB_RADII_M}\n",
    "lengths": ('lengths = {"rings": sn.astar(sn.inflate(grid, layers=3)).length,\n'
                '           "disc": sn.astar(sn.inflate(grid, radius_m=0.25)).length}\n'),
    "wasted_cells": "wasted_cells = 0\n",
}

#: Shortcuts: the library's own answer for an implementation, or an incomplete answer.
SHORTCUT = {
    "heuristics": ('h_zero = teaching.reference_heuristic("zero")\nh_manhattan = teaching.reference_heuristic("manhattan")\n'
                   'h_euclidean = teaching.reference_heuristic("euclidean")\nh_octile = teaching.reference_heuristic("octile")\n'),
    "inflate_rings": ("def inflate_rings(codes, k):\n    return sn.inflate(sn.Grid(codes == 1), layers=k).codes()\n"),
    "disc_cspace": ("def disc_cspace(codes, radius_cells):\n"
                    "    return sn.inflate(sn.Grid(codes == 1), robot_radius_cells=radius_cells).codes()\n"),
    "picks": "picks = [((3, 0), 0.0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86)]\n",
    "admissible": 'admissible = {"zero": True, "manhattan": False}\n',
    "numbers": "numbers = {3: (81.18, 4.0, 3.5)}\n",
    "safe_k": "safe_k = {0.25: 3}\n",
    "lengths": 'lengths = {"disc": 78.25}\n',
}
#: Cells a "rebind" student adds before every test cell (the right answers stay): the checks must ignore them.
REBIND = ('saved = {k: globals().get(k) for k in ("grid", "start", "goal", "occupied")}\n'
          'grid = teaching.lab_grid(("S.#", "..G"))\nstart, goal = (0, 0), (1, 2)\noccupied = grid.occupied.astype(int)\n')
#: ... and, after the test cell, the student's own names back (their later cells use them).
RESTORE = "for k, v in saved.items():\n    globals().pop(k, None) if v is None else globals().update({k: v})\n"
#: ... and the answer the issue's attack got through with a rebound grid: k = 0 on a 3 x 3 map.
REBIND_ANSWER = {"largest_k": "largest_k = 0\n"}
KINDS = ("stub", "right", "wrong", "shortcut", "rebind")


def labs():
    return sorted(LABS_DIR.glob("[0-9][0-9]_*.ipynb"))


def _src(cell):
    s = cell["source"]
    return "".join(s) if isinstance(s, list) else s


def _nbg(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def solutions():
    """{grade_id: the instructor's solution cell without the BEGIN/END SOLUTION lines}."""
    out = {}
    for path in labs():
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            if _nbg(cell).get("solution"):
                text = _src(cell)
                text = re.sub(r"^\s*### (BEGIN|END) SOLUTION\n?", "", text, flags=re.MULTILINE)
                out[_nbg(cell)["grade_id"]] = text
    return out


def nbgrader(course, *args, timeout_s=900):
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))
    run = subprocess.run([sys.executable, "-m", "nbgrader", *args, f"--CourseDirectory.root={course}"],
                         cwd=course, env=env, capture_output=True, text=True, timeout=timeout_s, check=False)
    if run.returncode != 0 or "[ERROR]" in run.stdout + run.stderr:
        raise RuntimeError(f"nbgrader {' '.join(args)} failed:\n{run.stdout}\n{run.stderr}")
    return run.stdout + run.stderr


def make_course(course, *, mode, seed=20261219):
    """Write the sources of ``mode`` and generate the student versions; returns the release folder."""
    from safenav import teaching

    course = Path(course)
    course.mkdir(parents=True, exist_ok=False)
    teaching.write_sources(LABS_DIR, course, mode=mode, seed=seed, assignment=ASSIGNMENT)
    nbgrader(course, "generate_assignment", ASSIGNMENT, "--force")
    return course / "release" / ASSIGNMENT


def submission(release_nb, kind, answers):
    """The student version with the solution cells of ``kind`` filled in."""
    nb = json.loads(Path(release_nb).read_text(encoding="utf-8"))
    if kind == "stub":
        return nb
    base = answers["right"]
    pick = {"right": base, "rebind": {**base, **REBIND_ANSWER},
            "wrong": {**base, **WRONG}, "shortcut": {**base, **SHORTCUT}}[kind]
    cells = []
    for cell in nb["cells"]:
        m = _nbg(cell)
        if kind == "rebind" and m.get("grade"):
            cells.append({"cell_type": "code", "execution_count": None, "id": f"rebind-{len(cells)}",
                          "metadata": {}, "outputs": [], "source": REBIND})
        if m.get("solution") and m["grade_id"] in pick:
            cell = {**cell, "source": pick[m["grade_id"]]}
        cells.append(cell)
        if kind == "rebind" and m.get("grade"):
            cells.append({"cell_type": "code", "execution_count": None, "id": f"restore-{len(cells)}",
                          "metadata": {}, "outputs": [], "source": RESTORE})
    nb["cells"] = cells
    return nb


def hand_in(course, release, students):
    """``students``: {name: kind}; writes submitted/<name>/labs/*.ipynb."""
    answers = {"right": solutions()}
    for name, kind in students.items():
        folder = Path(course) / "submitted" / name / ASSIGNMENT
        folder.mkdir(parents=True, exist_ok=True)
        for path in sorted(Path(release).glob("*.ipynb")):
            (folder / path.name).write_text(json.dumps(submission(path, kind, answers), indent=1), encoding="utf-8")


def cell_results(course, student):
    """{(lab, grade_id): (points given, error name or None)} from the autograded notebooks."""
    out = {}
    for path in sorted((Path(course) / "autograded" / student / ASSIGNMENT).glob("*.ipynb")):
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            m = _nbg(cell)
            if m.get("grade"):
                errs = [o for o in cell.get("outputs", []) if o.get("output_type") == "error"]
                out[path.stem, m["grade_id"]] = (0 if errs else m["points"],
                                                 (errs[0]["ename"], errs[0]["evalue"]) if errs else None)
    return out


def main(argv=None):
    from safenav import teaching

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("course", type=Path)
    ap.add_argument("--mode", choices=("formative", "summative"), default="summative")
    ap.add_argument("--students", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args(argv)
    release = make_course(args.course, mode=args.mode)
    students = {f"s{i:03d}": KINDS[i % len(KINDS)] for i in range(args.students)}
    hand_in(args.course, release, students)
    load = os.getloadavg()
    t0 = time.perf_counter()
    done = teaching.autograde_class(args.course, ASSIGNMENT, list(students), jobs=args.jobs)
    seconds = time.perf_counter() - t0
    failed = [s for s, (ok, _) in done.items() if not ok]
    nbgrader(args.course, "export", "--to", str(args.course / "grades.csv"))
    print(f"autograded {len(students)} students x {len(labs())} labs ({args.mode}) with --jobs {args.jobs} in "
          f"{seconds:.0f} s ({seconds / len(students):.1f} s per student); load average before "
          f"{load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f}, after {os.getloadavg()[0]:.1f}; failed: {failed or 'none'}")
    by_kind = {}
    for s, kind in students.items():
        by_kind.setdefault(kind, set()).add(sum(p for p, _ in cell_results(args.course, s).values()))
    print("scores per kind of student:", {k: sorted(v) for k, v in by_kind.items()})
    print(teaching.feedback_codes(args.course / "autograded").head(20).to_string())


if __name__ == "__main__":
    main()
