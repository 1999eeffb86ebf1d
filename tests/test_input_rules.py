"""Every public function: a wrong type is a TypeError, a bad value a SafenavError subclass.

The table below holds one bad-type call and one bad-value call per public function or class of
the top level and the wings (from their stubs).  A public function added without an entry fails
``test_every_public_callable_has_an_entry``.  Result types (made by the library, not by users)
and functions without inputs are listed as such.
"""

import importlib
import inspect

import numpy as np
import pytest

import safenav as sn

WINGS = ["safenav", "safenav.maps", "safenav.planning", "safenav.safety", "safenav.paper",
         "safenav.interactive", "safenav.study", "safenav.teaching"]

G = sn.Grid.from_codes([[-1, 0, 0, 0],
                        [0, 1, 1, 0],
                        [0, 0, 0, -2]], resolution=0.1)
PATH = [(0, 0), (0, 1), (0, 2), (0, 3)]
RESULT = "a result type: made by the library, not validated"
NO_INPUT = "takes no input"


def _paper():
    from safenav.paper import environment

    return environment


#: qualified name -> (bad-type call, bad-value call), or a reason string.
TABLE = {
    "safenav.maps.grid.Grid": (lambda: sn.Grid(np.zeros((2, 2), bool), resolution=True),
                               lambda: sn.Grid.from_codes([[0, 7]])),
    "safenav.maps.formats.load_map": (lambda: sn.load_map(3.5), lambda: sn.load_map("map.unknown-suffix")),
    "safenav.maps.formats.save_map": (lambda: sn.save_map([[0]], "x.npy"), lambda: sn.save_map(G, "x.unknown")),
    "safenav.maps.formats.movingai.load_scenarios": (lambda: sn.load_scenarios(3.5),
                                                     lambda: sn.load_scenarios("no/such/file.scen")),
    "safenav.maps.formats.movingai.save_scenarios": (
        lambda: sn.maps.save_scenarios([("not", "a", "row")], "x.scen"),
        lambda: sn.maps.save_scenarios([sn.maps.Scenario(0, "a\tb.map", 4, 3, (0, 0), (2, 3), 3.0)], "x.scen")),
    "safenav.maps.formats.movingai.Scenario": RESULT,
    "safenav.maps.inflation.inflate": (lambda: sn.inflate(G, layers="2"), lambda: sn.inflate(G, layers=-1)),
    "safenav.maps.inflation.obstacle_square_distance": (lambda: sn.maps.obstacle_square_distance(G.codes()),
                                                        lambda: sn.maps.obstacle_square_distance(
                                                            sn.Grid.from_codes([[0, 3]]))),
    "safenav.planning.diagonal.diagonal_allowed": (
        lambda: sn.planning.diagonal_allowed(3, True, True),
        lambda: sn.planning.diagonal_allowed("sometimes", True, True)),
    "safenav.planning.search.clear_caches": NO_INPUT,
    "safenav.maps.inflation.obstacle_distance": (lambda: sn.obstacle_distance(G, metric=2),
                                                 lambda: sn.obstacle_distance(G, metric="manhattan")),
    "safenav.maps.costmap.soft_costmap": (lambda: sn.soft_costmap(G, inscribed_radius_m="0.1"),
                                          lambda: sn.soft_costmap(G, inscribed_radius_m=-0.1)),
    "safenav.maps.costmap.nav2_costs": (lambda: sn.maps.nav2_costs(G, cost_scaling_factor="3"),
                                        lambda: sn.maps.nav2_costs(G, inflation_radius_cells=float("nan"))),
    "safenav.maps.generators.random_map": (lambda: sn.random_map((10, 10), density="0.2"),
                                           lambda: sn.random_map((10, 10), density=2.0)),
    "safenav.maps.generators.random_queries": (lambda: sn.random_queries(G, 1.5),
                                               lambda: sn.random_queries(G, -1)),
    "safenav.maps.generators.free_region": (lambda: sn.maps.free_region(np.zeros((2, 2))),
                                            lambda: sn.maps.free_region(sn.Grid.from_codes([[0, 3]]))),
    "safenav.planning.plan.Plan": RESULT,
    "safenav.planning.search.astar": (lambda: sn.astar(G, connectivity="8"), lambda: sn.astar(G, heuristic="l2")),
    "safenav.planning.search.shortest_path": (lambda: sn.shortest_path(G.codes()),
                                              lambda: sn.shortest_path(G, method="dstar")),
    "safenav.planning.search.Planner": (lambda: sn.Planner(G.codes()), lambda: sn.Planner(G, connectivity=6)),
    "safenav.planning.bottleneck.max_safe_inflation": (lambda: sn.max_safe_inflation(G, (0, 0), (2, 3), metric=1),
                                                       lambda: sn.max_safe_inflation(G, (0, 0), (9, 9))),
    "safenav.planning.bottleneck.max_safe_radius": (lambda: sn.max_safe_radius([[0]], (0, 0), (0, 0)),
                                                    lambda: sn.max_safe_radius(G, (0, 0), (9, 9))),
    "safenav.planning.bottleneck.bottleneck_values": (
        lambda: sn.planning.bottleneck_values([[0]], []),
        lambda: sn.planning.bottleneck_values(G, [((0, 0), (2, 3))], distance=np.zeros((2, 2)))),
    "safenav.planning.bottleneck.InflationLimit": RESULT,
    "safenav.planning.bottleneck.RadiusLimit": RESULT,
    "safenav.safety.metrics.clearance": (lambda: sn.clearance(G.codes(), PATH),
                                         lambda: sn.clearance(G, PATH, distance=np.zeros((2, 2)))),
    "safenav.safety.metrics.path_length": (lambda: sn.path_length(object()), lambda: sn.path_length([(0, 0, 0)])),
    "safenav.safety.metrics.Clearance": RESULT,
    "safenav.safety.robot.body_clearance": (lambda: sn.body_clearance(G.codes(), PATH),
                                            lambda: sn.body_clearance(G, [(0, 0), (9, 9)])),
    "safenav.safety.robot.collides": (lambda: sn.collides(G, PATH, "0.5"),
                                      lambda: sn.collides(G, PATH, radius_m=-1.0)),
    "safenav.safety.robot.collision_probability": (
        lambda: sn.collision_probability(G, PATH, radius_cells=0.3, sigma_cells=0.1, n_samples=1.5),
        lambda: sn.collision_probability(G, PATH, radius_cells=0.3, sigma_cells=0.1, n_samples=0)),
    "safenav.safety.robot.DiscRobot": (lambda: sn.DiscRobot(radius_m="0.1"), lambda: sn.DiscRobot(radius_m=-0.1)),
    "safenav.safety.robot.CollisionEstimate": RESULT,
    "safenav.safety.robot.wilson_interval": (lambda: sn.safety.wilson_interval("3", 10),
                                             lambda: sn.safety.wilson_interval(11, 10)),
    "safenav.plotting.plot_grid": (lambda: sn.plot_grid(G.codes()), lambda: sn.plot_grid(G, [[(0, 0, 0)]])),
    "safenav.plotting.save_figure": (lambda: sn.save_figure("not a figure", "x"),
                                     lambda: sn.save_figure(sn.plotting.new_figure()[0], "x", formats=("bmp9",))),
    "safenav.plotting.style": (lambda: sn.style(3).__enter__(), lambda: sn.style(**{"no.such.rc": 1}).__enter__()),
    "safenav.interactive.widgets.explorer": (lambda: sn.explorer(G.codes()), lambda: sn.explorer(G, shape="oval")),
    "safenav.paper.environment.paper_environment": NO_INPUT,
    "safenav.paper.environment.paper_env_text": NO_INPUT,
    "safenav.paper.environment.paper_grid": NO_INPUT,
    "safenav.paper.environment.best_clearance": (lambda: _paper().best_clearance(G.codes()),
                                                 lambda: _paper().best_clearance(G, length=-1)),
    "safenav.paper.environment.comparison": (lambda: _paper().comparison(G.codes()),
                                             lambda: _paper().comparison(G, max_layers=-1)),
    "safenav.paper.environment.gap_table": (lambda: _paper().gap_table(G.codes()),
                                            lambda: _paper().gap_table(G, max_layers=-1)),
    "safenav.paper.environment.layer_table": (lambda: _paper().layer_table(G.codes()),
                                              lambda: _paper().layer_table(G, max_layers=-1)),
    "safenav.paper.environment.not_searched": (lambda: _paper().not_searched(1, "k"),
                                               lambda: _paper().not_searched("k=-1", -1)),
    "safenav.paper.environment.numbers_table": (lambda: _paper().numbers_table(3),
                                                lambda: _paper().numbers_table([{"no": "panel"}])),
    "safenav.paper.environment.path_numbers": (
        lambda: _paper().path_numbers(G.codes(), sn.astar(G), label="x", layers=0),
        lambda: _paper().path_numbers(G, sn.astar(G), label="x", layers=-1)),
    "safenav.paper.environment.plan_with_rings": (lambda: _paper().plan_with_rings(G, "1"),
                                                  lambda: _paper().plan_with_rings(G, -1)),
    "safenav.paper.environment.route_of": (lambda: _paper().route_of(3), lambda: _paper().route_of([(0, 0, 0)])),
}

# the wings' own tables: tests/input_rules_<wing>.py holds TABLE for safenav.<wing> (same format)
for _wing in ("interactive", "study", "teaching"):
    TABLE.update(importlib.import_module(f"input_rules_{_wing}").TABLE)


def _public():
    out = {}
    for wing in WINGS:
        module = importlib.import_module(wing)
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.isclass(obj) and issubclass(obj, BaseException):
                continue
            if callable(obj) and hasattr(obj, "__qualname__"):  # functions, classes, cached functions
                out.setdefault(f"{obj.__module__}.{obj.__qualname__}", wing)
    return out


PUBLIC = _public()


@pytest.mark.parametrize("key", sorted(PUBLIC))
def test_every_public_callable_has_an_entry(key):
    assert key in TABLE, f"{key} is public: add its bad-type and bad-value calls to TABLE"


def test_the_table_names_only_public_callables():
    assert not set(TABLE) - set(PUBLIC)


CALLS = sorted(k for k, v in TABLE.items() if isinstance(v, tuple))


@pytest.mark.parametrize("key", CALLS)
def test_a_wrong_type_is_a_type_error(key, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(TypeError):
        TABLE[key][0]()


@pytest.mark.parametrize("key", CALLS)
def test_a_bad_value_is_a_safenav_error(key, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(sn.SafenavError):
        TABLE[key][1]()
