"""Re-run everything: the study, the numbered notebooks, every figure and every table.

This is the one command that rewrites the source checkout (and it says so):
the study's tables in ``safenav/study/data/``, the notebooks in place, the
figures in ``figures/`` and the paper's tables in ``data/``.  It refuses to
run outside a checkout.

:func:`reproduce` first recomputes the study's tables (with
``safenav.study.reproduce_tables`` where the installed safenav has it), then
executes each numbered notebook of ``notebooks/`` (``00_*.ipynb``,
``01_*.ipynb``, ...; any number of them) and then the labs' instructor
notebooks (``notebooks/labs/NN_*.ipynb``, :func:`notebooks_to_run`) in
place with nbclient and the ``python3`` kernel, in the notebooks' folder,
then writes every figure and table with :func:`safenav.figures.write_all`.
Figures are byte-reproducible; notebooks are re-executed so that their
outputs match the committed ones under ``pytest --nbval``.

Kernels are started over IPC (Unix domain sockets in Jupyter's runtime
folder), not TCP, so no other user of the machine can connect to them and
ipykernel does not warn about unencrypted TCP.

To keep re-executed notebooks free of run-specific noise, no timing metadata
is recorded, widget state is not stored, and the ``widget-view`` part of a
widget's output (a random model id) is dropped: a saved widget shows as its
text description until the cell is run again.

Library code reports progress through an optional callback, never by
printing; ``python -m safenav reproduce`` prints it.
"""

import os
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "NOTEBOOK_PATTERN",
    "NotebookFailed",
    "NotebookRun",
    "code_cells",
    "execute_notebook",
    "notebooks_to_run",
    "numbered_notebooks",
    "reproduce",
    "study_tables",
]

#: File names of the notebooks that are executed: two digits, underscore, name.
NOTEBOOK_PATTERN = re.compile(r"^\d{2}_.+\.ipynb$")
_WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


class NotebookFailed(RuntimeError):
    """A notebook raised while being executed; it was not written.

    Attributes
    ----------
    path : pathlib.Path
    ename, evalue : str
        The exception the failing cell raised (``"TypeError"``, its message).
    """

    def __init__(self, path, ename, evalue):
        self.path, self.ename, self.evalue = Path(path), ename, evalue
        super().__init__(f"{self.path.name}: a cell raised {ename}: {evalue} "
                         "(the notebook was left as it was)")


@dataclass(frozen=True)
class NotebookRun:
    """One executed notebook: its path, its number of code cells and its outputs."""

    path: Path
    cells: int
    outputs: int


def numbered_notebooks(directory=None):
    """The numbered notebooks of ``directory`` (default ``notebooks/``), sorted by name.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     for n in ("01_b.ipynb", "00_a.ipynb", "scratch.ipynb", "7_x.ipynb"):
    ...         _ = (pathlib.Path(d) / n).write_text("{}")
    ...     [p.name for p in numbered_notebooks(d)]
    ['00_a.ipynb', '01_b.ipynb']
    """
    if directory is None:
        from ._shared.paths import notebooks_dir

        directory = notebooks_dir()
    directory = Path(directory)
    return sorted(p for p in directory.iterdir() if p.is_file() and NOTEBOOK_PATTERN.match(p.name))


def notebooks_to_run(directory=None):
    """What the main job executes: the numbered notebooks, then the labs' instructor versions.

    The labs (``notebooks/labs/NN_*.ipynb``, nbgrader instructor notebooks with
    their solutions) are checked by strict nbval like the others, so the main
    job refreshes their outputs too.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     (pathlib.Path(d) / "labs").mkdir()
    ...     for n in ("01_b.ipynb", "labs/01_lab.ipynb", "00_a.ipynb"):
    ...         _ = (pathlib.Path(d) / n).write_text("{}")
    ...     [p.relative_to(d).as_posix() for p in notebooks_to_run(d)]
    ['00_a.ipynb', '01_b.ipynb', 'labs/01_lab.ipynb']
    """
    if directory is None:
        from ._shared.paths import notebooks_dir

        directory = notebooks_dir()
    labs = Path(directory) / "labs"
    return numbered_notebooks(directory) + (numbered_notebooks(labs) if labs.is_dir() else [])


def _drop_widget_views(nb):
    for cell in nb.cells:
        for out in cell.get("outputs", ()):
            data = out.get("data")
            if data and _WIDGET_VIEW in data:
                del data[_WIDGET_VIEW]
    nb.metadata.pop("widgets", None)


def _kernel_config(folder):
    """Kernel-manager settings: IPC sockets under ``folder`` (an absolute path).

    The socket path must be absolute: the kernel runs in the notebook's
    folder, the client in the caller's.  Windows has no IPC transport and
    keeps TCP.
    """
    from traitlets.config import Config

    if os.name != "posix":
        return Config()
    return Config({"KernelManager": {"transport": "ipc", "ip": str(Path(folder).resolve() / "kernel")}})


def execute_notebook(path, *, timeout=600, kernel_name="python3", write=True, on_cell=None):
    """Execute one notebook in its own folder and (by default) save it in place.

    Parameters
    ----------
    path : path
    timeout : float
        Seconds allowed per cell.
    kernel_name : str
    write : bool
        Save the executed notebook over ``path``.  A notebook whose
        execution fails is never written.
    on_cell : callable, optional
        Called as ``on_cell(0, count)`` before the first cell and
        ``on_cell(index, count)`` after each code cell has run (``index`` from
        1 to ``count``, the notebook's number of code cells).

    Returns
    -------
    NotebookRun

    Raises
    ------
    NotebookFailed
        When a cell raises (the notebook is not written).
    """
    import tempfile

    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    count = sum(c.cell_type == "code" for c in nb.cells)
    done = [0]

    def executed(**_):
        done[0] += 1
        if on_cell is not None:
            on_cell(done[0], count)

    if on_cell is not None:
        on_cell(0, count)
    with tempfile.TemporaryDirectory(prefix="safenav-kernel-") as sockets:
        client = NotebookClient(nb, timeout=timeout, kernel_name=kernel_name, record_timing=False,
                                store_widget_state=False, config=_kernel_config(sockets),
                                on_cell_executed=executed,
                                resources={"metadata": {"path": str(path.parent)}})
        try:
            client.execute()
        except CellExecutionError as exc:
            raise NotebookFailed(path, exc.ename, exc.evalue) from exc
    _drop_widget_views(nb)
    if write:
        nbformat.write(nb, path)
    code = [c for c in nb.cells if c.cell_type == "code"]
    return NotebookRun(path, len(code), sum(len(c.outputs) for c in code))


def code_cells(path):
    """The number of code cells of the notebook at ``path``."""
    import nbformat

    return sum(c.cell_type == "code" for c in nbformat.read(path, as_version=4).cells)


def _ignore(message):
    """The default ``progress``: report nothing."""


def study_tables(*, bars=False):
    """Recompute the study's tables with ``safenav.study.reproduce_tables``, if it exists.

    ``bars`` is passed on as its ``progress`` (show progress bars).  Returns
    what that function returns (the files written), or ``None`` when the
    installed :mod:`safenav.study` has no ``reproduce_tables``.
    """
    from .study import run as study

    recompute = getattr(study, "reproduce_tables", None)
    if recompute is None:
        return None
    from ._shared.paths import project_dir
    from ._shared.resources import data_folder

    project_dir()                       # only in a source checkout
    return recompute(progress=bool(bars), directory=data_folder("safenav.study"))


def reproduce(*, notebooks=True, figures=True, study=True, timeout=600, directory=None,
              progress=None, bars=False):
    """Recompute the study, execute every numbered notebook, then write every figure and table.

    Parameters
    ----------
    notebooks, figures, study : bool
        Which parts to run (``study``: the study's tables, before the
        notebooks that read them).
    timeout : float
        Seconds allowed per notebook cell.
    directory : path, optional
        Folder of the notebooks (default ``notebooks/``).
    progress : callable, optional
        Called as ``progress(message)`` before and after each part.
    bars : bool
        Show a progress bar per notebook (tqdm, on stderr), advancing by
        code cell.

    Returns
    -------
    dict
        ``{"study": files or None, "notebooks": [NotebookRun, ...],
        "files": [Path, ...]}``.
    """
    from ._shared.paths import project_dir

    say = progress or _ignore
    root = project_dir()             # a SafenavError outside a source checkout, before any work
    say(f"reproducing in the checkout {root}: this rewrites its notebooks, figures/, data/ and "
        "safenav/study/data/")
    result = {"study": None, "notebooks": [], "files": []}
    if study:
        say("recomputing the study's tables (safenav/study/data/)")
        result["study"] = study_tables(bars=bars)
        if result["study"] is None:
            say("  (this safenav.study has no reproduce_tables: the notebooks compute the study)")
    if notebooks:
        from tqdm import tqdm

        for nb in notebooks_to_run(directory):
            if bars:
                with tqdm(desc=nb.name, unit="cell", total=code_cells(nb), dynamic_ncols=True) as bar:
                    def advance(index, count, bar=bar):
                        bar.total = count
                        bar.update(index - bar.n)

                    run = execute_notebook(nb, timeout=timeout, on_cell=advance)
            else:
                say(f"executing {nb.name}")
                run = execute_notebook(nb, timeout=timeout)
            result["notebooks"].append(run)
            say(f"  {nb.name}: {run.cells} code cells, {run.outputs} outputs")
    if figures:
        from ._shared.paths import data_dir, figures_dir
        from .figures import write_all

        say(f"writing figures into {figures_dir()} and tables into {data_dir()} (the checkout)")
        result["files"] = write_all(figures_dir(), tables=data_dir())
        say(f"  {len(result['files'])} files written")
    return result
