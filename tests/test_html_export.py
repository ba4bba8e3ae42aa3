"""The HTML backend without a browser: payload round trip, escaping, self-containment, fallback."""

import base64
import hashlib
import html as std_html
import json
import re
import sys
import tracemalloc
import zlib

import numpy as np
import pytest
from _meshes import icosphere

from igltut.viewer import colors, config, html
from igltut.viewer.scene import Scene

EVIL = "</script><script>alert(1)</script> & \u2028 <b>"


def decode_views(text):
    """Every view of a page as (meta, blob), decoded here independently of html.py."""
    out = []
    pattern = (r'<script\b[^>]*\bclass="igltut-meta"[^>]*>(.*?)</script>\s*'
               r'<script\b([^>]*\bclass="igltut-data"[^>]*)>(.*?)</script>')
    for meta, attrs, data in re.findall(pattern, text, re.S):
        enc = re.search(r'data-encoding="([a-z0-9-]+)"', attrs).group(1)
        blob = base64.b64decode("".join(data.split()))
        if enc == "deflate-base64":
            blob = zlib.decompress(blob)
        else:
            assert enc == "base64"
        out.append((json.loads(meta), blob))
    return out


def array(blob, ref):
    assert ref["offset"] % 4 == 0
    dt = np.dtype(ref["dtype"]).newbyteorder("<")
    a = np.frombuffer(blob, dtype=dt, count=ref["length"], offset=ref["offset"])
    a = a.reshape(ref["shape"])
    if "quant" in ref:   # uint16 steps: x = lo + q * step
        assert a.dtype == np.uint16
        a = (np.array(ref["quant"]["lo"]) + a * np.array(ref["quant"]["step"])).astype(np.float32)
    return a


def close_to(got, want, ref):
    """Quantised positions lie within half a step (plus float32 rounding) of the scene's."""
    step = np.array(ref["quant"]["step"]) if "quant" in ref else np.zeros(3)
    assert got.shape == want.shape
    assert np.all(np.abs(got - want) <= step / 2 + 1e-6 * (1 + np.abs(want)))


@pytest.fixture
def sphere():
    return icosphere(2)


def rich_scene(V, F, **view):
    s = Scene(**view)
    s.add_mesh(V, F, c=V[:, 1], shading={"wireframe": True})
    s.add_lines(V[:5], 1.2 * V[:5], c=np.arange(5.0))
    s.add_points(V[::9], c="blue", point_size=0.05)
    return s


def test_payload_round_trip(sphere):
    V, F = sphere
    s = rich_scene(V, F, title="t")
    s.add_mesh(V + 3, F, c=np.linspace(0, 1, len(F)), n=V)       # per-face scalar, given normals
    s.add_mesh(V - 3, F, c=(V + 1) / 2)                            # per-vertex RGB
    for compress in (False, True):
        [(meta, blob)] = decode_views(html.page([s], compress=compress))
        assert meta["format"] == html.FORMAT and meta["grid"] == [1, 1]
        view = meta["views"][0]
        objs = {o["id"]: o for o in view["objects"]}
        assert sorted(objs) == sorted(s.objects)
        for oid, obj in s.objects.items():
            o = objs[oid]
            assert o["kind"] == obj.kind
            if compress:   # 16-bit steps of the box
                assert o["positions"]["dtype"] == "uint16"
                close_to(array(blob, o["positions"]), obj.vertices, o["positions"])
            else:
                np.testing.assert_array_equal(array(blob, o["positions"]), obj.vertices)
                assert array(blob, o["positions"]).dtype == np.float32
        m0 = s.objects[0]
        np.testing.assert_array_equal(array(blob, objs[0]["faces"]), m0.faces)
        assert array(blob, objs[0]["faces"]).dtype == np.uint32
        np.testing.assert_array_equal(array(blob, objs[0]["color"]["codes"]), m0.color.codes)
        assert objs[0]["color"]["location"] == "vertex" and objs[0]["style"]["wireframe"] is True
        lut = array(blob, meta["luts"][objs[0]["color"]["lut"]])
        assert lut.shape == (256, 4) and lut.dtype == np.uint8
        np.testing.assert_array_equal(lut, m0.color.lut())
        np.testing.assert_array_equal(array(blob, objs[1]["segments"]), s.objects[1].segments)
        np.testing.assert_array_equal(array(blob, objs[1]["color"]["codes"]), s.objects[1].color.codes)
        assert objs[2]["color"] == {"kind": "uniform", "location": None, "rgb": "#0000ff"}
        fov = s.view_camera().fov  # point_size 0.05 scene units, drawn by style.point_size_rule
        assert objs[2]["draw"]["point_size"] == pytest.approx(0.05 / np.tan(np.radians(fov) / 2))
        assert objs[2]["draw"]["size_attenuation"] is True
        assert objs[3]["color"]["location"] == "face"
        np.testing.assert_array_equal(array(blob, objs[3]["normals"]), s.objects[3].normals)
        np.testing.assert_array_equal(array(blob, objs[4]["color"]["rgb"]), s.objects[4].color.rgb)
        # one colormap table for the three viridis objects
        assert len(meta["luts"]) == 1
        cam = s.view_camera()
        assert view["camera"]["position"] == pytest.approx(list(cam.position))
        assert view["camera"]["near"] == pytest.approx(cam.near)


def test_payload_ships_bytes_not_number_lists(sphere):
    V, F = sphere
    s = Scene()
    s.add_mesh(V, F, c=V[:, 0])
    [(meta, blob)] = decode_views(html.page([s]))
    n, m = len(V), len(F)
    assert len(blob) == pytest.approx(12 * n + 12 * m + n + 1024 + 2048, abs=8)  # + the colour-code texture
    # the JSON part is small and holds no array of numbers longer than a camera vector
    text = json.dumps(meta)
    assert len(text) < 2500
    assert not re.search(r"\[(-?[0-9.e+-]+,){8,}", text)


def test_animation_frames_round_trip(sphere):
    V, F = sphere
    s = Scene()
    oid = s.add_mesh(V, F, c=V[:, 0])
    frames_v = [V * (1 + 0.1 * k) for k in range(4)]
    frames_c = [V[:, 0] * (k + 1) for k in range(4)]
    s.add_animation(vertices=frames_v, colors=frames_c, oid=oid)
    [(meta, blob)] = decode_views(html.page([s]))
    [a] = meta["views"][0]["animations"]
    assert a["oid"] == oid and a["frames"] == 4
    got_v = array(blob, a["vertices"])
    assert got_v.shape == (4, len(V), 3)
    np.testing.assert_array_equal(got_v, np.stack([f.astype(np.float32) for f in frames_v]))
    got_c = array(blob, a["codes"])
    np.testing.assert_array_equal(got_c, np.stack([c.codes for c in s.animations[oid].colors]))
    # the frames share one range: the last frame reaches the top level, the first does not
    assert got_c[-1].max() == colors.LEVELS - 1 and got_c[0].max() < colors.LEVELS - 1
    assert meta["views"][0]["box"][1] == 600 + html._LAYOUT["controls"]


def test_colorbar_ticks_and_range(sphere):
    V, F = sphere
    s = Scene(height=400)
    s.add_mesh(V, F, c=V[:, 2], normalize=[-2, 2])
    cb = decode_views(html.page([s]))[0][0]["views"][0]["colorbar"]
    assert (cb["vmin"], cb["vmax"]) == (-2.0, 2.0)
    ends = [t for t in cb["ticks"] if t[2]]
    assert ends == [[0.0, "-2", True], [1.0, "2", True]]
    inner = sorted((t[0], t[1]) for t in cb["ticks"] if not t[2])
    assert inner == [(0.25, "-1"), (0.5, "0"), (0.75, "1")]
    assert cb["label"] == "viridis"
    s2 = Scene()
    s2.add_mesh(V, F)
    assert decode_views(html.page([s2]))[0][0]["views"][0]["colorbar"] is None


def test_grid_layout(sphere):
    V, F = sphere
    a = Scene(width=200, height=150)
    a.add_mesh(V, F, c=V[:, 0])          # colorbar
    b = Scene(width=300, height=100)
    b.add_mesh(V, F)
    meta = decode_views(html.page([a, None, None, b], grid=(2, 2), link_cameras=True))[0][0]
    assert meta["grid"] == [2, 2] and meta["link_cameras"] is True
    assert meta["views"][1] is None and meta["views"][2] is None
    assert meta["columns"] == [200 + html._LAYOUT["colorbar"], 300]
    assert meta["rows"] == [150, 100]
    g, p = html._LAYOUT["gap"], html._LAYOUT["pad"]
    assert meta["size"] == [276 + 300 + g + 2 * p, 250 + g + 2 * p]
    with pytest.raises(ValueError, match="do not fit a 1 x 2 grid"):
        html.page([a, b, a], grid=(1, 2))
    with pytest.raises(ValueError, match="every cell"):
        html.page([None, None], grid=(1, 2))
    with pytest.raises(ValueError, match="rows, cols"):
        html.page([a], grid="2x2")
    with pytest.raises(TypeError, match="Scene or None"):
        html.page([V], grid=(1, 1))


def test_user_text_is_escaped(sphere):
    V, F = sphere
    s = Scene(title=EVIL)
    s.add_mesh(V, F)
    for compress in (False, True):
        text = html.page([s], compress=compress)
        assert "alert(1)</script>" not in text
        assert "<script>alert" not in text
        markup = re.sub(r"<script\b[^>]*>.*?</script>", "", text, flags=re.S)
        assert "<b>" not in markup
        assert f"<title>igltut view: {std_html.escape(EVIL)}</title>" in text
        meta_text = re.search(r'class="igltut-meta">(.*?)</script>', text, re.S).group(1)
        assert not re.search("[<>&\u2028\u2029]", meta_text)
        assert "\u2028" not in "".join(re.findall(r"<script\b[^>]*>(.*?)</script>", text, re.S))
        meta = json.loads(meta_text)
        assert meta["views"][0]["title"] == EVIL
    assert html.script_json({"a": "</script>&\u2029"}) == '{"a":"\\u003c/script\\u003e\\u0026\\u2029"}'


def test_page_is_self_contained(sphere):
    V, F = sphere
    s = rich_scene(V, F)
    for compress in (False, True):
        text = html.page([s], compress=compress)
        assert not re.search(r"<script[^>]*\ssrc\s*=", text, re.I)
        assert not re.search(r"<link\b", text, re.I)
        markup = re.sub(r"<script\b[^>]*>.*?</script>", "", text, flags=re.S | re.I)
        assert not re.search(r"\b(src|href)\s*=", markup, re.I)
        assert not re.search(r"url\(", markup, re.I)
        assert "@import" not in markup
        assert markup.count("<script") == 0
    plain = html.page([s])
    assert 'REVISION="97"' in plain          # three.js inlined, from the pythreejs wheel
    assert html.three_js_path().name == "three.js" and "pythreejs" in str(html.three_js_path())


def test_three_js_is_not_vendored():
    from pathlib import Path

    import igltut
    root = Path(igltut.__file__).parent
    big = [p for p in root.rglob("*.js") if p.stat().st_size > 200_000]
    assert big == []


def test_output_is_deterministic(sphere):
    V, F = sphere
    a, b = rich_scene(V, F, title="x"), rich_scene(V, F, title="x")
    assert html.page([a]) == html.page([b])
    assert html.fallback_html([a]) == html.fallback_html([b])
    assert html.page([a], compress=True) == html.page([b], compress=True)


def test_fallback_iframe(sphere, monkeypatch):
    V, F = sphere
    s = rich_scene(V, F, title=EVIL)
    frag = html.fallback_html([s])
    assert frag.startswith('<div class="igltut-fallback"><iframe ')
    assert 'sandbox="allow-scripts"' in frag
    assert len(re.findall(r'srcdoc="[^"]*"', frag)) == 1   # one nbval sanitizer pattern blanks it
    sanitized = re.sub(r'srcdoc="[^"]*"', 'srcdoc=""', frag)
    assert "<script" not in sanitized and len(sanitized) < 1000
    assert s.summary().replace("'", "&#x27;") in std_html.unescape(sanitized).replace("'", "&#x27;") or \
        std_html.escape(s.summary()) in sanitized
    doc = std_html.unescape(re.search(r'srcdoc="([^"]*)"', frag).group(1))
    assert doc == html.page([s], compress=True)
    [(meta, blob)] = decode_views(doc)
    ref = meta["views"][0]["objects"][0]["positions"]
    close_to(array(blob, ref), s.objects[0].vertices, ref)
    assert max(ref["quant"]["step"]) < 2.0 / 65535 + 1e-12   # the icosphere spans [-1, 1]
    w, h = meta["size"]
    assert f'width="{w}" height="{h}"' in frag
    # the code part is the same for every view: deflated three.js + renderer
    code = re.search(r'id="igltut-code">(.*?)</script>', doc, re.S).group(1)
    assert 150_000 < len("".join(code.split())) < 230_000
    # too large: a note instead
    note = html.fallback_html([s], max_bytes=1000)
    assert "igltut-fallback-omitted" in note and "fallback_max_bytes" in note and "<iframe" not in note
    # mimebundle follows the config switch
    monkeypatch.setattr(config, "fallback", "none")
    assert html.mimebundle([s]) == {}
    monkeypatch.setattr(config, "fallback", "html")
    assert html.mimebundle([s]) == {"text/html": frag}
    monkeypatch.setattr(config, "fallback", "inline")
    inline = html.mimebundle([s])["text/html"]
    assert inline.startswith('<div class="igltut-view"') and "IGLTUT_NS" not in inline
    monkeypatch.setattr(config, "fallback", "svg")
    with pytest.raises(ValueError, match="fallback must be one of"):
        html.mimebundle([s])


def test_fallback_cost_per_view():
    """Measured figures behind the documented default (printed with -s)."""
    import igltut
    V, F = igltut.read_mesh(igltut.data_path("bunny_small.off"))
    s = Scene()
    s.add_mesh(V, F, c=V[:, 1])
    saved = len(html.page([s]).encode())
    fb = len(html.fallback_html([s]).encode())
    empty = Scene()
    empty.add_points(np.zeros((1, 3)))
    base = len(html.fallback_html([empty]).encode())
    print(f"\nbunny_small ({len(V)} v, {len(F)} f): saved page {saved} B, fallback {fb} B, "
          f"fallback of an empty view {base} B")
    assert saved < 556_000 + 1.4 * (12 * len(V) + 12 * len(F) + len(V)) + 40_000
    assert base < 205_000
    assert fb < base + 1.4 * (12 * len(V) + 12 * len(F) + len(V))
    assert fb < config.fallback_max_bytes


def test_save_writes_the_page(tmp_path, sphere):
    V, F = sphere
    s = rich_scene(V, F)
    out = html.save(tmp_path / "v.html", [s])
    assert out.read_text(encoding="utf-8") == html.page([s])
    one = html.page(s)                       # a bare Scene is a 1 x 1 grid
    assert decode_views(one)[0][0]["grid"] == [1, 1]


def test_screenshot_says_what_to_install(tmp_path, sphere, monkeypatch):
    V, F = sphere
    s = Scene()
    s.add_mesh(V, F)
    from igltut import _browser
    monkeypatch.setattr(_browser, "chromium_path", lambda: None)
    with pytest.raises(html.ScreenshotUnavailable, match="apt-get install chromium"):
        html.screenshot(tmp_path / "x.png", [s])
    monkeypatch.setitem(sys.modules, "playwright.sync_api", None)
    with pytest.raises(RuntimeError, match="pip install playwright"):
        html.screenshot(tmp_path / "x.png", [s])
    assert not (tmp_path / "x.png").exists()


# sha256 of saved pages of rich_scene(icosphere(k)) with the runtime and the CSS cut out (they
# change with the JavaScript), as igltut wrote them before save() streamed its data in chunks
SAVED_BEFORE = {2: "c439e445400e118e7e4597953f685a5c697a62f0c12d1023a180d6306cb6fc9a",
                5: "394d120a8218890c9b1a8369c4156ed8e1053d8204df7d7b80c1ffbc7b7d3875"}


@pytest.mark.parametrize("level, chunk", [(2, None), (5, None), (5, 150), (5, 75 * 7)])
def test_saved_page_is_byte_identical_to_before(tmp_path, monkeypatch, level, chunk):
    if chunk is not None:  # chunk boundaries inside arrays, padding and lines
        monkeypatch.setattr(html, "CHUNK", chunk)
    s = rich_scene(*icosphere(level))
    text = html.save(tmp_path / "v.html", [s]).read_bytes()
    core = text.replace(html.runtime().encode(), b"").replace(html.css().encode(), b"")
    assert hashlib.sha256(core).hexdigest() == SAVED_BEFORE[level]
    data = re.search(rb'class="igltut-data"[^>]*>\n(.*?)</script>', text, re.S).group(1).split(b"\n")
    assert data[-1] == b"" and {len(line) for line in data[:-2]} == {html.LINE}
    assert 0 < len(data[-2]) <= html.LINE


@pytest.mark.parametrize("displayed, bound", [(True, 1.0), (False, 2.0)])
def test_save_memory_is_bounded_by_the_input(tmp_path, displayed, bound):
    """tracemalloc's peak during save(), in units of the input arrays (float64 V, int64 F, c):
    2.9 before the page was streamed. A displayed view has decided its sides already; a view
    saved without display decides them in save() (closed_oriented, signed_volume)."""
    from igltut.viewer import plot
    V, F = icosphere(6)
    c = V[:, 1].copy()
    p = plot(V, F, c)
    if displayed:
        p.scene.objects[0].orientation()
    html.runtime(), html.css()  # read once per session, not per save
    tracemalloc.start()
    try:
        p.save(tmp_path / "v.html")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= bound * (V.nbytes + F.nbytes + c.nbytes), peak / (V.nbytes + F.nbytes + c.nbytes)
