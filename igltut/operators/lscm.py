import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


@_validate.scale_normalized(0)  # uv is in the units of pinned_uv, whatever the mesh's size
def lscm(V: ArrayLike, F: ArrayLike, pinned: ArrayLike, pinned_uv: ArrayLike) -> np.ndarray:
    r"""Least squares conformal map of a disk, with a free boundary and a few pinned vertices.

    A map is conformal when its Jacobian on each triangle is a similarity
    (a rotation times a scale): the Cauchy-Riemann equations. LSCM minimises
    their squared violation integrated over the surface,

    .. math:: E(u) = \sum_{t} A_t \,\bigl\| \nabla u_t^{\perp} - \nabla v_t \bigr\|^2
              = E_{\mathrm{Dirichlet}}(u, v) - \mathcal{A}(u, v),

    the Dirichlet energy minus the (signed) area of the image (Lévy et al.
    2002, "Least squares conformal maps for automatic texture atlas
    generation"; Desbrun et al. 2002 for the same map from the other side).
    ``E`` is quadratic; it vanishes on every similarity, so at least two
    vertices must be pinned. The boundary is free: it takes the shape that
    keeps angles best.

    Trap: libigl 2.6's ``igl.lscm`` returns ``(uv, Q)``, the map and the
    energy's sparse matrix; the published tutorial unpacks it as if it
    returned ``(ok, uv)`` and so uses the matrix as uv.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A topological disk.
    pinned : (k,) array_like of int, k >= 2
        Distinct vertex ids held fixed (two boundary vertices far apart is usual).
    pinned_uv : (k, 2) array_like of float
        Their uv positions, not all equal.

    Returns
    -------
    uv : (n, 2) float64
        ``uv[pinned] == pinned_uv``.

    Notes
    -----
    The energy only sees the mesh's shape: scaling, rotating or moving ``V``
    leaves ``uv`` unchanged, and ``uv`` is linear in ``pinned_uv`` (a
    similarity of the pins moves the whole map by it). ``V`` and the pins
    are each divided by a power of two near their size before libigl sees
    them, so any size from 1e-150 to 1e150 works.
    """
    V, F, _ = _validate.disk_once(V, F, "lscm")
    b, bc = _validate.pins(pinned, pinned_uv, len(V))
    bc, e = _validate.normalize_values(bc, "pinned_uv")  # uv is linear in the pins: solve for bc / 2**e
    uv, _Q = _child.call("lscm", igl.lscm, V, F, b, bc, long=len(V) >= _child.SOLVE_FROM)
    uv = np.ascontiguousarray(uv)
    if not np.isfinite(uv).all():
        raise ValueError("lscm: the linear solve failed (non-finite uv); the mesh may be degenerate")
    return _validate.rescale(uv, e, 1, "lscm")
