"""The static site: notebooks executed, converted, views embedded; nothing asks the network."""

import contextlib
import json
import os
import re

import nbformat
import numpy as np
import pytest

import igltut
from igltut import site
from test_html_export import array, close_to, decode_views

# Builds a site by executing notebooks, and draws it in Chromium: `make test`, not `make check`.
pytestmark = [pytest.mark.slow, pytest.mark.browser]

CELLS = [
    ("markdown", "# Curvature, offline\n\nThe angle defect $K_i = 2\\pi - \\sum_j \\theta_{ij}$.\n\n"
                 "![local picture](data:image/gif;base64,R0lGODlhAQABAIAAAP///wAAACH5BAEAAAAALAAAAAABAAEAAAICRAEAOw==)"),
    ("code", "import numpy as np\n"
             "import igltut\n"
             "from IPython.display import display\n"
             "from igltut.viewer.scene import Scene\n"
             "from igltut.viewer import html, config\n"
             "V, F = igltut.read_mesh(igltut.data_path('bunny_small.off'))\n"
             "print(config.fallback)"),
    ("code", "s = Scene(title='bunny <y>')\n"
             "s.add_mesh(V, F, c=V[:, 1])\n"
             "display({'text/plain': s.summary(), **html.mimebundle([s])}, raw=True)"),
    ("code", "import ipywidgets\nipywidgets.IntSlider(value=3)"),
    ("code", "a = Scene(width=300, height=300)\n"
             "oid = a.add_mesh(V, F, c=V[:, 0])\n"
             "a.add_animation(vertices=[V * (1 + 0.1 * k) for k in range(4)], oid=oid)\n"
             "b = Scene(width=300, height=300)\n"
             "b.add_lines(V[:200], V[:200] + [0.02, 0, 0], c='red')\n"
             "display({'text/plain': 'grid', **html.mimebundle([a, b], grid=(1, 2))}, raw=True)"),
]


def make_notebook(path, cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell(src) if kind == "markdown" else nbformat.v4.new_code_cell(src)
                for kind, src in cells]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("site")
    nbdir = root / "notebooks"
    nbdir.mkdir()
    make_notebook(nbdir / "01-curvature.ipynb", CELLS)
    make_notebook(nbdir / "02-empty.ipynb", [("markdown", "Text only, no heading.")])
    out = root / "build" / "site"
    log = []
    chapters = site.build(nbdir, out, timeout=300, log=log.append)
    return out, chapters, log


def test_site_pages_and_index(built):
    out, chapters, log = built
    assert chapters == [("01-curvature.html", "Curvature, offline", 2), ("02-empty.html", "02-empty", 0)]
    index = (out / "index.html").read_text()
    assert '<a href="01-curvature.html">Curvature, offline</a>' in index
    assert '<a href="02-empty.html">02-empty</a>' in index
    assert sorted(p.name for p in out.iterdir()) == ["01-curvature.html", "02-empty.html", "index.html", "mathjax"]
    assert any("01-curvature.html" in line and "2 views" in line for line in log)
    assert any("copied MathJax" in line for line in log)


def test_site_copies_only_the_mathjax_it_loads(built):
    out, _, _ = built
    mj = out / "mathjax"
    for name in ("MathJax.js", "config/TeX-AMS-MML_HTMLorMML-full.js", "extensions/TeX/boldsymbol.js",
                 "jax/output/HTML-CSS/fonts/STIX-Web/fontdata.js", "jax/element/mml/optable/Arrows.js",
                 "fonts/HTML-CSS/STIX-Web/woff/STIXMathJax_Main-Regular.woff", "LICENSE"):
        assert (mj / name).is_file(), name
    for name in ("localization", "extensions/a11y", "jax/output/SVG", "config/Safe.js"):
        assert not (mj / name).exists(), name
    size = sum(f.stat().st_size for f in mj.rglob("*") if f.is_file())
    assert 1e6 < size < 3e6, size
    # a rebuild replaces the copy rather than piling up stale files
    (mj / "stale.js").write_text("")
    site.copy_mathjax(out)
    assert not (mj / "stale.js").exists()


def test_site_page_embeds_the_views_offline(built):
    out, _, _ = built
    page = (out / "01-curvature.html").read_text()
    assert site.network_references(page) == []
    # the one script loaded from a file is the site's own MathJax, by a relative URL
    assert re.findall(r"<script[^>]*\ssrc\s*=\s*[\"']?([^\"' >]+)", page, re.I) == [
        "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"]
    for marker in ("cdnjs", "unpkg", "jsdelivr", "require.min.js", "tex-chtml", "mathjax.org"):
        assert marker not in page
    assert "application/vnd.jupyter.widget-state+json" not in page
    assert page.count('REVISION="97"') == 1          # three.js once per page
    assert page.count('class="igltut-view"') == 2
    views = decode_views(page)
    assert [m["grid"] for m, _ in views] == [[1, 1], [1, 2]]
    V, F = igltut.read_mesh(igltut.data_path("bunny_small.off"))
    meta, blob = views[0]
    obj = meta["views"][0]["objects"][0]
    close_to(array(blob, obj["positions"]), V.astype(np.float32), obj["positions"])
    np.testing.assert_array_equal(array(blob, obj["faces"]), F.astype(np.uint32))
    assert meta["views"][0]["title"] == "bunny <y>"
    anim = views[1][0]["views"][0]["animations"][0]
    assert anim["frames"] == 4 and array(views[1][1], anim["vertices"]).shape == (4, len(V), 3)
    # the kernel ran with inline views; the slider widget fell back to its text
    assert ">inline" in page
    assert "IntSlider(value=3" in page
    # the TeX reaches the page as source, for MathJax to typeset
    assert "$K_i = 2\\pi - \\sum_j \\theta_{ij}$" in page


def test_network_reference_guard():
    assert site.network_references('<script src="https://cdn.x/y.js"></script>') != []
    assert site.network_references('<link rel="stylesheet" href="//fonts.x/css">') != []
    assert site.network_references('<img src="http://x/y.png">') != []
    assert site.network_references("<style>@import url('https://x/a.css');</style>") != []
    assert site.network_references("<script src='//cdn.x/y.js'></script>") != []
    assert site.network_references('<script type="text/javascript" src=HTTPS://cdn.x/y.js></script>') != []
    assert site.network_references('<a href="https://libigl.github.io">libigl</a>') == []
    assert site.network_references('<script src="mathjax/MathJax.js?config=X"></script>') == []
    assert site.network_references('<script>var u = "https://x/y.js";</script>') == []


def test_failing_cell_stops_the_build(tmp_path):
    from nbclient.exceptions import CellExecutionError
    nbdir = tmp_path / "nb"
    nbdir.mkdir()
    make_notebook(nbdir / "bad.ipynb", [("code", "1 / 0")])
    with pytest.raises(CellExecutionError, match="ZeroDivisionError"):
        site.build(nbdir, tmp_path / "out", timeout=120, log=lambda m: None)
    assert os.environ.get("IGLTUT_FALLBACK") in (None, "html", "none", "inline")


def _needs_chromium():
    from igltut import _browser
    if _browser.chromium_path() is None and not os.environ.get("CI"):
        pytest.skip("no Chromium at /usr/bin/chromium (apt-get install chromium)")


# Where a page may "request" from: its own files, data: URLs, and about:blank
# (MathJax's HTML-CSS output declares a blank @font-face at url(about:blank)).
LOCAL = ("file:", "data:", "about:blank")


def test_site_pages_draw_offline_in_chromium(built, playwright_instance):
    _needs_chromium()
    from igltut import _browser
    out, _, _ = built
    with contextlib.nullcontext(playwright_instance) as p:
        browser = _browser.launch(p)
        try:
            page = browser.new_page(device_scale_factor=1)
            requests, errors = [], []
            page.route("**/*", lambda r: r.continue_() if r.request.url.startswith(("file:", "data:"))
                       else r.abort())
            page.on("request", lambda r: requests.append(r.url))
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto((out / "01-curvature.html").as_uri())
            page.wait_for_function("document.body && document.body.dataset.ready === '1'", timeout=20_000)
            assert page.locator("canvas.igltut-canvas").count() == 3
            from PIL import Image
            import io
            for i in range(3):
                px = np.asarray(Image.open(io.BytesIO(
                    page.locator("canvas.igltut-canvas").nth(i).screenshot())).convert("RGB")).astype(int)
                assert (np.abs(px - 255).sum(axis=2) > 12).mean() > 0.02
            assert page.locator("input.igltut-slider").count() == 1
            page.goto((out / "index.html").as_uri())
            page.click("text=Curvature, offline")
            page.wait_for_function("document.body && document.body.dataset.ready === '1'", timeout=20_000)
            assert all(u.startswith(LOCAL) for u in requests), requests
            assert errors == []
        finally:
            browser.close()


def test_site_typesets_tex_offline_in_chromium(tmp_path, playwright_instance):
    _needs_chromium()
    from igltut import _browser
    nbdir = tmp_path / "nb"
    nbdir.mkdir()
    make_notebook(nbdir / "math.ipynb", [(
        "markdown", "# Gauss\n\nThe Gaussian curvature $K = \\kappa_1 \\kappa_2$ integrates to\n\n"
                    "$$\\int_S K \\, dA = 2\\pi \\chi(S).$$\n\n"
                    "A calligraphic letter, as chapters 3 and 4 write them: $\\mathcal A$.\n")])
    out = tmp_path / "site"
    site.build(nbdir, out, timeout=120, log=lambda m: None)
    with contextlib.nullcontext(playwright_instance) as p:
        browser = _browser.launch(p)
        try:
            page = browser.new_page()
            requests, errors = [], []
            page.route("**/*", lambda r: r.continue_() if r.request.url.startswith("file:") else r.abort())
            page.on("request", lambda r: requests.append(r.url))
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto((out / "math.html").as_uri())
            page.wait_for_function("document.documentElement.dataset.mathjax === 'done'", timeout=20_000)
            assert page.locator(".MathJax").count() == 3          # two inline and one displayed
            assert page.locator(".MathJax_Display .MathJax").count() == 1
            assert page.locator(".MathJax .merror").count() == 0
            box = page.locator(".MathJax_Display").bounding_box()
            assert box["width"] > 100 and box["height"] > 20
            text = page.inner_text("body")
            assert "The Gaussian curvature" in text
            for raw in ("\\kappa", "\\int", "\\chi", "$"):
                assert raw not in text
            # drawn in MathJax's STIX web fonts, read from the site's mathjax/ directory
            assert page.evaluate("MathJax.OutputJax['HTML-CSS'].fontInUse") == "STIX-Web"
            assert page.evaluate("[...document.fonts].some(f => f.family.includes('STIX')"
                                 " && f.status === 'loaded')")
            mj = (out / "mathjax").as_uri()
            assert any(u.startswith(mj + "/MathJax.js") for u in requests)
            assert any(u.startswith(mj + "/fonts/HTML-CSS/STIX-Web/woff/") for u in requests)
            assert all(u.startswith(LOCAL) for u in requests), requests
            # every file the page asks for is there (\mathcal once asked for MathJax_Script-Regular.otf)
            from pathlib import Path
            from urllib.parse import unquote, urlparse
            wanted = {Path(unquote(urlparse(u).path)) for u in requests if u.startswith("file:")}
            assert [str(w) for w in wanted if not w.is_file()] == []
            assert errors == []
        finally:
            browser.close()
