"""Print a constraints file pinning every requirement of safenav (and the given extras) to its floor.

``python tools/lowest_constraints.py notebooks > lowest.txt`` turns ``numpy>=2.1`` into
``numpy==2.1`` and so on, for the CI job that installs the wheel with the lowest versions its
ranges allow (``pip install -c lowest.txt safenav-*.whl``); what those packages need is resolved
as usual.  A requirement without a floor is left out (any version is allowed).
"""

import re
import sys
import tomllib
from pathlib import Path

PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"


def floors(extras=()):
    """``{name: floor}`` of safenav's requirements and those of ``extras`` (names lower-cased)."""
    project = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["project"]
    reqs = list(project["dependencies"])
    for extra in extras:
        reqs += [r for r in project["optional-dependencies"][extra] if not r.startswith("safenav[")]
    out = {}
    for req in reqs:
        m = re.match(r"^\s*([A-Za-z0-9_.\-]+)(\[[^\]]*\])?\s*(.*)$", req)
        name, spec = m.group(1).lower(), m.group(3)
        low = re.search(r">=\s*([0-9][^,;\s]*)", spec)
        if low:
            out[name] = low.group(1)
    return out


if __name__ == "__main__":
    for name, version in sorted(floors(sys.argv[1:]).items()):
        print(f"{name}=={version}")
