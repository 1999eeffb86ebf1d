"""Start-up: what a new Python process pays for ``import safenav`` and a first query.

Each benchmark runs a short program in a fresh interpreter
(``subprocess.run([sys.executable, "-c", code])``) and reports the wall
time from before the run to after it, interpreter start-up included
(``python`` alone is the baseline to subtract).  ``setup`` runs the same
program once first, so numba's on-disk cache of the compiled kernels is
warm and the files are in the OS cache: the numbers are a user's second
session, not the first compilation.

The child runs in the directory the benchmarked ``safenav`` package sits
in, so that it imports the same copy as this process (the installed one
under asv, a checkout under pytest).
"""

import importlib.resources
import importlib.util
import subprocess
import sys
import time
from pathlib import Path

#: The directory holding the ``safenav`` package this process imports (the child's working
#: directory, first on its ``sys.path``).
_ROOT = str(Path(importlib.util.find_spec("safenav").origin).parents[1])

#: The paper's map, shipped as package data.
_PAPER = str(importlib.resources.files("safenav.paper") / "data" / "paper_env.txt")

#: A 512 x 512 noise map (as in ``_grids``), corner to corner: shortest_path runs JPS, compiled.
_JPS = ("import numpy as np; import safenav as sn; "
        "occ = np.random.default_rng(0).random((512, 512)) < 0.2; occ[0, 0] = occ[-1, -1] = False; "
        "sn.shortest_path(sn.Grid(occ), (0, 0), (511, 511))")

#: The programs timed, by name.
PROGRAMS = {
    "python": "pass",
    "import": "import safenav",
    "paper_astar": f"import safenav as sn; g = sn.load_map({_PAPER!r}); sn.astar(g)",
    "paper_shortest_path": f"import safenav as sn; g = sn.load_map({_PAPER!r}); sn.shortest_path(g)",
    "jps_512": _JPS,
}

#: Modules that ``import safenav`` and ``load_map`` should leave unimported.
HEAVY = ("numba", "scipy")


def run(code):
    """Run ``code`` in a fresh interpreter; its standard output (raises if it fails)."""
    done = subprocess.run([sys.executable, "-c", code], cwd=_ROOT, capture_output=True, text=True,
                          check=True)
    return done.stdout


class StartUp:
    """Seconds from launching the interpreter to the end of each program of :data:`PROGRAMS`.

    ``python`` is the bare interpreter; ``import`` is ``import safenav``
    (lazy: it should stay close to the bare interpreter); ``paper_astar``
    and ``paper_shortest_path`` load the paper's 50 x 50 map and plan its
    query (a small grid: the pure-Python twin of the kernel answers before
    numba is loaded); ``jps_512`` plans on a 512 x 512 map, which imports
    numba and loads the compiled JPS kernel from its cache.
    """

    params = tuple(PROGRAMS)
    param_names = ("program",)
    unit = "seconds"
    timeout = 180  # setup may compile the kernels when numba's cache is cold

    def setup(self, program):
        run(PROGRAMS[program])

    def track_seconds(self, program):
        t0 = time.perf_counter()
        run(PROGRAMS[program])
        return time.perf_counter() - t0


class ImportWeight:
    """How many of numba and scipy ``import safenav`` and ``load_map`` import: should be 0.

    Loading a map needs neither, so a script that only reads, converts or
    draws maps does not pay for them; a change that imports one at module
    level shows here as a step from 0.
    """

    unit = "modules"
    timeout = 60

    def track_heavy_modules(self):
        code = (f"import sys; import safenav as sn; sn.load_map({_PAPER!r}); "
                f"print(sum(m in sys.modules for m in {HEAVY!r}))")
        return int(run(code))
