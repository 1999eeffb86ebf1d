"""Re-run everything: the numbered notebooks, every figure and every table.

:func:`reproduce` executes each numbered notebook of ``notebooks/``
(``00_*.ipynb``, ``01_*.ipynb``, ...; any number of them) in place with
nbclient and the ``python3`` kernel, in the notebooks' folder, then writes
every figure and table with :func:`safenav.figures.write_all`.  Figures are
byte-reproducible; notebooks are re-executed so that their outputs match the
committed ones under ``pytest --nbval``.

To keep re-executed notebooks free of run-specific noise, no timing metadata
is recorded, widget state is not stored, and the ``widget-view`` part of a
widget's output (a random model id) is dropped: a saved widget shows as its
text description until the cell is run again.

Library code reports progress through an optional callback, never by
printing; ``python -m safenav reproduce`` prints it.
"""

import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["NOTEBOOK_PATTERN", "numbered_notebooks", "execute_notebook", "reproduce",
           "NotebookRun", "NotebookFailed"]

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
        from .paths import notebooks_dir

        directory = notebooks_dir()
    directory = Path(directory)
    return sorted(p for p in directory.iterdir() if p.is_file() and NOTEBOOK_PATTERN.match(p.name))


def _drop_widget_views(nb):
    for cell in nb.cells:
        for out in cell.get("outputs", ()):
            data = out.get("data")
            if data and _WIDGET_VIEW in data:
                del data[_WIDGET_VIEW]
    nb.metadata.pop("widgets", None)


def execute_notebook(path, *, timeout=600, kernel_name="python3", write=True):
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

    Returns
    -------
    NotebookRun

    Raises
    ------
    NotebookFailed
        When a cell raises (the notebook is not written).
    """
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=timeout, kernel_name=kernel_name, record_timing=False,
                            store_widget_state=False,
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


def reproduce(*, notebooks=True, figures=True, timeout=600, directory=None, progress=None):
    """Execute every numbered notebook, then write every figure and table.

    Parameters
    ----------
    notebooks, figures : bool
        Which parts to run.
    timeout : float
        Seconds allowed per notebook cell.
    directory : path, optional
        Folder of the notebooks (default ``notebooks/``).
    progress : callable, optional
        Called as ``progress(message)`` before and after each part.

    Returns
    -------
    dict
        ``{"notebooks": [NotebookRun, ...], "files": [Path, ...]}``.
    """
    say = progress or (lambda message: None)
    result = {"notebooks": [], "files": []}
    if notebooks:
        for nb in numbered_notebooks(directory):
            say(f"executing {nb.name}")
            run = execute_notebook(nb, timeout=timeout)
            result["notebooks"].append(run)
            say(f"  {nb.name}: {run.cells} code cells, {run.outputs} outputs")
    if figures:
        from .figures import write_all

        say("writing figures and tables")
        result["files"] = write_all()
        say(f"  {len(result['files'])} files written")
    return result
