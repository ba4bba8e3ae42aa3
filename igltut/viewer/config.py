"""Switches for what a view puts in a notebook besides the live widget.

``fallback`` decides the ``text/html`` representation that a viewer's output
carries next to the widget view, for front ends that cannot load the widget's
JavaScript (VS Code without the extension, Colab, nbviewer, a notebook reopened
without its kernel):

- ``"html"`` (default): a sandboxed ``<iframe srcdoc>`` holding the whole
  self-contained page (three.js and the data deflated and base64-encoded),
  turnable with the mouse. It costs about 190 kB per view for the code plus
  roughly 1.5 bytes per vertex-byte of data (see ``igltut.viewer.html``); a
  view whose page would exceed ``fallback_max_bytes`` gets a short note
  instead, so one huge mesh cannot bloat a notebook.
- ``"none"``: no fallback; such front ends show the text summary only.
- ``"inline"``: the view as a ``<div>`` that expects igltut-view.js and
  three.js in the same page; used by ``igltut.site``, which adds them once per
  page.

The environment variable ``IGLTUT_FALLBACK`` sets the initial value (the site
builder starts its kernels with ``IGLTUT_FALLBACK=inline``), and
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

MODES = ("jupyter", "offline", "website")
mode = "jupyter"

FALLBACKS = ("html", "none", "inline")

fallback = os.environ.get("IGLTUT_FALLBACK", "html")
if fallback not in FALLBACKS:  # a typo in the environment must not break imports
    fallback = "html"

try:
    fallback_max_bytes = int(os.environ.get("IGLTUT_FALLBACK_MAX_BYTES", 2_000_000))
except ValueError:
    fallback_max_bytes = 2_000_000
