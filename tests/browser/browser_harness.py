"""A real Jupyter server and headless Chromium, driven from pytest.

The pieces, used by ``conftest.py`` (see its fixtures) and directly by tests:

* :class:`JupyterServer`: one ``jupyter lab`` process on a free localhost port,
  with a token, isolated config/data/runtime/settings directories, announcements
  and update checks off, ``window.jupyterapp`` exposed in both front ends
  (JupyterLab at ``/lab``, Notebook 7 at ``/notebooks``: the notebook server
  extension is loaded by the same process).
* :func:`run_notebook`: opens a notebook in a fresh browser context, runs all its
  cells through the front end's own ``notebook:run-all-cells`` command, waits for
  every cell to finish and every widget view to render, and returns a
  :class:`NotebookRun` with the cell errors, console messages and the 3-D views.
* :func:`make_notebook`: writes a notebook from a list of cell sources.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
BUILD_DIR = REPO_ROOT / "build" / "browser"

# Console messages whose source is pythreejs / three.js itself; they are listed
# in the report, never treated as failures of our code.
PYTHREEJS_MARKERS = ("jupyter-threejs", "pythreejs", "THREE.", "three.module", "three.js")

# Console errors of the Jupyter front ends themselves, seen on every page load
# with nothing of ours involved (Notebook 7.6.6: its shortcut settings handler
# reads the schema of a plugin it has not loaded; its file browser restore
# calls a command the single-document page does not register). Listed in the
# report, not failures.
JUPYTER_NOISE = (
    r"Cannot read properties of undefined \(reading 'schema'\)",
    r"Failed to restore the file browser",
    r"Unsatisfied version .* of shared singleton module",
    # JupyterLab's debugger asks the kernel for its state on opening; a test that shuts the
    # kernel down before it answers (the reopened-without-kernel tests) cancels that request
    r"Could not restore the debugger state: Canceled future for debug_request",
)
# anywidget (0.9-0.11) gives each model a fixed two seconds, from its creation in the
# page, to load its module and run initialize(). A page busy for longer (a notebook's
# first pythreejs views under SwiftShader on a loaded 2-core machine: the label module
# ran 0.3-0.5 s after the timer started with two busy processes beside it, more in a
# full CI run) misses the window: anywidget logs this error, then draws the widget
# anyway, and igltut-late-init.js keeps the model hearing the kernel. Listed in the
# report, not a failure: the tests check that the widgets work (labels placed, frames
# switched), and test_browser_late_init.py makes every model miss the window on purpose.
ANYWIDGET_LATE = r"^(Error: )?\[anywidget\] Failed to initialize model\.$"
# (message, url) pairs: Notebook 7.6.6 references MathJax fonts it does not ship
# (the server answers 403 "not in root static directory").
JUPYTER_NOISE_URLS = (
    (r"status of 403", r"/static/notebook/[0-9a-f]+\.woff2?$"),
)


#: seconds the set of views must stay unchanged before a run counts as displayed
SETTLE_VIEWS = 1.5


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _write_json(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2))


# --------------------------------------------------------------------------- server


class ServerAPI:
    """The HTTP side of a Jupyter server running on 127.0.0.1: its ``port`` and
    ``token``, URLs with the token, the REST API. :class:`JupyterServer` is one the
    harness starts; test_browser_newcomer.py wraps one that ``make lab`` started."""

    def __init__(self, port: int | None = None, token: str = ""):
        self.port, self.token = port, token

    # -- HTTP --------------------------------------------------------------------
    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def url(self, path: str, **query) -> str:
        query = {"token": self.token, **query}
        q = "&".join(f"{k}={v}" if v is not None else k for k, v in query.items())
        return f"{self.base_url}{path}?{q}"

    def api(self, method: str, path: str, body=None):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(
            f"{self.base_url}{path}", data=data, method=method,
            headers={"Authorization": f"token {self.token}", "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(req, timeout=10) as r:
            text = r.read().decode() or "null"
        return json.loads(text)

    def shutdown_session(self, rel_path: str) -> None:
        """Shut down the kernel of the notebook at ``rel_path`` (if any)."""
        try:
            for s in self.api("GET", "/api/sessions"):
                if s.get("path") == rel_path:
                    self.api("DELETE", f"/api/sessions/{s['id']}")
        except Exception:
            pass

    def shutdown_kernels(self) -> None:
        """Delete every session and kernel, so the next notebook starts clean."""
        try:
            for s in self.api("GET", "/api/sessions"):
                self.api("DELETE", f"/api/sessions/{s['id']}")
            for k in self.api("GET", "/api/kernels"):
                self.api("DELETE", f"/api/kernels/{k['id']}")
        except Exception:
            pass

    def wait_no_kernels(self, timeout: float = 30.0) -> None:
        """Wait until the server lists no kernel (after ``shutdown_kernels``)."""
        deadline = time.monotonic() + timeout
        while kernels := self.api("GET", "/api/kernels"):
            assert time.monotonic() < deadline, f"{len(kernels)} kernels still running after {timeout:g} s"
            time.sleep(0.1)


class JupyterServer(ServerAPI):
    """One ``jupyter lab`` process serving JupyterLab and Notebook 7.

    ``home`` is a temporary directory that receives the isolated Jupyter
    directories and ``root`` (the server's root dir, where notebooks go).
    """

    def __init__(self, home: Path):
        self.home = Path(home)
        self.root = self.home / "root"
        super().__init__(port=None, token=secrets.token_hex(16))
        self.proc = None
        self.log_path = self.home / "server.log"
        self.env = self._make_env()

    # -- set-up ------------------------------------------------------------------
    def _make_env(self) -> dict:
        h = self.home
        dirs = {
            "JUPYTER_CONFIG_DIR": h / "config",
            "JUPYTER_DATA_DIR": h / "data",
            "JUPYTER_RUNTIME_DIR": h / "runtime",
            "JUPYTERLAB_SETTINGS_DIR": h / "lab-settings",
            "JUPYTERLAB_WORKSPACES_DIR": h / "lab-workspaces",
            "IPYTHONDIR": h / "ipython",
            "MPLCONFIGDIR": h / "mpl",
        }
        for d in dirs.values():
            d.mkdir(parents=True, exist_ok=True)
        self.root.mkdir(parents=True, exist_ok=True)
        env = dict(os.environ)
        env.update({k: str(v) for k, v in dirs.items()})
        # The venv's own share/jupyter (labextensions jupyter-threejs and the
        # widget manager) stays on the data path: sys.prefix is always searched.
        env.pop("JUPYTER_PATH", None)
        env.pop("JUPYTER_CONFIG_PATH", None)
        env["JUPYTER_PLATFORM_DIRS"] = "1"
        # The kernel imports igltut from this working tree.
        env["PYTHONPATH"] = os.pathsep.join(
            [str(REPO_ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
        )
        env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
        self._write_config(dirs)
        return env

    def _write_config(self, dirs) -> None:
        no_news = {
            "LabApp": {
                "expose_app_in_browser": True,
                "news_url": None,
                "check_for_updates_class": "jupyterlab.handlers.announcements.NeverCheckForUpdate",
            },
            "JupyterNotebookApp": {"expose_app_in_browser": True},
            "ServerApp": {
                # No terminals (nothing uses them). The language-server extension
                # stays: without it the front ends log a 404 for /lsp/status.
                "jpserver_extensions": {"jupyter_server_terminals": False},
                "terminals_enabled": False,
            },
            "LanguageServerManager": {"autodetect": False},
        }
        _write_json(dirs["JUPYTER_CONFIG_DIR"] / "jupyter_server_config.json", no_news)
        settings = dirs["JUPYTERLAB_SETTINGS_DIR"]
        _write_json(
            settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings",
            {"fetchNews": "false", "checkForUpdates": False},
        )
        # Tests work on temporary copies; nothing should be saved behind our back
        # (a "file changed on disk" dialog would block the run).
        _write_json(
            settings / "@jupyterlab" / "docmanager-extension" / "plugin.jupyterlab-settings",
            {"autosave": False},
        )
        _write_json(
            settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings",
            # every cell stays in the page, so views off-screen are found and drawn
            {"kernelShutdown": True, "windowingMode": "none"},
        )
        _write_json(
            settings / "@jupyterlab" / "lsp-extension" / "plugin.jupyterlab-settings",
            {"activate": "off"},
        )

    # -- life cycle --------------------------------------------------------------
    def start(self, timeout: float = 90.0) -> "JupyterServer":
        last_error = None
        for _attempt in range(3):
            self.port = free_port()
            cmd = [
                sys.executable, "-m", "jupyterlab",
                "--no-browser",
                "--ServerApp.ip=127.0.0.1",
                f"--ServerApp.port={self.port}",
                "--ServerApp.port_retries=0",
                f"--IdentityProvider.token={self.token}",
                f"--ServerApp.root_dir={self.root}",
                "--ServerApp.open_browser=False",
                "--ServerApp.allow_remote_access=False",
            ]
            if hasattr(os, "geteuid") and os.geteuid() == 0:
                cmd.append("--allow-root")  # CI containers run as root
            log_start = self.log_path.stat().st_size if self.log_path.exists() else 0
            log = open(self.log_path, "ab")
            self.proc = subprocess.Popen(
                cmd, env=self.env, cwd=self.root, stdout=log, stderr=subprocess.STDOUT,
                start_new_session=True,
            )
            log.close()
            try:
                self._wait_ready(timeout)
                return self
            except RuntimeError as exc:
                last_error = exc
                self.stop()
                log = self.log_path.read_text(errors="replace")[log_start:]
                if not re.search(r"already in use|not available|Errno 98", log):
                    break  # only a port taken in between is worth another try
        raise RuntimeError(f"Jupyter server did not start: {last_error}\n{self.log_tail()}")

    def _wait_ready(self, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited with {self.proc.returncode}")
            try:
                status = self.api("GET", "/api/status")
                if "started" in status:
                    # The lab handler is ready too (it is loaded after the API).
                    with urllib.request.urlopen(self.url("/lab"), timeout=10) as r:
                        if r.status == 200:
                            return
            except (urllib.error.URLError, ConnectionError, OSError):
                pass
            time.sleep(0.25)
        raise RuntimeError(f"not ready after {timeout:.0f} s")

    def stop(self) -> None:
        if self.proc is None or self.proc.poll() is not None:
            self.proc = None
            return
        try:
            self.api("POST", "/api/shutdown")
            self.proc.wait(timeout=15)
        except Exception:
            pass
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        self.proc = None

    def log_tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""

    # -- notebooks ---------------------------------------------------------------
    def add_notebook(self, path, subdir: str = "", name: str | None = None) -> str:
        """Copy a notebook under the root; return its path relative to root.

        The copy is not signed: it opens with the trust a user's copy would have
        (a notebook without stored outputs is trusted; one with stored outputs is
        not, and shows text instead of its widget views). A test that needs stored
        outputs rendered calls :meth:`sign` and says why.
        """
        path = Path(path)
        dest_dir = self.root / subdir
        dest_dir.mkdir(parents=True, exist_ok=True)
        dest = dest_dir / (name or path.name)
        if dest.resolve() != path.resolve():
            shutil.copyfile(path, dest)
        return dest.relative_to(self.root).as_posix()

    def sign(self, path) -> None:
        """Mark the notebook at ``path`` trusted for this server (its own notary)."""
        import nbformat
        from nbformat.sign import NotebookNotary

        notary = NotebookNotary(data_dir=self.env["JUPYTER_DATA_DIR"])
        nb = nbformat.read(path, as_version=4)
        notary.sign(nb)
        notary.store.close()


def make_recipe(target: str, cwd, venv, port: int, args: str = "") -> list:
    """The shell commands ``make <target>`` runs in ``cwd`` (read with ``make -n``, the venv
    stamp taken as up to date), for the venv ``venv``, LAB_PORT=``port``, LAB_ARGS=``args``:
    what a user's ``make lab`` does, so a test and the Makefile cannot drift apart."""
    out = subprocess.run(
        ["make", "--no-print-directory", "-n", "-o", str(Path(venv) / ".igltut-installed"), target,
         f"VENV={venv}", f"LAB_PORT={port}", f"LAB_ARGS={args}"],
        cwd=cwd, capture_output=True, text=True, check=True).stdout.strip().splitlines()
    return [line for line in out if line.strip()]


#: Jupyter's per-user directories, pointed by tests at empty folders (a new user's home)
JUPYTER_USER_DIRS = ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR",
                     "JUPYTERLAB_SETTINGS_DIR", "JUPYTERLAB_WORKSPACES_DIR", "IPYTHONDIR",
                     "MPLCONFIGDIR")


class MakeServer(ServerAPI):
    """The server ``make <target>`` (lab or notebook) starts in the checkout ``cwd``, run
    exactly as its recipe says, for a user whose Jupyter directories are empty folders
    under ``home``; ``args`` is passed as LAB_ARGS (--no-browser and whatever the test
    needs to reach the page). Port and token are read from the server's info file."""

    def __init__(self, target: str, cwd, venv, home, args: str = ""):
        super().__init__()
        self.home, self.cwd = Path(home), Path(cwd)
        self.env = {k: v for k, v in os.environ.items()
                    if k not in ("JUPYTER_PATH", "JUPYTER_CONFIG_PATH", "JUPYTER_TOKEN")}
        for name in JUPYTER_USER_DIRS:
            (self.home / name).mkdir(parents=True, exist_ok=True)
            self.env[name] = str(self.home / name)
        self.commands = make_recipe(target, cwd, venv, free_port(), args)
        self.log_path = self.home / "make.log"
        self.proc = None

    def start(self, timeout: float = 120.0) -> "MakeServer":
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(" && ".join(self.commands), shell=True, cwd=self.cwd,
                                         env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                         start_new_session=True)
        runtime = self.home / "JUPYTER_RUNTIME_DIR"
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"{self.commands} exited with {self.proc.returncode}:\n"
                                   + self.log_path.read_text(errors="replace")[-3000:])
            if time.monotonic() > deadline:
                raise RuntimeError(f"no server after {timeout:.0f} s:\n"
                                   + self.log_path.read_text(errors="replace")[-3000:])
            try:
                info = json.loads(next(runtime.glob("jpserver-*.json")).read_text())
                self.port, self.token = info["port"], info["token"]
                if "started" in self.api("GET", "/api/status"):
                    return self
            except (StopIteration, json.JSONDecodeError, KeyError, OSError, urllib.error.URLError):
                pass  # not written yet, or not answering yet
            time.sleep(0.3)

    def open_url(self) -> str:
        """The URL ``make lab`` opens in the user's browser (from the server's open file)."""
        page = next((self.home / "JUPYTER_RUNTIME_DIR").glob("jpserver-*-open.html")).read_text()
        return re.search(r'url=([^"]+)"', page)[1]

    def stop(self) -> None:
        if self.proc is None:
            return
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        self.proc = None


def without_outputs(path, out_dir) -> Path:
    """A copy of notebook ``path`` in ``out_dir`` with no stored outputs or widget
    state: what running it shows. (Opening the stored outputs first makes Notebook 7
    log "widget model not found" now and then, before its widget manager has
    restored the saved state; reopening from saved state is test_browser_newcomer.py.)"""
    import nbformat

    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nb.metadata.pop("widgets", None)
    out = Path(out_dir) / Path(path).name
    nbformat.write(nb, out)
    return out


def cells_matching(run, patterns) -> list:
    """Indices of the code cells whose source matches every regular expression of ``patterns``."""
    return [c["index"] for c in run.cells if c["type"] == "code"
            and all(re.search(p, c["source"]) for p in patterns)]


def find_cells(run, cells: dict, what: str) -> dict:
    """{name: cell index}: for each ``cells[name] = (patterns, n_views)``, the one code cell
    whose source matches every pattern and, when views are expected, shows some.
    Raises AssertionError naming every name not found (``what`` says whose cells)."""
    found, problems = {}, []
    for name, (patterns, n_views) in cells.items():
        by_source = cells_matching(run, patterns)
        hits = [i for i in by_source if n_views == 0 or run.views_in_cell(i)]
        if len(hits) != 1:
            problems.append(f"{name}: {len(hits)} cells match {patterns}"
                            f"{' and show views' if n_views else ''} (views of the cells matching "
                            f"by source: { {i: len(run.views_in_cell(i)) for i in by_source} })")
        else:
            found[name] = hits[0]
    assert not problems, f"{what} cells not found by their source:\n  " + "\n  ".join(problems)
    return found


def run_chapter(notebook_runner, path, cells: dict, frontend: str, tmp_dir, label: str,
                timeout: float, frame_timeout: float):
    """Run chapter notebook ``path`` without its stored outputs (:func:`without_outputs`) in
    ``frontend`` and find its ``cells`` ({name: (source patterns, number of views)}).

    The run gets ``cells`` and ``cell_of`` ({name: cell index}), its cells' views waited
    for (a late cell's views can arrive after the run settled, in Notebook 7). If they are
    not found, ``cell_of`` is None and ``find_error`` says what the page showed (with a
    screenshot under build/browser/); :func:`chapter_views` raises it.
    """
    import pytest

    if not Path(path).exists():
        pytest.skip(f"{path} does not exist")
    # subdir keeps ../data reachable (the server root links data/ to the repo's)
    run = notebook_runner.run(without_outputs(path, tmp_dir), frontend=frontend, subdir="notebooks",
                              label=label, timeout=timeout, frame_timeout=frame_timeout)
    run.cells_wanted, run.cell_of = cells, None
    try:
        run.cell_of = run.wait_until(lambda: find_cells(run, cells, label), timeout=60)
        run.wait_view_counts({run.cell_of[k]: n for k, (_, n) in cells.items()}, timeout=60)
    except AssertionError as exc:
        run.refresh()
        outputs = {c["index"]: [sorted(o.get("data", {})) or o.get("output_type") for o in c.get("outputs", [])]
                   for c in run.cells if c["type"] == "code"}
        run.find_error = AssertionError(
            f"{exc}\n  outputs per cell: {outputs}\n  pending: {run.pending_widgets}\n"
            f"  widget errors: {run.widget_errors}\n  pythreejs: {run.pythreejs_console_errors}\n"
            f"  other: {run.other_console_errors}\n  views: {[(v.cell, v.kind) for v in run.views]}")
        BUILD_DIR.mkdir(parents=True, exist_ok=True)
        run.page.screenshot(path=str(BUILD_DIR / f"{run.label}-find-error.png"), full_page=True)
    return run


def chapter_fixture(path, cells: dict, frontend: str, label: str, timeout: float, frame_timeout: float):
    """A module-scoped pytest fixture: the :func:`run_chapter` run of ``path`` in ``frontend``,
    shared by the module's tests and closed after them. Assign it to the fixture's name
    in the test module (``lab0 = chapter_fixture(...)``)."""
    import pytest

    @pytest.fixture(scope="module")
    def fixture(notebook_runner, tmp_path_factory):
        run = run_chapter(notebook_runner, path, cells, frontend, tmp_path_factory.mktemp(label),
                          label, timeout, frame_timeout)
        yield run
        notebook_runner.close(run)
    return fixture


def chapter_cell(run, name: str) -> int:
    """The index of cell ``name`` of a :func:`run_chapter` run (raises its find error)."""
    if run.cell_of is None:
        raise run.find_error
    return run.cell_of[name]


def chapter_views(run, name: str) -> list:
    """The views of cell ``name`` of a :func:`run_chapter` run, exactly as many as expected."""
    i = chapter_cell(run, name)
    vs, want = run.views_in_cell(i), run.cells_wanted[name][1]
    assert len(vs) == want, f"{name} (cell {i}) shows {len(vs)} views, expected {want}"
    return vs


def make_notebook(path, cells, kernel="python3") -> Path:
    """Write a notebook of code cells (strings) or ("markdown", text) pairs."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    for c in cells:
        if isinstance(c, tuple) and c[0] == "markdown":
            nb.cells.append(nbformat.v4.new_markdown_cell(c[1]))
        else:
            nb.cells.append(nbformat.v4.new_code_cell(c))
    nb.metadata["kernelspec"] = {"name": kernel, "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


# --------------------------------------------------------------------------- browser side

_JS_FIND_PANEL = """
(path) => {
  const app = window.jupyterapp;
  if (!app) return null;
  for (const w of app.shell.widgets('main')) {
    if (w.context && w.context.path === path && w.content && w.content.widgets) {
      return w.id;
    }
  }
  return null;
}
"""

_JS_PREPARE = """
async ([id, timeoutMs]) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  app.shell.activateById(id);
  // More room for wide subplot grids: JupyterLab's file browser folds away.
  if (app.shell.collapseLeft) app.shell.collapseLeft();
  await w.context.ready;
  await w.sessionContext.ready;
  const t0 = Date.now();
  while (Date.now() - t0 < timeoutMs) {
    const k = w.sessionContext.session && w.sessionContext.session.kernel;
    if (k && k.connectionStatus === 'connected' && k.status === 'idle') return true;
    await new Promise(r => setTimeout(r, 100));
  }
  return false;
}
"""

_JS_RUN_ALL = """
async (id) => {
  const app = window.jupyterapp;
  app.shell.activateById(id);
  const ok = await app.commands.execute('notebook:run-all-cells');
  return ok === undefined ? null : ok;
}
"""

# State of every cell, read from the notebook model (same in Lab and Notebook 7).
_JS_CELLS = """
(id) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  const cells = w.content.widgets.map((c, i) => {
    const m = c.model;
    const out = { index: i, type: m.type, source: m.sharedModel.getSource() };
    if (m.type === 'code') {
      out.execution_count = m.executionCount;
      out.execution_state = m.executionState || null;
      const prompt = c.node.querySelector('.jp-InputPrompt');
      out.prompt = prompt ? prompt.textContent.trim() : '';
      out.outputs = m.outputs.toJSON();
    }
    return out;
  });
  return { kernel: k ? k.status : null, cells };
}
"""

# Mark every pythreejs view (its element carries the class 'jupyter-threejs')
# with data-igltut-view so that Playwright locators can address it.
_JS_VIEWS = """
(id) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  const cells = w.content.widgets;
  const views = [];
  const pending = [];
  cells.forEach((c, ci) => {
    c.node.querySelectorAll('.jp-OutputArea-output').forEach(o => {
      const t = o.textContent || '';
      if (o.getAttribute('data-mime-type') === 'application/vnd.jupyter.widget-view+json') {
        if (!o.querySelector('.jupyter-widgets')) pending.push({cell: ci, text: t.slice(0, 200)});
      }
    });
    c.node.querySelectorAll('.jupyter-threejs').forEach(el => {
      const k = views.length;
      el.setAttribute('data-igltut-view', String(k));
      const child = el.querySelector('canvas, img');
      views.push({
        index: k, cell: ci,
        kind: child ? child.tagName.toLowerCase() : null,
        width: child ? child.width : 0, height: child ? child.height : 0,
      });
    });
  });
  const widgetErrors = Array.from(w.node.querySelectorAll('.jp-OutputArea-output'))
    .map(o => o.textContent || '')
    .filter(t => /Error displaying widget|Failed to load model class|model not found/i.test(t))
    .map(t => t.slice(0, 500));
  return { views, pending, widgetErrors };
}
"""

# A cheap in-page look at a view's pixels (canvas or frozen <img>): the number of
# distinct colours in a 48 x 48 sample. Used only to wait for the first frame;
# the assertions use real screenshots.
_JS_SIGNATURE = """
(el) => {
  const src = el.querySelector('canvas, img');
  if (!src) return null;
  const w = 48, h = 48;
  const c = document.createElement('canvas');
  c.width = w; c.height = h;
  const ctx = c.getContext('2d');
  try { ctx.drawImage(src, 0, 0, w, h); } catch (e) { return null; }
  const d = ctx.getImageData(0, 0, w, h).data;
  const seen = new Set();
  let hash = 0;
  for (let i = 0; i < d.length; i += 4) {
    const v = (d[i] << 16) | (d[i+1] << 8) | d[i+2];
    seen.add(v);
    hash = (hash * 31 + v + d[i+3]) | 0;
  }
  return { colours: seen.size, hash };
}
"""


# Does the pythreejs view (div.jupyter-threejs) show a live WebGL canvas, not a frozen <img>?
# pythreejs swaps them on mouseenter, and enables the view's controls (orbit, pickers) with
# the canvas.
_JS_LIVE = ("el => { const v = el.closest('.jupyter-threejs') || el; "
            "const c = v.matches('canvas, img') ? v : v.querySelector('canvas, img'); "
            "return c !== null && c.tagName === 'CANVAS'; }")

# How many ipywidgets models of the notebook still wait for the kernel: messages sent and
# not yet answered by the kernel's idle (``_pending_msgs``), or held back meanwhile
# (``_msg_buffer``). The widget manager is reached through a widget output's renderer;
# null if there is none.
_JS_WIDGETS_WAITING = """
async (id) => {
  const app = window.jupyterapp;
  const w = Array.from(app.shell.widgets('main')).find(x => x.id === id);
  const find = (x) => {
    if (x._manager && x._manager.promise) return x._manager.promise;
    for (const c of (x.widgets || [])) { const p = find(c); if (p) return p; }
    return null;
  };
  let found = null;
  for (const cell of w.content.widgets) {
    if (cell.outputArea && (found = find(cell.outputArea))) break;
  }
  if (!found) return null;
  const manager = await found;
  const models = await Promise.all(Object.values(manager._models));
  return { models: models.length, waiting: models.filter(m => m._pending_msgs > 0 || m._msg_buffer).length };
}
"""


# Every view's pixels read in the page in one call, for tests that look at many views
# only to see that each draws a shaded picture: the canvas (or frozen <img>) drawn over
# white into a 2-D canvas at its displayed size, then the figures browser_pixels computes
# from a screenshot: the background (commonest border colour), the fraction of pixels
# more than 12 from it in some channel (and the box [x0, y0, x1, y1) around them), and
# the distinct colours at 32 levels a channel.
# A view that is not laid out (zero size, display:none, visibility:hidden) reports
# visible: false.
_JS_PIXEL_STATS = """
() => Array.from(document.querySelectorAll('[data-igltut-view]')).map(el => {
  const index = Number(el.getAttribute('data-igltut-view'));
  const src = el.querySelector('canvas, img');
  if (!src) return { index, error: 'no canvas or img' };
  const r = src.getBoundingClientRect();
  const style = getComputedStyle(src);
  const w = Math.round(r.width), h = Math.round(r.height);
  if (!w || !h || style.visibility === 'hidden' || src.offsetParent === null)
    return { index, visible: false, width: w, height: h };
  const c = document.createElement('canvas');
  c.width = w; c.height = h;
  const ctx = c.getContext('2d');
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  let d;
  try { ctx.drawImage(src, 0, 0, w, h); d = ctx.getImageData(0, 0, w, h).data; }
  catch (e) { return { index, error: String(e) }; }
  const key = (i) => (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
  const border = new Map();
  const count = (i) => { const k = key(i); border.set(k, (border.get(k) || 0) + 1); };
  for (let x = 0; x < w; x++) { count(4 * x); count(4 * ((h - 1) * w + x)); }
  for (let y = 0; y < h; y++) { count(4 * y * w); count(4 * (y * w + w - 1)); }
  let bg = 0, most = -1;
  border.forEach((n, k) => { if (n > most) { most = n; bg = k; } });
  const br = bg >> 16, bgG = (bg >> 8) & 255, bb = bg & 255;
  const colours = new Set();
  let fg = 0, x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.max(Math.abs(d[i] - br), Math.abs(d[i + 1] - bgG), Math.abs(d[i + 2] - bb)) > 12) {
      fg++;
      const p = i / 4, x = p % w, y = (p - x) / w;
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
    colours.add(((d[i] >> 3) << 10) | ((d[i + 1] >> 3) << 5) | (d[i + 2] >> 3));
  }
  return { index, visible: true, width: w, height: h, kind: src.tagName.toLowerCase(),
           background: [br, bgG, bb], foreground: fg / (w * h), colours: colours.size,
           box: fg ? [x0, y0, x1 + 1, y1 + 1] : null };
})
"""


@dataclass
class View:
    """One pythreejs renderer view in the page."""

    index: int
    cell: int
    kind: str | None  # "canvas" (live WebGL) or "img" (frozen by pythreejs's renderer pool)
    locator: object  # the view's element (div.jupyter-threejs)
    run: "NotebookRun" = field(repr=False)

    @property
    def surface(self):
        """The canvas (or frozen img) inside the view: what gets screenshotted."""
        return self.locator.locator("canvas, img").first

    def box(self) -> dict:
        self.locator.scroll_into_view_if_needed()
        return self.surface.bounding_box()

    def signature(self):
        return self.locator.evaluate(_JS_SIGNATURE)

    def screenshot(self, name: str | None = None):
        """PIL image of the view as composited on the page; also saved under build/browser/."""
        from io import BytesIO
        from PIL import Image

        self.locator.scroll_into_view_if_needed()
        # A page screenshot clipped to the canvas (or frozen <img>) box, not an
        # element screenshot of the child: pythreejs swaps the canvas for an <img>
        # (and back) when its pool of 8 WebGL contexts changes hands, which would
        # detach the child in the middle of an element screenshot; and the view's
        # own div is as wide as the output area in Notebook 7.
        box = self.locator.evaluate("""(el) => {
            const s = el.querySelector('canvas, img') || el;
            const r = s.getBoundingClientRect();
            return {x: r.x, y: r.y, width: r.width, height: r.height};
        }""")
        x0, y0 = round(box["x"]), round(box["y"])
        clip = {"x": x0, "y": y0, "width": round(box["x"] + box["width"]) - x0,
                "height": round(box["y"] + box["height"]) - y0}
        png = self.run.page.screenshot(clip=clip)
        img = Image.open(BytesIO(png)).convert("RGB")
        self.run.save_image(img, name or f"view{self.index}")
        return img


    def wait_changed(self, before, timeout: float = 15.0, min_fraction: float = 0.005,
                     name: str | None = None):
        """Screenshot until the picture differs from ``before`` (then once more after
        it settles); return the last image (unchanged if ``timeout`` ran out)."""
        from browser_pixels import changed_fraction

        name = name or f"view{self.index}-after"
        deadline = time.monotonic() + timeout
        while True:
            img = self.screenshot(name)
            if changed_fraction(before, img) >= min_fraction:
                break
            if time.monotonic() > deadline:
                return img
            time.sleep(0.2)
        for _ in range(20):  # settle: two equal frames in a row
            time.sleep(0.2)
            again = self.screenshot(name)
            if changed_fraction(img, again) == 0:
                return again
            img = again
        return img


@dataclass
class NotebookRun:
    """What a run of all cells left behind."""

    page: object
    context: object
    server: "JupyterServer"
    frontend: str
    path: str
    panel_id: str
    label: str
    cells: list = field(default_factory=list)
    kernel_status: str | None = None
    console: list = field(default_factory=list)  # dicts: type, text, url
    page_errors: list = field(default_factory=list)
    widget_errors: list = field(default_factory=list)
    pending_widgets: list = field(default_factory=list)
    views: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)

    # -- results -----------------------------------------------------------------
    @property
    def errors(self) -> list:
        """Error outputs of every cell: dicts with cell, ename, evalue."""
        found = []
        for c in self.cells:
            for o in c.get("outputs", []) or []:
                if o.get("output_type") == "error":
                    found.append({"cell": c["index"], "ename": o.get("ename"),
                                  "evalue": o.get("evalue")})
        return found

    @property
    def unexecuted(self) -> list:
        return [c["index"] for c in self.cells
                if c["type"] == "code" and c["source"].strip() and c.get("execution_count") is None]

    def outputs_text(self, cell: int) -> str:
        parts = []
        for o in self.cells[cell].get("outputs", []) or []:
            if o.get("output_type") == "stream":
                parts.append("".join(o.get("text", "")))
            elif "data" in o and "text/plain" in o["data"]:
                parts.append("".join(o["data"]["text/plain"]))
        return "".join(parts)

    @property
    def console_errors(self) -> list:
        return [m for m in self.console if m["type"] == "error"]

    @staticmethod
    def classify(m: dict) -> str:
        """'pythreejs', 'jupyter' (known front-end noise), 'anywidget-late' or 'other'."""
        blob = f"{m.get('text', '')} {m.get('url', '')} {m.get('stack', '')}"
        if re.search(ANYWIDGET_LATE, m.get("text", "").strip()):
            return "anywidget-late"
        if any(s in blob for s in PYTHREEJS_MARKERS):
            return "pythreejs"
        if any(re.search(p, m.get("text", "")) for p in JUPYTER_NOISE):
            return "jupyter"
        if any(re.search(t, m.get("text", "")) and re.search(u, m.get("url", ""))
               for t, u in JUPYTER_NOISE_URLS):
            return "jupyter"
        return "other"

    @property
    def renderer_views_created(self) -> int:
        """How many pythreejs renderer views the page created (each logs
        "TV(<id>): unfreeze" at its first render; console.debug is captured)."""
        ids = {m["text"].split(")")[0] for m in self.console
               if m["type"] == "debug" and re.match(r"TV\(\d+\): unfreeze", m["text"])}
        return len(ids)

    def _errors_of(self, kind: str) -> list:
        return [m for m in self.console_errors + self.page_errors if self.classify(m) == kind]

    @property
    def pythreejs_console_errors(self) -> list:
        return self._errors_of("pythreejs")

    @property
    def jupyter_console_errors(self) -> list:
        return self._errors_of("jupyter")

    @property
    def other_console_errors(self) -> list:
        """Errors neither from pythreejs nor known Jupyter noise: ours, or new."""
        return self._errors_of("other")

    def assert_clean(self) -> None:
        """No cell error, every code cell ran, every widget displayed, no foreign console error."""
        problems = []
        if self.errors:
            problems.append(f"cell errors: {self.errors}")
        if self.unexecuted:
            problems.append(f"cells not executed: {self.unexecuted}")
        if self.widget_errors:
            problems.append(f"widget display errors: {self.widget_errors}")
        if self.pending_widgets:
            problems.append(f"widgets never displayed: {self.pending_widgets}")
        if self.other_console_errors:
            problems.append(f"console errors: {self.other_console_errors}")
        assert not problems, f"{self.label}:\n  " + "\n  ".join(problems)

    # -- helpers -----------------------------------------------------------------
    def save_image(self, img, name: str) -> Path:
        BUILD_DIR.mkdir(parents=True, exist_ok=True)
        safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", f"{self.label}-{name}")
        path = BUILD_DIR / f"{safe}.png"
        img.save(path)
        return path

    def refresh(self) -> None:
        """Re-read cells and views (after an interaction ran more code)."""
        state = self.page.evaluate(_JS_CELLS, self.panel_id)
        self.cells, self.kernel_status = state["cells"], state["kernel"]
        info = self.page.evaluate(_JS_VIEWS, self.panel_id)
        self.widget_errors = info["widgetErrors"]
        self.pending_widgets = info["pending"]
        self.views = [
            View(v["index"], v["cell"], v["kind"],
                 self.page.locator(f'[data-igltut-view="{v["index"]}"]'), self)
            for v in info["views"]
        ]

    def pixel_stats(self) -> dict:
        """{view index: figures of its pixels, read in the page} for every view (see
        _JS_PIXEL_STATS): one call instead of a screenshot per view."""
        self.refresh()
        return {s["index"]: s for s in self.page.evaluate(_JS_PIXEL_STATS)}

    def boxes(self, views) -> list:
        """Bounding boxes (page pixels) of ``views``' canvases, read in one go so that
        they are consistent (scrolling between reads would shift them)."""
        views = list(views)
        views[0].locator.scroll_into_view_if_needed()
        return self.page.evaluate("""(ids) => ids.map(i => {
            const el = document.querySelector(`[data-igltut-view="${i}"]`);
            const s = el.querySelector('canvas, img') || el;
            const r = s.getBoundingClientRect();
            return {x: r.x, y: r.y, width: r.width, height: r.height};
        })""", [v.index for v in views])

    def cell(self, index: int):
        """Locator of cell ``index`` (its input and outputs)."""
        return self.page.locator(".jp-Notebook .jp-Cell").nth(index)

    def move_slider(self, cell: int, presses: int = 1, key: str = "ArrowRight", nth: int = 0) -> str:
        """Move the ``nth`` ipywidgets slider of ``cell`` with the keyboard, wait for the
        kernel to handle it; return the slider's readout."""
        slider = self.cell(cell).locator(".widget-slider").nth(nth)
        handle = slider.locator(".noUi-handle").first
        readout = slider.locator(".widget-readout").first
        handle.scroll_into_view_if_needed()
        start = readout.inner_text().strip()
        handle.click()  # focus (a click on the handle itself does not move it)
        for _ in range(presses):
            handle.press(key)
        if not text_changed(readout, start, timeout=0.5):
            # Notebook 7 does not hand the arrow keys to the slider: its shortcuts listen
            # in the capture phase (JupyterLab's bubble), so ArrowRight / ArrowLeft on the
            # focused handle run "move to the next / previous heading", which scrolls the
            # notebook and may leave the handle under the menu bar. Drag the handle by
            # ``presses`` steps instead (noUiSlider's aria range), from where it is now.
            lo = float(handle.get_attribute("aria-valuemin"))
            hi = float(handle.get_attribute("aria-valuemax"))
            handle.scroll_into_view_if_needed()
            track = slider.locator(".noUi-target, .noUi-base").first.bounding_box()
            hb = handle.bounding_box()
            sign = -1 if key in ("ArrowLeft", "ArrowDown") else 1
            x, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
            hit = handle.evaluate("(h, [x, y]) => { const e = document.elementFromPoint(x, y);"
                                  " return h.contains(e) ? '' : (e ? e.outerHTML.slice(0, 120) : 'nothing'); }",
                                  [x, y])
            assert not hit, f"{self.label}: the drag would press {hit}, not the slider's handle"
            dx = sign * presses * track["width"] / max(hi - lo, 1)
            self.page.mouse.move(x, y)
            self.page.mouse.down()
            self.page.mouse.move(x + dx, y, steps=8)
            self.page.mouse.up()
            text_changed(readout, start, timeout=5.0)  # a readout that did not move fails the caller
        self.wait_widgets_synced()
        self.wait_idle()
        return readout.inner_text().strip()

    def wait_widgets_synced(self, timeout: float = 30.0) -> None:
        """Wait until the kernel has answered every widget message the page sent (each
        ipywidgets model's count of messages awaiting the kernel's idle is 0, and none is
        buffered): the kernel has handled a slider's moves, and what it sent back on
        their account (updates, echoes) has arrived, being sent before its idle."""
        deadline = time.monotonic() + timeout
        while True:
            state = self.page.evaluate(_JS_WIDGETS_WAITING, self.panel_id)
            assert state, f"{self.label}: no widget manager found in the notebook's outputs"
            if not state["waiting"]:
                return
            if time.monotonic() > deadline:
                raise TimeoutError(f"{self.label}: {state['waiting']} of {state['models']} widget models "
                                   f"still wait for the kernel after {timeout:.0f} s")
            time.sleep(0.05)

    def hover_live(self, views, timeout: float = 10.0) -> None:
        """Move the mouse over each of ``views`` (pythreejs hands its pool of WebGL contexts
        to the views the mouse visits: a frozen <img> becomes a live canvas) and wait until
        each shows a canvas that has drawn: more than one colour, the same in two looks."""
        views = list(views)
        for v in views:
            v.surface.hover()
        deadline = time.monotonic() + timeout
        last = None
        while True:
            now = [(v.locator.evaluate(_JS_LIVE), v.signature()) for v in views]
            if now == last and all(live and sig and sig["colours"] > 1 for live, sig in now):
                return
            if time.monotonic() > deadline:
                raise AssertionError(f"{self.label}: views {[v.index for v in views]} not live and drawn "
                                     f"after hovering {timeout:.0f} s: (canvas, signature) {now}")
            last = now
            time.sleep(0.1)

    def views_in_cell(self, cell: int) -> list:
        return [v for v in self.views if v.cell == cell]

    def wait_views_settled(self, timeout: float = 30.0, settle: float = SETTLE_VIEWS) -> None:
        """Wait until no widget output is pending and the page's views (cell, kind)
        have stayed the same for ``settle`` seconds; give up quietly after ``timeout``
        (what is missing then is reported by the test that needs it)."""
        deadline = time.monotonic() + timeout
        last, since = None, time.monotonic()
        while True:
            self.refresh()
            now = time.monotonic()
            seen = [(v.cell, v.kind) for v in self.views]
            if seen != last:
                last, since = seen, now
            elif not self.pending_widgets and now - since >= settle:
                return
            if now > deadline:
                return
            time.sleep(0.2)

    def wait_view_counts(self, expected: dict, timeout: float = 60.0) -> bool:
        """Wait until every cell of ``expected`` ({cell index: number of views}) shows
        that many views; True if they all do, False after ``timeout`` (the test's
        own count assertion then says which cell is short)."""
        def check():
            short = {c: len(self.views_in_cell(c)) for c, n in expected.items()
                     if len(self.views_in_cell(c)) != n}
            assert not short, f"views per cell {short}, expected {expected}"
        try:
            self.wait_until(check, timeout=timeout)
            return True
        except AssertionError:
            return False

    def wait_until(self, check, timeout: float = 60.0):
        """Call ``check()`` after a refresh until it returns without an AssertionError
        (views still arriving); return its value, or raise its last error after ``timeout``.
        New views get their first frames waited for before returning."""
        deadline = time.monotonic() + timeout
        n_views = len(self.views)
        while True:
            self.refresh()
            try:
                value = check()
            except AssertionError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
                continue
            if len(self.views) != n_views:
                self.wait_frames(timeout=30.0)
            return value

    def wait_idle(self, timeout: float = 60.0) -> None:
        """Wait until no cell is queued or running and the kernel is idle."""
        deadline = time.monotonic() + timeout
        while True:
            self.refresh()
            busy = [c["index"] for c in self.cells if c["type"] == "code" and
                    ("*" in c.get("prompt", "") or c.get("execution_state") == "running")]
            if not busy and self.kernel_status == "idle":
                return
            if time.monotonic() > deadline:
                raise TimeoutError(f"{self.label}: cells {busy} still running, kernel {self.kernel_status}")
            time.sleep(0.2)

    def wait_frames(self, timeout: float = 30.0, settle: float = 1.5) -> dict:
        """Wait until every view has drawn: its pixels are not one colour, or
        have not changed for ``settle`` seconds (a blank view stays blank).

        Returns {view index: seconds from the call to its first non-blank frame}.
        """
        t0 = time.monotonic()
        first = {}
        last = {}
        stable_since = {}
        while True:
            self.refresh()
            now = time.monotonic()
            done = True
            for v in self.views:
                sig = v.signature()
                if sig is None:
                    done = False
                    continue
                if sig["colours"] > 1 and v.index not in first:
                    first[v.index] = now - t0
                if last.get(v.index) != sig["hash"]:
                    last[v.index] = sig["hash"]
                    stable_since[v.index] = now
                if v.index not in first and now - stable_since[v.index] < settle:
                    done = False
                if v.index in first and now - stable_since[v.index] < 0.3:
                    done = False
            if done and self.views:
                return first
            if now - t0 > timeout:
                return first
            time.sleep(0.1)

    def kernel_execute(self, code: str, timeout: float = 30.0) -> str:
        """Run ``code`` in this notebook's kernel from the test (a second client on the
        same kernel; the page does not show it) and return its stdout and result
        text. Handy for reading what the front end synced back (a camera position)."""
        from jupyter_client import BlockingKernelClient

        server = self.server
        kid = next(s["kernel"]["id"] for s in server.api("GET", "/api/sessions")
                   if s.get("path") == self.path)
        client = BlockingKernelClient(connection_file=str(
            Path(server.env["JUPYTER_RUNTIME_DIR"]) / f"kernel-{kid}.json"))
        client.load_connection_file()
        client.start_channels()
        try:
            msg_id = client.execute(code, store_history=False)
            out = []
            deadline = time.monotonic() + timeout
            while True:
                msg = client.get_iopub_msg(timeout=max(deadline - time.monotonic(), 0.1))
                if msg["parent_header"].get("msg_id") != msg_id:
                    continue
                t, c = msg["msg_type"], msg["content"]
                if t == "stream":
                    out.append(c["text"])
                elif t in ("execute_result", "display_data"):
                    out.append(c["data"].get("text/plain", "") + "\n")
                elif t == "error":
                    raise RuntimeError(f"{c['ename']}: {c['evalue']}")
                elif t == "status" and c["execution_state"] == "idle":
                    return "".join(out)
        finally:
            client.stop_channels()

    def close(self) -> None:
        try:
            self.context.close()
        except Exception:
            pass


def _console_entry(msg) -> dict:
    loc = msg.location or {}
    entry = {"type": msg.type, "text": msg.text, "url": loc.get("url", "")}
    if msg.type == "error":
        # The stack of an Error passed to console.error tells whose code threw it
        # (the widget manager logs errors raised inside pythreejs's models).
        stacks = []
        for a in msg.args:
            try:
                st = a.evaluate("x => (x && x.stack) ? String(x.stack) : ''")
            except Exception:
                st = ""
            if st:
                stacks.append(st)
        entry["stack"] = "\n".join(stacks)
    return entry


def open_notebook(browser, server: JupyterServer, rel_path: str, frontend: str = "lab",
                  label: str | None = None, viewport=(1600, 1000),
                  init_script: str | None = None) -> NotebookRun:
    """Open ``rel_path`` (relative to the server root) in a fresh browser context;
    ``init_script`` (JavaScript) runs in the page before the page's own code."""
    context = browser.new_context(viewport={"width": viewport[0], "height": viewport[1]},
                                  device_scale_factor=1)
    if init_script:
        context.add_init_script(init_script)
    # Nothing may come from outside the server (no CDN, no news feed).
    context.route(re.compile(r"^(?!http://127\.0\.0\.1:%d/).*" % server.port),
                  lambda route: route.abort())
    page = context.new_page()
    run = NotebookRun(page=page, context=context, server=server, frontend=frontend, path=rel_path,
                      panel_id="", label=label or f"{frontend}-{Path(rel_path).stem}")
    page.on("console", lambda m: run.console.append(_console_entry(m)))
    page.on("pageerror", lambda e: run.page_errors.append(
        {"type": "pageerror", "text": str(e), "url": "", "stack": getattr(e, "stack", "") or ""}))
    if frontend == "lab":
        url = server.url(f"/lab/tree/{rel_path}", reset=None)
    elif frontend == "notebook":
        url = server.url(f"/notebooks/{rel_path}")
    else:
        raise ValueError(f"frontend must be 'lab' or 'notebook', not {frontend!r}")
    t0 = time.monotonic()
    page.goto(url, wait_until="domcontentloaded")
    page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
    page.wait_for_function(_JS_FIND_PANEL, arg=rel_path, timeout=60_000)
    run.panel_id = page.evaluate(_JS_FIND_PANEL, rel_path)
    if not page.evaluate(_JS_PREPARE, [run.panel_id, 60_000]):
        raise TimeoutError(f"{run.label}: kernel did not become idle")
    run.timings["open"] = time.monotonic() - t0
    return run


def run_all(run: NotebookRun, timeout: float = 180.0, frame_timeout: float = 30.0) -> NotebookRun:
    """Run all cells with the front end's command, wait for cells, widgets and frames."""
    t0 = time.monotonic()
    run.page.set_default_timeout(timeout * 1000)
    run.page.evaluate(_JS_RUN_ALL, run.panel_id)
    run.timings["run_all"] = time.monotonic() - t0
    run.wait_idle(timeout=timeout)
    # Widget views attach asynchronously after the kernel is idle: a cell's widget
    # output may still be on its way (Notebook 7 lags most), and a box's renderer
    # views are built after the box. Wait until nothing is pending and the views
    # have not changed for SETTLE_VIEWS seconds.
    run.wait_views_settled(timeout=30.0)
    t1 = time.monotonic()
    run.timings["first_frame"] = run.wait_frames(timeout=frame_timeout)
    # seconds from the run-all command to each view's first non-blank frame
    run.timings["first_frame_from_run"] = {i: t1 - t0 + dt for i, dt in run.timings["first_frame"].items()}
    run.timings["frames"] = time.monotonic() - t1
    run.timings["stable_from_run"] = time.monotonic() - t0  # every view drawn and settled
    run.timings["total"] = time.monotonic() - t0 + run.timings.get("open", 0.0)
    run.page.set_default_timeout(30_000)
    return run


class NotebookRunner:
    """Runs notebooks on one server and browser; closes what it opened."""

    def __init__(self, browser, server: JupyterServer, on_run=None):
        self.browser, self.server, self.on_run = browser, server, on_run
        self.opened: list[NotebookRun] = []

    def run(self, path, frontend: str = "lab", subdir: str = "", label: str | None = None,
            timeout: float = 180.0, frame_timeout: float = 30.0,
            init_script: str | None = None) -> NotebookRun:
        """Copy ``path`` under the server root, open it in ``frontend`` ("lab" or
        "notebook"), run all cells and wait for cells, widgets and first frames.

        A notebook whose path is open already (the same chapter in JupyterLab and
        in Notebook 7, both kept by module fixtures) is copied under a new name
        (``chapter4-2.ipynb``): two pages on one path would share one kernel and one
        document, and each page's run would disturb the other's outputs.
        """
        name, stem, k = Path(path).name, Path(path).stem, 2
        taken = {r.path for r in self.opened}
        while (Path(subdir) / name).as_posix() in taken:
            name, k = f"{stem}-{k}.ipynb", k + 1
        rel = self.server.add_notebook(path, subdir=subdir, name=name)
        r = run_notebook(self.browser, self.server, rel, frontend=frontend,
                         label=label or f"{frontend}-{Path(rel).stem}",
                         timeout=timeout, frame_timeout=frame_timeout, init_script=init_script)
        self.opened.append(r)
        if self.on_run:
            self.on_run(r)
        return r

    def close(self, run: NotebookRun) -> None:
        run.close()
        self.server.shutdown_session(run.path)
        if run in self.opened:
            self.opened.remove(run)

    def close_all(self) -> None:
        for r in list(self.opened):
            self.close(r)


def run_notebook(browser, server: JupyterServer, rel_path: str, frontend: str = "lab",
                 label: str | None = None, timeout: float = 180.0,
                 frame_timeout: float = 30.0, init_script: str | None = None) -> NotebookRun:
    run = open_notebook(browser, server, rel_path, frontend=frontend, label=label,
                        init_script=init_script)
    try:
        return run_all(run, timeout=timeout, frame_timeout=frame_timeout)
    except Exception:
        run.close()
        raise


# --------------------------------------------------------------------------- interaction


def hover(page, locator) -> tuple:
    """Move the mouse onto the centre of ``locator``; return that point (x, y)."""
    locator.scroll_into_view_if_needed()
    box = locator.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.move(x + 1, y + 1)  # mouseenter: a frozen pythreejs view grabs a renderer
    wait_live(page, locator)
    return x, y


def double_click(page, view, at=(0.5, 0.5), name: str = "double-click") -> tuple:
    """Double-click ``view``'s surface at the fractions ``at`` of its box, once its live canvas
    is up (the pickers work there); return the picture before, the picture once it changed,
    and the point (x, y)."""
    view.locator.evaluate("el => el.scrollIntoView({block: 'center'})")
    first = view.screenshot(name + "-0")
    box = view.surface.bounding_box()
    x, y = box["x"] + at[0] * box["width"], box["y"] + at[1] * box["height"]
    page.mouse.move(x, y)
    wait_live(page, view.surface)
    page.mouse.dblclick(x, y)
    return first, view.wait_changed(first, name=name + "-moved"), (x, y)


def drag(page, locator, dx: float = 120, dy: float = 40, steps: int = 12) -> None:
    """Press the left button at the centre of ``locator`` and drag by (dx, dy)."""
    x, y = hover(page, locator)
    page.mouse.down()
    page.mouse.move(x + dx, y + dy, steps=steps)
    page.mouse.up()


def wait_live(page, locator, timeout: float = 10.0) -> None:
    """Wait until the pythreejs view holding ``locator`` shows a live canvas (its controls
    on), not the <img> it was frozen to: after the mouse entered it. Elsewhere (a canvas
    of a saved page) at once."""
    view = locator.evaluate_handle("el => el.closest('.jupyter-threejs') || el")
    wait_js(page, _JS_LIVE, view, timeout, "the view under the mouse shows a live canvas, not a frozen <img>")


def wait_js(page, predicate: str, arg=None, timeout: float = 10.0, what: str = "") -> None:
    """``page.wait_for_function(predicate, arg)`` with ``timeout`` in seconds; on timeout an
    AssertionError that says what was waited for."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    try:
        page.wait_for_function(predicate, arg=arg, timeout=timeout * 1000)
    except PlaywrightTimeout:
        raise AssertionError(f"not within {timeout:g} s: {what}") from None


def text_changed(locator, start: str, timeout: float) -> bool:
    """Wait up to ``timeout`` seconds for ``locator``'s text (stripped) to differ from
    ``start``; whether it did."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    try:
        locator.page.wait_for_function("([el, s]) => el.textContent.trim() !== s",
                                       arg=[locator.element_handle(), start], timeout=timeout * 1000)
        return True
    except PlaywrightTimeout:
        return False


# Resolves once the element's box has been the same in three animation frames in a row
# (a scroll, a layout after it, are over); false after 120 frames of moving.
_JS_STILL = """
(el) => new Promise((done) => {
  let last = null, same = 0, frames = 0;
  const look = () => {
    const r = el.getBoundingClientRect();
    const now = [r.x, r.y, r.width, r.height].join();
    same = now === last ? same + 1 : 0;
    last = now;
    if (same >= 2) done(true); else if (++frames > 120) done(false); else requestAnimationFrame(look);
  };
  requestAnimationFrame(look);
})
"""


def wait_still(locator) -> None:
    """Wait until ``locator``'s box stays put for a few animation frames (after a scroll)."""
    assert locator.evaluate(_JS_STILL), "the element kept moving for 120 animation frames"
