"""Shared test helpers: tiny grids, path checks, and the Moving AI benchmark maps.

The Moving AI maps are not shipped with safenav.  Every test that needs them
takes the ``movingai_dir`` fixture (or calls :func:`movingai_or_skip`), so
there is one place that finds them and one skip message that says how to get
them.  They are looked up by :func:`safenav._shared.paths.shared_dir`:
``$SAFENAV_SHARED_DIR/movingai`` or ``../shared/movingai`` beside the checkout.
"""

import math

import numpy as np
import pytest

from safenav._shared.paths import project_dir, shared_dir

REPO = project_dir()

#: The five benchmark maps the tests use (each with its ``.scen`` beside it) and their row counts.
MOVINGAI_MAPS = {
    "dao/arena2.map": 910,
    "maze/maze512-1-0.map": 12120,
    "random/random512-10-0.map": 1780,
    "room/8room_000.map": 2140,
    "street/Berlin_0_512.map": 1870,
}

#: Why a Moving AI test was skipped, and how to run it (the one message every such test uses).
MOVINGAI_SKIP = (
    "Moving AI benchmark maps not found in {where}: get {maps} (.map and .map.scen) from "
    "movingai.com/benchmarks into <shared>/movingai/<category>/ and set SAFENAV_SHARED_DIR=<shared> "
    "(default: ../shared beside the checkout); see README.md, 'Moving AI maps'"
)


def movingai_location():
    """Where the Moving AI maps are looked for: ``<shared>/movingai``, existing or not."""
    return shared_dir(existing=False) / "movingai"


def movingai_missing(directory=None):
    """The map and scenario files missing under ``directory`` (default :func:`movingai_location`)."""
    directory = movingai_location() if directory is None else directory
    return [f"{name}{ext}" for name in MOVINGAI_MAPS for ext in ("", ".scen")
            if not (directory / f"{name}{ext}").is_file()]


def movingai_skip_reason(directory=None):
    """:data:`MOVINGAI_SKIP`, naming where the maps were looked for."""
    directory = movingai_location() if directory is None else directory
    maps = ", ".join(f"{n}" for n in MOVINGAI_MAPS)
    return MOVINGAI_SKIP.format(maps=maps, where=directory)


def movingai_or_skip():
    """The Moving AI folder with all five maps and their scenarios, or skip saying how to get them."""
    directory = movingai_location()
    if movingai_missing(directory):
        pytest.skip(movingai_skip_reason(directory))
    return directory


@pytest.fixture(scope="session")
def movingai_dir():
    """The Moving AI benchmark folder (``<shared>/movingai``), or skip with :data:`MOVINGAI_SKIP`."""
    return movingai_or_skip()


# ------------------------------------------------------------------ grids
def grid_from_text(text):
    """A grid from rows of characters: '#' obstacle, '.' free, 'S' start, 'G' goal, 'v' virtual."""
    import safenav as sn

    table = {"#": 1, ".": 0, "S": -1, "G": -2, "v": 2}
    rows = [line.strip() for line in text.strip().splitlines()]
    return sn.Grid.from_codes(np.array([[table[ch] for ch in row] for row in rows]))


# ------------------------------------------------------------------ paths
def assert_valid_path(grid, plan, *, connectivity=8, corner_cutting=False, weights=None):
    """A plan's path is a real path on ``grid``, and its numbers are the sums of its steps.

    Checks: no path is an empty ``(0, 2)`` array with infinite length;
    otherwise it runs from ``plan.start`` to ``plan.goal`` over unblocked
    cells, each step to one of the ``connectivity`` neighbours, no diagonal
    past a blocked corner unless ``corner_cutting``, no cell twice, and
    ``length`` (and ``cost``: ten times the steps, times ``weights`` of the
    cells entered) equal to the sum of its steps.
    """
    p = plan.path
    if not plan.found:
        assert p.shape == (0, 2) and math.isinf(plan.length)
        return
    assert p.ndim == 2 and p.shape[1] == 2 and p.dtype.kind == "i"
    assert tuple(int(v) for v in p[0]) == tuple(plan.start)
    assert tuple(int(v) for v in p[-1]) == tuple(plan.goal)
    assert not grid.blocked[p[:, 0], p[:, 1]].any(), "a path cell is blocked"
    assert len({tuple(x) for x in p.tolist()}) == len(p), "a cell visited twice"
    d = np.diff(p, axis=0)
    if len(d):
        assert (np.abs(d).max(axis=1) == 1).all(), "a step longer than one cell"
    diag = np.abs(d).sum(axis=1) == 2
    if connectivity == 4:
        assert not diag.any(), "a diagonal step on a 4-connected grid"
    if not corner_cutting:
        for (r, c), (dr, dc) in zip(p[:-1][diag], d[diag], strict=True):
            assert not grid.blocked[r + dr, c] and not grid.blocked[r, c + dc], "corner cut"
    steps = np.where(diag, math.sqrt(2.0), 1.0)
    assert plan.length == pytest.approx(steps.sum(), abs=1e-9)
    w = 1.0 if weights is None else np.asarray(weights)[p[1:, 0], p[1:, 1]]
    assert plan.cost == pytest.approx(10 * float(np.sum(steps * w)), abs=1e-9)


@pytest.fixture(autouse=True)
def _close_pyplot_figures():
    """Close the pyplot figures a test made (plot functions called without ``ax`` make them)."""
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


#: Tests that take seconds each, marked ``slow`` here so that ``pytest -m "not slow"`` stays quick
#: (CI runs everything): the real-browser tests, every test of the ``written`` fixture (write_all of
#: every figure), and these by name.
_SLOW_FILES = {"test_browser.py"}
_SLOW_FIXTURES = {"written"}
_SLOW_TESTS = {"test_jps_is_optimal_on_every_row", "test_write_all_options", "test_serial_and_dask_give_the_same_rows",
               "test_dask_client_executor", "test_save_figure_is_byte_reproducible",
               "test_write_all_writes_where_it_is_told"}


def pytest_collection_modifyitems(config, items):
    """Mark the tests above ``slow``."""
    for item in items:
        name = getattr(item, "originalname", item.name)
        if (item.path.name in _SLOW_FILES or name in _SLOW_TESTS
                or _SLOW_FIXTURES & set(getattr(item, "fixturenames", ()))):
            item.add_marker(pytest.mark.slow)
