"""The widgets a view made, found in ipywidgets' registry, closed together."""

from contextlib import contextmanager
from itertools import islice

from ._fast_widgets import live_widgets


class Owned:
    """The widgets created inside :meth:`collect` blocks, closed together by :meth:`close`.

    Every widget a view builds (pythreejs nodes, buffers, textures, layouts,
    links, frame players) opens a comm and sits in ipywidgets' registry until
    ``Widget.close()``; a view that only drops its references keeps them all
    alive. The set is taken as the registry's new entries, so nothing needs
    to know which widgets a builder made: the registry is a dict, in the order
    widgets opened, so the entries past its length at the start are the new
    ones (a widget closed meanwhile only shifts them left, so an old widget is
    never taken for a new one).
    """

    def __init__(self):
        self.widgets = []

    @contextmanager
    def collect(self):
        registry = live_widgets()
        start = len(registry)
        try:
            yield self
        finally:
            self.widgets.extend(islice(registry.values(), start, None))

    def close(self):
        for w in self.widgets:
            w.close()
        self.widgets.clear()
