"""igltut: libigl's tutorial, executable and tested, with a Jupyter mesh viewer.

Layers (data flows one way)::

    io (read_mesh, read_dmat)  ->  operators (arrays in, arrays / sparse out)
                                        |  numpy arrays
                                        v
                     viewer: scene model -> widget backend | html backend

The viewer does not import the operators. Heavy submodules (the viewer and
its pythreejs backend) load lazily on first use, so ``import igltut`` is cheap.
"""

from importlib import import_module

__version__ = "0.1.0"

# public name -> module that defines it
_LAZY = {
    "read_mesh": "igltut.io",
    "read_tet_mesh": "igltut.io",
    "read_dmat": "igltut.io",
    "write_dmat": "igltut.io",
    "write_mesh": "igltut.io",
    "read_tgf": "igltut.io",
    "data_path": "igltut.data",
    "plot": "igltut.viewer",
    "subplot": "igltut.viewer",
    "interact": "igltut.viewer",
    "Viewer": "igltut.viewer",
    "cut_away": "igltut.viewer",
    "cut_away_frames": "igltut.viewer",
    "jupyter": "igltut.viewer",
    "offline": "igltut.viewer",
    "website": "igltut.viewer",
}

__all__ = sorted(_LAZY) + ["operators", "viewer"]


def __getattr__(name):
    if name in ("operators", "viewer", "io", "data"):
        return import_module(f"igltut.{name}")
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'igltut' has no attribute {name!r}")


def __dir__():
    return __all__
