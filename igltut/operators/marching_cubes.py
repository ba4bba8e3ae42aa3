import igl
import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


def marching_cubes(values: ArrayLike, grid_points: ArrayLike, shape: tuple[int, int, int],
                   isovalue: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    r"""Extract the surface ``values = isovalue`` from samples on a regular grid.

    Each cube of eight neighbouring grid points is classified by which
    corners lie below the isovalue; one of 256 cases (15 up to symmetry) says
    which cube edges the surface crosses and how the crossings are joined
    into triangles (Lorensen & Cline 1987, "Marching cubes: a high resolution
    3D surface construction algorithm"). A crossing on the edge from ``a`` to
    ``b`` is placed by linear interpolation,

    .. math:: p = a + t\,(b - a), \qquad t = \frac{c - s_a}{s_b - s_a},

    so for a signed distance the surface is within about one grid spacing of
    the true level set, and closer (second order) where it is smooth. Cubes
    share their crossings, so the output is one welded mesh; for ``values``
    negative inside its normals point out (positive enclosed volume).
    libigl's ``marching_cubes``.

    Parameters
    ----------
    values : (nx*ny*nz,) array_like of float
        The samples; ``values[x + nx*y + nx*ny*z]`` at grid corner (x, y, z).
    grid_points : (nx*ny*nz, 3) array_like of float
        The corners' positions in the same order (x fastest); the x
        coordinate depends on x only and increases with it, likewise y and z
        (spacings may vary).
    shape : (nx, ny, nz), each int >= 2
    isovalue : float

    Returns
    -------
    V : (k, 3) float64
    F : (f, 3) int64
        Empty (0, 3) arrays when the level is not crossed.
    """
    values, G, (nx, ny, nz) = _validate.grid_inputs(values, grid_points, shape)
    if np.ndim(isovalue) != 0:
        raise ValueError(f"isovalue must be one number, got {np.asarray(isovalue).tolist()}")
    isovalue = float(_validate.finite_values(isovalue, "isovalue")[0])
    e = _validate.exponent(G)
    V, F, _ = _child.call("marching_cubes", igl.marching_cubes, values, np.ldexp(G, -e), nx, ny, nz, isovalue,
                          long=len(values) >= 4_000_000)
    if len(F) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    _validate.finite_result(V, "marching_cubes")
    return _validate.rescale(np.ascontiguousarray(V), e, 1, "marching_cubes"), np.ascontiguousarray(F, dtype=np.int64)
