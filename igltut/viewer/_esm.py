"""The JavaScript of igltut's anywidgets: one ES module per widget, read from ``static/``.

Each module is ``static/igltut-models.js`` (finding another widget's model, and
waiting for it), then, for widgets the kernel talks to later,
``static/igltut-late-init.js`` (what keeps a widget hearing the kernel when
anywidget's two-second initialisation window was missed), then the files of
code the widget shares with the saved page (``shared``: ``igltut-steps.js``,
``igltut-label-place.js``; html.runtime puts them before igltut-view.js), then
the widget's own file. Whole-line ``//`` comments and blank lines are left out:
every widget of a notebook stores its module in the saved state (the files in
``static/`` keep them; no module has a multi-line string).
"""

import re
from pathlib import Path

STATIC = Path(__file__).parent / "static"


def module_text(name: str, late_init: bool = True, shared: tuple = ()) -> str:
    """The ES module text of ``static/<name>``, with the shared code first (see above)."""
    parts = ["igltut-models.js"] + (["igltut-late-init.js"] if late_init else []) + list(shared) + [name]
    text = "\n".join((STATIC / p).read_text(encoding="utf-8") for p in parts)
    return "\n".join(line for line in text.splitlines() if not _COMMENT_OR_BLANK.match(line)) + "\n"


_COMMENT_OR_BLANK = re.compile(r"^\s*(//.*)?$")
