"""Chapter 8 (part 1): triangulate, tetrahedralize, winding_number and read_tet_mesh.

Values: areas and volumes conserved, quality bounds met, winding numbers of closed and open
meshes, the shipped tet meshes read as libigl reads them. Bad inputs, which make Triangle hang
or return garbage and TetGen fail or abort, run in a child process (``test_bad_input_*``), so
that a crash or a hang fails the test instead of killing pytest.
"""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import igltut
from igltut import operators as op


def square_with_hole(a=1.0, b=0.4):
    """The square [0, a]^2 with the square hole of side b at its centre: area a**2 - b**2."""
    lo, hi = (a - b) / 2, (a + b) / 2
    P = np.array([[0, 0], [a, 0], [a, a], [0, a], [lo, lo], [hi, lo], [hi, hi], [lo, hi]], float)
    ring = lambda o: [[o, o + 1], [o + 1, o + 2], [o + 2, o + 3], [o + 3, o]]
    return P, np.array(ring(0) + ring(4)), np.array([[a / 2, a / 2]])


def areas(V, F):
    e1, e2 = V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]
    return (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2


def angles(V, F):
    """(m, 3) the triangles' angles in degrees."""
    out = []
    for i in range(3):
        a, b, c = V[F[:, i]], V[F[:, (i + 1) % 3]], V[F[:, (i + 2) % 3]]
        u, v = b - a, c - a
        cos = np.einsum("ij,ij->i", u, v) / np.linalg.norm(u, axis=1) / np.linalg.norm(v, axis=1)
        out.append(np.degrees(np.arccos(np.clip(cos, -1, 1))))
    return np.column_stack(out)


def tet_volumes(TV, TT):
    a, b, c, d = (TV[TT[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6


def signed_volume(V, F):
    return np.einsum("ij,ij->i", np.cross(V[F[:, 0]], V[F[:, 1]]), V[F[:, 2]]).sum() / 6


def cube():
    """The unit cube [0, 1]^3, 12 triangles oriented outwards."""
    V = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], float)
    F = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return V, F


# -- triangulate --------------------------------------------------------------------------
def test_triangulation_of_a_square_with_a_hole_conserves_its_area():
    P, E, H = square_with_hole()
    V, F = op.triangulate(P, E, H)
    A = areas(V, F)
    assert (A > 0).all()  # counter-clockwise
    assert abs(A.sum() - (1 - 0.16)) < 1e-14
    np.testing.assert_array_equal(V[: len(P)], P)
    assert len(V) == 8 and len(F) == 8  # no Steiner points without bounds: 8 triangles fill the ring


@pytest.mark.parametrize("min_angle", [20, 30, 33])
def test_refinement_meets_the_angle_and_area_bounds_and_keeps_the_area(min_angle):
    P, E, H = square_with_hole()
    V, F = op.triangulate(P, E, H, max_area=0.005, min_angle=min_angle)
    A = areas(V, F)
    assert (A > 0).all() and A.max() <= 0.005
    assert abs(A.sum() - 0.84) < 1e-13
    assert angles(V, F).min() >= min_angle - 1e-9
    np.testing.assert_array_equal(V[: len(P)], P)
    assert len(F) >= 0.84 / 0.005


def test_a_polygon_with_a_polygonal_hole_has_the_shoelace_area():
    k = np.arange(40)
    outer = np.column_stack([np.cos(k * np.pi / 20), np.sin(k * np.pi / 20)]) * (1 + 0.2 * np.cos(3 * k * np.pi / 20))[:, None]
    inner = 0.3 * np.column_stack([np.cos(k[:7] * 2 * np.pi / 7), np.sin(k[:7] * 2 * np.pi / 7)]) + [0.1, 0]
    shoelace = lambda Q: 0.5 * abs(np.sum(Q[:, 0] * np.roll(Q[:, 1], -1) - np.roll(Q[:, 0], -1) * Q[:, 1]))
    ring = lambda n, o: np.column_stack([o + np.arange(n), o + (np.arange(n) + 1) % n])
    V, F = op.triangulate(np.vstack([outer, inner]), np.vstack([ring(40, 0), ring(7, 40)]), [[0.1, 0]],
                          min_angle=28)
    assert abs(areas(V, F).sum() - (shoelace(outer) - shoelace(inner))) < 1e-13
    assert angles(V, F).min() >= 28 - 1e-9


def test_the_triangulation_is_constrained_delaunay_for_a_convex_polygon():
    """No vertex strictly inside a triangle's circumcircle (a convex domain: every point sees every other)."""
    rng = np.random.default_rng(3)
    k = np.sort(rng.uniform(0, 2 * np.pi, 30))
    P = np.column_stack([np.cos(k), np.sin(k)])
    P = np.vstack([P, rng.uniform(-0.5, 0.5, (40, 2))])
    E = np.column_stack([np.arange(30), (np.arange(30) + 1) % 30])
    V, F = op.triangulate(P, E)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    d = 2 * (a[:, 0] * (b[:, 1] - c[:, 1]) + b[:, 0] * (c[:, 1] - a[:, 1]) + c[:, 0] * (a[:, 1] - b[:, 1]))
    sq = lambda x: (x ** 2).sum(axis=1)
    ux = (sq(a) * (b[:, 1] - c[:, 1]) + sq(b) * (c[:, 1] - a[:, 1]) + sq(c) * (a[:, 1] - b[:, 1])) / d
    uy = (sq(a) * (c[:, 0] - b[:, 0]) + sq(b) * (a[:, 0] - c[:, 0]) + sq(c) * (b[:, 0] - a[:, 0])) / d
    centre = np.column_stack([ux, uy])
    r = np.linalg.norm(a - centre, axis=1)
    dist = np.linalg.norm(V[None, :, :] - centre[:, None, :], axis=2)
    assert (dist >= r[:, None] * (1 - 1e-9)).all()
    assert len(F) == 2 * len(V) - 30 - 2  # Euler: 2n - h - 2 triangles for h hull points


# -- tetrahedralize -----------------------------------------------------------------------
def test_the_cube_is_filled_with_its_volume():
    V, F = cube()
    TV, TT, TF = op.tetrahedralize(V, F, quality=False)
    assert len(TV) == 8 and (tet_volumes(TV, TT) > 0).all()
    assert abs(tet_volumes(TV, TT).sum() - 1) < 1e-15
    assert abs(signed_volume(TV, TF) - 1) < 1e-15  # the boundary, oriented outwards


@pytest.mark.parametrize("max_volume", [0.01, 0.002])
def test_max_volume_is_respected_and_the_volume_conserved(max_volume):
    V, F = cube()
    TV, TT, TF = op.tetrahedralize(V, F, max_volume=max_volume)
    vol = tet_volumes(TV, TT)
    # TetGen treats the bound as a target: measured, 0 and 9 of the tets above it, by at most 1.1 times
    assert (vol > 0).all() and vol.max() <= 1.5 * max_volume and (vol > max_volume).mean() < 0.02
    assert abs(vol.sum() - 1) < 1e-13
    assert len(TT) >= 1 / max_volume
    np.testing.assert_array_equal(TV[:8], V)
    assert abs(signed_volume(TV, TF) - 1) < 1e-13
    assert len(TF) > 12  # the surface was split so that the bound can hold near it


def test_max_volume_is_met_by_almost_every_tet_of_the_knight():
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    TV, TT, TF = op.tetrahedralize(V, F, max_volume=1e-5)
    vol = tet_volumes(TV, TT)
    # measured: 40 of 6,650 tets above the bound, the largest 1.35 times it
    assert (vol > 0).all() and vol.max() <= 1.5e-5 and (vol > 1e-5).mean() < 0.01
    assert abs(vol.sum() - signed_volume(V, F)) < 1e-12 * signed_volume(V, F)


def test_keeping_the_surface_keeps_the_cube_whole():
    """TetGen's Y: the cube's 12 triangles cannot be split, and no interior point fits beside them."""
    V, F = cube()
    TV, TT, TF = op.tetrahedralize(V, F, max_volume=0.01, keep_surface=True)
    assert len(TV) == 8 and len(TT) == 6 and tet_volumes(TV, TT).max() > 0.01


def test_the_knight_keeps_its_surface_and_volume():
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    TV, TT, TF = op.tetrahedralize(V, F)
    vol = tet_volumes(TV, TT)
    assert (vol > 0).all()
    assert abs(vol.sum() - abs(signed_volume(V, F))) < 1e-12 * abs(signed_volume(V, F))
    np.testing.assert_array_equal(TV[: len(V)], V)
    key = lambda G: {tuple(sorted(f)) for f in G.tolist()}
    assert key(TF) == key(F)  # the surface's triangles, kept (TetGen's Y)
    assert len(TV) > len(V)  # quality refinement inserted points


# -- winding_number -----------------------------------------------------------------------
def test_winding_numbers_of_a_closed_cube_are_one_inside_and_zero_outside():
    V, F = cube()
    inside = np.random.default_rng(0).uniform(0.05, 0.95, (50, 3))
    outside = inside + [1.5, 0, 0]
    w = op.winding_number(V, F, np.vstack([inside, outside]))
    np.testing.assert_allclose(w[:50], 1, atol=1e-12)
    np.testing.assert_allclose(w[50:], 0, atol=1e-12)
    np.testing.assert_allclose(op.winding_number(V, F[:, ::-1], inside), -1, atol=1e-12)


def test_a_cube_without_its_top_is_five_sixths_at_its_centre_and_one_half_in_the_missing_face():
    V, F = cube()
    open_box = F[[not (V[f, 2] == 1).all() for f in F]]
    assert len(open_box) == 10
    w = op.winding_number(V, open_box, [[0.5, 0.5, 0.5], [0.5, 0.5, 1.0], [0.5, 0.5, 3.0]])
    # each face subtends 4 pi / 6 at the centre; a face's centre sees the five others as half the sphere
    np.testing.assert_allclose(w[:2], [5 / 6, 1 / 2], atol=1e-12)
    assert 0 < w[2] < 0.05  # outside, above the hole: small, not 0


def test_fast_winding_numbers_agree_with_the_exact_ones():
    V, F = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    Q = np.random.default_rng(1).uniform(V.min(axis=0), V.max(axis=0), (2000, 3))
    exact, fast = op.winding_number(V, F, Q), op.winding_number(V, F, Q, exact=False)
    assert np.abs(exact - fast).max() < 0.02
    assert set(np.round(exact, 6)) <= {0.0, 1.0}  # a closed mesh: 0 or 1 (away from the surface)


def test_the_bunny_surface_encloses_exactly_its_volume_of_tets():
    """bunny.mesh fills a region around the bunny; its triangles (the bunny) are faces of the tets."""
    V, T, F = igltut.read_tet_mesh(igltut.data_path("bunny.mesh"))
    w = op.winding_number(V, F, V[T].mean(axis=1))
    assert np.abs(w - np.round(w)).max() < 1e-9 and set(np.round(w)) == {0.0, 1.0}
    inside = w > 0.5
    assert inside.sum() == 22874
    assert abs(tet_volumes(V, T)[inside].sum() - signed_volume(V, F)) < 1e-12 * signed_volume(V, F)
    fast = op.winding_number(V, F, V[T].mean(axis=1), exact=False)
    assert np.array_equal(fast > 0.5, inside)


# -- read_tet_mesh ------------------------------------------------------------------------
@pytest.mark.parametrize("name, counts", [("bunny.mesh", (5433, 34055, 6966)), ("hand.mesh", (7234, 29998, 9556)),
                                          ("octopus-low.mesh", (452, 1140, 898))])
def test_the_shipped_tet_meshes_read_as_libigl_reads_them(name, counts):
    import igl

    V, T, F = igltut.read_tet_mesh(igltut.data_path(name))
    assert (len(V), len(T), len(F)) == counts
    assert V.dtype == np.float64 and T.dtype == np.int64 and F.dtype == np.int64
    V2, T2, F2 = igl.readMESH(str(igltut.data_path(name)))
    np.testing.assert_array_equal(V, V2)
    np.testing.assert_array_equal(T, T2)
    np.testing.assert_array_equal(F, F2)
    # the listed triangles are faces of the tets; for the hand and the octopus, their boundary
    faces = np.sort(T[:, [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]].reshape(-1, 3), axis=1)
    unique, counts_ = np.unique(faces, axis=0, return_counts=True)
    listed = {tuple(sorted(f)) for f in F.tolist()}
    assert listed <= {tuple(f) for f in unique.tolist()}
    if name != "bunny.mesh":  # the bunny's tets fill a box-like region around it (see above)
        assert {tuple(f) for f in unique[counts_ == 1].tolist()} == listed
        vol = np.abs(tet_volumes(V, T)).sum()
        assert abs(abs(signed_volume(V, F)) - vol) < 1e-9 * vol


MEDIT = "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"


@pytest.mark.parametrize("text, words", [
    (MEDIT + "Tetrahedra\n1\n0 1 2 3 0\nEnd\n", "outside 1..4"),
    (MEDIT + "Tetrahedra\n1\n1 2 3 5 0\nEnd\n", "outside 1..4"),
    (MEDIT + "Tetrahedra\n2\n1 2 3 4 0\nEnd\n", "ends first"),
    (MEDIT + "Tetrahedra\n1\n1 2 2 4 0\nEnd\n", "repeat a vertex"),
    (MEDIT + "Triangles\n1\n1 2 3 0\nEnd\n", "no Tetrahedra"),
    (MEDIT.replace("1 0 0 0", "nan 0 0 0") + "Tetrahedra\n1\n1 2 3 4 0\n", "non-finite"),
    (MEDIT.replace("Dimension 3", "Dimension 2") + "Tetrahedra\n1\n1 2 3 4 0\n", "Dimension 3"),
    (MEDIT + "Prisms\n1\n1 2 3 4 0\n", "unknown section"),
    ("OFF\n3 1 0\n", "not a MEDIT"),
    (MEDIT + "Tetrahedra\n1\n1 2 x 4 0\n", "must be numbers"),
])
def test_bad_medit_files_raise_naming_the_problem(tmp_path, text, words):
    path = tmp_path / "bad.mesh"
    path.write_text(text)
    with pytest.raises(ValueError, match=words):
        igltut.read_tet_mesh(path)


def test_a_small_medit_file_with_other_sections_reads():
    import os, tempfile

    text = MEDIT + "Edges\n1\n1 2 0\nTetrahedra\n1\n1 2 3 4 7\nCorners\n1\n1\nEnd\n"
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "ok.mesh")
        open(path, "w").write(text)
        V, T, F = igltut.read_tet_mesh(path)
    assert T.tolist() == [[0, 1, 2, 3]] and F.shape == (0, 3) and V[1].tolist() == [1, 0, 0]
    with pytest.raises(FileNotFoundError):
        igltut.read_tet_mesh("no-such-file.mesh")


# -- bad inputs, each in a child process ----------------------------------------------------
CHILD = textwrap.dedent("""
    import json, sys
    import numpy as np
    import igltut
    from igltut import operators as op
    sys.path.insert(0, {tests!r})
    import test_triangle_tetgen_winding as t

    P, E, H = t.square_with_hole()
    V, F = t.cube()
    KV, KF = igltut.read_mesh(igltut.data_path("decimated-knight.off"))
    for name, code in json.loads(sys.stdin.read()):
        try:
            exec(code)
            out = {{"name": name, "error": None}}
        except Exception as e:
            out = {{"name": name, "error": type(e).__name__, "message": str(e)}}
        print(json.dumps(out), flush=True)  # a crash in the next case leaves this line behind
""")


def run_cases(cases, timeout=300):
    """Run ``[(name, code), ...]`` one after the other in ONE child process; return ``{name: result}``
    for the cases that finished, and the child's exit code and stderr."""
    tests = str(__import__("pathlib").Path(__file__).resolve().parent)
    r = subprocess.run([sys.executable, "-c", CHILD.format(tests=tests)], input=json.dumps(cases),
                       capture_output=True, text=True, timeout=timeout, cwd=tests)
    results = {}
    for line in r.stdout.splitlines():
        if line.startswith("{"):
            out = json.loads(line)
            results[out["name"]] = out
    return results, r.returncode, r.stderr[-2000:]


BAD = {
    # Triangle: hangs on NaN, returns a wrong mesh for crossing segments, loops on high angle bounds
    "triangle NaN point": ("Q = P.copy(); Q[2, 0] = np.nan; op.triangulate(Q, E, H)", "points", "non-finite"),
    "triangle NaN hole": ("op.triangulate(P, E, [[np.nan, 0.5]])", "holes", "non-finite"),
    "triangle duplicate points": ("op.triangulate(np.vstack([P, P[:1]]), E, H)", "points", "same point"),
    "triangle zero-length segment": ("op.triangulate(P, np.vstack([E, [[2, 2]]]), H)", "segments", "zero length"),
    "triangle crossing segments": ("op.triangulate(P, np.vstack([E, [[0, 2], [1, 3]]]), H)", "segments", "cross"),
    "triangle segment through a point": ("op.triangulate(np.vstack([P, [[0.5, 0]]]), E, H)", "lies on", "split"),
    "triangle overlapping segments": (
        "op.triangulate(np.vstack([P, [[0.5, 0], [1.5, 0]]]), np.vstack([E, [[8, 9]]]), H)", "segments", "cross"),
    "triangle index out of range": ("op.triangulate(P, E + 1, H)", "segments", "outside"),
    "triangle collinear points": ("op.triangulate([[0, 0], [1, 1], [2, 2]], [[0, 1], [1, 2]])", "points", "one line"),
    "triangle min_angle 40": ("op.triangulate(P, E, H, min_angle=40)", "min_angle", "33"),
    "triangle min_angle NaN": ("op.triangulate(P, E, H, min_angle=float('nan'))", "min_angle", "degrees"),
    "triangle tiny max_area": ("op.triangulate(P, E, H, max_area=1e-12)", "max_area", "elements"),
    "triangle open graph": ("op.triangulate(P, E[:3])", "nothing", "enclose"),
    "triangle 3-D points": ("op.triangulate(np.zeros((4, 3)), E[:4])", "points", "(n, 2)"),
    # TetGen: fails (or aborts) on open, non-manifold, self-intersecting surfaces and duplicated faces
    "tetgen open surface": ("op.tetrahedralize(KV, KF[1:])", "open", "exactly two"),
    "tetgen duplicated face": ("op.tetrahedralize(KV, np.vstack([KF, KF[:1]]))", "not edge-manifold", "exactly two"),
    "tetgen non-manifold edge": (
        "op.tetrahedralize(np.vstack([V, [[0.5, -1, 0.5]]]), np.vstack([F, [[0, 1, 8], [0, 8, 1]]]))",
        "not edge-manifold", "exactly two"),
    "tetgen self-intersection": (
        "op.tetrahedralize(np.vstack([V, V + 0.5]), np.vstack([F, F + 8]))", "intersects itself", "F["),
    "tetgen duplicate point": (
        "G = F.copy(); G[G == 7] = 8; G[0] = [0, 2, 1]; op.tetrahedralize(np.vstack([V, V[7:]]), "
        "np.vstack([G[:3], [[5, 7, 6]], G[4:]]))", "same point", "merge"),
    "tetgen unused vertex": ("op.tetrahedralize(np.vstack([V, [[5, 5, 5]]]), F)", "V[8]", "no face"),
    "tetgen repeated corner": ("G = F.copy(); G[0] = [0, 0, 1]; op.tetrahedralize(V, G)", "F", "repeat"),
    "tetgen flat face": (
        "W = np.vstack([V, [[0.5, 0, 0]]]); G = F.copy(); G[4] = [0, 8, 4]; "
        "op.tetrahedralize(W, np.vstack([G, [[8, 1, 4], [1, 8, 0]]]))", "zero area", "positive"),
    "tetgen NaN vertex": ("W = V.copy(); W[3, 1] = np.nan; op.tetrahedralize(W, F)", "V", "non-finite"),
    "tetgen tiny max_volume": ("op.tetrahedralize(V, F, max_volume=1e-9)", "max_volume", "elements"),
    "tetgen quality 'yes'": ("op.tetrahedralize(V, F, quality='yes')", "quality", "True or False"),
    # winding_number: an index past the end crashes libigl
    "winding index out of range": ("op.winding_number(V, F + 1, [[0.5, 0.5, 0.5]])", "F", "outside"),
    "winding NaN point": ("op.winding_number(V, F, [[np.nan, 0.5, 0.5]])", "points", "non-finite"),
    "winding 2-D points": ("op.winding_number(V, F, [[0.5, 0.5]])", "points", "(n, 3)"),
}


@pytest.fixture(scope="module")
def bad_results():
    return run_cases([(name, code) for name, (code, _, _) in BAD.items()])


@pytest.mark.parametrize("name", list(BAD))
def test_bad_input_raises_a_clear_error_in_a_child_process(name, bad_results):
    results, code, stderr = bad_results
    assert name in results, f"the child process died at or before this case (exit {code}): {stderr}"
    out = results[name]
    assert out["error"] in ("ValueError", "TypeError"), out
    _, first, second = BAD[name]
    assert first in out["message"] and second in out["message"], out["message"]


def test_the_child_process_check_would_catch_a_crash():
    results, code, _ = run_cases([("fine", "pass"), ("crash", "import os; os.abort()"), ("after", "pass")])
    assert results["fine"]["error"] is None and "crash" not in results and "after" not in results
    assert code != 0


# -- cut-away views (igltut.cut_away, igltut.cut_away_frames) ---------------------------------
def test_cut_away_of_a_tet_grid_is_the_closed_surface_of_the_lower_half():
    TV, TT = op.tet_grid(4)
    V, F = igltut.cut_away(TV, TT, normal=(0, 0, 2), offset=0.0)  # any normal length
    # the tets below z = 0 form the box [-1, 1]^2 x [-1, 0] exactly: volume 4, area 4 + 4 + 4 * 2 * 1
    assert abs(signed_volume(V, F) - 4) < 1e-12
    e = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert abs(np.linalg.norm(e, axis=1).sum() / 2 - 16) < 1e-12
    assert V[np.unique(F), 2].max() == 0.0
    _, none = igltut.cut_away(TV, TT, offset=-5.0)
    assert none.shape == (0, 3)


def test_cut_away_frames_show_each_cut_and_hide_the_rest():
    TV, TT = op.tet_grid(3)
    offsets = [-0.5, 0.2, 2.0]
    frames, F, got = igltut.cut_away_frames(TV, TT, normal=(1, 0, 0), offsets=offsets)
    assert len(frames) == 3 and got.tolist() == offsets
    for frame, d in zip(frames, offsets):
        corners = frame.reshape(-1, 3, 3).astype(float)
        shown = np.ptp(corners, axis=1).max(axis=1) > 0
        _, expected = igltut.cut_away(TV, TT, normal=(1, 0, 0), offset=d)
        assert shown.sum() == len(expected)
        assert abs(signed_volume(corners[shown].reshape(-1, 3), F[: shown.sum()]) -
                   signed_volume(TV, expected)) < 1e-6  # float32 corners
    assert abs(signed_volume(frames[-1].astype(float), F) - 8) < 1e-5  # the whole box, hidden triangles add 0


@pytest.mark.parametrize("call, words", [
    (lambda: igltut.cut_away(*op.tet_grid(2), normal=(0, 0, 0)), "normal"),
    (lambda: igltut.cut_away(*op.tet_grid(2), offset=float("nan")), "offset"),
    (lambda: igltut.cut_away(op.tet_grid(2)[0], op.tet_grid(2)[1] + 100), r"\bT\b"),
    (lambda: igltut.cut_away_frames(*op.tet_grid(2), steps=1), "steps"),
    (lambda: igltut.cut_away_frames(*op.tet_grid(2), offsets=np.zeros(65)), "offsets"),
])
def test_cut_away_checks_its_arguments(call, words):
    with pytest.raises((ValueError, TypeError), match=words):
        call()
