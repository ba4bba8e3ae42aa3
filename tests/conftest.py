"""Fixtures shared by every test directory.

Playwright's sync API runs an event loop in the thread that starts it, and a
second ``sync_playwright()`` in the same thread fails ("Sync API inside the
asyncio loop"). So the whole test session shares ONE Playwright instance:
the browser tests under tests/browser, the export tests and the site tests
all launch their Chromium through it.
"""

import os

import pytest

# No progress display (igltut/_progress.py) in the tests, nor in the kernels nbval starts (they
# inherit this environment): a call slowed down by a loaded machine must not add outputs.
os.environ.setdefault("IGLTUT_PROGRESS", "0")


@pytest.fixture(scope="session")
def playwright_instance():
    """The session's Playwright (sync API), started on first use."""
    sync_api = pytest.importorskip("playwright.sync_api")
    pw = sync_api.sync_playwright().start()
    yield pw
    pw.stop()


@pytest.fixture(autouse=True)
def fresh_buffer_store(monkeypatch):
    """Each test starts with an empty store of shared buffers (igltut.viewer.widget.buffers):
    a view left by an earlier test must not share, and so copy on write, a test's buffers."""
    try:
        from igltut.viewer import widget
    except ImportError:  # pragma: no cover - the viewer's dependencies are missing
        return
    monkeypatch.setattr(widget, "buffers", widget.BufferStore())
