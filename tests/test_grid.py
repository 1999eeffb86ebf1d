import numpy as np
import pytest

import safenav as sn
from safenav.maps.grid import check_size


def test_from_codes_round_trip():
    codes = np.array([[-1, 0, 1], [2, 0, 1], [0, 0, -2]])
    g = sn.Grid.from_codes(codes)
    assert g.start == (0, 0) and g.goal == (2, 2)
    assert g.occupied.tolist() == [[False, False, True], [False, False, True], [False, False, False]]
    assert g.virtual.tolist() == [[False, False, False], [True, False, False], [False, False, False]]
    assert (g.blocked == (g.occupied | g.virtual)).all()
    assert g.codes().dtype == np.int8
    assert (g.codes() == codes).all()
    assert g.resolution == 1.0


def test_layers_are_read_only_and_grid_immutable():
    g = sn.Grid.from_codes([[0, 1]])
    with pytest.raises(ValueError, match="read-only"):
        g.occupied[0, 0] = True
    with pytest.raises(AttributeError):
        g.start = (0, 0)


def test_bool_and_float_codes():
    assert sn.Grid.from_codes(np.array([[True, False]])).occupied.tolist() == [[True, False]]
    assert sn.Grid.from_codes(np.array([[1.0, -1.0]])).start == (0, 1)


@pytest.mark.parametrize(("codes", "fragment"), [
    ([[0, 3]], "code 3 at cell (0, 1)"),
    ([[0, 0.5]], "code 0.5 at cell (0, 1) is not an integer"),
    ([[0, np.nan]], "cell (0, 1) is not an integer"),
    ([0, 1], "2-D"),
    ([[[0]]], "2-D"),
    (np.zeros((0, 3)), "empty"),
    ([[-1, -1]], "2 start cells"),
    ([[-2, 0], [0, -2]], "2 goal cells"),
    ([["a", "b"]], "integers"),
])
def test_bad_codes(codes, fragment):
    with pytest.raises(sn.InvalidGridError) as err:
        sn.Grid.from_codes(codes)
    assert fragment in str(err.value)
    assert isinstance(err.value, ValueError) and isinstance(err.value, sn.SafenavError)


@pytest.mark.parametrize("resolution", [True, np.bool_(False), None, [0.1]])
def test_resolution_of_the_wrong_type_is_a_type_error(resolution):
    with pytest.raises(TypeError, match="resolution"):
        sn.Grid(np.zeros((2, 2), bool), resolution=resolution)


@pytest.mark.parametrize(("kwargs", "fragment"), [
    (dict(resolution=0), "resolution"),
    (dict(resolution=float("nan")), "resolution"),
    (dict(resolution="x"), "resolution"),
    (dict(resolution=1e-320), "resolution"),
    (dict(resolution=1e10), "resolution"),
    (dict(resolution=10**400), "resolution"),
    (dict(occupancy=[[0, 101], [0, 0]]), "occupancy"),
    (dict(occupancy=[[0, 0]]), "shape"),
    (dict(occupancy=[[0.5, 0], [0, 0]]), "integers"),
    (dict(start=(5, 0)), "outside the grid"),
    (dict(goal=(0, -1)), "outside the grid"),
    (dict(start=(0.5, 0)), "integer"),
    (dict(start=7), "(row, col)"),
    (dict(origin=(0, "a")), "origin"),
])
def test_bad_grid_arguments(kwargs, fragment):
    with pytest.raises(sn.SafenavError) as err:
        sn.Grid(np.zeros((2, 2), bool), **kwargs)
    assert fragment in str(err.value)


def test_virtual_on_obstacle_counts_as_obstacle():
    g = sn.Grid([[True, False]], virtual=[[True, True]])
    assert g.virtual.tolist() == [[False, True]]


def test_replace_and_endpoints():
    g = sn.Grid.from_codes([[0, 0], [0, 0]], resolution=0.05)
    h = g.with_endpoints((0, 0), (1, 1))
    assert (h.start, h.goal, h.resolution) == ((0, 0), (1, 1), 0.05)
    assert g.start is None
    with pytest.raises(TypeError):
        g.replace(colour="red")
    assert h == h.replace() and h != g


def test_memory_guard_refuses_huge_maps_up_front():
    with pytest.raises(sn.MapTooLargeError) as err:
        check_size((10**7, 10**7), what="huge.map")
    assert "huge.map" in str(err.value) and "GB" in str(err.value)
    check_size((4096, 4096))


def test_endpoint_on_obstacle():
    g = sn.Grid.from_codes([[1, 0]])
    with pytest.raises(sn.InvalidQueryError, match="real obstacle"):
        g.check_endpoint((0, 0), "start")


def test_lazy_exports_all_resolve():
    import importlib

    pkg = importlib.import_module("safenav")
    missing = []
    for name in pkg.__all__:
        try:
            getattr(pkg, name)
        except (AttributeError, ImportError) as exc:
            missing.append(f"{name}: {exc}")
    assert not missing, missing


def test_import_is_light():
    import subprocess
    import sys

    code = ("import sys, safenav; "
            "print(sorted(m for m in ('numba', 'matplotlib', 'scipy', 'pandas') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_occupancy_layer_and_weights():
    g = sn.Grid([[0, 0, 1]], occupancy=[[0, 40, 100]], resolution="0.05")
    assert g.occupancy.dtype == np.int8 and g.occupancy.tolist() == [[0, 40, 100]]
    assert g.resolution == 0.05
    with pytest.raises(ValueError, match="read-only"):
        g.occupancy[0, 0] = 5
    assert g.replace(start=(0, 0)).occupancy.tolist() == [[0, 40, 100]]
    assert g == sn.Grid([[0, 0, 1]], resolution=0.05)  # == ignores the annotation
    assert g.occupancy_weights(alpha=5).tolist() == [[1.0, 3.0, 6.0]]
    u = sn.Grid([[0, 0]], occupancy=[[-1, 0]])
    assert u.occupancy_weights(alpha=1).tolist() == [[2.0, 1.0]]
    with pytest.raises(sn.InvalidGridError, match="occupancy"):
        sn.Grid([[0]]).occupancy_weights()
    with pytest.raises(sn.InvalidOptionError):
        g.occupancy_weights(alpha=-1)
    with pytest.raises(TypeError):
        g.occupancy_weights(alpha="1")
    plan = sn.astar(sn.Grid(np.zeros((3, 5), bool), occupancy=[[0] * 5, [0, 99, 99, 99, 0], [0] * 5]),
                    (1, 0), (1, 4), weights=None)
    assert plan.found


def test_grid_pickles_and_deep_copies():
    import copy
    import pickle

    g = sn.Grid.from_codes([[-1, 2, 1], [0, 0, -2]], resolution=0.05, origin=(1.0, 2.0, 0.5),
                           name="m").replace(occupancy=[[0, 50, 100], [-1, 0, 0]])
    for h in (pickle.loads(pickle.dumps(g)), copy.deepcopy(g)):
        assert h == g and h.name == "m" and h.occupancy.tolist() == g.occupancy.tolist()
        assert not h.occupied.flags.writeable
