"""Switches for what a view puts in a notebook besides the live widget.

``fallback`` decides the ``text/html`` representation that a viewer's output
carries next to the widget view and its text summary:

- ``"auto"`` (default): :func:`effective_fallback` picks ``"html"`` or
  ``"none"`` by the front end the kernel runs under (:func:`frontend`), by
  what that front end can show:

  * JupyterLab 4 and Notebook 7 (and nbclient / nbval / ``make execute``,
    whose notebooks are opened there): ``"none"``. Their widget renderer
    always takes the widget view over ``text/html`` (with no model it shows
    "Error displaying widget: model not found", never the HTML), and a
    notebook reopened without a kernel draws from the widget state saved in
    its metadata. A fallback would be stored and never shown: it doubled
    chapter 1 (3.15 of its 6.2 MB).
  * VS Code and Colab: ``"html"``. VS Code does not render widgets from saved
    state when a notebook is reopened (microsoft/vscode-jupyter#4404) and
    loads third-party widget code only from a CDN when allowed; Colab renders
    custom widgets only after ``enable_custom_widget_manager()``. Both show
    ``text/html`` outputs, so the offline page keeps the view visible.

- ``"html"``: a sandboxed ``<iframe srcdoc>`` holding the whole
  self-contained page (three.js and the data deflated and base64-encoded),
  turnable with the mouse. It costs about 190 kB per view for the code plus
  roughly 1.5 bytes per vertex-byte of data (see ``igltut.viewer.html``); a
  view whose page would exceed ``fallback_max_bytes`` gets a short note
  instead, so one huge mesh cannot bloat a notebook.
- ``"none"``: no fallback; front ends without the widget show the text summary.
- ``"inline"``: the view as a ``<div>`` that expects igltut-view.js and
  three.js in the same page; used by ``igltut.site``, which adds them once per
  page.

The environment variable ``IGLTUT_FALLBACK`` sets the initial value (the site
builder starts its kernels with ``IGLTUT_FALLBACK=inline``; ``make execute``
and the notebook checks with ``none``, so that what is stored and compared
does not depend on the terminal they run in), and
``IGLTUT_FALLBACK_MAX_BYTES`` the size limit.

``mode`` is meshplot's rendering switch, set by :func:`igltut.jupyter`,
:func:`igltut.offline` and :func:`igltut.website`:

- ``"jupyter"`` (default): ``plot()`` and ``subplot()`` show their view in the
  notebook when the cell ends.
- ``"offline"``: nothing is shown; ``plot()`` writes its view to an HTML file
  (``filename=``, or ``igltut-plot-N.html`` in the working directory) and says so.
- ``"website"``: nothing is shown or written; ``plot()`` and ``subplot()``
  return the view, for ``to_html()`` or ``save()``.
"""

import os
import sys

MODES = ("jupyter", "offline", "website")
mode = "jupyter"

FALLBACKS = ("auto", "html", "none", "inline")

fallback = os.environ.get("IGLTUT_FALLBACK", "auto")
if fallback not in FALLBACKS:  # a typo in the environment must not break imports
    fallback = "auto"

try:
    fallback_max_bytes = int(os.environ.get("IGLTUT_FALLBACK_MAX_BYTES", 2_000_000))
except ValueError:
    fallback_max_bytes = 2_000_000


def frontend():
    """The front end this kernel serves: ``"colab"``, ``"vscode"`` or ``"jupyter"`` (anything else).

    Colab is recognised by its ``google.colab`` module (loaded in every Colab
    kernel), VS Code by the ``VSCODE_PID`` its kernels inherit.
    """
    if "google.colab" in sys.modules:
        return "colab"
    if "VSCODE_PID" in os.environ:
        return "vscode"
    return "jupyter"


def effective_fallback():
    """``fallback`` with ``"auto"`` resolved: ``"html"`` for VS Code and Colab, else ``"none"``."""
    if fallback != "auto":
        return fallback
    return "html" if frontend() in ("colab", "vscode") else "none"
