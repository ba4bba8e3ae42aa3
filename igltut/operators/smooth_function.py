import igl
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike

from .. import _child, _validate

ENERGIES = ("laplacian", "hessian", "curved_hessian")


def _energy_matrix(V, F, energy, M):
    if energy == "laplacian":
        L = igl.cotmatrix(V, F)
        return (L.T @ sp.diags(1.0 / M.diagonal()) @ L).tocsc()
    if energy == "hessian":
        return igl.hessian_energy(V, F)
    return igl.curved_hessian_energy(V, F)


def smooth_function(V: ArrayLike, F: ArrayLike, f: ArrayLike, alpha: float, energy: str = "laplacian") -> np.ndarray:
    r"""Denoise a function on a mesh: the minimiser of a smoothness energy plus a data term.

    .. math::

        u = \arg\min_u\; \alpha\, E(u) + (1 - \alpha) \int_S (u - f)^2\, dA
        \quad\Longleftrightarrow\quad
        \big(\alpha Q + (1 - \alpha) M\big)\, u = (1 - \alpha)\, M f

    with ``M`` the barycentric mass matrix and ``E(u) = u^T Q u``:

    - ``"laplacian"``: the squared Laplacian energy ``Q = L^T M^{-1} L``
      (``L`` the cotangent Laplacian). Its natural boundary conditions force
      the result to be flat at the boundary, so isolines meet it at right
      angles.
    - ``"hessian"``: the squared Hessian energy of Stein, Grinspun, Wardetzky
      and Jacobson (2018), "Natural boundary conditions for smoothing in
      geometry processing" (libigl's ``hessian_energy``, mixed finite
      elements). Its kernel holds every linear function, so the boundary does
      not bias the result; on a flat mesh a linear ``f`` is returned unchanged.
    - ``"curved_hessian"``: its version for curved surfaces (Stein, Jacobson,
      Wardetzky and Grinspun 2020, libigl's ``curved_hessian_energy``).

    The right-hand side carries the factor ``(1 - alpha)`` of the data term.
    (libigl's tutorial multiplies it by ``alpha`` instead, which shrinks the
    result by ``alpha / (1 - alpha)``, about 1000 times for its values.)
    So ``u`` stays on the scale of ``f``: a constant ``f`` comes back
    unchanged, and ``u`` and ``f`` have the same integral for the Laplacian
    and Hessian energies (constants are in their kernels).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Every vertex in a face (a vertex in no face has no mass: refused).
    f : (n,) array_like of float
        The noisy function, one value per vertex.
    alpha : float in (0, 1)
        Weight of the smoothness energy: larger is smoother.
    energy : {"laplacian", "hessian", "curved_hessian"}

    Returns
    -------
    u : (n,) float64

    Notes
    -----
    ``u`` is linear in ``f`` and does not change when the mesh is rotated
    or moved. ``alpha`` has a unit: the energy is measured in 1 / length**2
    and the data term in length**2, so scaling the mesh by ``s`` gives the
    same ``u`` only if ``alpha / (1 - alpha)`` is multiplied by ``s**4``
    too. The solve runs on ``V`` divided by a power of two near its size
    (exactly) with the weight converted to match; a ValueError says so when
    that weight leaves float64's range (``alpha`` cannot express a useful
    balance at a mesh's size beyond about 1e+-75: scale the mesh nearer 1).
    """
    V, e = _validate.normalize(V)  # lengths in units of s = 2**e (exact)
    V, F = _validate.surface(V, F)
    _validate.positive_areas(V, F, "smooth_function")
    _validate.every_vertex_in_a_face(F, len(V), "smooth_function")  # its mass would be 0: u undefined there
    f = _validate.vertex_field(f, V.shape[0], "f")
    f, ef = _validate.normalize_values(f, "f")  # u is linear in f: solve for f / 2**ef, multiply back
    alpha = _validate.open_unit_interval(alpha, "alpha")
    energy = _validate.choice(energy, "energy", ENERGIES)
    # In the unit s, Q is s**2 and M s**-2 times their values in V's unit: the system divided by
    # (1 - alpha) s**2 is (w Q + M) u = M f with w = alpha / (1 - alpha) / s**4.
    w = _validate.rescale(alpha / (1.0 - alpha), e, -4, "alpha / (1 - alpha) / size**4 (the energy's weight)")
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC)
    if (M.diagonal() <= 0).any():
        raise ValueError("V, F: some vertex is in no triangle; smooth_function needs every vertex in a face")
    Q = _energy_matrix(V, F, energy, M)
    u = _child.call("smooth_function", spla.spsolve, (w * Q + M).tocsc(), M @ f,
                    long=len(V) >= _child.SOLVE_FROM // 4)  # a Hessian energy: two rings
    _validate.finite_result(u, "smooth_function", why="the system is singular (a degenerate mesh?)")
    return _validate.rescale(np.asarray(u, dtype=np.float64), ef, 1, "smooth_function")
