"""The input rules of safenav.study: one bad-type and one bad-value call per public callable.

Read by tests/test_input_rules.py (same format as its TABLE).  Every call is refused before any
map is drawn, any file is written or any figure is made: the tables below are tiny stand-ins
with the right columns, and the sweep parameters are :data:`safenav.study.DEFAULT_STUDY`.
"""

import warnings

import numpy as np
import pandas as pd

import safenav as sn
from safenav import study

G = sn.Grid.from_codes([[-1, 0, 0, 0],
                        [0, 1, 1, 0],
                        [0, 0, 0, -2]], resolution=0.1)
D = sn.obstacle_distance(G)
NO_INPUT = "takes no input"
#: Every key a sweep's ``df.attrs["params"]`` has (the checks read the keys, not the values).
P = dict(study.DEFAULT_STUDY)
CONFIG = study.StudyConfig(maps_per_family=1)
#: One row of the study (run_study) with one collision column.
ROWS = pd.DataFrame({"family": ["random-50-0.2"], "regime": ["open"], "map_id": [0], "query_id": [0],
                     "setting": ["classical"], "method": ["classical"], "param": [0.0], "param2": [np.nan],
                     "robot_cells": [np.nan], "found": [True], "length_ratio": [1.0], "body_clearance": [1.0],
                     "p_s0_r0.5": [0.0]})
#: One row of a sweep (every column of study.COLUMNS, noise 0 and 0.2 for a robot of 0.5 cells).
SWEEP = pd.DataFrame({**{c: [0] for c in study.COLUMNS}, "method": ["classical"], "family": ["classical"],
                      "found": [True], "reason": ["found"], "pcoll_s0_r0.5": [0.0], "pcoll_s0.2_r0.5": [0.1]})
#: One row of a sensitivity table (stats.sensitivity_table).
SENS = pd.DataFrame(dict(rule=["no corner cutting"], k=[1], sigma_cells=[0.2], radius_cells=[0.5], closed=[0.1],
                         p_rings=[0.01], p_classical=[0.5], p_classical_best=[0.4], p_classical_worst=[0.6],
                         reduction_vs_best=[0.97], verdict=["undecided"]))
#: One row of a robot table (stats.robot_table).
ROBOTS = pd.DataFrame(dict(robot=["small"], radius_m=[0.1], setting=["classical"], inflation_m=[0.0],
                           sigma_m=[0.02], p=[0.1], success=[1.0]))


def _legacy(call):
    """``call()`` with its deprecation warning silenced (the test config turns warnings into errors)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        return call()


#: qualified name -> (bad-type call, bad-value call), or a reason string.
TABLE = {
    "safenav.study.config.MapFamily": (lambda: study.MapFamily(3, 50), lambda: study.MapFamily("cave", 50)),
    "safenav.study.config.StudyConfig": (lambda: study.StudyConfig(regimes=("open", 3)),
                                         lambda: study.StudyConfig(maps_per_family=0)),
    "safenav.study.execute.default_workers": NO_INPUT,
    "safenav.study.execute.read_study": (lambda: study.read_study(3), lambda: study.read_study("no/such/folder")),
    "safenav.study.execute.read_table": (lambda: study.read_table(3), lambda: study.read_table("study_summary.csv")),
    "safenav.study.execute.run_study": (lambda: study.run_study(CONFIG, workers="2"),
                                        lambda: study.run_study(CONFIG, chunk_size=0)),
    "safenav.study.execute.write_study": (lambda: study.write_study(ROWS.to_dict(), "out"),
                                          lambda: study.write_study(ROWS, "out")),
    "safenav.study.families.building_map": (lambda: study.building_map(40, rng=0),
                                            lambda: study.building_map(10, rng=np.random.default_rng(0))),
    "safenav.study.maps.chunk_rows": (lambda: study.chunk_rows(P, 0.5, 2), lambda: study.chunk_rows(P, 1, 1)),
    "safenav.study.maps.draw_map": (lambda: study.draw_map(P, "0"), lambda: study.draw_map({"seed": 0}, 0)),
    "safenav.study.maps.map_rows": (lambda: study.map_rows([("seed", 0)], 0), lambda: study.map_rows(P, -1)),
    "safenav.study.maps.pcoll_column": (lambda: study.pcoll_column("0.2", 1), lambda: study.pcoll_column(0.2, 0)),
    "safenav.study.maps.settings": (lambda: study.settings(["layers"]), lambda: study.settings({"layers": (0, 1)})),
    "safenav.study.methods.voronoi_field": (lambda: study.voronoi_field(G.codes(), alpha=1.0, dmax_cells=3.0),
                                            lambda: study.voronoi_field(G, alpha=1.0, dmax_cells=0.0)),
    "safenav.study.methods.widest_shortest_path": (
        lambda: study.widest_shortest_path(G, (0, 0), (2, 3), clearance="far"),
        lambda: study.widest_shortest_path(G, (0, 0), (2, 9), clearance=D)),
    "safenav.study.noise.heading_noise_deg": (lambda: study.heading_noise_deg(0.2, 3),
                                              lambda: study.heading_noise_deg(0.2, "ar1", length_cells=0)),
    "safenav.study.outcomes.compare_table": (lambda: study.compare_table(ROWS, baselines="classical"),
                                             lambda: study.compare_table(ROWS, baselines=("clasical",))),
    "safenav.study.outcomes.outcome_table": (lambda: study.outcome_table(ROWS.to_dict("list")),
                                             lambda: study.outcome_table(ROWS.drop(columns="p_s0_r0.5"))),
    "safenav.study.legacy_plots.figure_width": (lambda: study.figure_width(True), lambda: study.figure_width(0)),
    "safenav.study.legacy_plots.plot_collisions": (lambda: study.plot_collisions(SENS.to_dict()),
                                                   lambda: study.plot_collisions(SENS, radii_cells=(3.0,))),
    "safenav.study.legacy_plots.plot_robots": (lambda: study.plot_robots(ROBOTS, sigma_m="0.02"),
                                               lambda: study.plot_robots(ROBOTS, sigma_m=0.5)),
    "safenav.study.legacy_plots.plot_sensitivity": (
        lambda: study.plot_sensitivity(SENS, width=True),
        lambda: study.plot_sensitivity(SENS, panels=[("no corner cutting", 7)])),
    "safenav.study.legacy_plots.plot_success": (lambda: study.plot_success([1, 2]),
                                                lambda: study.plot_success(pd.DataFrame({"method": ["classical"]}))),
    "safenav.study.legacy_plots.plot_tradeoff": (lambda: study.plot_tradeoff(SWEEP, ax="left"),
                                                 lambda: study.plot_tradeoff(SWEEP.drop(columns="expanded"))),
    "safenav.study.run.reproduce_tables": (lambda: study.reproduce_tables(directory=3),
                                           lambda: study.reproduce_tables(directory="tables.csv")),
    "safenav.study.run.robot_study": (lambda: _legacy(lambda: study.robot_study(["TurtleBot3"])),
                                      lambda: _legacy(lambda: study.robot_study(resolution_m=0))),
    "safenav.study.run.run_default_study": (lambda: _legacy(lambda: study.run_default_study(path=3)),
                                            lambda: _legacy(lambda: study.run_default_study(executor="cluster"))),
    "safenav.study.run.study_key": (lambda: study.study_key(3), lambda: study.study_key({"seed": 0})),
    "safenav.study.run.summarize": (lambda: study.summarize("rows"), lambda: study.summarize(SWEEP, sigma_cells=-0.2)),
    "safenav.study.run.sweep": (lambda: _legacy(lambda: study.sweep(1, 1, seed="0")),
                                lambda: _legacy(lambda: study.sweep(1, 1, density=2.0))),
    "safenav.study.stats.paired_table": (lambda: study.paired_table(SWEEP, methods="classical"),
                                         lambda: study.paired_table(SWEEP, sigma_cells=0.3)),
    "safenav.study.stats.reduction": (lambda: study.reduction(["a"], [0.5], [0]),
                                      lambda: study.reduction([0.1, 0.2], [0.5], [0, 0])),
    "safenav.study.stats.robot_table": (
        lambda: study.robot_table(SWEEP, robots=["TurtleBot3"], resolution_m=0.05, margin_m=0.05, sigmas_m=(0.0,)),
        lambda: study.robot_table(SWEEP, robots=[sn.DiscRobot(radius_m=0.1)], resolution_m=0.05, margin_m=0.05,
                                  sigmas_m=(0.0,))),
    "safenav.study.stats.sensitivity_table": (lambda: study.sensitivity_table(SWEEP, n_boot=10.5),
                                              lambda: study.sensitivity_table(SWEEP, target=1.5)),
    "safenav.study.stats.verdict_sentence": (lambda: study.verdict_sentence(SENS, rule=1),
                                             lambda: study.verdict_sentence(SENS, rule="cutting corners")),
}
