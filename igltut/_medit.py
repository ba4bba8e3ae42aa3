"""A private reader of MEDIT .mesh tetrahedral meshes for the notebooks of issue 21 (hand.mesh,
octopus-low.mesh), until the public ``igltut.read_tet_mesh`` (another part of the same issue) takes
its place. It calls ``igl.readMESH`` on a checked file name and checks what comes back."""

import os

import igl

from . import _validate


def read_medit(path):
    """Read a MEDIT .mesh file: ``(V, T, F)``, float64 (n, 3) vertices, int64 (m, 4) tetrahedra and
    int64 (k, 3) boundary triangles; a missing file raises ``FileNotFoundError``, an unreadable one
    ``ValueError`` (libigl's bare ``RuntimeError`` in 2.6.3)."""
    path = _validate.path(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no such file: {path!r}")
    try:
        V, T, F = igl.readMESH(path)
    except RuntimeError as e:
        raise ValueError(f"{path}: not a readable MEDIT .mesh file ({e})") from None
    V, T = _validate.tet_mesh(V, T)
    return V, T, _validate.faces(F, len(V), "F") if len(F) else F.reshape(0, 3)
