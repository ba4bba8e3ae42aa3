"""One test per root-cause class of issue 19 (the seams between the chapters).

Each class was fixed as a class; each test here failed before the fix.
Class 1 (vertices in no face) and the whole-API contract are in
tests/test_contract.py; class 2 (long work) in tests/test_long_work.py.
"""

import numpy as np
import pytest
import scipy.sparse as sp

import igltut
import igltut.operators as op
from igltut.viewer import html as _html


# -- class 3: quadratic_program with equal bounds -------------------------------------------
def test_quadratic_program_equal_bounds_fix_the_variable():
    # min 1/2 |z|^2 + b.z with z0 in [0, 0] and z1 in [0.5, 0.5]: the active set used to cycle
    # (a multiplier of exactly 0 released z0, whose free solve then landed past its bound)
    Q = sp.eye(3).tocsc()
    z = op.quadratic_program(Q, np.array([1.0, -1.0, 0.3]), [], [], [0.0, 0.5, -1.0], [0.0, 0.5, 1.0])
    assert z.tolist() == [0.0, 0.5, -0.3]
    # bounds equal to the unconstrained minimiser: every multiplier is 0 (up to rounding) and
    # the old active set cycled ("did not converge"); the bounds are the answer, exactly
    rng = np.random.default_rng(0)
    for _ in range(20):
        A = rng.normal(size=(4, 4))
        Q4 = sp.csc_matrix(A @ A.T + 0.1 * np.eye(4))
        z0 = rng.normal(size=4)
        assert op.quadratic_program(Q4, -(Q4 @ z0), [], [], z0, z0).tolist() == z0.tolist()
    # equal bounds on every variable of a coupled problem: the bounds are the answer, exactly
    L = sp.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(5, 5)).tocsc()
    b = np.linspace(-1, 1, 5)
    z = op.quadratic_program(L, np.zeros(5), [], [], b, b)
    assert z.tolist() == b.tolist()


@pytest.mark.parametrize("end", [np.inf, -np.inf])
def test_quadratic_program_infinite_equal_bounds_are_refused(end):
    with pytest.raises(ValueError, match=r"lower\[1\] == upper\[1\]"):
        op.quadratic_program(sp.eye(2).tocsc(), np.zeros(2), [], [], [0.0, end], [1.0, end])


def test_quadratic_program_iterations_are_bounded_above():
    with pytest.raises(ValueError, match="max_iterations"):
        op.quadratic_program(sp.eye(2).tocsc(), np.zeros(2), [], [], 0.0, 1.0, max_iterations=10**9)


# -- class 4: functions that take only faces do not trust the largest index ------------------
HUGE = 2**40


def test_face_only_functions_work_in_memory_of_the_faces():
    F = np.array([[0, 1, HUGE], [1, 2, HUGE]])  # a two-triangle strip with one far index
    loop = op.boundary_loop(F)
    assert loop.tolist() == [0, 1, 2, HUGE]
    E = op.boundary_facets(F)
    assert sorted(map(tuple, E.tolist())) == sorted([(0, 1), (HUGE, 0), (1, 2), (2, HUGE)])
    # the messages keep the caller's numbering
    with pytest.raises(ValueError, match=rf"edge \[1, {HUGE}\] is shared by 3"):
        op.boundary_facets(np.array([[0, 1, HUGE], [1, 2, HUGE], [1, HUGE, 3]]))


def test_irregular_vertices_refuses_a_result_beyond_memory():
    with pytest.raises(ValueError, match="F: its largest index 1099511627776.*available"):
        op.irregular_vertices(np.array([[0, 1, HUGE]]))
    # far indices within memory: the same answer as the compact mesh, False in no face
    V, F = np.array([[0, 1, 2], [0, 2, 3]]), None
    compact = op.irregular_vertices(V)
    far = op.irregular_vertices(np.where(V == 3, 1000, V))
    assert far.shape == (1001,) and far[[0, 1, 2, 1000]].tolist() == compact.tolist()
    assert not far[3:1000].any()


# -- class 5: I/O edge cases --------------------------------------------------------------------
def test_off_with_an_index_beyond_int64_names_its_line(tmp_path):
    p = tmp_path / "big.off"
    p.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n")
    with pytest.raises(ValueError, match="line 6"):
        igltut.read_mesh(p)


@pytest.mark.parametrize("shape", [(0, 0), (0, 3), (4, 0)])
def test_empty_dmat_round_trips(tmp_path, shape):
    p = tmp_path / "empty.dmat"
    igltut.write_dmat(p, np.zeros(shape))
    A = igltut.read_dmat(p)
    assert A.shape == shape and A.dtype == np.float64


def test_binary_dmat_still_read(tmp_path):
    p = tmp_path / "b.dmat"
    p.write_bytes(b"0 0\n2 1\n" + np.array([1.5, -2.0], "<f8").tobytes())
    assert igltut.read_dmat(p).tolist() == [[1.5, -2.0]]


# -- class 6: uv_distortion(kind="area") on collapsed faces -----------------------------------
def test_area_distortion_of_collapsed_faces_is_minus_inf():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float)
    F = np.array([[0, 1, 2], [1, 3, 2]])
    point = np.zeros((4, 2))                                  # every face to one point
    assert op.uv_distortion(V, F, point, kind="area").tolist() == [-np.inf, -np.inf]
    segment = np.c_[V[:, 0], np.zeros(4)]                     # every face to a segment
    assert op.uv_distortion(V, F, segment, kind="area").tolist() == [-np.inf, -np.inf]
    half = V[:, :2].copy()
    half[3] = [0.5, 0.5]                                      # face 1 collapses, face 0 keeps all the area
    d = op.uv_distortion(V, F, half, kind="area")
    assert d[1] == -np.inf and d[0] == pytest.approx(1.0)     # log2(1 / (1/2))


# -- class 7: viewer -----------------------------------------------------------------------------
TRI_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
TRI_F = np.array([[0, 1, 2]])


@pytest.mark.parametrize("arg", ["uv", "n"])
def test_viewer_refuses_uv_and_normals_beyond_float32(arg):
    bad = {"uv": np.array([[0, 0], [1e39, 0], [0, 1]]), "n": np.array([[0, 0, 1], [0, 0, 1e39], [0, 0, 1]])}
    v = igltut.Viewer()
    with pytest.raises(ValueError, match=f"{arg} has coordinates too large for float32"):
        v.add_mesh(TRI_V, TRI_F, **{arg: bad[arg]})
    assert v.scene.objects == {} or len(v.scene.objects) == 0


def test_subplot_add_animation_is_all_or_nothing():
    s = igltut.subplot(TRI_V, TRI_F, s=[1, 2, 0])
    igltut.subplot(TRI_V, TRI_F, s=[1, 2, 1], data=s)
    bad = {(0, 0): {"vertices": [TRI_V + 1, TRI_V + 2]}, (1, 0): {"vertices": [TRI_V + 1, TRI_V * np.nan]}}
    with pytest.raises(ValueError, match=r"vertices\[1\]"):
        s.add_animation(bad)
    for fps in (0, -1, float("nan"), True):
        with pytest.raises(ValueError, match="fps"):
            s.add_animation({(0, 0): {"vertices": [TRI_V + 1, TRI_V + 2]}}, fps=fps)
    for cell in s.cells:   # every cell still shows its mesh, nothing animated
        assert cell.scene.objects[0].vertices.tolist() == TRI_V.tolist()
        assert cell.scene.animations == {}


@pytest.mark.parametrize("arg", ["imports", "html_frame"])
@pytest.mark.parametrize("value", [1, "no", [], None])
def test_to_html_switches_are_booleans(arg, value):
    v = igltut.plot(TRI_V, TRI_F, return_plot=True)
    with pytest.raises(TypeError, match=arg):
        v.to_html(**{arg: value})
    with pytest.raises(TypeError, match=arg):
        _html.fragment(v.scenes() if hasattr(v, "scenes") else [v.scene], **{arg: value})


# -- class 8: tet_grid validates before it converts -------------------------------------------
@pytest.mark.parametrize("bad", ["abc", [0, 0], [[0, 0, 0], [1, 1, 1]], [0, None, 0], {"x": 0}])
def test_tet_grid_names_its_bad_corner(bad):
    with pytest.raises((ValueError, TypeError), match="lower"):
        op.tet_grid(2, lower=bad)
    with pytest.raises((ValueError, TypeError), match="upper"):
        op.tet_grid(2, upper=bad)
