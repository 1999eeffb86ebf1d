"""The asv suite (benchmarks/asv) runs: every benchmark once, called directly (asv not needed).

Each case loads the benchmark modules as a package of their own (as asv does), makes the
class, calls ``setup`` and the benchmark once with every combination of its ``params``, and
checks what a ``track_`` returns: a positive number, or 0 for ``unit = "modules"`` (the count of
heavy modules ``import safenav`` and ``load_map`` load).
"""

import importlib
import importlib.util
import inspect
import itertools
import pkgutil
import sys

import pytest

from conftest import REPO

SUITE = REPO / "benchmarks" / "asv"

#: The name the suite is imported under here (asv itself names it after its folder).
PACKAGE = "safenav_asv_suite"

PREFIXES = ("time_", "peakmem_", "track_")


def _package():
    if PACKAGE not in sys.modules:
        spec = importlib.util.spec_from_file_location(PACKAGE, SUITE / "__init__.py",
                                                      submodule_search_locations=[str(SUITE)])
        module = importlib.util.module_from_spec(spec)
        sys.modules[PACKAGE] = module
        spec.loader.exec_module(module)
    return sys.modules[PACKAGE]


def _modules():
    package = _package()
    names = sorted(info.name for info in pkgutil.iter_modules(package.__path__))
    return [importlib.import_module(f"{PACKAGE}.{name}") for name in names]


def _combinations(cls):
    """Every parameter combination, as asv reads ``params``: one list of values, or a list of lists."""
    params = getattr(cls, "params", None)
    if not params:
        return [()]
    if isinstance(params[0], (list, tuple)):
        return list(itertools.product(*params))
    return [(p,) for p in params]


def _cases():
    for module in _modules():
        for cls_name, cls in inspect.getmembers(module, inspect.isclass):
            if cls.__module__ != module.__name__ or cls_name.startswith("_"):
                continue
            for name, _ in inspect.getmembers(cls, inspect.isfunction):
                if name.startswith(PREFIXES):
                    for args in _combinations(cls):
                        case = f"{module.__name__.rpartition('.')[2]}.{cls_name}.{name}"
                        yield pytest.param(cls, name, args, id="-".join([case, *map(str, args)]))


CASES = list(_cases())


def test_the_suite_has_every_kind_of_benchmark():
    names = {case.values[1].partition("_")[0] for case in CASES}
    assert names == {"time", "peakmem", "track"}, names


@pytest.mark.parametrize(("cls", "name", "args"), CASES)
def test_benchmark_runs(cls, name, args):
    bench = cls()
    if hasattr(bench, "setup"):
        bench.setup(*args)
    try:
        method = getattr(bench, name)
        result = method(*args)
    finally:
        if hasattr(bench, "teardown"):
            bench.teardown(*args)
    if name.startswith("track_"):
        assert isinstance(result, (int, float)) and not isinstance(result, bool), result
        unit = getattr(method, "unit", None) or getattr(cls, "unit", None)
        if unit == "modules":
            assert result == 0, f"{name}: {result} heavy module(s) imported"
        else:
            assert result > 0, result
    else:
        assert result is None
