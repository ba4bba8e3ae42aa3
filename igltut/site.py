"""Build the tutorial as a static site whose 3-D views turn offline.

Usage::

    python -m igltut.site NOTEBOOK_DIR OUT_DIR      # make html: notebooks -> build/site

Each ``*.ipynb`` of NOTEBOOK_DIR (sorted by name) is executed with nbclient in
a fresh kernel started with ``IGLTUT_FALLBACK=inline``, so that every igltut
view's output carries a ``text/html`` ``<div class="igltut-view">`` (its scene
as binary data, see :mod:`igltut.viewer.html`) beside the widget view. The
widget views and the widget state are then dropped (their JavaScript would
come from a CDN), nbconvert's lab template renders the rest, and the page gets
three.js and igltut-view.js inline, once, which mount every view. The chapter
pages and ``index.html`` are written to OUT_DIR; they ask the network for
nothing (require.js and the widget manager are left out), and work from
file:// or any static host.

TeX in the Markdown (``$...$``, ``$$...$$``, ``\\(...\\)``, ``\\[...\\]``) is typeset
by MathJax 2.7 from the ``jupyter-server-mathjax`` wheel: the files it needs
(TeX input, HTML-CSS output, STIX-Web fonts; about 2 MB) are copied to
OUT_DIR/mathjax/ and each page loads them with a relative ``<script src>``.
When MathJax has finished, it sets ``data-mathjax="done"`` on ``<html>``.

A cell that fails stops the build (nbclient's CellExecutionError), as in CI;
``--allow-errors`` keeps going and shows the tracebacks in the pages.
"""

import argparse
import html as _html
import os
import re
import shutil
import sys
from pathlib import Path

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"

TEMPLATE = r"""{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mathjax -%}
{%- if resources.igltut.mathjax %}
<script type="text/x-mathjax-config">{{ resources.igltut.mathjax_config }}</script>
<script src="{{ resources.igltut.mathjax }}"></script>
{%- endif -%}
{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{% block extra_css %}<style type="text/css">{{ resources.igltut.css }}
.igltut-view { margin: 4px 0; }
.igltut-site-nav { font: 14px system-ui, sans-serif; padding: 8px 0; }
/* MathJax's hidden MathML copy for screen readers (AssistiveMML) is styled by its
   NativeMML rules, which name the TeX web fonts (MathJax_Script-WEB for \mathcal, ...)
   that the wheel does not ship: the browser would ask for them. It is never seen. */
.MJX_Assistive_MathML, .MJX_Assistive_MathML * { font-family: serif !important; }
</style>{% endblock extra_css %}
{%- block body_header -%}
{{ super() }}
<nav class="igltut-site-nav"><a href="index.html">igltut tutorial</a>{{ resources.igltut.nav }}</nav>
{%- endblock body_header -%}
{% block body_footer %}
</main>
{% if resources.igltut.runtime -%}
<script>
{{ resources.igltut.runtime }}
</script>
<script>window.igltutView.boot();</script>
{%- else -%}
<script>document.body.dataset.ready = "1";</script>
{%- endif %}
</body>
{% endblock body_footer %}
"""

# What a page must not contain: anything that makes the browser fetch from the web.
_NETWORK = re.compile(
    r"<script[^>]*\ssrc\s*=\s*[\"']?(https?:)?//|<link[^>]*\shref\s*=\s*[\"']?(https?:)?//"
    r"|<(img|iframe|source|video|audio|embed)[^>]*\ssrc\s*=\s*[\"']?(https?:)?//"
    r"|@import\s+(url\()?[\"']?(https?:)?//|url\(\s*[\"']?(https?:)?//", re.I)


# MathJax 2.7.9 as the jupyter-server-mathjax wheel ships it (trimmed to STIX-Web
# fonts, HTML-CSS output, one combined configuration). What the site copies:
# the loader, the configuration (which holds the TeX input, HTML-CSS output,
# menus and AMS extensions), and what that configuration loads on demand: TeX
# extensions (\boldsymbol, \color, \cancel, ...), the MathML operator tables,
# the font metrics and the woff fonts. Left out: localization (English is
# built in), the a11y explorer (0.9 MB speech engine; only the math menu's
# Accessibility items load it), MathML input, and the SVG fonts (no SVG output
# in the wheel).
MATHJAX_CONFIG_FILE = "TeX-AMS-MML_HTMLorMML-full"
MATHJAX_FILES = [
    "MathJax.js", "LICENSE", f"config/{MATHJAX_CONFIG_FILE}.js", "extensions/*.js", "extensions/TeX",
    "extensions/HTML-CSS", "jax/input/TeX", "jax/element/mml", "jax/output/HTML-CSS",
    "fonts/HTML-CSS/STIX-Web/woff",
]
MATHJAX_DIR = "mathjax"
MATHJAX_SRC = f"{MATHJAX_DIR}/MathJax.js?config={MATHJAX_CONFIG_FILE}"

# As nbconvert's and the classic notebook's: $...$ and \(...\) inline, $$...$$ and
# \[...\] displayed, \$ for a dollar sign, \begin{align} etc. without dollars;
# STIX-Web web fonts only (the wheel has no TeX fonts), no image fonts, no
# loading messages.
MATHJAX_INLINE_CONFIG = r"""
MathJax.Hub.Config({
  tex2jax: {inlineMath: [["$", "$"], ["\\(", "\\)"]], displayMath: [["$$", "$$"], ["\\[", "\\]"]],
            processEscapes: true, processEnvironments: true},
  TeX: {equationNumbers: {autoNumber: "AMS", useLabelIds: true}},
  "HTML-CSS": {availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null,
               linebreaks: {automatic: true}},
  MathMenu: {showRenderer: false, showFontMenu: false, showLocale: false},
  displayAlign: "center",
  messageStyle: "none"
});
MathJax.Hub.Queue(function () { document.documentElement.dataset.mathjax = "done"; });
"""


def mathjax_static():
    """The directory of MathJax's files in the installed jupyter-server-mathjax wheel."""
    import importlib.util
    spec = importlib.util.find_spec("jupyter_server_mathjax")   # without importing jupyter_server
    static = Path(spec.submodule_search_locations[0]) / "static" if spec else None
    if static is None or not (static / "MathJax.js").is_file():
        raise RuntimeError("the site typesets TeX with MathJax from the jupyter-server-mathjax package: "
                           "pip install 'jupyter-server-mathjax>=0.2.6,<0.3'")
    return static


def copy_mathjax(out_dir):
    """Copy the MathJax files that the pages load into ``out_dir``/mathjax (replacing it); returns bytes copied."""
    static, dest = mathjax_static(), Path(out_dir) / MATHJAX_DIR
    if dest.exists():
        shutil.rmtree(dest)
    for pattern in MATHJAX_FILES:
        matches = sorted(static.glob(pattern))
        if not matches:
            raise RuntimeError(f"jupyter-server-mathjax at {static} has no {pattern}")
        for src in matches:
            target = dest / src.relative_to(static)
            if src.is_dir():
                shutil.copytree(src, target)
            else:
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, target)
    return sum(f.stat().st_size for f in dest.rglob("*") if f.is_file())


def network_references(page_html):
    """The fragments of ``page_html`` that would make a browser ask the network (empty when none)."""
    stripped = re.sub(r"(<script\b[^>]*>).*?(</script>)", r"\1\2", page_html, flags=re.S | re.I)
    return [m.group(0) for m in _NETWORK.finditer(stripped)]


def execute(nb, cwd, timeout=1200, kernel_name="python3", allow_errors=False):
    """Run every cell of ``nb`` (in place) in a fresh kernel whose igltut views carry inline HTML."""
    from nbclient import NotebookClient
    saved = os.environ.get("IGLTUT_FALLBACK")
    os.environ["IGLTUT_FALLBACK"] = "inline"
    try:
        NotebookClient(nb, timeout=timeout, kernel_name=kernel_name, store_widget_state=False,
                       allow_errors=allow_errors, resources={"metadata": {"path": str(cwd)}}).execute()
    finally:
        if saved is None:
            os.environ.pop("IGLTUT_FALLBACK", None)
        else:
            os.environ["IGLTUT_FALLBACK"] = saved
    return nb


def offline_outputs(nb):
    """Drop widget views and widget state so that nbconvert renders each output's HTML or text.

    Returns the number of igltut views found. An output that was only a widget
    (an ipywidgets slider, say) keeps its text/plain; such controls need a
    kernel and have no offline form; igltut's animations have one.
    """
    views = 0
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            data = out.get("data")
            if not data:
                continue
            data.pop(WIDGET_VIEW, None)
            data.pop(WIDGET_STATE, None)
            text = data.get("text/html", "")
            text = "".join(text) if isinstance(text, list) else text
            views += text.count('class="igltut-view"') + text.count('class="igltut-fallback"')
    return views


def title_of(nb, default):
    """The notebook's first Markdown heading, else ``default``."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            m = re.search(r"^\s{0,3}#{1,6}\s+(.+?)\s*#*\s*$", cell.source, re.M)
            if m:
                return m.group(1)
    return default


def render(nb, nav="", views=True, mathjax=True):
    """The chapter page (str) from an executed notebook, with the views' runtime inline if ``views``.

    With ``mathjax`` the page loads MathJax from ``mathjax/`` beside it (see :func:`copy_mathjax`).
    """
    import jinja2
    from nbconvert import HTMLExporter

    from .viewer import html as view_html
    exporter = HTMLExporter(extra_loaders=[jinja2.DictLoader({"igltut_site.html.j2": TEMPLATE})],
                            template_file="igltut_site.html.j2")
    body, _ = exporter.from_notebook_node(
        nb, resources={"igltut": {"runtime": view_html.runtime() if views else "", "css": view_html.css(), "nav": nav,
                              "mathjax": MATHJAX_SRC if mathjax else "", "mathjax_config": MATHJAX_INLINE_CONFIG}})
    bad = network_references(body)
    if bad:
        raise RuntimeError(f"the page would load from the network: {bad[:3]}")
    return body


def index_page(chapters):
    """index.html: a list of links to the chapter pages. ``chapters``: [(file name, title, views)]."""
    items = "\n".join(
        f'<li><a href="{_html.escape(name)}">{_html.escape(title)}</a>'
        f' <span class="views">({views} view{"s" if views != 1 else ""})</span></li>'
        for name, title, views in chapters) or "<li>No chapters yet.</li>"
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<title>igltut tutorial</title><style>body{font:16px/1.5 system-ui,sans-serif;"
            "max-width:48em;margin:2em auto;padding:0 1em}.views{color:#666;font-size:13px}</style>"
            "</head><body><h1>igltut tutorial</h1><p>Discrete differential geometry with libigl. "
            "Every view turns with the mouse (drag: rotate, right-drag or shift-drag: pan, wheel: "
            "zoom, double-click: reset), without a kernel or a network.</p>\n"
            f"<ol>\n{items}\n</ol></body></html>\n")


def build(notebook_dir, out_dir, timeout=1200, log=print, allow_errors=False):
    """Execute and convert every notebook of ``notebook_dir``; write the site to ``out_dir``.

    Returns the list of (page file name, title, number of views).
    """
    import nbformat
    notebook_dir, out_dir = Path(notebook_dir), Path(out_dir)
    if not notebook_dir.is_dir():
        raise FileNotFoundError(f"no notebook directory {notebook_dir}")
    out_dir.mkdir(parents=True, exist_ok=True)
    size = copy_mathjax(out_dir)
    log(f"copied MathJax to {out_dir / MATHJAX_DIR} ({size / 1e6:.2f} MB)")
    paths = sorted(p for p in notebook_dir.glob("*.ipynb") if not p.name.startswith("."))
    chapters = []
    for path in paths:
        log(f"executing {path}")
        nb = nbformat.read(path, as_version=4)
        execute(nb, path.parent.resolve(), timeout=timeout, allow_errors=allow_errors)
        views = offline_outputs(nb)
        title = title_of(nb, path.stem)
        name = path.stem + ".html"
        page = render(nb, nav=f" &rsaquo; {_html.escape(title)}", views=views > 0)
        (out_dir / name).write_text(page, encoding="utf-8")
        log(f"wrote {out_dir / name} ({len(page.encode()) / 1e6:.2f} MB, {views} views)")
        chapters.append((name, title, views))
    (out_dir / "index.html").write_text(index_page(chapters), encoding="utf-8")
    log(f"wrote {out_dir / 'index.html'} ({len(chapters)} chapters)")
    return chapters


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m igltut.site", description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", help="directory of the chapter notebooks (*.ipynb)")
    ap.add_argument("out", help="output directory, e.g. build/site")
    ap.add_argument("--timeout", type=int, default=1200, help="seconds per cell (default 1200)")
    ap.add_argument("--allow-errors", action="store_true",
                    help="keep going past failing cells (their tracebacks go into the page)")
    args = ap.parse_args(argv)
    build(args.notebooks, args.out, timeout=args.timeout, allow_errors=args.allow_errors)
    return 0


if __name__ == "__main__":
    sys.exit(main())
