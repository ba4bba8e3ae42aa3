"""The JavaScript of igltut's anywidgets: one ES module per widget, read from ``static/``.

Each module is ``static/igltut-late-init.js`` (what keeps a widget hearing the
kernel when anywidget's two-second initialisation window was missed) followed by
the widget's own file.
"""

from pathlib import Path

STATIC = Path(__file__).parent / "static"


def module_text(name: str) -> str:
    """The ES module text of ``static/<name>``, with the shared late-init code first."""
    shared = (STATIC / "igltut-late-init.js").read_text(encoding="utf-8")
    return shared + "\n" + (STATIC / name).read_text(encoding="utf-8")
