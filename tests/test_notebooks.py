"""The committed notebooks: executed, in order, without errors, on the python3 kernel.

Their outputs are checked against a fresh run by nbval::

    pytest --nbval notebooks/ --nbval-sanitize-with notebooks/nbval_sanitize.cfg
"""

import configparser
import json
import re

import pytest

from safenav.paths import notebooks_dir
from safenav.reproduce import numbered_notebooks

NOTEBOOKS = numbered_notebooks()
IDS = [p.name for p in NOTEBOOKS]
MINE = [p for p in NOTEBOOKS if p.name[:2] in {"00", "01", "02", "03", "04", "05"}]


def _load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def _code(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def test_the_six_paper_notebooks_exist():
    assert [p.name[:3] for p in MINE] == ["00_", "01_", "02_", "03_", "04_", "05_"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_kernelspec_is_python3(path):
    nb = _load(path)
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert nb["nbformat"] == 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_executed_in_order_without_errors(path):
    cells = _code(_load(path))
    assert cells, "no code cells"
    counts = [c["execution_count"] for c in cells]
    missing = [i for i, n in enumerate(counts) if n is None]
    assert not missing, f"unexecuted code cells: {missing}"
    assert counts == list(range(1, len(cells) + 1)), f"not executed top to bottom: {counts}"
    for i, c in enumerate(cells):
        for out in c["outputs"]:
            assert out["output_type"] != "error", f"cell {i} raised {out.get('ename')}"
            if out["output_type"] == "stream":
                assert out["name"] == "stdout", f"cell {i} wrote to stderr: {out['text'][:200]}"


@pytest.mark.parametrize("path", MINE, ids=[p.name for p in MINE])
def test_paper_notebook_conventions(path):
    nb = _load(path)
    cells = _code(nb)
    setup = "".join(cells[0]["source"])
    assert "import safenav" in setup and "SEED" in setup and "rng" in setup
    assert "STYLE" in setup
    later = ["".join(c["source"]) for c in cells[1:]]
    assert not any(re.search(r"^\s*(import|from \S+ import)\s", s, re.M) for s in later), \
        "imports belong in the setup cell"
    text = json.dumps(nb)
    assert not re.search(r"\b\d+(\.\d+)?\s*(ms|seconds)\b|Wall time|CPU times", text), "timings"
    for c, source in zip(cells[1:], later):
        if "inflation_explorer" in source:
            assert source.startswith("# NBVAL_IGNORE_OUTPUT")
    assert len(path.read_bytes()) < 400_000, "outputs too large"
    images = [o for c in cells for o in c["outputs"] if "image/png" in o.get("data", {})]
    for o in images:                                   # stable text stand-ins for figures
        plain = "".join(o["data"]["text/plain"])
        assert re.fullmatch(r"<Figure size \d+x\d+ with \d Axes>", plain)


def test_sanitize_file_documents_every_regex():
    path = notebooks_dir() / "nbval_sanitize.cfg"
    text = path.read_text()
    parser = configparser.ConfigParser()
    parser.read_string(text)
    names = [n.name for n in NOTEBOOKS]
    for section in parser.sections():
        assert parser.has_option(section, "regex") and parser.has_option(section, "replace")
        block = text.split(f"[{section}]")[0].rstrip().splitlines()
        comment = block[-1] if block else ""
        assert comment.startswith("#") and any(n.split(".")[0] in comment for n in names), \
            f"[{section}] needs a comment naming the notebook that needs it"
