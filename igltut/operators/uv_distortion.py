import numpy as np
from numpy.typing import ArrayLike

from .. import _validate

_KINDS = ("angle", "area", "isometric")


def local_frames(V, F):
    """(m, 3, 2) corners of each triangle in an orthonormal frame of its own plane.

    Corner 0 at the origin, corner 1 on the positive first axis, corner 2 on
    the positive side of it (counter-clockwise seen from the face normal).
    Inputs are assumed validated (float64 V (n, 3), int64 F (m, 3)).
    """
    e1 = V[F[:, 1]] - V[F[:, 0]]
    e2 = V[F[:, 2]] - V[F[:, 0]]
    x = e1 / np.linalg.norm(e1, axis=1, keepdims=True)
    n = np.cross(e1, e2)
    y = np.cross(n / np.linalg.norm(n, axis=1, keepdims=True), x)
    X = np.zeros((len(F), 3, 2))
    X[:, 1, 0] = np.einsum("ij,ij->i", e1, x)
    X[:, 2, 0] = np.einsum("ij,ij->i", e2, x)
    X[:, 2, 1] = np.einsum("ij,ij->i", e2, y)
    return X


def face_jacobians(V, F, uv):
    """(m, 2, 2) Jacobians of the piecewise linear map from each triangle to its uv image.

    ``J_t`` maps the coordinates of :func:`local_frames` to uv; ``det J_t < 0``
    means the triangle is flipped. Inputs are assumed validated (float64
    V (n, 3), int64 F (m, 3), float64 uv (n, 2)).
    """
    X = local_frames(V, F)
    Xm = np.stack([X[:, 1], X[:, 2]], axis=-1)  # (m, 2, 2): columns are the edges 01, 02
    U = np.stack([uv[F[:, 1]] - uv[F[:, 0]], uv[F[:, 2]] - uv[F[:, 0]]], axis=-1)
    return U @ np.linalg.inv(Xm)


def uv_distortion(V: ArrayLike, F: ArrayLike, uv: ArrayLike, kind: str = "angle") -> np.ndarray:
    r"""Distortion of a parametrization, one value per face, from the singular values of its Jacobian.

    On each triangle the map to the plane is linear, with Jacobian ``J_t``
    (2 x 2 in an orthonormal frame of the triangle) and singular values
    :math:`\sigma_1 \ge \sigma_2`: a small circle on the surface becomes an
    ellipse with these semi-axes (Hormann, Lévy and Sheffer 2007, "Mesh
    parameterization: theory and practice", SIGGRAPH course, section 2).

    - ``"angle"``: :math:`\sigma_1 / \sigma_2 \ge 1`, equal to 1 exactly
      where the map is conformal (keeps angles).
    - ``"area"``: :math:`\log_2(\sigma_1 \sigma_2 / s)` with ``s`` the
      total uv area over the total surface area, so that a uniform scaling
      gives 0 everywhere; +1 means the face got twice its share of the
      domain, -1 half.
    - ``"isometric"``: :math:`(\sigma_1 - 1)^2 + (\sigma_2 - 1)^2`, zero
      only where lengths are kept; its area-weighted sum is the energy that
      ARAP minimises (:func:`arap_parametrization`). Depends on scale.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Triangles of positive area.
    uv : (n, 2) array_like of float
    kind : {"angle", "area", "isometric"}

    Returns
    -------
    d : (m,) float64
        ``inf`` (angle) or ``-inf`` (area) on faces mapped to a segment or a point.

    Notes
    -----
    Every kind is unchanged by rotating or moving ``V``. ``"angle"`` and
    ``"area"`` are also unchanged by scaling ``V`` or ``uv`` (ratios);
    ``"isometric"`` is unchanged when both are scaled alike (uv in the
    surface's units of length, as :func:`arap_parametrization` gives it).
    ``V`` is divided by a power of two near its size first, so any size from
    1e-150 to 1e150 works.
    """
    V, e = _validate.normalize(V)
    V, F = _validate.surface(V, F)
    _validate.positive_areas(V, F, "uv_distortion")
    uv = _validate.uv_coordinates(uv, len(V))
    _validate.choice(kind, "kind", _KINDS)
    # "isometric" compares uv lengths with surface lengths: uv in V's unit, divided by the same power
    # of two; "angle" and "area" are ratios, which do not depend on uv's unit: uv by its own
    uv = _validate.rescale(uv, e, -1, "uv / size") if kind == "isometric" else _validate.normalize_values(uv, "uv")[0]
    s = np.linalg.svd(face_jacobians(V, F, uv), compute_uv=False)  # (m, 2), descending
    with np.errstate(divide="ignore", invalid="ignore"):
        if kind == "angle":
            return np.where(s[:, 1] > 0, s[:, 0] / np.where(s[:, 1] > 0, s[:, 1], 1), np.inf)
        if kind == "area":
            A3 = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
            Auv = s[:, 0] * s[:, 1] * A3
            scale = Auv.sum() / A3.sum()
            # a face mapped to a segment or a point (Auv == 0) is -inf, as documented, also when
            # every face is collapsed and the overall scale is 0 (0 / 0 would give NaN)
            return np.where(Auv > 0, np.log2(Auv / (A3 * scale)), -np.inf)
    return (s[:, 0] - 1) ** 2 + (s[:, 1] - 1) ** 2
