import numpy as np
from numpy.typing import ArrayLike

from .. import _validate

BRUSHES = ("grab", "twist", "scale", "pinch")


def kelvinlet(V: ArrayLike, center: ArrayLike, force: ArrayLike, epsilon: float, brush: str = "grab",
              poisson_ratio: float = 0.4) -> np.ndarray:
    r"""Regularized Kelvinlet brush: the displaced points of an infinite elastic medium under a smooth load.

    de Goes and James (2017) sculpt with closed-form solutions of linear
    elasticity in all of space. A force ``f`` spread over a blob of radius
    ``epsilon`` around ``center`` displaces a point at offset ``r`` by

    .. math:: u(r) = K_\varepsilon(r) f, \qquad
              K_\varepsilon(r) = \Big(\frac{a-b}{r_\varepsilon}
              + \frac{a\varepsilon^2}{2 r_\varepsilon^3}\Big) I + \frac{b}{r_\varepsilon^3} r r^T,

    with :math:`r_\varepsilon = \sqrt{|r|^2 + \varepsilon^2}`,
    :math:`a = 1/(4\pi\mu)`, :math:`b = a / (4(1-\nu))`, shear modulus
    :math:`\mu = 1` and Poisson ratio :math:`\nu`. At the centre
    :math:`u(0) = \frac{3a - 2b}{2\varepsilon} f` and far away ``u`` decays
    like ``1/|r|``. The other brushes apply a force *matrix* ``F`` (a pair
    of opposite forces a vanishing distance apart, the first moment of the
    load): :math:`u(r) = -\sum_k \partial_k K_\varepsilon(r)\, F_{:,k}`,

    .. math:: u(r) = \Big(\frac{a-b}{r_\varepsilon^3} + \frac{3a\varepsilon^2}{2r_\varepsilon^5}\Big) F r
              - \frac{b}{r_\varepsilon^3}\big(F^T r + \operatorname{tr}(F)\, r\big)
              + \frac{3b}{r_\varepsilon^5} (r^T F r)\, r,

    which decays like ``1/|r|^2``. ``twist`` takes ``F = [q]_x`` (it turns
    the neighbourhood about the axis ``q`` by the right-hand rule,
    :math:`u = a(r_\varepsilon^{-3} + \tfrac32 \varepsilon^2 r_\varepsilon^{-5})\, q \times r`),
    ``scale`` takes ``F = s I`` (s > 0 swells, s < 0 shrinks), ``pinch``
    a symmetric ``F`` (a traceless one, e.g. diag(1, -1, 0), squeezes one
    way and stretches the other). One evaluation, no time stepping
    (de Goes & James, "Regularized Kelvinlets: sculpting brushes based on
    fundamental solutions of elasticity", ACM TOG 36(4), SIGGRAPH 2017).

    Parameters
    ----------
    V : (n, 3) array_like of float
        Points to move (a mesh's vertices).
    center : (3,) array_like of float
        The brush's centre.
    force : array_like of float
        ``grab``: the force, (3,). ``twist``: the axis times the strength q,
        (3,). ``scale``: the strength s, a number. ``pinch``: a symmetric
        (3, 3) force matrix.
    epsilon : float > 0
        The brush's radius (the regularisation).
    brush : {"grab", "twist", "scale", "pinch"}
    poisson_ratio : float in [0, 0.5]
        The material's compressibility (0.5: incompressible).

    Returns
    -------
    U : (n, 3) float64
        The moved points ``V + u(V - center)``.

    Notes
    -----
    A rigid motion of ``V`` and ``center`` with the force rotated along
    moves ``U`` rigidly. Scaling lengths by ``s`` scales ``U`` by ``s``
    when the force follows ``s**2`` (grab) or ``s**3`` (the matrix brushes:
    their ``u`` is a force over a squared length). libigl's ``igl.kelvinlets``
    (2.6.3) combines several radii and is slow (its default ``falloff=1``
    did not return in 100 s on six points); this is the closed form, in numpy.
    """
    V = _validate.vertices(V, "V")
    center = _validate.finite_matrix(center, "center", rows=3, ndim=(1,))
    epsilon = _validate.positive_float(epsilon, "epsilon")
    brush = _validate.choice(brush, "brush", BRUSHES)
    nu = _validate.number_in(poisson_ratio, "poisson_ratio", 0.0, 0.5)
    F = _validate.kelvinlet_force(force, brush)
    # lengths in units of epsilon: r / eps, and u = (force / eps**2) * (dimensionless field) * eps**p
    r = (V - center) / epsilon
    rho2 = np.einsum("ij,ij->i", r, r) + 1.0
    rho = np.sqrt(rho2)
    a = 1.0 / (4.0 * np.pi)
    b = a / (4.0 * (1.0 - nu))
    if brush == "grab":
        f = F / epsilon                                   # u = K_eps(r) f, K in 1 / length
        rf = r @ f
        u = (((a - b) / rho + a / (2 * rho * rho2)) * 1.0)[:, None] * f + (b * rf / (rho * rho2))[:, None] * r
    else:
        F = F / epsilon**2                                # u = F times 1 / length**2
        Fr, FTr = r @ F.T, r @ F
        rFr = np.einsum("ij,ij->i", r, Fr)
        rho3, rho5 = rho * rho2, rho * rho2 * rho2
        u = (((a - b) / rho3 + 1.5 * a / rho5)[:, None] * Fr - (b / rho3)[:, None] * (FTr + np.trace(F) * r)
             + (3 * b * rFr / rho5)[:, None] * r)
    U = V + u
    _validate.finite_result(U, "kelvinlet", why="the force over epsilon exceeds float64")
    return U
