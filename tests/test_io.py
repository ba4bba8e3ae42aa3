"""read_mesh, read_dmat, write_dmat: round trips, agreement with libigl, and every error case."""

import numpy as np
import pytest

import igltut
from igltut import io

MESHES = ["bumpy.off", "bunny_small.off", "cheburashka.off", "cow.off"]


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


TRIANGLE_OFF = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"


# --- read_mesh ------------------------------------------------------------------

@pytest.mark.parametrize("name", MESHES)
def test_read_mesh_matches_libigl_on_shipped_meshes(name):
    import igl

    path = igltut.data_path(name)
    V, F = igltut.read_mesh(path)
    assert V.dtype == np.float64 and F.dtype == np.int64
    assert V.ndim == F.ndim == 2 and V.shape[1] == F.shape[1] == 3
    assert V.flags.c_contiguous and F.flags.c_contiguous
    V2, F2 = igl.read_triangle_mesh(str(path))
    np.testing.assert_array_equal(V, V2)
    np.testing.assert_array_equal(F, F2)


SHIPPED_MESHES = [n for n in igltut.data.available() if n.endswith((".off", ".obj"))]


@pytest.mark.parametrize("name", SHIPPED_MESHES)
def test_every_shipped_mesh_reads_as_libigl_reads_it(name):
    """Triangle and polygon files alike: polygons are split into the same fans as libigl's."""
    import igl

    path = igltut.data_path(name)
    V, F = igltut.read_mesh(path)
    V2, F2 = igl.read_triangle_mesh(str(path))
    assert V.dtype == np.float64 and F.dtype == np.int64 and F.shape[1] == 3
    np.testing.assert_array_equal(V, V2)
    np.testing.assert_array_equal(F, F2)


def test_quad_off_with_faces_over_several_lines():
    """inspired_mesh_quads_Conjugate.off lists each quad as '4 a' then b, c, d on their own lines."""
    V, Q = igltut.read_mesh(igltut.data_path("inspired_mesh_quads_Conjugate.off"), polygons=True)
    assert V.shape == (1749, 3) and Q.shape == (1633, 4) and Q.dtype == np.int64
    np.testing.assert_array_equal(Q[0], [887, 46, 888, 0])
    np.testing.assert_array_equal(Q[-1], [1744, 1710, 1709, 1708])
    _, F = igltut.read_mesh(igltut.data_path("inspired_mesh_quads_Conjugate.off"))
    np.testing.assert_array_equal(F[:2], [[887, 46, 888], [887, 888, 0]])  # the fan of quad 0
    assert len(F) == 2 * len(Q)


def test_quad_obj_as_polygons():
    V, Q = igltut.read_mesh(igltut.data_path("horse_quad.obj"), polygons=True)
    assert V.shape == (2400, 3) and Q.shape == (2398, 4)
    np.testing.assert_array_equal(Q[0], [0, 1, 2, 3])


def test_off_face_stream_variants(tmp_path):
    """Counts and corners split anywhere across lines, comments between them, colours after the last corner."""
    text = ("OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0 0.5 0.5 0.5\n"
            "4\n0 1\n# a comment inside a face\n2 3 255 0 0\n"
            "3 1 4 2\n"
            "5 0 1 4\n\n2 3\n")
    V, P = igltut.read_mesh(write(tmp_path, "s.off", text), polygons=True)
    assert V.shape == (5, 3)
    assert isinstance(P, list) and [p.tolist() for p in P] == [[0, 1, 2, 3], [1, 4, 2], [0, 1, 4, 2, 3]]
    assert all(p.dtype == np.int64 for p in P)
    _, F = igltut.read_mesh(write(tmp_path, "s.off", text))
    np.testing.assert_array_equal(F, [[0, 1, 2], [0, 2, 3], [1, 4, 2], [0, 1, 4], [0, 4, 2], [0, 2, 3]])


def test_triangle_file_as_polygons_is_its_triangles():
    V, F = igltut.read_mesh(igltut.data_path("2triangles.off"), polygons=True)
    np.testing.assert_array_equal(F, [[0, 1, 2], [1, 3, 2]])
    np.testing.assert_array_equal(V, [[0, 0, 0], [1, 0, 0], [1, 1, 1], [2, 1, 0]])


def test_polygons_must_be_a_bool():
    with pytest.raises(TypeError, match="polygons"):
        igltut.read_mesh(igltut.data_path("2triangles.off"), polygons="yes")


def test_careful_and_fast_off_parsers_agree(tmp_path):
    """A face colour on the last line sends the whole file through the line-by-line parser."""
    text = igltut.data_path("cow.off").read_text().rstrip("\n") + " 255 0 0\n"
    V, F = igltut.read_mesh(write(tmp_path, "coloured.off", text))
    V2, F2 = igltut.read_mesh(igltut.data_path("cow.off"))
    np.testing.assert_array_equal(V, V2)
    np.testing.assert_array_equal(F, F2)


def test_read_mesh_sizes_of_shipped_meshes():
    sizes = {n: tuple(len(a) for a in igltut.read_mesh(igltut.data_path(n))) for n in MESHES}
    assert sizes == {"bumpy.off": (1250, 2496), "bunny_small.off": (3485, 6966),
                     "cheburashka.off": (6669, 13334), "cow.off": (2762, 5520)}


def test_read_off_variants(tmp_path):
    text = ("# a comment\nCOFF 4 2 0\n"          # counts on the keyword line, colours
            "0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n"
            "4 0 1 2 3   # a quad\n\n3 0 2 3 10 20 30\n")
    V, F = igltut.read_mesh(write(tmp_path, "q.OFF", text))
    np.testing.assert_array_equal(V, [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    np.testing.assert_array_equal(F, [[0, 1, 2], [0, 2, 3], [0, 2, 3]])


def test_read_obj(tmp_path):
    text = ("# cube corner\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
            "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -4 -2 -1\ng group\nusemtl x\n")
    V, F = igltut.read_mesh(write(tmp_path, "m.obj", text))
    assert V.shape == (4, 3)
    np.testing.assert_array_equal(F, [[0, 1, 2], [0, 2, 3], [0, 2, 3]])


def test_read_mesh_accepts_path_objects_and_strings(tmp_path):
    p = write(tmp_path, "t.off", TRIANGLE_OFF)
    a = igltut.read_mesh(p)
    b = igltut.read_mesh(str(p))
    np.testing.assert_array_equal(a[1], b[1])


@pytest.mark.parametrize("text, words", [
    ("", ["not an OFF file"]),
    ("hello world\n", ["not an OFF file", "hello world"]),
    ("OFF\n", ["truncated", "counts"]),
    ("OFF\nthree 1 0\n", ["line 2", "counts"]),
    ("OFF\n3\n", ["line 2", "counts"]),
    ("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ["truncated", "2 faces"]),
    ("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n", ["truncated", "4 vertices"]),
    ("OFF\n100000000000 1 0\n0 0 0\n", ["truncated"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ["line 6", "vertex 7", "3 vertices"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", ["line 6", "vertex -1"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", ["line 6", "face indices"]),
    ("OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", ["line 4", "vertex coordinates"]),
    ("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", ["line 4", "vertex 1", "3 coordinates"]),
    ("OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n", ["line 3", "non-finite"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n", ["line 4", "non-finite"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", ["line 6", "promises 4 corners", "ends after 3"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1\n2\n", ["line 6", "promises 4 corners", "ends after 3"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0\n1\n9\n", ["line 8", "vertex 9"]),
    ("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0\n1 2\n", ["truncated", "2 faces", "after 1 faces"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", ["line 6", "at least 3"]),
    ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", ["line 7", "unexpected"]),
    ("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", ["no faces"]),
])
def test_malformed_off_raises_value_error_naming_file(tmp_path, text, words):
    p = write(tmp_path, "bad.off", text)
    with pytest.raises(ValueError) as e:
        igltut.read_mesh(p)
    assert "bad.off" in str(e.value)
    for w in words:
        assert w in str(e.value)


@pytest.mark.parametrize("text, words", [
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", ["line 4", "vertex 8"]),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ["line 4", "start at 1"]),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", ["vertex -1"]),
    ("v 0 zz 0\nf 1 2 3\n", ["line 1", "vertex coordinates"]),
    ("v 0 0\n", ["line 1", "3 coordinates"]),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", ["no faces"]),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", ["at least 3"]),
])
def test_malformed_obj_raises_value_error_naming_file(tmp_path, text, words):
    p = write(tmp_path, "bad.obj", text)
    with pytest.raises(ValueError) as e:
        igltut.read_mesh(p)
    assert "bad.obj" in str(e.value)
    for w in words:
        assert w in str(e.value)


def test_read_mesh_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        igltut.read_mesh(tmp_path / "nothing.off")


def test_read_mesh_unknown_extension_lists_supported(tmp_path):
    for name in ("m.ply", "m.stl", "m"):
        p = write(tmp_path, name, "ply\n")
        with pytest.raises(ValueError) as e:
            igltut.read_mesh(p)
        assert name in str(e.value) and ".off" in str(e.value) and ".obj" in str(e.value)


def test_read_mesh_binary_file(tmp_path):
    p = tmp_path / "b.off"
    p.write_bytes(b"OFF\n\x00\x01\x02")
    with pytest.raises(ValueError, match="not a text file"):
        igltut.read_mesh(p)


def test_read_mesh_bad_path_type():
    with pytest.raises(TypeError, match="path"):
        igltut.read_mesh(None)
    with pytest.raises(TypeError, match="path"):
        igltut.read_mesh(3)


def test_read_mesh_directory(tmp_path):
    d = tmp_path / "dir.off"
    d.mkdir()
    with pytest.raises(OSError):
        igltut.read_mesh(d)


# --- DMAT -----------------------------------------------------------------------

def test_read_shipped_dmat_matches_libigl():
    import igl

    path = igltut.data_path("cheburashka-scalar.dmat")
    d = igltut.read_dmat(path)
    assert d.shape == (6669,) and d.dtype == np.float64
    np.testing.assert_array_equal(d, igl.readDMAT(str(path))[:, 0])
    assert d[0] == 1.048064687751691


def test_dmat_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(0)
    for A in (rng.standard_normal((7, 3)) * 10.0 ** rng.integers(-300, 300, (7, 3)),
              rng.standard_normal(11),
              np.array([[0.1, -0.0, 5e-324, 1.7976931348623157e308, np.pi]]),
              np.arange(12, dtype=np.int32).reshape(4, 3)):
        p = tmp_path / "a.dmat"
        igltut.write_dmat(p, A)
        B = igltut.read_dmat(p)
        assert B.shape == A.shape and B.dtype == np.float64
        np.testing.assert_array_equal(B, A)
        assert np.array_equal(np.signbit(B), np.signbit(A))


def test_dmat_is_column_major_with_cols_rows_header(tmp_path):
    p = tmp_path / "m.dmat"
    igltut.write_dmat(p, [[1, 2, 3], [4, 5, 6]])
    assert p.read_text().split() == ["3", "2", "1.0", "4.0", "2.0", "5.0", "3.0", "6.0"]
    import igl

    np.testing.assert_array_equal(igl.readDMAT(str(p)), [[1, 2, 3], [4, 5, 6]])


def test_dmat_written_by_libigl_reads_back(tmp_path):
    import igl

    A = np.random.default_rng(1).standard_normal((5, 2))
    p = tmp_path / "l.dmat"
    igl.writeDMAT(str(p), A)
    np.testing.assert_allclose(igltut.read_dmat(p), A, rtol=1e-15)


def test_dmat_nan_inf_and_single_column(tmp_path):
    p = tmp_path / "n.dmat"
    igltut.write_dmat(p, [[np.nan], [np.inf], [-np.inf]])
    d = igltut.read_dmat(p)
    assert d.shape == (3,)
    assert np.isnan(d[0]) and d[1] == np.inf and d[2] == -np.inf


def test_dmat_empty(tmp_path):
    p = tmp_path / "e.dmat"
    igltut.write_dmat(p, np.zeros(0))
    assert igltut.read_dmat(p).shape == (0,)


@pytest.mark.parametrize("text, words", [
    ("", ["empty file", "header"]),
    ("3\n1\n2\n3\n", ["line 1", "bad header"]),
    ("a b\n1\n", ["line 1", "bad header"]),
    ("1 2 3\n1\n2\n", ["line 1", "bad header"]),
    ("-1 2\n", ["negative"]),
    ("2 3\n1 2 3 4 5\n", ["too few", "6 values", "has 5"]),
    ("1 2\n1\n2\n3\n", ["too many"]),
    ("1 3\n1\n2\nabc\n", ["line 4", "'abc'"]),
    ("0 0\n2 2\n\x01", ["binary"]),
])
def test_bad_dmat_raises_value_error_saying_where(tmp_path, text, words):
    p = write(tmp_path, "bad.dmat", text)
    with pytest.raises(ValueError) as e:
        igltut.read_dmat(p)
    assert "bad.dmat" in str(e.value)
    for w in words:
        assert w in str(e.value)


def test_read_dmat_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        igltut.read_dmat(tmp_path / "none.dmat")


def test_write_dmat_bad_arguments(tmp_path):
    with pytest.raises(ValueError, match="array"):
        igltut.write_dmat(tmp_path / "a.dmat", np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="array"):
        igltut.write_dmat(tmp_path / "a.dmat", 3.0)
    with pytest.raises(TypeError, match="array"):
        igltut.write_dmat(tmp_path / "a.dmat", ["a", "b"])
    with pytest.raises(TypeError, match="array"):
        igltut.write_dmat(tmp_path / "a.dmat", None)
    with pytest.raises(TypeError, match="path"):
        igltut.write_dmat(None, [1.0])
    with pytest.raises(FileNotFoundError):
        igltut.write_dmat(tmp_path / "no" / "such" / "dir.dmat", [1.0])


# --- write_mesh -----------------------------------------------------------------

@pytest.mark.parametrize("ext", [".off", ".obj", ".OFF"])
def test_write_mesh_round_trip_is_exact(tmp_path, ext):
    rng = np.random.default_rng(3)
    V = rng.standard_normal((50, 3)) * 10.0 ** rng.integers(-300, 300, (50, 3))
    V[0] = [-0.0, 5e-324, 1.7976931348623157e308]
    V[1] = [0.1, 1 / 3, np.pi]
    F = rng.integers(0, 50, (80, 3))
    p = igltut.write_mesh(tmp_path / f"m{ext}", V, F)
    assert p == tmp_path / f"m{ext}"
    V2, F2 = igltut.read_mesh(p)
    np.testing.assert_array_equal(V2, V)
    assert np.array_equal(np.signbit(V2), np.signbit(V))
    np.testing.assert_array_equal(F2, F)


@pytest.mark.parametrize("name", ["cheburashka.off", "horse_quad.obj", "inspired_mesh_quads_Conjugate.off"])
def test_shipped_meshes_round_trip_through_both_formats(tmp_path, name):
    V, P = igltut.read_mesh(igltut.data_path(name), polygons=True)
    for ext in (".off", ".obj"):
        V2, P2 = igltut.read_mesh(igltut.write_mesh(tmp_path / f"copy{ext}", V, P), polygons=True)
        np.testing.assert_array_equal(V2, V)
        np.testing.assert_array_equal(P2, P)


def test_write_mesh_formats(tmp_path):
    V, F = [[0, 0, 0], [1, 0, 0], [0, 1, 0.5]], np.array([[0, 1, 2]], dtype=np.int32)
    assert igltut.write_mesh(tmp_path / "t.off", V, F).read_text() == (
        "OFF\n3 1 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.5\n3 0 1 2\n")
    assert igltut.write_mesh(tmp_path / "t.obj", np.float32(V), F).read_text() == (
        "v 0.0 0.0 0.0\nv 1.0 0.0 0.0\nv 0.0 1.0 0.5\nf 1 2 3\n")


def test_write_mesh_mixed_polygons(tmp_path):
    V = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]]
    P = [[0, 1, 2, 3], [1, 4, 2]]
    p = igltut.write_mesh(tmp_path / "p.obj", V, P)
    assert p.read_text().splitlines()[-2:] == ["f 1 2 3 4", "f 2 5 3"]
    _, P2 = igltut.read_mesh(p, polygons=True)
    assert [q.tolist() for q in P2] == P
    _, F = igltut.read_mesh(p)
    np.testing.assert_array_equal(F, [[0, 1, 2], [0, 2, 3], [1, 4, 2]])


@pytest.mark.parametrize("V, F, error, words", [
    (np.zeros((3, 2)), [[0, 1, 2]], ValueError, ["V", "(n, 3)"]),
    ([[0, 0, np.nan]] * 3, [[0, 1, 2]], ValueError, ["V", "non-finite"]),
    (np.zeros((3, 3)), [[0, 1, 3]], ValueError, ["F", "index 3"]),
    (np.zeros((3, 3)), [[0, 1, -1]], ValueError, ["F", "index -1"]),
    (np.zeros((3, 3)), [[0, 1]], ValueError, ["F", "k >= 3"]),
    (np.zeros((3, 3)), np.zeros((0, 3), int), ValueError, ["F", "empty"]),
    (np.zeros((3, 3)), [[0, 1, 2], [0, 1]], ValueError, ["F[1]", "at least 3"]),
    (np.zeros((3, 3)), [[0, 1, 2.5]], TypeError, ["F", "integer"]),
    (np.zeros((3, 3)), None, TypeError, ["F"]),
    ([["a", "b", "c"]] * 3, [[0, 1, 2]], TypeError, ["V"]),
])
def test_write_mesh_bad_arguments(tmp_path, V, F, error, words):
    p = tmp_path / "bad.off"
    with pytest.raises(error) as e:
        igltut.write_mesh(p, V, F)
    for w in words:
        assert w in str(e.value)
    assert not p.exists()


def test_write_mesh_bad_path(tmp_path):
    V, F = np.eye(3), [[0, 1, 2]]
    with pytest.raises(ValueError, match=r"unknown mesh format '\.ply'.*\.off.*\.obj"):
        igltut.write_mesh(tmp_path / "m.ply", V, F)
    with pytest.raises(TypeError, match="path"):
        igltut.write_mesh(None, V, F)
    with pytest.raises(FileNotFoundError):
        igltut.write_mesh(tmp_path / "no" / "dir.off", V, F)


def test_io_module_exports():
    assert igltut.write_mesh is io.write_mesh and "write_mesh" in igltut.__all__
    assert igltut.read_mesh is io.read_mesh
    assert igltut.read_dmat is io.read_dmat and igltut.write_dmat is io.write_dmat


# --- binary DMAT and TGF skeletons (chapters 3 and 7) --------------------------------

def test_binary_dmat_is_read_column_major(tmp_path):
    p = tmp_path / "b.dmat"
    A = np.arange(6, dtype=np.float64).reshape(3, 2)        # 3 rows, 2 columns
    p.write_bytes(b"0 0\n2 3\n" + A.T.astype("<f8").tobytes())
    np.testing.assert_array_equal(igltut.read_dmat(p), A)
    p.write_bytes(b"0 0\n1 3\n" + np.array([1.5, 2.5, 3.5]).astype("<f8").tobytes())
    np.testing.assert_array_equal(igltut.read_dmat(p), [1.5, 2.5, 3.5])


def test_shipped_binary_dmat_weights_sum_to_one():
    W = igltut.read_dmat(igltut.data_path("elephant-weights.dmat"))
    assert W.shape == (6034, 24)
    np.testing.assert_allclose(W.sum(axis=1), 1, atol=1e-12)


@pytest.mark.parametrize("data, words", [
    (b"0 0\n2 2\n\x01", ["too few bytes", "binary", "32 bytes"]),
    (b"0 0\nx y\n", ["line 2", "binary DMAT header"]),
    (b"0 0\n1 1\n" + bytes(16), ["too many bytes"]),
])
def test_bad_binary_dmat(tmp_path, data, words):
    p = tmp_path / "bad.dmat"
    p.write_bytes(data)
    with pytest.raises(ValueError) as e:
        igltut.read_dmat(p)
    for w in words:
        assert w in str(e.value)


def test_read_tgf(tmp_path):
    p = write(tmp_path, "s.tgf", "1 0 0 0\n2 0 1 0\n3\t1 1 0\n#\n1 2 1 0 0\n2\t3\n#\nignored\n")
    C, BE = igltut.read_tgf(p)
    np.testing.assert_array_equal(C, [[0, 0, 0], [0, 1, 0], [1, 1, 0]])
    np.testing.assert_array_equal(BE, [[0, 1], [1, 2]])
    assert C.dtype == np.float64 and BE.dtype == np.int64
    assert igltut.read_tgf is io.read_tgf


@pytest.mark.parametrize("text, words", [
    ("", ["no joints"]),
    ("1 0 0 0\n#\n", ["no bones"]),
    ("1 0 0\n#\n1 1\n", ["line 1", "id x y z"]),
    ("1 0 0 a\n#\n", ["line 1", "joint coordinates must be numbers"]),
    ("1 0 0 nan\n#\n", ["line 1", "non-finite"]),
    ("1 0 0 0\n1 1 1 1\n#\n", ["line 2", "listed twice"]),
    ("1 0 0 0\n2 1 1 1\n#\n1 3\n", ["line 4", "joint id 3"]),
    ("1 0 0 0\n2 1 1 1\n#\n1\n", ["line 4", "two joint ids"]),
])
def test_bad_tgf_raises_value_error_saying_where(tmp_path, text, words):
    p = write(tmp_path, "bad.tgf", text)
    with pytest.raises(ValueError) as e:
        igltut.read_tgf(p)
    assert "bad.tgf" in str(e.value)
    for w in words:
        assert w in str(e.value)


def test_read_tgf_missing_file_and_bad_path(tmp_path):
    with pytest.raises(FileNotFoundError):
        igltut.read_tgf(tmp_path / "none.tgf")
    with pytest.raises(TypeError):
        igltut.read_tgf(None)
