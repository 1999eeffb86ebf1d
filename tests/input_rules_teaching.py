"""The input rules of ``safenav.teaching``: one bad-type and one bad-value call per public callable.

Merged into ``TABLE`` by ``tests/test_input_rules.py`` (this module is not collected itself).  The
``check_*`` functions grade a student's answer, and a wrong answer is feedback
(:class:`safenav.teaching.FeedbackError`, an AssertionError), so their entries are about the
options the instructor passes (``mode=``, ``seed=``, ``layers=``, ``tol=``, a grid ...), never the
answer.  Every call is cheap (a 3 x 4 grid) and fails before any search, file or nbgrader run.
"""

import numpy as np

import safenav as sn
from safenav import teaching

G = sn.Grid.from_codes([[-1, 0, 0, 0],
                        [0, 1, 1, 0],
                        [0, 0, 0, -2]], resolution=0.1)
RESULT = "a result type: made by the library, not validated"


def _h(cell, goal):
    """A student's (admissible) heuristic: the octile distance in paper units."""
    dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])
    return 10.0 * max(dr, dc) + (10.0 * 2 ** 0.5 - 10.0) * min(dr, dc)


def _fn(*args):
    """A student's function (never called: the options fail first)."""
    raise AssertionError("the student's function must not run when an option is bad")


def _search():
    return teaching.PaperSearch(G)


def _anim():
    return teaching.animate_search(sn.Grid.from_codes([[-1, 0, -2]]), max_frames=2, hold=0, dpi=20)


#: qualified name -> (bad-type call, bad-value call), or a reason string.
TABLE = {
    # ---------------------------------------------------------------- step-through search
    "safenav.teaching.stepwise.PaperSearch": (lambda: teaching.PaperSearch(G, heuristic=3),
                                              lambda: teaching.PaperSearch(G, algorithm="bfs")),
    "safenav.teaching.bidirectional.BidirectionalSearch": (
        lambda: teaching.BidirectionalSearch(G, heuristic=3),
        lambda: teaching.BidirectionalSearch(G, heuristic="manhattan")),
    "safenav.teaching.searches.teaching_search": (lambda: teaching.teaching_search(G, algorithm=3),
                                                  lambda: teaching.teaching_search(G, algorithm="bfs")),
    "safenav.teaching.stepwise.paper_astar": (lambda: teaching.paper_astar(G.codes()),
                                              lambda: teaching.paper_astar(G, heuristic="l2")),
    "safenav.teaching.stepwise.paper_steps": (lambda: teaching.paper_steps(G.codes()),
                                              lambda: teaching.paper_steps(G, goal=(9, 9))),
    "safenav.teaching.stepwise.algorithm_label": (lambda: teaching.algorithm_label(3),
                                                  lambda: teaching.algorithm_label("weighted_astar", 0.5)),
    "safenav.teaching.stepwise.backtrack": (lambda: teaching.backtrack([(0, 0)], (0, 0), (0, 1)),
                                            lambda: teaching.backtrack({(0, 2): (0, 1)}, (0, 0), (0, 2))),
    "safenav.teaching.stepwise.check_against_astar": (
        lambda: teaching.check_against_astar(0),
        lambda: teaching.check_against_astar(np.random.default_rng(0), n=-1)),
    "safenav.teaching.stepwise.ClosedList": RESULT,
    "safenav.teaching.stepwise.OpenEntry": RESULT,
    "safenav.teaching.stepwise.PaperResult": RESULT,
    "safenav.teaching.stepwise.Step": RESULT,
    # ---------------------------------------------------------------- drawing and animation
    "safenav.teaching.stepview.plot_search": (lambda: teaching.plot_search(G, step=0),
                                              lambda: teaching.plot_search(_search(), step=-1)),
    "safenav.teaching.stepview.step_widget": (lambda: teaching.step_widget(G),
                                              lambda: teaching.step_widget(_search(), interval_ms=0)),
    "safenav.teaching.animation.search_history": (lambda: teaching.search_history(G.codes()),
                                                  lambda: teaching.search_history(G, algorithm="bfs")),
    "safenav.teaching.animation.animate_search": (lambda: teaching.animate_search(G, max_frames="40"),
                                                  lambda: teaching.animate_search(G, max_frames=0)),
    "safenav.teaching.animation.save_animation": (lambda: teaching.save_animation("not an animation", "x.gif"),
                                                  lambda: teaching.save_animation(_anim(), "x.mp4")),
    "safenav.teaching.animation.SearchAnimation": RESULT,
    "safenav.teaching.animation.SearchHistory": RESULT,
    # ---------------------------------------------------------------- lab maps and references
    "safenav.teaching.checks.lab_grid": (lambda: teaching.lab_grid("S.G"),
                                         lambda: teaching.lab_grid(["S.x", "..G"])),
    "safenav.teaching.checks.reference_heuristic": (lambda: teaching.reference_heuristic(3),
                                                    lambda: teaching.reference_heuristic("l2")),
    "safenav.teaching.checks.true_remaining_cost": (lambda: teaching.true_remaining_cost(G.codes(), (2, 3)),
                                                    lambda: teaching.true_remaining_cost(G, (9, 9))),
    "safenav.teaching.checks.admissibility": (lambda: teaching.admissibility(_h, G.codes(), (2, 3)),
                                              lambda: teaching.admissibility(_h, G, (1, 1))),
    "safenav.teaching.checks.compare_heuristics": (lambda: teaching.compare_heuristics(["zero"]),
                                                   lambda: teaching.compare_heuristics({})),
    "safenav.teaching.checks_maps.tradeoff_table": (lambda: teaching.tradeoff_table(G.codes()),
                                                    lambda: teaching.tradeoff_table(G, layers=())),
    "safenav.teaching.checks_disc.ring_disc_table": (lambda: teaching.ring_disc_table(G.codes()),
                                                     lambda: teaching.ring_disc_table(G, radii_m=(-0.1,))),
    # ---------------------------------------------------------------- checks: the instructor's options
    "safenav.teaching.checks.check_step_cost": (lambda: teaching.check_step_cost(_fn, mode=3),
                                                lambda: teaching.check_step_cost(_fn, mode="nope")),
    "safenav.teaching.checks.check_path_cost": (lambda: teaching.check_path_cost(_fn, seed="x"),
                                                lambda: teaching.check_path_cost(_fn, mode="summative", seed=-1)),
    "safenav.teaching.checks.check_costs": (lambda: teaching.check_costs([], n="4"),
                                            lambda: teaching.check_costs([], n=0)),
    "safenav.teaching.checks.check_heuristic": (lambda: teaching.check_heuristic(_fn, 3),
                                                lambda: teaching.check_heuristic(_fn, "chebyshev")),
    "safenav.teaching.checks.check_admissible": (lambda: teaching.check_admissible(_h, G.codes(), (2, 3)),
                                                 lambda: teaching.check_admissible(_h, G, (9, 9))),
    "safenav.teaching.checks.check_admissibility": (lambda: teaching.check_admissibility({}, mode=3),
                                                    lambda: teaching.check_admissibility({}, mode="nope")),
    "safenav.teaching.checks.check_extra_cost": (lambda: teaching.check_extra_cost(17.57, tol="0.05"),
                                                 lambda: teaching.check_extra_cost(17.57, tol=-1)),
    "safenav.teaching.checks.check_value": (lambda: teaching.check_value("length", 1.0, "1.0"),
                                            lambda: teaching.check_value("length", 1.0, 1.0, tol=float("nan"))),
    "safenav.teaching.checks_maps.check_inflation": (lambda: teaching.check_inflation(_fn, layers=("1",)),
                                                     lambda: teaching.check_inflation(_fn, layers=(-1,))),
    "safenav.teaching.checks_maps.check_max_layers": (lambda: teaching.check_max_layers(0, G.codes()),
                                                      lambda: teaching.check_max_layers(0, G, goal=(9, 9))),
    "safenav.teaching.checks_maps.check_corner_rule": (lambda: teaching.check_corner_rule(_fn, mode=3),
                                                       lambda: teaching.check_corner_rule(_fn, mode="nope")),
    "safenav.teaching.checks_maps.check_tradeoff": (lambda: teaching.check_tradeoff({}, layers=3),
                                                    lambda: teaching.check_tradeoff({}, layers=())),
    "safenav.teaching.checks_maps.check_robot_radius": (lambda: teaching.check_robot_radius(0.15, k="1"),
                                                        lambda: teaching.check_robot_radius(0.15, k=-1)),
    "safenav.teaching.checks_disc.check_disc_cspace": (
        lambda: teaching.check_disc_cspace(_fn, radii_cells=1.0),
        lambda: teaching.check_disc_cspace(_fn, radii_cells=(float("inf"),))),
    "safenav.teaching.checks_disc.check_safe_k": (lambda: teaching.check_safe_k({}, seed=1.5),
                                                  lambda: teaching.check_safe_k({}, radii_m=())),
    "safenav.teaching.checks_disc.check_disc_lengths": (
        lambda: teaching.check_disc_lengths({}, radius_m="0.25"),
        lambda: teaching.check_disc_lengths({}, radius_m=-0.25)),
    "safenav.teaching.checks_disc.check_wasted_cells": (lambda: teaching.check_wasted_cells(113, seed=[1]),
                                                        lambda: teaching.check_wasted_cells(113, radius_m=-1)),
    # ---------------------------------------------------------------- course: before nbgrader or a file
    "safenav.teaching.feedback.feedback_codes": (lambda: teaching.feedback_codes(3),
                                                 lambda: teaching.feedback_codes("no/such/autograded")),
    "safenav.teaching.course.lab_version": (lambda: teaching.lab_version([], "formative"),
                                            lambda: teaching.lab_version({"cells": []}, "exam")),
    "safenav.teaching.course.write_sources": (lambda: teaching.write_sources("labs", "course", mode=3),
                                              lambda: teaching.write_sources("labs", "course", mode="exam")),
    "safenav.teaching.course.autograde_class": (lambda: teaching.autograde_class(".", "labs", ["ann"], jobs="2"),
                                                lambda: teaching.autograde_class(".", "labs", ["ann"], jobs=0)),
}
