"""Viewer.add_text: the scene's text objects, their options, the saved page's payload and the live overlay."""

import json
import re

import numpy as np
import pytest

import igltut
from _meshes import grid
from igltut.viewer import html, options as opts
from igltut.viewer.labels import LabelOverlay, overlay_items
from igltut.viewer.scene import Scene

from test_html_export import EVIL, array, decode_views

V, F = grid(1, 1)  # 4 vertices, 2 faces


def test_add_text_stores_positions_and_strings():
    s = Scene()
    s.add_mesh(V, F)
    oid = s.add_text(V, ["a", 1, np.int64(2), 2.5], text_size=18, text_color="red")
    t = s.get(oid)
    assert t.kind == "text" and t.vertices.dtype == np.float32 and t.vertices.shape == (4, 3)
    assert t.labels == ["a", "1", "2", "2.5"]
    assert s.summary() == "Viewer 600x600: mesh 0 (4 vertices, 2 faces; #f2c84b); text 1 (4 labels, red 18px)"
    assert t.css().startswith("position:absolute;left:0;top:0;color:#ff0000;font:18px/1 sans-serif;")
    two_d = s.add_text(V[:2, :2], ["p", "q"])
    assert s.get(two_d).vertices[:, 2].tolist() == [0.0, 0.0]
    assert s.get(two_d).summary() == "2 labels, black 14px"


def test_text_counts_in_the_camera_frame():
    s = Scene()
    s.add_text([[0, 0, 0], [10, 0, 0]], ["a", "b"])
    lo, hi = s.bounds()
    assert lo.tolist() == [0, 0, 0] and hi.tolist() == [10, 0, 0]


@pytest.mark.parametrize("args, kwargs, error, words", [
    ((V, ["a", "b"]), {}, ValueError, ["labels has 2", "positions has 4"]),
    ((V, "abcd"), {}, TypeError, ["labels", "list of strings"]),
    ((V, ["a", None, "c", "d"]), {}, TypeError, ["labels[1]"]),
    ((V, ["a", True, "c", "d"]), {}, TypeError, ["labels[1]"]),
    ((np.zeros((4, 4)), list("abcd")), {}, ValueError, ["positions", "(n, 3)"]),
    ((V, list("abcd")), {"text_size": 2}, ValueError, ["text_size", "4..200"]),
    ((V, list("abcd")), {"text_colour": "red"}, ValueError, ["text_color"]),
    ((V, list("abcd")), {"text_color": "nocolour"}, ValueError, ["text_color"]),
])
def test_add_text_errors(args, kwargs, error, words):
    with pytest.raises(error) as e:
        Scene().add_text(*args, **kwargs)
    for w in words:
        assert w in str(e.value)


def test_text_options_are_declared_for_text_only():
    for name, default in (("text_color", "black"), ("text_size", 14)):
        assert opts.OPTIONS[name].default == default and opts.OPTIONS[name].scopes == (opts.TEXT,)
    assert opts.resolve(opts.TEXT, {"text_size": 9})["text_size"] == 9.0
    assert "text_size" not in opts.resolve(opts.MESH, {"text_size": 9})  # a shading dict may carry it


def test_update_moves_text_and_rejects_colours():
    s = Scene()
    oid = s.add_text(V, list("abcd"))
    assert s.update_object(oid, vertices=V + 1) == {"vertices"}
    np.testing.assert_array_equal(s.get(oid).vertices, (V + 1).astype(np.float32))
    with pytest.raises(ValueError, match="only vertices"):
        s.update_object(oid, colors="red")
    with pytest.raises(ValueError, match="rows"):
        s.update_object(oid, vertices=V[:2])
    with pytest.raises(ValueError, match="text"):
        s.add_animation(vertices=[V, V], oid=oid)


def test_saved_page_carries_labels_as_escaped_json():
    s = Scene()
    s.add_mesh(V, F)
    s.add_text(V, ["0", "1", EVIL, "<img src=x onerror=alert(2)>"], text_color="blue")
    text = html.page([s])
    assert "alert(1)</script>" not in text and "<img src=x" not in text
    (meta, blob), = decode_views(text)
    (obj,) = [o for o in meta["views"][0]["objects"] if o["kind"] == "text"]
    assert obj["labels"] == ["0", "1", EVIL, "<img src=x onerror=alert(2)>"]
    assert obj["css"] == s.get(1).css() and "color:#0000ff" in obj["css"]
    np.testing.assert_array_equal(array(blob, obj["positions"]), V.astype(np.float32))
    js = (html.STATIC / "igltut-view.js").read_text()
    assert "span.textContent = text" in js and "innerHTML" not in js


def test_widget_overlay_holds_the_labels_and_follows_updates():
    p = igltut.Viewer()
    p.add_mesh(V, F)
    view = p._view
    assert view.labels is None  # no text, no overlay widget
    oid = p.add_text(V, ["<b>0</b>", "1", "2", "3"], text_size=20)
    overlay = view.labels
    assert isinstance(overlay, LabelOverlay) and view.body.children[0] is overlay
    assert overlay.camera is view.camera and (overlay.width, overlay.height) == (600, 600)
    (item,) = overlay.items
    assert item["labels"] == ["<b>0</b>", "1", "2", "3"] and item["positions"] == V.tolist()
    assert "font:20px/1" in item["css"]
    p.update_object(oid, vertices=V * 2)
    assert overlay.items[0]["positions"] == (V * 2).tolist()
    p.add_text([[0.5, 0.5, 0]], ["c"], text_color="red")
    assert [len(i["labels"]) for i in overlay.items] == [4, 1]
    p.remove_object(oid)
    assert overlay_items(p.scene.objects) == overlay.items and len(overlay.items) == 1
    assert "textContent = text" in LabelOverlay._esm.default_value and "innerHTML" not in LabelOverlay._esm.default_value


def test_text_in_a_view_built_after_adding():
    p = igltut.plot(V, F, c=np.arange(4.0))
    p.add_text(V, list("abcd"))
    assert p._view.labels is not None and p._view.labels.items[0]["labels"] == list("abcd")
    assert re.search(r"text 1 \(4 labels, black 14px\)", p.summary())
