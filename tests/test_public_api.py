"""The public face: each stub is what the package (or wing) exports, every listed name resolves,
every public function and class documents a runnable example, and every dropped name warns."""

import ast
import importlib
import inspect
import re
import warnings
from pathlib import Path

import pytest

import safenav as sn

ROOT = Path(sn.__file__).resolve().parent
WINGS = ["safenav", "safenav.maps", "safenav.planning", "safenav.safety", "safenav.paper",
         "safenav.interactive", "safenav.study", "safenav.teaching"]


def _stub_names(module_name):
    """The names a wing's ``__init__.pyi`` imports, read from the stub's syntax (not from lazy_loader)."""
    path = ROOT.joinpath(*module_name.split(".")[1:], "__init__.pyi")
    tree = ast.parse(path.read_text())
    names, declared = set(), None
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            names |= {a.asname or a.name for a in node.names}
        elif isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__" for t in node.targets):
            declared = set(ast.literal_eval(node.value))
    return names, declared


@pytest.mark.parametrize("module_name", WINGS)
def test_all_and_dir_are_the_stub(module_name):
    module = importlib.import_module(module_name)
    names, declared = _stub_names(module_name)
    extra = {"__version__"} if module_name == "safenav" else set()
    assert declared == names | extra, "the stub's __all__ lists what it imports"
    assert set(module.__all__) == names
    assert set(dir(module)) == names
    assert module_name.rpartition(".")[2] not in names or module_name == "safenav"  # not itself


@pytest.mark.parametrize("module_name", WINGS)
def test_every_listed_name_resolves_without_a_warning(module_name):
    module = importlib.import_module(module_name)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for name in module.__all__:
            assert getattr(module, name) is not None


def test_the_top_level_is_lean():
    public = [n for n in sn.__all__ if not inspect.ismodule(getattr(sn, n))]
    assert len(public) <= 32, public
    for name in ("shortest_path", "Planner", "astar", "Plan", "Grid", "load_map", "save_map", "inflate", "clearance"):
        assert name in public
    for twin in ("paper_astar", "paper_steps", "PaperSearch", "explore", "inflation_explorer", "bottleneck_value"):
        assert twin not in public


def _public_objects(module_name):
    module = importlib.import_module(module_name)
    for name in module.__all__:
        obj = getattr(module, name)
        if callable(obj) and hasattr(obj, "__qualname__"):  # functions, classes, cached functions
            yield name, obj


@pytest.mark.parametrize("module_name", WINGS)
def test_every_public_function_and_class_has_a_runnable_example(module_name):
    missing = []
    for name, obj in _public_objects(module_name):
        doc = inspect.getdoc(obj) or ""
        section = re.split(r"^Examples\n-{8,}\n", doc, maxsplit=1, flags=re.M)
        if len(section) < 2 or ">>> " not in section[1]:
            missing.append(name)
            continue
        # the example runs as a doctest of the module that defines it (collected by --doctest-modules)
        source = inspect.getmodule(obj)
        assert source.__name__.startswith("safenav"), (name, source)
    assert not missing, f"{module_name}: no numpydoc Examples with a doctest: {missing}"


@pytest.mark.parametrize("name", sorted(sn._MOVED_NAMES))
def test_every_dropped_top_level_name_warns_with_its_replacement_and_removal(name):
    new = sn._MOVED_NAMES[name]
    with pytest.warns(FutureWarning, match=rf"safenav\.{name} is deprecated .* 0\.4\.0; use .+"):
        obj = getattr(sn, name)
    assert obj is not None and name not in dir(sn)
    if name != "bottleneck_value":
        module, _, attr = new.rpartition(".")
        assert obj is getattr(importlib.import_module(module), attr)


def test_old_module_paths_still_import_with_a_warning():
    with pytest.warns(FutureWarning, match=r"safenav\.robot is deprecated .*0\.4\.0; use safenav\.safety\.robot"):
        robot = sn.robot
    assert robot is importlib.import_module("safenav.safety.robot")


def test_grid_codes_and_paper_cells_have_distinct_names():
    from safenav.maps import grid
    from safenav.paper import environment

    assert grid.START_CODE == -1 and grid.GOAL_CODE == -2
    assert environment.START == (40, 5) and isinstance(environment.GOAL, tuple)
    with pytest.warns(FutureWarning, match="START_CODE"):
        assert grid.START == grid.START_CODE
