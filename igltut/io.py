"""Reading and writing meshes (OFF, OBJ) and DMAT matrices, with precise errors.

igltut parses these text formats itself, in plain Python and numpy, instead of
calling libigl's readers: those raise one bare ``RuntimeError`` for every
problem, accept out-of-range face indices silently, and can hang or run out of
memory on a header that promises billions of vertices. Here every problem is a
``ValueError`` that names the file, the line and what is wrong, and a missing
file is a ``FileNotFoundError``.
"""

import math
import os
import pathlib
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import _validate

MESH_FORMATS = (".off", ".obj")


def read_mesh(path: str | os.PathLike, polygons: bool = False) -> tuple[np.ndarray, np.ndarray | list[np.ndarray]]:
    """Read a mesh from an OFF or OBJ file.

    By default every polygon with more than three corners is split into a fan
    of triangles around its first corner (corners ``0, k, k + 1``), the same
    split as libigl's ``read_triangle_mesh``. With ``polygons=True`` the faces
    come back as the file lists them (quads stay quads). Colours, normals and
    texture coordinates are ignored.

    OFF is read as libigl reads it: a keyword line (``OFF``, ``COFF``,
    ``NOFF``, ...), the counts ``vertices faces edges``, one vertex per line
    (extra numbers on the line, such as colours, are ignored), then the faces
    as a stream of numbers: each face is its corner count followed by that
    many indices, which may continue over several lines; whatever follows the
    last index on its line (a face colour) is ignored.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.off`` or ``.obj`` file (the extension decides the format, case
        insensitive).
    polygons : bool, default False
        False: return triangles. True: return the polygons unchanged.

    Returns
    -------
    V : (n, 3) float64, C-contiguous
        Vertex positions.
    F : (m, 3) int64, C-contiguous, when ``polygons`` is False
        Triangles as 0-based indices into ``V``.
        With ``polygons=True``: an (m, k) int64 array when every face has the
        same number ``k`` of corners (a pure quad mesh gives (m, 4)), otherwise
        a list of m 1-D int64 arrays, one per face, in file order. Either way
        ``F[i]`` is face i's corners in order, and :func:`write_mesh` writes it
        back.

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    ValueError
        Unknown extension, malformed or truncated content, a face index out of
        range, a non-finite coordinate, or no faces at all. The message names
        the file and, where it applies, the line.
    TypeError
        ``path`` is not a str or path, or ``polygons`` is not a bool.
    """
    path = _validate.path(path, "path")
    polygons = _validate.boolean(polygons, "polygons")
    ext = _mesh_extension(path)
    lines = _text_lines(path)
    V, faces = _parse_off(path, lines) if ext == ".off" else _parse_obj(path, lines)
    if len(faces) == 0:
        raise ValueError(f"{path}: the file has no faces")
    V = np.ascontiguousarray(V, dtype=np.float64)
    if isinstance(faces, np.ndarray):  # the fast path: already an (m, 3) triangle array
        return V, np.ascontiguousarray(faces, dtype=np.int64)
    if polygons:
        sizes = {len(f) for f in faces}
        if len(sizes) == 1:
            return V, np.array(faces, dtype=np.int64).reshape(len(faces), sizes.pop())
        return V, [np.array(f, dtype=np.int64) for f in faces]
    F = [[f[0], f[k], f[k + 1]] for f in faces for k in range(1, len(f) - 1)]
    return V, np.array(F, dtype=np.int64).reshape(-1, 3)


def _mesh_extension(path):
    """The lower-case extension of a mesh file name, checked against :data:`MESH_FORMATS`."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in MESH_FORMATS:
        raise ValueError(
            f"{path}: unknown mesh format {ext or '(no extension)'!r}; "
            f"igltut reads and writes {', '.join(MESH_FORMATS)}"
        )
    return ext


def _text_lines(path):
    """Return the file's lines as ``(line_number, tokens)`` with comments and blank lines removed."""
    with open(path, "rb") as f:
        raw = f.read()
    if b"\0" in raw:
        raise ValueError(f"{path}: not a text file (binary files are not supported)")
    text = raw.decode("utf-8", errors="replace")  # only comments could hold non-ASCII text
    out = []
    for number, line in enumerate(text.splitlines(), start=1):
        tokens = line.split("#", 1)[0].split()
        if tokens:
            out.append((number, tokens))
    return out


def _numbers(path, number, tokens, kind, what):
    """Convert tokens to ``kind`` (float or int), raising ValueError that names the line."""
    try:
        return [kind(t) for t in tokens]
    except ValueError:
        raise ValueError(f"{path}: line {number}: {what} must be numbers, got {' '.join(tokens)!r}") from None


def _check_vertex(path, number, xyz, index):
    if len(xyz) < 3:
        raise ValueError(f"{path}: line {number}: vertex {index} needs 3 coordinates, got {len(xyz)}")
    if not all(math.isfinite(x) for x in xyz[:3]):
        raise ValueError(f"{path}: line {number}: vertex {index} has a non-finite coordinate {xyz[:3]}")
    return xyz[:3]


def _check_polygon(path, number, corners, n_vertices, index):
    """Check a polygon's 0-based corners: at least three, each in ``range(n_vertices)``; return them."""
    if len(corners) < 3:
        raise ValueError(f"{path}: line {number}: face {index} needs at least 3 corners, got {len(corners)}")
    for c in corners:
        if not 0 <= c < n_vertices:
            raise ValueError(
                f"{path}: line {number}: face {index} refers to vertex {c}, but the file has "
                f"{n_vertices} vertices (valid indices 0..{n_vertices - 1})"
            )
    return corners


def _parse_off(path, lines):
    """Parse OFF into ``(V, faces)``: faces an (m, 3) array (fast path) or a list of corner lists."""
    if not lines or not lines[0][1][0].upper().endswith("OFF"):
        first = " ".join(lines[0][1]) if lines else "(empty file)"
        raise ValueError(f"{path}: not an OFF file: the first line should be 'OFF', got {first!r}")
    head = lines[0][1][1:]  # counts may follow the keyword on the same line
    rest = lines[1:]
    if not head:
        if not rest:
            raise ValueError(f"{path}: truncated: no 'vertices faces edges' counts line")
        (number, head), rest = rest[0], rest[1:]
    else:
        number = lines[0][0]
    counts = _numbers(path, number, head, int, "the counts 'vertices faces edges'")
    if len(counts) < 2 or min(counts[:2]) < 0:
        raise ValueError(f"{path}: line {number}: expected counts 'vertices faces edges', got {' '.join(head)!r}")
    nv, nf = counts[0], counts[1]
    if len(rest) < nv + (1 if nf else 0):
        raise ValueError(
            f"{path}: truncated: the header promises {nv} vertices and {nf} faces "
            f"but only {len(rest)} data lines follow"
        )
    if len(rest) == nv + nf:
        fast = _fast_off(rest, nv)
        if fast is not None:
            return fast
    V = [_check_vertex(path, n, _numbers(path, n, t, float, "vertex coordinates"), i)
         for i, (n, t) in enumerate(rest[:nv])]
    return np.array(V, dtype=np.float64).reshape(-1, 3), _off_faces(path, rest[nv:], nv, nf)


def _off_faces(path, lines, nv, nf):
    """Read ``nf`` faces from OFF's face section, a stream of numbers (see :func:`read_mesh`)."""
    faces = []
    row = 0
    for i in range(nf):
        if row == len(lines):
            raise ValueError(
                f"{path}: truncated: the header promises {nv} vertices and {nf} faces "
                f"but the file ends after {i} faces"
            )
        start, tokens = lines[row]
        size = _numbers(path, start, tokens[:1], int, "the corner count")[0]
        corners = tokens[1:1 + size]
        while len(corners) < size:  # the face continues on the next line
            row += 1
            if row == len(lines):
                raise ValueError(
                    f"{path}: line {start}: face {i} promises {size} corners but the file ends "
                    f"after {len(corners)}"
                )
            corners = corners + lines[row][1][:size - len(corners)]
        number = lines[row][0]
        corners = _numbers(path, number, corners, int, "face indices")
        faces.append(_check_polygon(path, number, corners, nv, i))
        row += 1  # the rest of the face's last line (a face colour) is ignored
    if row < len(lines):
        raise ValueError(
            f"{path}: line {lines[row][0]}: unexpected content after the {nf} faces the header promises"
        )
    return faces


def _fast_off(rest, nv):
    """Convert a plain triangle OFF body in one go; None when any line needs the careful parser.

    The careful, line-by-line parser then finds the problem and reports its
    line, so this only speeds up files that are already correct.
    """
    vertex_tokens = [t for _, t in rest[:nv]]
    face_tokens = [t for _, t in rest[nv:]]
    if any(len(t) != 3 for t in vertex_tokens) or any(len(t) != 4 or t[0] != "3" for t in face_tokens):
        return None
    try:
        V = np.array(vertex_tokens, dtype=np.float64).reshape(-1, 3)
        F = np.array(face_tokens, dtype=np.int64).reshape(-1, 4)[:, 1:]
    except (ValueError, OverflowError):  # an index beyond int64: the careful parser names its line
        return None
    if not np.isfinite(V).all() or (len(F) and (F.min() < 0 or F.max() >= nv)):
        return None
    return V, F


def _parse_obj(path, lines):
    """Parse OBJ 'v x y z' and 'f a b c ...' lines (1-based or negative relative indices, 'a/t/n' corners).

    Returns ``(V, faces)``, faces a list of 0-based corner lists.
    """
    V, faces = [], []
    face_lines = []
    for number, tokens in lines:
        if tokens[0] == "v":
            xyz = _numbers(path, number, tokens[1:], float, "vertex coordinates")
            V.append(_check_vertex(path, number, xyz, len(V)))
        elif tokens[0] == "f":
            corners = _numbers(path, number, [t.split("/")[0] for t in tokens[1:]], int, "face indices")
            face_lines.append((number, corners, len(V)))
    n = len(V)
    for i, (number, corners, seen) in enumerate(face_lines):
        if 0 in corners:
            raise ValueError(f"{path}: line {number}: face {i} uses index 0, but OBJ indices start at 1")
        zero_based = [c - 1 if c > 0 else seen + c for c in corners]
        faces.append(_check_polygon(path, number, zero_based, n, i))
    return np.array(V, dtype=np.float64).reshape(-1, 3), faces


def read_dmat(path: str | os.PathLike) -> np.ndarray:
    """Read a matrix from an ASCII DMAT file.

    DMAT is libigl's plain text matrix format: a header line ``cols rows``,
    then the ``rows * cols`` values in column-major order (all of column 0,
    then column 1, ...), separated by any white space. libigl's binary
    variant (a first line ``0 0``, then ``cols rows``, then the values as
    little-endian float64, column-major) is read too: the elephant's weights
    and animation come that way.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    A : (rows,) float64 if the file has one column, else (rows, cols) float64
        A file holding only the header ``0 0`` is the empty (0, 0) matrix
        (what :func:`write_dmat` writes for it).

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    ValueError
        A bad header, too few or too many values, or a non-numeric value;
        the message names the file and the line.
    """
    path = _validate.path(path, "path")
    with open(path, "rb") as f:
        start = f.read(5)
    # binary: "0 0" then a second header line; a text file of just "0 0" is the empty (0, 0) matrix
    if start.startswith(b"0 0\n") and start[4:].strip():
        return _read_binary_dmat(path)
    lines = _text_lines(path)
    if not lines:
        raise ValueError(f"{path}: empty file, expected a 'cols rows' header")
    number, head = lines[0]
    try:
        cols, rows = (int(t) for t in head)
    except ValueError:
        raise ValueError(f"{path}: line {number}: bad header {' '.join(head)!r}, expected two counts 'cols rows'") from None
    if cols < 0 or rows < 0:
        raise ValueError(f"{path}: line {number}: negative size in header {' '.join(head)!r}")
    values = []
    for number, tokens in lines[1:]:
        for t in tokens:
            try:
                values.append(float(t))
            except ValueError:
                raise ValueError(f"{path}: line {number}: value {len(values)} is not a number: {t!r}") from None
    want = rows * cols
    if len(values) != want:
        problem = "too few" if len(values) < want else "too many"
        raise ValueError(
            f"{path}: {problem} values: the header says {cols} column(s) x {rows} row(s) "
            f"= {want} values, the file has {len(values)}"
        )
    A = np.array(values, dtype=np.float64).reshape(cols, rows).T
    return np.ascontiguousarray(A[:, 0] if cols == 1 else A)


def _read_binary_dmat(path):
    """libigl's binary DMAT: a line '0 0', a line 'cols rows', then cols*rows little-endian float64, column-major."""
    with open(path, "rb") as f:
        raw = f.read()
    end = raw.find(b"\n", 4)
    head = raw[4:end].decode("ascii", errors="replace").split() if end > 0 else []
    try:
        cols, rows = (int(t) for t in head)
    except ValueError:
        raise ValueError(f"{path}: line 2: bad binary DMAT header {' '.join(head)!r}, "
                         "expected two counts 'cols rows'") from None
    if cols < 0 or rows < 0:
        raise ValueError(f"{path}: line 2: negative size in header {' '.join(head)!r}")
    body = raw[end + 1:]
    want = 8 * rows * cols
    if len(body) != want:
        problem = "too few" if len(body) < want else "too many"
        raise ValueError(f"{path}: {problem} bytes: the binary header says {cols} column(s) x {rows} "
                         f"row(s) = {want} bytes of float64, the file has {len(body)}")
    A = np.frombuffer(body, dtype="<f8").reshape(cols, rows).T.astype(np.float64)
    return np.ascontiguousarray(A[:, 0] if cols == 1 else A)


def write_dmat(path: str | os.PathLike, array: ArrayLike) -> None:
    """Write a 1-D or 2-D array to an ASCII DMAT file (read back exactly by :func:`read_dmat`).

    Values are written with Python's shortest round-trip representation
    (``repr``), one per line, column-major after a ``cols rows`` header. A 1-D
    array is written as one column.

    Parameters
    ----------
    path : str or os.PathLike
    array : (rows,) or (rows, cols) array_like of real numbers
        Converted to float64; NaN and inf are written as ``nan`` / ``inf``.

    Raises
    ------
    TypeError
        ``array`` is not real numbers, or ``path`` is not a path.
    ValueError
        ``array`` is not 1-D or 2-D.
    OSError
        The file cannot be written (for example, its folder does not exist).
    """
    path = _validate.path(path, "path")
    A = _validate.matrix(array, "array")
    if A.ndim == 1:
        A = A[:, None]
    rows, cols = A.shape
    body = "".join(repr(x) + "\n" for x in A.T.ravel().tolist())
    with open(path, "w", encoding="ascii") as f:
        f.write(f"{cols} {rows}\n{body}")


def write_mesh(path: str | os.PathLike, V: ArrayLike, F: ArrayLike | Sequence[ArrayLike]) -> pathlib.Path:
    """Write a mesh to an OFF or OBJ file (read back exactly by :func:`read_mesh`).

    Coordinates are written with Python's shortest representation that reads
    back to the same float64 (``repr``), so ``read_mesh(path)`` returns ``V``
    bit for bit. OFF faces are written 0-based with their corner count
    (``3 i j k``), OBJ faces 1-based (``f i j k``), one face per line.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.off`` or ``.obj`` file name (the extension decides the format).
    V : (n, 3) array_like of real numbers
        Vertex positions, finite; converted to float64.
    F : (m, k) array_like of int, or a list of 1-D index sequences
        Faces as 0-based indices into ``V``: triangles (k = 3), quads, or any
        polygons with at least three corners, as ``read_mesh(path, polygons=True)``
        returns them.

    Returns
    -------
    pathlib.Path
        The file written, so that ``read_mesh(write_mesh(p, V, F))`` reads it.

    Raises
    ------
    ValueError
        Unknown extension, bad shapes, non-finite coordinates, a face index out
        of range (the message names the argument).
    TypeError
        ``path`` is not a path, or ``V`` / ``F`` are not numbers.
    OSError
        The file cannot be written (for example, its folder does not exist).
    """
    path = _validate.path(path, "path")
    ext = _mesh_extension(path)
    V = _validate.vertices(V, "V")
    F = _validate.polygon_faces(F, V.shape[0], "F")
    vertex_lines = [f"{x!r} {y!r} {z!r}\n" for x, y, z in V.tolist()]
    rows = F.tolist() if isinstance(F, np.ndarray) else [f.tolist() for f in F]
    if ext == ".off":
        text = [f"OFF\n{len(V)} {len(rows)} 0\n", *vertex_lines]
        text += [f"{len(f)} {' '.join(map(str, f))}\n" for f in rows]
    else:
        text = ["v " + line for line in vertex_lines]
        text += ["f " + " ".join(str(c + 1) for c in f) + "\n" for f in rows]
    with open(path, "w", encoding="ascii") as f:
        f.write("".join(text))
    return pathlib.Path(path)


def read_tgf(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a skeleton from a TGF ("trivial graph format") file, as libigl writes them.

    The file lists the joints, one per line as ``id x y z`` (ids count from
    1), then a line ``#``, then the bones, one per line as ``a b`` (the ids of
    the two joints, parent first; further columns, libigl's bone flags, are
    ignored). A second ``#`` line and anything after it are ignored.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    C : (#J, 3) float64, C-contiguous
        Joint positions, in the order of the file.
    BE : (#B, 2) int64, C-contiguous
        Bone edges as 0-based indices into ``C``: bone ``i`` goes from joint
        ``BE[i, 0]`` to joint ``BE[i, 1]``.

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    ValueError
        A joint line without three finite coordinates, a repeated joint id, a
        bone naming a joint that is not listed, no joints or no bones; the
        message names the file and the line.
    TypeError
        ``path`` is not a str or path.
    """
    path = _validate.path(path, "path")
    with open(path, "rb") as f:
        raw = f.read()
    if b"\0" in raw:
        raise ValueError(f"{path}: not a text file (binary files are not supported)")
    C: list[list[float]] = []
    BE: list[list[int]] = []
    section, ids = 0, {}
    for number, line in enumerate(raw.decode("utf-8", errors="replace").splitlines(), start=1):
        tokens = line.split()
        if not tokens:
            continue
        if tokens[0] == "#":
            section += 1
            if section == 2:
                break
            continue
        if section == 0:
            if len(tokens) < 4:
                raise ValueError(f"{path}: line {number}: a joint needs 'id x y z', got {line.strip()!r}")
            joint = _numbers(path, number, tokens[:1], int, "the joint id")[0]
            xyz = _check_vertex(path, number, _numbers(path, number, tokens[1:4], float,
                                                       "joint coordinates"), len(C))
            if joint in ids:
                raise ValueError(f"{path}: line {number}: joint id {joint} is listed twice")
            ids[joint] = len(C)
            C.append(xyz)
        else:
            if len(tokens) < 2:
                raise ValueError(f"{path}: line {number}: a bone needs two joint ids 'a b', got {line.strip()!r}")
            pair = _numbers(path, number, tokens[:2], int, "bone joint ids")
            for joint in pair:
                if joint not in ids:
                    raise ValueError(f"{path}: line {number}: bone {len(BE)} refers to joint id {joint}, "
                                     f"but the file lists joints {min(ids, default=0)}..{max(ids, default=0)}")
            BE.append([ids[pair[0]], ids[pair[1]]])
    if not C:
        raise ValueError(f"{path}: the file has no joints (expected lines 'id x y z' before '#')")
    if not BE:
        raise ValueError(f"{path}: the file has no bones (expected lines 'a b' after a '#' line)")
    return (np.ascontiguousarray(np.array(C, dtype=np.float64).reshape(-1, 3)),
            np.ascontiguousarray(np.array(BE, dtype=np.int64).reshape(-1, 2)))


class _Tokens:
    """``tokens[k]`` -> (line number, word), the line found only when asked (the fast path needs none)."""

    def __init__(self, words, line_of):
        self.words, self.line_of = words, line_of

    def __len__(self):
        return len(self.words)

    def __getitem__(self, k):
        return self.line_of(k), self.words[k]


# MEDIT .mesh sections: numbers per entry (the last one of each is a reference label)
_MEDIT_SECTIONS = {
    "vertices": 4, "triangles": 4, "tetrahedra": 5, "edges": 3, "quadrilaterals": 5,
    "hexahedra": 9, "corners": 1, "ridges": 1, "requiredvertices": 1, "requirededges": 1,
    "normals": 3, "tangents": 3, "normalatvertices": 2, "tangentatedges": 2,
}


def read_tet_mesh(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Read a tetrahedral mesh from a MEDIT ``.mesh`` file (libigl's tet mesh format).

    The file is a list of sections, each a keyword and a count: ``Vertices``
    (``x y z ref`` per line), ``Triangles`` (``a b c ref``), ``Tetrahedra``
    (``a b c d ref``), with 1-based indices, after a ``MeshVersionFormatted``
    and a ``Dimension 3`` line and up to ``End``. Reference labels and the
    other sections (``Edges``, ``Corners``, ...) are read past and ignored.
    Parsed here: libigl's ``readMESH`` accepts index 0 and indices past the
    last vertex, which then crash the functions that use them.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    V : (n, 3) float64
        Vertex positions.
    T : (t, 4) int64
        Tetrahedra, 0-based, as the file lists them (orientation unchanged).
    F : (f, 3) int64
        The file's triangles, 0-based (usually the boundary; (0, 3) if the
        file has no ``Triangles`` section).

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    ValueError
        Not a MEDIT file, a dimension other than 3, an unknown or truncated
        section, a non-number, a non-finite coordinate, an index outside
        1..n, a tetrahedron with a repeated corner, no vertices or no
        tetrahedra. The message names the file and the line.
    """
    path = _validate.path(path, "path")
    with open(path, "rb") as f:
        raw = f.read()
    if b"\0" in raw:
        raise ValueError(f"{path}: not a text file (binary files are not supported)")
    text = raw.decode("utf-8", errors="replace")
    if "#" in text:
        text = "\n".join(line.split("#", 1)[0] for line in text.splitlines())
    lines = text.splitlines()
    # the line of token k: the first line whose running token count exceeds k
    ends = np.cumsum([len(line.split()) for line in lines])
    words = text.split()
    def line_of(k):
        return int(np.searchsorted(ends, k, side="right")) + 1
    if not words or words[0] != "MeshVersionFormatted":
        raise ValueError(f"{path}: not a MEDIT .mesh file: it should start with 'MeshVersionFormatted'")
    tokens = _Tokens(words, line_of)
    blocks, k = {}, 2  # skip 'MeshVersionFormatted' and its version
    while k < len(tokens):
        number, word = tokens[k]
        key = word.lower()
        if key == "end":
            break
        if key == "dimension":
            if k + 1 >= len(tokens) or tokens[k + 1][1] != "3":
                raise ValueError(f"{path}: line {number}: only 'Dimension 3' is supported")
            k += 2
            continue
        if key not in _MEDIT_SECTIONS:
            raise ValueError(f"{path}: line {number}: unknown section {word!r}")
        if k + 1 >= len(tokens):
            raise ValueError(f"{path}: line {number}: section {word!r} has no count")
        count = _numbers(path, tokens[k + 1][0], [tokens[k + 1][1]], int, f"the count of {word}")[0]
        width = _MEDIT_SECTIONS[key]
        start, stop = k + 2, k + 2 + count * width
        if count < 0 or stop > len(tokens):
            raise ValueError(f"{path}: line {number}: section {word!r} promises {count} entries, "
                             f"but the file ends first")
        blocks[key] = (number, count, words[start:stop])
        k = stop
    if "vertices" not in blocks:
        raise ValueError(f"{path}: the file has no Vertices section")
    if "tetrahedra" not in blocks:
        raise ValueError(f"{path}: the file has no Tetrahedra section")

    def table(key, kind, columns):
        number, count, words = blocks[key]
        try:
            a = np.array(words, dtype=kind).reshape(count, _MEDIT_SECTIONS[key])[:, :columns]
        except ValueError:
            raise ValueError(f"{path}: section {key.capitalize()} (line {number}): entries must be numbers") from None
        return number, a

    number, V = table("vertices", np.float64, 3)
    if len(V) == 0:
        raise ValueError(f"{path}: line {number}: the file has no vertices")
    if not np.isfinite(V).all():
        raise ValueError(f"{path}: vertex {int(np.flatnonzero(~np.isfinite(V).all(axis=1))[0])} "
                         f"has a non-finite coordinate")
    out = [np.ascontiguousarray(V)]
    for key, columns in (("tetrahedra", 4), ("triangles", 3)):
        if key not in blocks:
            out.append(np.zeros((0, columns), dtype=np.int64))
            continue
        number, I = table(key, np.int64, columns)
        if len(I) and (I.min() < 1 or I.max() > len(V)):
            row = int(np.flatnonzero(((I < 1) | (I > len(V))).any(axis=1))[0])
            raise ValueError(f"{path}: section {key.capitalize()} (line {number}): entry {row} has index "
                             f"{I[row].tolist()} outside 1..{len(V)} (MEDIT indices start at 1)")
        out.append(np.ascontiguousarray(I - 1))
    if len(out[1]) == 0:
        raise ValueError(f"{path}: the file has no tetrahedra")
    _validate.distinct_corners(out[1], "T", "tetrahedra", "tetrahedron")
    V, T, F = out
    return V, T, F
