"""The README runs as written: its quick start and its command-line examples print what it shows."""

import os
import re
import shlex
import subprocess
import sys

import pytest

import safenav as sn
from conftest import MOVINGAI_MAPS, REPO, movingai_or_skip
from safenav.cli import main

README = (REPO / "README.md").read_text(encoding="utf-8")
ENVIRONMENT = (REPO / "environment.md").read_text(encoding="utf-8")


def section(text, title):
    """The body of the ``## title`` section of a Markdown text."""
    m = re.search(rf"^## {re.escape(title)}\n(.*?)(?=^## |\Z)", text, re.MULTILINE | re.DOTALL)
    assert m, f"no section '## {title}'"
    return m.group(1)


def blocks(text, language):
    """The fenced code blocks of ``language`` in ``text``, in order."""
    return re.findall(rf"^```{language}\n(.*?)^```$", text, re.MULTILINE | re.DOTALL)


@pytest.fixture
def checkout_copy(tmp_path):
    """A folder to run the README from: ``safenav/`` of the checkout, and ``../shared`` beside it."""
    work = tmp_path / "checkout"
    work.mkdir()
    # the README's commands name safenav/paper/data/paper_env.txt, as in the checkout
    (work / "safenav").symlink_to(REPO / "safenav", target_is_directory=True)
    shared = sn._shared.paths.shared_dir()
    if shared is not None:
        (tmp_path / "shared").symlink_to(shared, target_is_directory=True)
    return work


def test_the_quick_start_prints_what_the_readme_shows(checkout_copy):
    body = section(README, "Quick start")
    (code,) = blocks(body, "python")
    (expected,) = blocks(body, "text")
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, "-c", code], check=False, cwd=checkout_copy, capture_output=True,
                          text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout == expected
    assert done.stderr == "", "the quick start must not warn"
    assert sorted(p.name for p in checkout_copy.iterdir()) == ["safenav"], "the quick start writes no file"


def console_examples():
    """``(command, expected output)`` for every ``$ safenav ...`` line of the README."""
    out = []
    for block in blocks(README, "console"):
        for chunk in re.split(r"^(?=\$ )", block, flags=re.MULTILINE):
            if chunk.strip():
                command, _, expected = chunk.partition("\n")
                out.append((command[2:], expected))
    return out


EXAMPLES = console_examples()


def test_the_readme_has_command_line_examples():
    assert len(EXAMPLES) >= 3 and all(c.startswith("safenav ") for c, _ in EXAMPLES)


@pytest.mark.parametrize(("command", "expected"), EXAMPLES, ids=[c[:60] for c, _ in EXAMPLES])
def test_command_line_examples_print_what_the_readme_shows(capsys, monkeypatch, checkout_copy,
                                                           command, expected):
    if "movingai" in command:
        movingai_or_skip()
    monkeypatch.chdir(checkout_copy)
    code = main(shlex.split(command)[1:])
    out, err = capsys.readouterr()
    assert out + err == expected
    assert code == (2 if "error:" in expected else 0)


def test_the_readme_says_where_the_movingai_maps_come_from():
    body = " ".join(section(README, "Moving AI maps").split())
    assert "movingai.com/benchmarks" in body and "SAFENAV_SHARED_DIR" in body
    assert "Open Data Commons Attribution License" in body
    for name, rows in MOVINGAI_MAPS.items():
        assert f"`{name}`" in body and f"{rows:,}" in body, name


def test_python_versions_are_stated_alike_in_readme_and_environment():
    readme = re.search(r"Tested on CPython (\d+\.\d+) \((\d+\.\d+\.\d+)", section(README, "Python versions"))
    env = re.search(r"^\| Python \(tested\) \| (\d+\.\d+\.\d+) \|", ENVIRONMENT, re.MULTILINE)
    assert readme and env
    assert readme.group(2) == env.group(1) and env.group(1).startswith(readme.group(1) + ".")
    pyproject = (REPO / "pyproject.toml").read_text()
    low = re.search(r'requires-python = ">=(\d+)\.(\d+)"', pyproject)
    assert tuple(map(int, readme.group(1).split("."))) >= (int(low.group(1)), int(low.group(2)))


# --------------------------------------------------------- what help() names
def test_every_wing_the_package_docs_name_is_an_attribute():
    doc = sn.__doc__
    layout = doc[doc.index("below it"):doc.index("The names below are loaded")]
    first_column = [line.strip().split("  ")[0] for line in layout.splitlines()[3:] if line.strip()]
    named = set(re.findall(r"\b(_?[a-z][a-z_]+)\b", " ".join(first_column)))
    public = {n for n in named if not n.startswith("_")}
    assert {"maps", "planning", "safety", "paper", "study", "teaching", "interactive", "figures", "cli"} <= public
    for name in sorted(public):
        module = getattr(sn, name)
        assert module.__name__ == f"safenav.{name}"
        assert name in sn.__all__


def test_dir_lists_no_stray_helpers():
    names = dir(sn)
    assert "import_module" not in names and "importlib" not in names and "_importlib" not in names
    for name in names:
        value = getattr(sn, name)              # every listed name resolves, and is safenav's own
        if not name.startswith("_"):
            assert name in sn.__all__, name
            assert getattr(value, "__module__", getattr(value, "__name__", "safenav")).startswith("safenav"), name


def test_wings_are_attributes_in_a_fresh_interpreter():
    """Nothing imported them first: ``sn.planning.search`` works from ``import safenav`` alone."""
    code = ("import safenav as sn\n"
            "print(sn.planning.search.__name__, sn.paper.__name__, sn.cli.__name__, 'import_module' in dir(sn))\n")
    done = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["safenav.planning.search", "safenav.paper", "safenav.cli", "False"]
