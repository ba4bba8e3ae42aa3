import igl.copyleft.cgal
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate

_OPERATIONS = ("union", "intersection", "difference", "xor")


def mesh_boolean(VA: ArrayLike, FA: ArrayLike, VB: ArrayLike, FB: ArrayLike,
                 operation: str = "union") -> tuple[np.ndarray, np.ndarray]:
    r"""Union, intersection, difference or symmetric difference of two solids given by their surfaces.

    Both surfaces are cut along their intersection curve with exact
    arithmetic, which splits space into cells; each cell gets the pair of
    winding numbers :math:`(w_A, w_B)` (1 inside a solid, 0 outside), and the
    output keeps the faces between a cell that is in the result and one that
    is not (Zhou, Grinspun, Zorin & Jacobson 2016, "Mesh arrangements for
    solid geometry"). A cell is in

    - ``"union"`` :math:`A \cup B` when :math:`w_A > 0` or :math:`w_B > 0`;
    - ``"intersection"`` :math:`A \cap B` when both are;
    - ``"difference"`` :math:`A \setminus B` when :math:`w_A > 0` and :math:`w_B = 0`;
    - ``"xor"`` :math:`(A \setminus B) \cup (B \setminus A)` when exactly one is.

    Volumes therefore satisfy :math:`|A \cup B| + |A \cap B| = |A| + |B|`,
    :math:`|A \setminus B| = |A| - |A \cap B|` and
    :math:`|A \,\triangle\, B| = |A \cup B| - |A \cap B|`. libigl's
    ``copyleft.cgal.mesh_boolean``. Each input is checked to be the boundary
    of a solid first (closed, consistently and outward oriented, free of
    self-intersections): CGAL gives meaningless results or fails otherwise,
    and aborts the process on an infinite coordinate. Computed on
    coordinates divided by a power of two near their size (exact).

    Parameters
    ----------
    VA : (na, 3) array_like of float
    FA : (ma, 3) array_like of int
    VB : (nb, 3) array_like of float
    FB : (mb, 3) array_like of int
    operation : {"union", "intersection", "difference", "xor"}

    Returns
    -------
    V : (n, 3) float64
    F : (m, 3) int64
        Outward-oriented; empty (0, 3) arrays when the result is empty
        (the intersection of disjoint solids).
    """
    operation = _validate.choice(operation, "operation", _OPERATIONS)
    VA, FA = _validate.solid(VA, FA, "A")
    VB, FB = _validate.solid(VB, FB, "B")
    e = _validate.exponent(np.concatenate([VA.reshape(-1), VB.reshape(-1)]))
    try:
        V, F, _ = _child.call("mesh_boolean", igl.copyleft.cgal.mesh_boolean, np.ldexp(VA, -e), FA,
                              np.ldexp(VB, -e), FB, operation, long=len(FA) + len(FB) >= 10_000)
    except RuntimeError as err:
        raise ValueError(f"CGAL's mesh_boolean failed on these meshes: {err}") from None
    if len(F) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    V = _validate.rescale(np.ascontiguousarray(V, dtype=np.float64), e, 1, "mesh_boolean")
    return V, np.ascontiguousarray(F, dtype=np.int64)
