"""The explorer in a real browser: JupyterLab and Voilà, headless Chromium driven by Playwright.

Each check starts its server on 127.0.0.1 (a free port, a random token, its own config, data,
runtime, settings and workspace directories), opens a fresh copy of
``notebooks/07_explorer.ipynb`` with its outputs cleared, runs it, and then, as a person would:

1. moves the inflation slider with the keyboard: the readout and the plot's pixels change;
2. clicks a free cell of the map: the readout says the start moved there;
3. slides on until the passage closes: the readout says there is no path;
4. switches the click mode to *wall* and clicks a free cell: the readout says a wall was drawn
   there and the plot's pixels change;
5. presses *step through this query*: the step-through's figure appears below the explorer.

At device-pixel ratios 1 and 2 (the click is mapped through the canvas's CSS box, never
through physical pixels).  Screenshots before and after go to ``test-output/browser/``
(git-ignored; ``$SAFENAV_TEST_OUTPUT`` overrides).  Every wait has a timeout and the servers
are killed in a ``finally``; without Chromium or Playwright the tests skip, saying why.
"""

import importlib.util
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest

from safenav.interactive.view import axes_rect

REPO = Path(__file__).resolve().parents[1]
NOTEBOOK = REPO / "notebooks" / "07_explorer.ipynb"
OUTPUT = Path(os.environ.get("SAFENAV_TEST_OUTPUT", REPO / "test-output")) / "browser"
CHROMIUM = os.environ.get("SAFENAV_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PAGE_TIMEOUT_MS = 120_000       # any single wait in a page (2 busy cores: generous, but finite)
SERVER_TIMEOUT_S = 120
CLICK_CELL = (30, 10)           # a free cell of the paper's environment, left of the dividing wall
WALL_CELL = (25, 10)            # another free cell, where the wall is drawn
MAP_SHAPE = (50, 50)

pytestmark = [pytest.mark.browser, pytest.mark.timeout(480)]


def _skip_reason():
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        return (f"Chromium not found at {CHROMIUM} (install Debian's chromium: apt-get install chromium; "
                "or set SAFENAV_CHROMIUM)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright (Python) is not installed: pip install -e .[test]"
    for mod in ("jupyterlab", "voila", "ipympl"):  # found, not imported: ipympl's import switches pyplot's backend
        if importlib.util.find_spec(mod) is None:
            return f"{mod} is not installed: pip install -e .[notebooks]"
    return None


_REASON = _skip_reason()
if _REASON:
    pytestmark.append(pytest.mark.skip(reason=_REASON))


# ---------------------------------------------------------------- servers
def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _fresh_notebook(directory, name):
    """A copy of the explorer notebook without outputs (a saved one shows stale stand-ins)."""
    nb = json.loads(NOTEBOOK.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [], None
    nb["metadata"].pop("widgets", None)
    path = directory / name
    path.write_text(json.dumps(nb), encoding="utf-8")
    return path


def _environment(root):
    """Per-run Jupyter directories and Lab settings (windowing off, autosave off, no news)."""
    dirs = {k: root / k for k in ("config", "data", "runtime", "settings", "workspaces", "ipython",
                                  "mpl", "tmp")}
    for d in dirs.values():
        d.mkdir()
    settings = {
        "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
        "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
        "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
            {"fetchNews": "false", "checkForUpdates": False},
    }
    for rel, value in settings.items():
        p = dirs["settings"] / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(value))
    env = dict(os.environ)
    env.update(JUPYTER_CONFIG_DIR=str(dirs["config"]), JUPYTER_DATA_DIR=str(dirs["data"]),
               JUPYTER_RUNTIME_DIR=str(dirs["runtime"]), JUPYTERLAB_SETTINGS_DIR=str(dirs["settings"]),
               JUPYTERLAB_WORKSPACES_DIR=str(dirs["workspaces"]), IPYTHONDIR=str(dirs["ipython"]),
               MPLCONFIGDIR=str(dirs["mpl"]), TMPDIR=str(dirs["tmp"]), PYTHONWARNINGS="ignore",
               JUPYTER_PLATFORM_DIRS="1")
    env.pop("MPLBACKEND", None)
    return env


class Server:
    """A Jupyter server process (its own session: killed with its kernels)."""

    def __init__(self, argv, env, cwd, port, token, log):
        self.port, self.token = port, token
        self.base = f"http://127.0.0.1:{port}"
        self.log = log
        self._out = open(log, "wb")
        self.proc = subprocess.Popen(argv, cwd=cwd, env=env, stdout=self._out, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, start_new_session=True)

    def wait_listening(self, probe):
        deadline = time.monotonic() + SERVER_TIMEOUT_S
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited with {self.proc.returncode}:\n{self.tail()}")
            try:
                if probe():
                    return
            except OSError:
                pass
            time.sleep(0.5)
        raise TimeoutError(f"server not ready after {SERVER_TIMEOUT_S} s:\n{self.tail()}")

    def tail(self):
        self._out.flush()
        return Path(self.log).read_text(errors="replace")[-3000:]

    def stop(self):
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=20)
        self._out.close()


def _tcp_open(port):
    with socket.create_connection(("127.0.0.1", port), timeout=2):
        return True


@pytest.fixture
def run_root():
    root = Path(tempfile.mkdtemp(prefix="safenav-browser-"))
    try:
        yield root
    finally:
        shutil.rmtree(root, ignore_errors=True)


def _start_lab(root):
    env = _environment(root)
    nbdir = root / "nb"
    nbdir.mkdir()
    port, token = _free_port(), secrets.token_hex(16)
    argv = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--allow-root", "--ip=127.0.0.1",
            f"--port={port}", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={nbdir}",
            "--ServerApp.port_retries=0", "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=None",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    server = Server(argv, env, nbdir, port, token, root / "lab.log")

    def probe():
        with urllib.request.urlopen(f"{server.base}/api/status?token={token}", timeout=5) as r:
            return r.status == 200

    return server, nbdir, probe


def _start_voila(root, notebook):
    env = _environment(root)
    port, token = _free_port(), secrets.token_hex(16)
    argv = [sys.executable, "-m", "voila", str(notebook), "--no-browser", f"--port={port}",
            "--Voila.ip=127.0.0.1", f"--token={token}", "--Voila.port_retries=0"]
    server = Server(argv, env, notebook.parent, port, token, root / "voila.log")
    return server, (lambda: _tcp_open(port))


# ---------------------------------------------------------------- the page
def _browser(playwright, root, dpr):
    return playwright.chromium.launch_persistent_context(
        str(root / "profile"), executable_path=CHROMIUM, headless=True, args=FLAGS,
        device_scale_factor=dpr, viewport={"width": 1500, "height": 1100})


def _readout(page):
    return page.locator(".safenav-readout").inner_text()


def _wait_readout(page, text):
    page.wait_for_function(
        "t => { const e = document.querySelector('.safenav-readout'); return e && e.innerText.includes(t); }",
        arg=text, timeout=PAGE_TIMEOUT_MS)
    return _readout(page)


_IMAGE_JS = """() => {
  const c = document.querySelector('.safenav-plot .jupyter-matplotlib-canvas-div canvas');
  return c && c.width > 0 ? c.toDataURL() : null;
}"""


def _image(page):
    return page.evaluate(_IMAGE_JS)


def _wait_image_change(page, before):
    page.wait_for_function(f"b => {{ const u = ({_IMAGE_JS})(); return u !== null && u !== b; }}",
                           arg=before, timeout=PAGE_TIMEOUT_MS)
    return _image(page)


def _wait_drawn(page):
    """Until the figure's canvas holds a drawing that has stopped changing."""
    blank = page.evaluate("""() => {
      const c = document.querySelector('.safenav-plot .jupyter-matplotlib-canvas-div canvas');
      const b = document.createElement('canvas'); b.width = c.width; b.height = c.height;
      return b.toDataURL(); }""")
    last = _wait_image_change(page, blank)
    deadline = time.monotonic() + PAGE_TIMEOUT_MS / 1000
    while time.monotonic() < deadline:
        page.wait_for_timeout(700)
        now = _image(page)
        if now == last:
            return now
        last = now
    raise TimeoutError("the figure kept changing")


def _press_slider(page, key="ArrowRight"):
    handle = page.locator(".safenav-inflation .noUi-handle")
    handle.focus()
    handle.press(key)


def _slider_value(page):
    return int(float(page.locator(".safenav-inflation .noUi-handle").get_attribute("aria-valuenow")))


def _click_cell(page, cell):
    """Click the centre of ``cell`` on the figure (the top canvas receives the mouse)."""
    box = page.locator(".safenav-plot .jupyter-matplotlib-canvas-div canvas").last.bounding_box()
    x0, y0, w, h = axes_rect(MAP_SHAPE)
    rows, cols = MAP_SHAPE
    fx = x0 + (cell[1] + 0.5) / cols * w
    fy = 1.0 - (y0 + (1.0 - (cell[0] + 0.5) / rows) * h)      # from the top of the canvas
    page.mouse.click(box["x"] + fx * box["width"], box["y"] + fy * box["height"])


def _shot(page, name):
    OUTPUT.mkdir(parents=True, exist_ok=True)
    page.locator(".safenav-explorer").screenshot(path=str(OUTPUT / f"{name}.png"), timeout=PAGE_TIMEOUT_MS)


def _accept_kernel_dialog(page, wait_ms=8000):
    """Lab may ask which kernel to start ("Select Kernel"): take the preselected one."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    button = page.locator(".jp-Dialog .jp-mod-accept")
    try:
        button.wait_for(state="visible", timeout=wait_ms)
    except PlaywrightTimeout:  # no dialog came up
        return
    button.click()
    page.wait_for_selector(".jp-Dialog", state="detached", timeout=PAGE_TIMEOUT_MS)


def _on_failure(page, server, tag):
    """Keep what explains a failure: a screenshot of the page and the server's log."""
    OUTPUT.mkdir(parents=True, exist_ok=True)
    from playwright.sync_api import Error as PlaywrightError

    try:
        page.screenshot(path=str(OUTPUT / f"{tag}-FAILED.png"), timeout=30_000)
    except PlaywrightError as exc:  # the page may be gone; the log still helps
        (OUTPUT / f"{tag}-FAILED-screenshot.txt").write_text(str(exc))
    (OUTPUT / f"{tag}-FAILED-server.log").write_text(server.tail())


def _exercise(page, tag):
    """The three checks on a page whose explorer is showing the paper's environment."""
    text0 = _wait_readout(page, "path found")
    assert "k=1" in text0 and "through gap A" in text0, text0
    image0 = _wait_drawn(page)
    _shot(page, f"{tag}-1-before")
    # (1) the slider, by keyboard: one more ring moves the path to gap B
    assert _slider_value(page) == 1
    _press_slider(page)
    text1 = _wait_readout(page, "k=2")
    assert "through gap B" in text1 and text1 != text0, text1
    image1 = _wait_image_change(page, image0)
    assert image1 != image0
    _shot(page, f"{tag}-2-slider-k2")
    # (2) a click on a free cell moves the start there
    _click_cell(page, CLICK_CELL)
    text2 = _wait_readout(page, f"start {CLICK_CELL}")
    assert f"start placed at {CLICK_CELL}" in text2, text2
    _wait_image_change(page, image1)
    _shot(page, f"{tag}-3-clicked-start")
    # (3) slide on until the passage closes
    for _ in range(4):
        if "no path" in _readout(page):
            break
        k = _slider_value(page)
        _press_slider(page)
        _wait_readout(page, f"k={k + 1}")
    text3 = _readout(page)
    assert "no path (no_path)" in text3 and _slider_value(page) == 4, text3
    assert f"start {CLICK_CELL}" in text3
    page.wait_for_timeout(1500)
    _shot(page, f"{tag}-4-closed")
    # (4) map editing: in wall mode a click draws a wall cell
    image3 = _image(page)
    page.locator(".safenav-click button", has_text="wall").click()
    _click_cell(page, WALL_CELL)
    text4 = _wait_readout(page, f"wall drawn at {WALL_CELL}")
    assert f"start {CLICK_CELL}" in text4, text4
    _wait_image_change(page, image3)
    _shot(page, f"{tag}-5-wall")
    # (5) the step-through of this query opens below the explorer
    page.locator(".safenav-step").click()
    _wait_readout(page, "step-through: A*")
    page.wait_for_selector(".safenav-stepview img", timeout=PAGE_TIMEOUT_MS)
    _shot(page, f"{tag}-6-step-through")


# ---------------------------------------------------------------- the tests
@pytest.mark.parametrize("dpr", [1, 2])
def test_explorer_in_jupyterlab(run_root, dpr):
    from playwright.sync_api import sync_playwright

    server, nbdir, probe = _start_lab(run_root)
    name = f"07_explorer_dpr{dpr}.ipynb"
    _fresh_notebook(nbdir, name)
    try:
        server.wait_listening(probe)
        with sync_playwright() as pw:
            ctx = _browser(pw, run_root, dpr)
            page = ctx.new_page()
            try:
                page.set_default_timeout(PAGE_TIMEOUT_MS)
                page.goto(f"{server.base}/lab/tree/{name}?token={server.token}&reset",
                          timeout=PAGE_TIMEOUT_MS)
                page.wait_for_selector('.jp-Notebook-ExecutionIndicator[data-status="idle"]',
                                       timeout=PAGE_TIMEOUT_MS)
                page.wait_for_function("() => window.jupyterapp && window.jupyterapp.commands"
                                       ".hasCommand('runmenu:run-all')", timeout=PAGE_TIMEOUT_MS)
                _accept_kernel_dialog(page)
                # not awaited: page.evaluate has no timeout of its own
                page.evaluate("() => { window.jupyterapp.commands.execute('runmenu:run-all'); }")
                _accept_kernel_dialog(page)
                page.wait_for_selector(".safenav-plot .jupyter-matplotlib-canvas-div canvas",
                                       timeout=PAGE_TIMEOUT_MS)
                assert page.locator(".safenav-plot").count() == 1
                assert page.get_by_text("VBox(children=").count() == 0   # the widget manager is there
                _exercise(page, f"lab-dpr{dpr}")
            except BaseException:
                _on_failure(page, server, f"lab-dpr{dpr}")
                raise
            finally:
                ctx.close()
    finally:
        server.stop()


@pytest.mark.parametrize("dpr", [1, 2])
def test_explorer_in_voila(run_root, dpr):
    from playwright.sync_api import sync_playwright

    nbdir = run_root / "nb"
    nbdir.mkdir()
    notebook = _fresh_notebook(nbdir, "07_explorer.ipynb")
    server, probe = _start_voila(run_root, notebook)
    try:
        server.wait_listening(probe)
        with sync_playwright() as pw:
            ctx = _browser(pw, run_root, dpr)
            page = ctx.new_page()
            try:
                page.set_default_timeout(PAGE_TIMEOUT_MS)
                page.goto(f"{server.base}/?token={server.token}", timeout=PAGE_TIMEOUT_MS)
                page.wait_for_selector("#rendered_cells", timeout=PAGE_TIMEOUT_MS, state="attached")
                page.wait_for_selector("#loading", state="detached", timeout=PAGE_TIMEOUT_MS)
                page.wait_for_selector(".safenav-plot .jupyter-matplotlib-canvas-div canvas",
                                       timeout=PAGE_TIMEOUT_MS)
                _exercise(page, f"voila-dpr{dpr}")
            except BaseException:
                _on_failure(page, server, f"voila-dpr{dpr}")
                raise
            finally:
                ctx.close()
    finally:
        server.stop()
