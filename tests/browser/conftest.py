"""Fixtures for the browser tests: one Jupyter server and one Chromium per session (per
pytest-xdist worker under ``make test``).

Writing a test against a notebook::

    def test_my_chapter(run_notebook):
        run = run_notebook("notebooks/chapter1.ipynb", frontend="lab")   # or "notebook"
        run.assert_clean()                      # no cell error, no foreign console error
        img = run.views[0].screenshot("gauss")  # PIL image, also in build/browser/
        pixels.assert_not_blank(img)
        pixels.assert_pseudocolour(img)

``run_notebook(path, ...)`` copies the notebook (any path: a repo file or one
written into ``tmp_path``) under the server's root (``subdir=`` keeps a relative
layout; the root has ``data`` linked to the repo's ``data``), opens it in a fresh
browser context, runs all cells and waits for them, their widgets and first
frames; the page is closed and the kernel shut down after the test.

Skipping: the tests skip when no Chromium (``/usr/bin/chromium``, or
``IGLTUT_CHROMIUM``) or no Playwright is installed, unless ``CI`` is set, in which
case they fail: CI must never pass by skipping them.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import pytest

from browser_harness import BUILD_DIR, REPO_ROOT, JupyterServer, NotebookRunner, make_notebook

HERE = Path(__file__).parent
if str(REPO_ROOT) not in sys.path:  # test this working tree's igltut
    sys.path.insert(0, str(REPO_ROOT))


def _ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def _missing() -> str | None:
    """Why the browser tests cannot run here, or None."""
    try:
        from igltut._browser import chromium_path
    except Exception as exc:  # the launcher is part of igltut
        return f"igltut._browser not importable: {exc}"
    if chromium_path() is None:
        return ("no Chromium at /usr/bin/chromium (install it: apt-get install chromium, "
                "or set IGLTUT_CHROMIUM)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright Python package is not installed (pip install -e '.[test]')"
    try:
        import jupyterlab  # noqa: F401
        import notebook  # noqa: F401
        import pythreejs  # noqa: F401
    except ImportError as exc:
        return f"{exc.name} is not installed (pip install -e '.[test]')"
    return None


# Module-level check, evaluated once at collection.
MISSING = _missing()


def pytest_collection_modifyitems(config, items):
    for item in items:
        if Path(str(item.fspath)).resolve().is_relative_to(HERE.resolve()):
            item.add_marker(pytest.mark.browser)


def require_browser():
    if MISSING is None:
        return
    if _ci():
        pytest.fail(f"browser tests cannot run under CI=true: {MISSING}", pytrace=False)
    pytest.skip(f"browser tests skipped: {MISSING}")


@pytest.fixture(scope="session")
def build_dir() -> Path:
    BUILD_DIR.mkdir(parents=True, exist_ok=True)
    return BUILD_DIR


@pytest.fixture(scope="session")
def jupyter_server(tmp_path_factory):
    """A running ``jupyter lab`` (JupyterLab at /lab, Notebook 7 at /notebooks)."""
    require_browser()
    server = JupyterServer(tmp_path_factory.mktemp("jupyter"))
    # Notebooks copied as root/notebooks/x.ipynb find the tutorial data at ../data.
    (server.root / "data").symlink_to(REPO_ROOT / "data", target_is_directory=True)
    t0 = time.monotonic()
    server.start()
    print(f"\n[browser] Jupyter server on port {server.port} ready in {time.monotonic() - t0:.1f} s")
    yield server
    server.stop()


@pytest.fixture(scope="session")
def browser(playwright_instance):
    """One headless Chromium (SwiftShader WebGL) for the whole session."""
    require_browser()
    from igltut._browser import launch

    b = launch(playwright_instance)
    yield b
    b.close()


def _timings_path() -> Path:
    """build/browser/timings.txt, or timings-gw0.txt ... for each pytest-xdist worker."""
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    return BUILD_DIR / (f"timings-{worker}.txt" if worker else "timings.txt")


@pytest.fixture(scope="session")
def timings_file(build_dir):
    path = _timings_path()
    path.write_text("")
    return path


@pytest.fixture
def record_timing(timings_file, request):
    """record_timing("what", seconds): print and append to build/browser/timings.txt."""
    def record(what: str, seconds: float) -> None:
        line = f"{request.node.name}: {what}: {seconds:.2f} s"
        print(f"[browser] {line}")
        with open(timings_file, "a") as f:
            f.write(line + "\n")
    return record


@pytest.fixture
def notebook_file(tmp_path):
    """notebook_file(cells, name="x.ipynb") -> Path of a fresh notebook in tmp_path."""
    def write(cells, name: str = "test.ipynb") -> Path:
        return make_notebook(tmp_path / name, cells)
    return write


def _report(run) -> None:
    line = (f"{run.label} ({run.frontend} {run.path}): open {run.timings['open']:.1f} s, "
            f"run all + first frames {run.timings['total']:.1f} s, {len(run.views)} views")
    print(f"\n[browser] {line}")
    with open(_timings_path(), "a") as f:
        f.write(line + "\n")
    for kind in ("pythreejs", "jupyter", "anywidget-late", "other"):
        errs = run._errors_of(kind)
        if errs:
            print(f"[browser] {run.label}: console errors from {kind}: "
                  f"{[e['text'][:200] for e in errs]}")


@pytest.fixture(scope="session")
def notebook_runner(browser, jupyter_server, timings_file):
    """Session-wide NotebookRunner: ``notebook_runner.run(path, frontend=...)`` for
    module-scoped fixtures that run one notebook and share it between tests;
    ``notebook_runner.close(run)`` when done."""
    runner = NotebookRunner(browser, jupyter_server, on_run=_report)
    yield runner
    runner.close_all()


@pytest.fixture
def run_notebook(notebook_runner, request):
    """run_notebook(path, frontend="lab"|"notebook", subdir="", timeout=180) -> NotebookRun,
    closed (page and kernel) after the test."""
    opened = []

    def run(path, frontend: str = "lab", **kw):
        kw.setdefault("label", f"{request.node.name}-{frontend}")
        r = notebook_runner.run(path, frontend=frontend, **kw)
        opened.append(r)
        return r

    yield run
    for r in opened:
        notebook_runner.close(r)
