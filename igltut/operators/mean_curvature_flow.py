import igl
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike

from .. import _child, _validate
from .mass_matrix import vertex_areas

_KINDS = ("barycentric", "voronoi")


def mean_curvature_flow(V: ArrayLike, F: ArrayLike, steps: int = 10, dt: float = 1e-3, *,
                        kind: str = "barycentric") -> list[np.ndarray]:
    r"""Conformalized mean curvature flow: smooth a surface by moving it along ``-2 H n``.

    Each step is one semi-implicit Euler step,

    .. math:: (M_k - \delta t\, L)\, V_{k+1} = M_k V_k,

    where ``L`` is the cotangent Laplacian of the *input* mesh, kept fixed,
    and ``M_k`` the mass matrix of the current frame, recomputed every step
    (Kazhdan, Solomon and Ben-Chen 2012, "Can mean-curvature flow be modified
    to be non-singular?"). Keeping ``L`` fixed avoids the degenerate necks of
    the classical flow (Desbrun et al. 1999). The frames are not rescaled:
    the surface shrinks (a sphere of radius r by about ``2 dt / r`` per step
    while ``dt`` is small) and its area decreases.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        No triangle may be thinner than 1e-6 (height over longest edge), as
        for :func:`cotangent_laplacian`.
    steps : int, >= 0
        Number of time steps; at most as many as keep the frames within
        4 GiB (``(steps + 1) * n * 24`` bytes).
    dt : float, > 0
        Time step, in units of length squared (compare with
        ``average_edge_length(V, F) ** 2``; the tutorial uses 1e-3 on cow.off).
        A very large ``dt`` shrinks the surface to a point in one step. Any
        size of mesh works: the flow runs on ``V / s`` with ``dt / s**2``
        (``s`` a power of two, see :func:`igltut._validate.normalize`) and the
        frames are scaled back.
    kind : {"barycentric", "voronoi"}, keyword only
        Mass matrix recomputed each step (see :func:`mass_matrix`).

    Returns
    -------
    frames : list of steps + 1 arrays, each (n, 3) float64
        ``frames[0]`` is a copy of the input, ``frames[k]`` the surface after
        ``k`` steps. Vertices in no face do not move.

    Raises
    ------
    ValueError
        Also if a step produces non-finite positions (a degenerate mesh), or
        if ``dt`` is so small or large for the mesh's size that ``dt / s**2``
        leaves float64's range.
    """
    V, e = _validate.normalize(V)  # lengths in units of s = 2**e, so dt in units of s**2
    V, F = _validate.surface(V, F)
    most = max(1, 2**32 // (24 * len(V)) - 1)
    steps = _validate.integer(steps, "steps", 0, most, f" (the {len(V)}-vertex frames would not fit in 4 GiB)")
    dt = _validate.rescale(_validate.positive_float(dt, "dt"), e, -2, "dt / size**2")
    _validate.choice(kind, "kind", _KINDS)
    _validate.cotangents_defined(V, F, "mean_curvature_flow")
    L = igl.cotmatrix(V, F)
    unused = np.bincount(F.ravel(), minlength=len(V)) == 0
    frames = [V.copy()]
    for k in range(steps):
        U = frames[-1]
        # diagonal; a vertex in no face gets 1 instead of 0, so it stays where it is
        M = sp.diags(vertex_areas(U, F, kind) + unused)
        U_next = _child.call("mean_curvature_flow", spla.spsolve, (M - dt * L).tocsc(), M @ U,
                             long=len(V) >= _child.SOLVE_FROM)
        U_next = np.ascontiguousarray(U_next.reshape(U.shape))
        if not np.isfinite(U_next).all():
            raise ValueError(f"mean_curvature_flow: step {k + 1} produced non-finite positions "
                             f"(degenerate faces?); try a smaller dt than {_validate.rescale(dt, e, 2, 'dt')}")
        frames.append(U_next)
    return _validate.rescale(frames, e, 1, "mean_curvature_flow")
