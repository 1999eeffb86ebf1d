"""Fixtures for every test the run collects: the doctests under ``safenav/`` and ``tests/``."""

import matplotlib
import pytest

#: The backend the run was started with (MPLBACKEND=Agg in tools/test.sh and CI).
_BACKEND = matplotlib.get_backend()


@pytest.fixture(autouse=True)
def _keep_the_runs_pyplot_backend():
    """A first ``import ipympl`` anywhere (a module's importorskip, a widget doctest) switches
    pyplot's backend to ipympl's; every test and doctest draws under the run's own backend.
    """
    if matplotlib.get_backend() != _BACKEND:
        matplotlib.use(_BACKEND)
