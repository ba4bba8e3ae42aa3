import numpy as np
from numpy.typing import ArrayLike

from .. import _child, _validate


def triangulate(points: ArrayLike, segments: ArrayLike, holes: ArrayLike | None = None, max_area: float | None = None,
                min_angle: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    r"""Constrained Delaunay triangulation of a planar straight-line graph (Triangle).

    The domain is the region that the ``segments`` enclose, minus the
    regions that contain a point of ``holes``. Its triangulation is
    *constrained Delaunay*: every segment is a union of triangle edges, and
    each triangle's circumcircle contains no point that the triangle can
    see (a segment blocks the view). With ``min_angle`` or ``max_area``,
    Triangle refines it by Ruppert's algorithm: it inserts the circumcentre
    of each triangle that is too large or has an angle below the bound, and
    splits a segment at its midpoint when a new point would encroach on it,
    until every triangle passes (Shewchuk 1996, "Triangle: engineering a 2D
    quality mesh generator and Delaunay triangulator"). The refinement is
    proven to end for angle bounds up to about 20.7 degrees and in practice
    ends up to about 33.8, so ``min_angle`` is limited to 33.

    Validated first (Triangle hangs on NaN, and returns a wrong mesh for
    crossing segments): no two equal points, segments of nonzero length
    that meet only at shared endpoints, no point inside a segment, not all
    points on one line, and bounds that ask for at most ten million
    triangles. Triangle runs on the points moved to the origin and divided
    by a power of two near their size; the input points come back exactly,
    so the result moves with any similarity of the input.

    Parameters
    ----------
    points : (n, 2) array_like of float
        The graph's vertices; points that no segment uses become vertices of
        the triangulation too.
    segments : (s, 2) array_like of int
        Edges that the triangulation must contain; those around the domain
        must close it (closed loops), else everything is carved away.
    holes : (h, 2) array_like of float, optional
        One point inside each hole (a region enclosed by segments to leave out).
    max_area : float > 0, optional
        The largest triangle area allowed (in the units of ``points`` squared).
    min_angle : float in (0, 33], optional
        The smallest angle allowed, in degrees.

    Returns
    -------
    V : (k, 2) float64
        The vertices: ``points`` first, unchanged and in order, then the
        points Triangle inserted.
    F : (m, 3) int64
        Triangles, counter-clockwise.
    """
    import igl.triangle

    P, E, H = _validate.planar_graph(points, segments, holes)
    lo, hi = P.min(axis=0), P.max(axis=0)
    center = (lo + hi) / 2
    e = _validate.exponent(hi - lo)
    U, UH = np.ldexp(P - center, -e), np.ldexp(H - center, -e)
    flags = "Q"
    if min_angle is not None:
        min_angle = _validate.number_in(min_angle, "min_angle", 0, _validate.MAX_MIN_ANGLE, "degrees")
        if min_angle == 0:
            raise ValueError("min_angle must be > 0 degrees (None for no angle bound)")
        flags += f"q{min_angle:.10f}"
    max_area = _validate.element_bound(max_area, "max_area", np.ldexp(hi - lo, -e), e, 2, "the units of points, squared")
    if max_area is not None:
        flags += f"a{max_area:.40f}"  # fixed point: Triangle misreads 1e-12
    V, F = _child.call("triangulate", igl.triangle.triangulate, U, E, UH, flags=flags,
                       long=len(U) + len(E) >= 50_000)[:2]
    if len(F) == 0:
        raise ValueError("nothing was left to triangulate: the segments must enclose a region "
                         "(closed loops) that is not inside a hole")
    V = np.ldexp(V, e) + center
    V[: len(P)] = P  # Triangle keeps the input points first: return them exactly
    return np.ascontiguousarray(V), np.ascontiguousarray(F, dtype=np.int64)
