"""The fallback policy: which front end gets the HTML page beside the widget (see igltut/viewer/config.py)."""

import sys
import types

import pytest

import igltut
from _meshes import icosphere
from igltut.viewer import config, html
from igltut.viewer.scene import Scene

V, F = icosphere(1)


@pytest.fixture
def auto(monkeypatch):
    monkeypatch.setattr(config, "fallback", "auto")
    monkeypatch.delenv("VSCODE_PID", raising=False)
    monkeypatch.delitem(sys.modules, "google.colab", raising=False)
    return monkeypatch


def _scene():
    s = Scene()
    s.add_mesh(V, F, c=V[:, 0])
    return s


def test_auto_is_the_default_without_the_environment_variable(monkeypatch):
    import importlib
    monkeypatch.delenv("IGLTUT_FALLBACK", raising=False)
    fresh = importlib.reload(config)
    try:
        assert fresh.fallback == "auto"
    finally:
        importlib.reload(config)


def test_jupyter_gets_no_fallback(auto):
    assert config.frontend() == "jupyter"
    assert config.effective_fallback() == "none"
    assert html.mimebundle([_scene()]) == {}
    bundle = igltut.plot(V, F, V[:, 0])._repr_mimebundle_()
    assert set(bundle) == {"text/plain", "application/vnd.jupyter.widget-view+json"}


@pytest.mark.parametrize("where", ["vscode", "colab"])
def test_vscode_and_colab_get_the_html_page(auto, where):
    if where == "vscode":
        auto.setenv("VSCODE_PID", "4242")
    else:
        auto.setitem(sys.modules, "google.colab", types.ModuleType("google.colab"))
    assert config.frontend() == where
    assert config.effective_fallback() == "html"
    s = _scene()
    assert html.mimebundle([s]) == {"text/html": html.fallback_html([s])}
    bundle = igltut.plot(V, F, V[:, 0])._repr_mimebundle_()
    assert bundle["text/html"].startswith('<div class="igltut-fallback"><iframe')


def test_an_explicit_setting_wins_over_the_front_end(auto):
    auto.setenv("VSCODE_PID", "4242")
    auto.setattr(config, "fallback", "none")
    assert html.mimebundle([_scene()]) == {}
    auto.delenv("VSCODE_PID")
    auto.setattr(config, "fallback", "html")
    assert "text/html" in html.mimebundle([_scene()])
