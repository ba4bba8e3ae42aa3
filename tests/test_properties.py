"""Invariances of every operator under scaling, rotation and translation, and the limits of their input.

Each operator runs on copies ``s * (V R^T + t)`` of small meshes, for s from
1e-150 to 1e150, and its result is compared with the result on ``V``
transformed the way the quantity transforms (Gaussian curvature unchanged,
areas times s**2, curvatures over s, normals rotated, positions moved, ...).
The relative error is ``max |got - expected| / max |expected|``. Then: needle
triangles and out-of-range parameters raise a ValueError naming the cause.
"""

import math

import numpy as np
import pytest
import scipy.sparse as sp

import igltut
from igltut import _validate
from igltut import operators as op

import _meshes

SCALES = [1e-150, 1e-80, 1e-3, 1e3, 1e80, 1e150]


def bumpy():
    return igltut.read_mesh(igltut.data_path("bumpy.off"))


MESHES = {"bumpy.off": bumpy, "perturbed_grid": _meshes.perturbed_grid}


def rotation(seed):
    q, r = np.linalg.qr(np.random.default_rng(seed).standard_normal((3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


# What each operator is checked on: a function of (V, F, s) returning arrays (dt of the flow
# is given in units of length squared, so it is scaled with the mesh), and how its result
# transforms under V -> s (V R^T + t): "same", a power of s ("s^2", "1/s"), "rotate" (unit
# vectors, 1/s**p optionally), "position" (points: s (p R^T + t)).
def _principal(V, F, s):
    pc = op.principal_curvature(V, F)
    return pc.k1, pc.k2, pc.d1, pc.d2, pc.bad


def _flow(V, F, s):
    return op.mean_curvature_flow(V, F, steps=2, dt=1e-3 * s**2)[-1]


def _geodesic(V, F, s):
    return op.exact_geodesic(V, F, [0, 7])


def _gradient(V, F, s):
    G = op.gradient(V, F)
    u = np.sin(np.arange(len(V)))  # any fixed function of the vertices
    return G, op.face_vectors(G @ u)


OPERATORS = {
    "gaussian_curvature": (lambda V, F, s: op.gaussian_curvature(V, F), 0, "same"),
    "mass_matrix voronoi": (lambda V, F, s: op.mass_matrix(V, F), 2, "same"),
    "mass_matrix barycentric": (lambda V, F, s: op.mass_matrix(V, F, "barycentric"), 2, "same"),
    "cotangent_laplacian": (lambda V, F, s: op.cotangent_laplacian(V, F), 0, "same"),
    "laplacian_from_gradient": (lambda V, F, s: op.laplacian_from_gradient(V, F), 0, "same"),
    "mean_curvature": (lambda V, F, s: op.mean_curvature(V, F), -1, "same"),
    "mean_curvature_normal": (lambda V, F, s: op.mean_curvature_normal(V, F), -1, "rotate"),
    "principal_curvature": (_principal, -1, "principal"),
    "gradient": (_gradient, -1, "gradient"),
    "mean_curvature_flow": (_flow, 1, "position"),
    "exact_geodesic": (_geodesic, 1, "same"),
    "face_areas": (lambda V, F, s: op.face_areas(V, F), 2, "same"),
    "face_normals": (lambda V, F, s: op.face_normals(V, F), 0, "rotate"),
    "face_barycenters": (lambda V, F, s: op.face_barycenters(V, F), 1, "position"),
    "vertex_normals": (lambda V, F, s: op.vertex_normals(V, F), 0, "rotate"),
    "vertex_normals area": (lambda V, F, s: op.vertex_normals(V, F, "area"), 0, "rotate"),
    "average_edge_length": (lambda V, F, s: op.average_edge_length(V, F), 1, "same"),
}

# Largest relative error allowed. Measured worst case over these meshes, scales and operators:
# 8.1e-14 (mean_curvature_normal on bumpy.off at 1e150); before the scaling, results at 1e-80
# and 1e80 were NaN, inf or 100 % wrong.
TOLERANCE = 1e-11


def relative_error(got, expected):
    if sp.issparse(expected):
        return abs(sp.csr_matrix(got) - expected).max() / abs(expected).max()
    got, expected = np.asarray(got, float), np.asarray(expected, float)
    assert got.shape == expected.shape
    return np.abs(got - expected).max() / np.abs(expected).max()


def transformed(kind, power, ref, s, R, t):
    """The reference result, transformed as the operator's quantity transforms."""
    k = s ** power
    if kind == "same":
        return ref * k
    if kind == "rotate":
        return ref @ R.T * k
    if kind == "position":
        return (ref @ R.T + t) * s
    raise ValueError(kind)


@pytest.fixture(scope="module", params=sorted(MESHES))
def case(request):
    V, F = MESHES[request.param]()
    V = V / np.abs(V).max()
    reference = {name: f(V, F, 1.0) for name, (f, _, _) in OPERATORS.items()}
    copies = []
    for i, s in enumerate(SCALES):
        R = rotation(i)
        t = np.array([0.3, -1.2, 2.0]) * (i + 1) / len(SCALES)  # up to twice the mesh's size
        copies.append((s, R, t, (V @ R.T + t) * s))
    return request.param, V, F, reference, copies


@pytest.mark.parametrize("name", list(OPERATORS))
def test_operator_obeys_its_invariance_at_every_scale(name, case):
    mesh, V, F, reference, copies = case
    f, power, kind = OPERATORS[name]
    ref = reference[name]
    errors = {}
    for s, R, t, W in copies:
        got = f(W, F, s)
        if kind == "principal":
            k1, k2, d1, d2, bad = got
            np.testing.assert_array_equal(bad, ref[4])
            good = np.setdiff1d(np.arange(len(V)), bad)
            # directions are defined up to sign, and only where the curvatures differ
            distinct = good[np.abs(ref[0] - ref[1])[good] > 1e-3 * np.abs(ref[0]).max()]
            err = max(relative_error(k1, ref[0] / s), relative_error(k2, ref[1] / s),
                      np.max(1 - np.abs(np.einsum("ij,ij->i", d1[distinct], ref[2][distinct] @ R.T))),
                      np.max(1 - np.abs(np.einsum("ij,ij->i", d2[distinct], ref[3][distinct] @ R.T))))
        elif kind == "gradient":
            G, g = got
            assert G.shape == ref[0].shape
            err = relative_error(g, ref[1] @ R.T / s)  # the gradient of the same u, rotated, over s
        else:
            assert np.all(np.isfinite(got.data if sp.issparse(got) else got))
            err = relative_error(got, transformed(kind, power, ref, s, R, t))
        errors[s] = err
    print(f"{mesh} {name}: " + " ".join(f"{s:.0e}:{e:.1e}" for s, e in errors.items()))
    assert max(errors.values()) < TOLERANCE, errors


def test_every_operator_is_in_the_property_table():
    """A new operator must say how it transforms (add it to OPERATORS above)."""
    covered = {name.split()[0] for name in OPERATORS}
    exported = set(op.__all__) - {"PrincipalCurvature", "face_vectors"}
    assert exported - covered == set()


def test_reference_values_are_what_the_operators_give_at_unit_scale():
    """The references are the operators' usual answers, not artefacts of the scaling (a cross-check)."""
    V, F = bumpy()
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
    for s in (1e-150, 1e150):
        W = V * s
        assert op.gaussian_curvature(W, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
        assert op.mass_matrix(W, F).diagonal().sum() == pytest.approx(op.face_areas(V, F).sum() * s**2, rel=1e-12)
        L = op.cotangent_laplacian(W, F)
        assert np.abs(L @ np.ones(len(V))).max() < 1e-12 * abs(L).max()


# --- the scaling mechanism ---------------------------------------------------

def test_normalize_divides_by_a_power_of_two_exactly():
    V, F = bumpy()
    for s in (2.0**-400, 1.0, 3e140):
        U, e = _validate.normalize(V * s)
        assert 0.5 <= np.abs(U).max() < 1
        np.testing.assert_array_equal(np.ldexp(U, e), V * s)  # exact: no digit changed


def test_rescaled_results_equal_the_unit_scale_results_times_a_power_of_two():
    """For s a power of two the scaling is exact, so the results are equal to the last bit."""
    V, F = bumpy()
    s = 2.0**300
    np.testing.assert_array_equal(op.mean_curvature(V * s, F), op.mean_curvature(V, F) / s)
    np.testing.assert_array_equal(op.face_areas(V / s, F), op.face_areas(V, F) / s**2)
    np.testing.assert_array_equal(op.exact_geodesic(V * s, F, 3), op.exact_geodesic(V, F, 3) * s)


def test_a_result_beyond_float64_raises_instead_of_returning_inf():
    V, F = _meshes.icosphere(1)
    with pytest.raises(ValueError, match=r"mass_matrix does not fit in float64.*1e3[01]\d"):
        op.mass_matrix(V * 1e155, F)
    with pytest.raises(ValueError, match=r"face_areas does not fit in float64"):
        op.face_areas(V * 1e-155, F)
    assert op.gaussian_curvature(V * 1e300, F).sum() == pytest.approx(4 * np.pi)  # an angle always fits


def test_the_decorator_keeps_the_signature_and_the_docstring():
    import inspect
    assert list(inspect.signature(op.mean_curvature).parameters) == ["V", "F"]
    assert "Signed mean curvature" in op.mean_curvature.__doc__


# --- needle triangles --------------------------------------------------------

def needle_fan(height, x=0.5):
    """A closed fan around the apex P = (x, height, 0) of the thin triangle (0, 1, P)."""
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, -0.3], [0, 1, -0.3], [x, height, 0], [0.5, 0.5, -1]], float)
    F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 5], [2, 1, 5], [3, 2, 5], [0, 3, 5]])
    return V, F


def exact_cotangent_laplacian(V, F):
    """Cotangents from the coordinates (dot over cross), which stay accurate for needles."""
    L = np.zeros((len(V), len(V)))
    for f in F:
        for k in range(3):
            o, i, j = f[k], f[(k + 1) % 3], f[(k + 2) % 3]
            a, b = V[i] - V[o], V[j] - V[o]
            c = 0.5 * a @ b / np.linalg.norm(np.cross(a, b))
            L[i, j] += c
            L[j, i] += c
    L[np.diag_indices(len(V))] = -L.sum(axis=1)
    return L


def test_libigl_cotangents_break_on_a_needle_1e_9_high():
    """The measurement behind the threshold: NaN at 1e-9, digits lost long before, right at 1e-6."""
    import igl
    V, F = needle_fan(1e-9)
    assert not np.isfinite(igl.cotmatrix(V, F).data).all()  # what libigl gives on its own
    for height, worst in ((1e-6, 1e-4), (1e-7, 1e-2)):
        V, F = needle_fan(height)
        err = relative_error(igl.cotmatrix(V, F).toarray(), exact_cotangent_laplacian(V, F))
        assert err < worst
    V, F = needle_fan(1e-7)
    assert relative_error(igl.cotmatrix(V, F).toarray(), exact_cotangent_laplacian(V, F)) > 1e-5


@pytest.mark.parametrize("operator", ["cotangent_laplacian", "mean_curvature", "mean_curvature_normal",
                                      "mean_curvature_flow"])
@pytest.mark.parametrize("height", [1e-9, 5e-7])
def test_cotangent_operators_refuse_a_needle(operator, height):
    V, F = needle_fan(height)
    with pytest.raises(ValueError, match=r"F\[0\] = \[0, 1, 4\].*too thin|too thin.*F\[0\]") as e:
        getattr(op, operator)(V, F)
    assert operator in str(e.value) and "1e-06" in str(e.value)


def test_cotangent_operators_accept_a_triangle_just_above_the_threshold():
    V, F = needle_fan(2e-6)  # relative height 2e-6 over the longest edge, 1
    L = op.cotangent_laplacian(V, F).toarray()
    assert relative_error(L, exact_cotangent_laplacian(V, F)) < 1e-5
    assert np.isfinite(op.mean_curvature(V, F)).all()


@pytest.mark.parametrize("height", [1e-9, 1e-11])
def test_operators_without_cotangents_stay_finite_on_a_needle(height):
    """Angles, areas, normals, gradients, fitting and geodesics do not need the threshold (measured)."""
    V, F = needle_fan(height)
    assert op.gaussian_curvature(V, F).sum() == pytest.approx(4 * np.pi, abs=1e-9)
    assert np.isfinite(op.mass_matrix(V, F).diagonal()).all()
    assert np.isfinite(op.vertex_normals(V, F)).all()
    assert np.isfinite(op.gradient(V, F).data).all()
    assert np.isfinite(op.principal_curvature(V, F).k1).all()
    assert np.isfinite(op.exact_geodesic(V, F, 0)).all()
    assert op.face_areas(V, F)[0] == pytest.approx(height / 2, rel=1e-6)


def test_zero_area_faces_raise_in_the_gradient_instead_of_giving_nan():
    V, F = _meshes.grid(2, 2)
    V[4] = [0.25, 0, 0]  # on the segment from V[0] to V[3]: the face [0, 3, 4] is flat
    for operator in (op.gradient, op.laplacian_from_gradient):
        with pytest.raises(ValueError, match=r"zero area.*F\[0\] = \[0, 3, 4\]"):
            operator(V, F)


def test_folded_faces_raise_in_vertex_normals_instead_of_giving_nan():
    Q, QF = _meshes.grid(1, 1)
    with pytest.raises(ValueError, match=r"vertex_normals.*row 0.*cancel out"):
        op.vertex_normals(Q, [QF[0], QF[1, ::-1]])


# --- parameter ranges ---------------------------------------------------------

V1, F1 = _meshes.icosphere(1)

RANGES = {
    "radius 2**31 (wraps in C)": (lambda: op.principal_curvature(V1, F1, radius=2**31), "radius", "2147483647"),
    "radius 2**40 (binding error)": (lambda: op.principal_curvature(V1, F1, radius=2**40), "radius", "C int"),
    "radius 1": (lambda: op.principal_curvature(V1, F1, radius=1), "radius", ">= 2"),
    "steps beyond memory": (lambda: op.mean_curvature_flow(V1, F1, steps=10**9), "steps", "4 GiB"),
    "steps negative": (lambda: op.mean_curvature_flow(V1, F1, steps=-1), "steps", ">= 0"),
    "dt underflows at the mesh's scale": (lambda: op.mean_curvature_flow(V1 * 1e150, F1, dt=1e-20), "dt", "float64"),
    "dt overflows at the mesh's scale": (lambda: op.mean_curvature_flow(V1 * 1e-150, F1, dt=1e10), "dt", "float64"),
    "dt zero": (lambda: op.mean_curvature_flow(V1, F1, dt=0.0), "dt", "> 0"),
    "dt NaN": (lambda: op.mean_curvature_flow(V1, F1, dt=math.nan), "dt", "finite"),
}


@pytest.mark.parametrize("name", list(RANGES))
def test_out_of_range_parameters_raise_naming_the_argument(name):
    call, argument, words = RANGES[name]
    with pytest.raises(ValueError) as e:
        call()
    assert argument in str(e.value) and words in str(e.value), str(e.value)


def test_largest_accepted_radius_and_a_large_dt_work():
    pc = op.principal_curvature(V1, F1, radius=2**31 - 1)  # every vertex's neighbourhood is the whole mesh
    np.testing.assert_array_equal(pc.k1, op.principal_curvature(V1, F1, radius=10).k1)
    frames = op.mean_curvature_flow(V1, F1, steps=1, dt=1e100)  # collapses to a point, finitely
    assert np.isfinite(frames[1]).all() and np.ptp(frames[1], axis=0).max() < 1e-50
