"""The contract of the whole public API (issue 19), over the table in tests/contract_table.py.

Every exported callable (``igltut``, ``igltut.operators``, the viewer's
public classes and functions) has an entry; :func:`test_every_export_has_an_entry`
fails when one is missing. To add one, see the docstring of
tests/contract_table.py (one line per callable).

The contract, for generated inputs (:func:`meshes`: unreferenced vertices,
duplicate, degenerate, flipped and collinear faces, non-manifold edges and
vertices, coincident corners, indices out of range, huge and tiny
coordinates, int32 / uint16 / float32 arrays, lists, Fortran order,
strided views, empty arrays; numeric arguments at and beyond their
documented range, and of wrong types): the call either

- raises ``ValueError`` or ``TypeError`` (igltut's validation family:
  TypeError for the wrong kind of thing) whose message names one of the
  callable's arguments, or ``OSError`` for files, or an error the entry
  documents (``also=``); or
- returns the documented shape and dtype, finite (where the entry does not
  document NaN or inf).

Every call runs in a forked child process, so that a crash (a segfault in
libigl) or a call that does not return within ``TIMEOUT`` seconds fails the
test instead of killing the run. ``make check`` runs ``CHECK_EXAMPLES``
derandomized examples per entry; ``make test`` also runs the slow
:func:`test_contract_long` (``LONG_EXAMPLES``, derandomized, no shrinking; ``IGLTUT_CONTRACT_EXAMPLES``
overrides the count).

The policy for a vertex that no face uses (class 1 of issue 19) is tested
once for every operator by :func:`test_vertex_in_no_face`; see
``igltut/operators/_unreferenced.py`` for the policy itself.
"""

import inspect
import os
import pickle
import re
import select
import signal

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, Phase, given, settings, strategies as st  # noqa: E402

import igltut  # noqa: E402
import igltut.operators as op  # noqa: E402
import igltut.viewer as viewer  # noqa: E402

from contract_table import BASES, TABLE, Draw, call, check_result, mesh_of  # noqa: E402

CHECK_EXAMPLES = 2  # per entry in make check (plus the long run in make test)
LONG_EXAMPLES = int(os.environ.get("IGLTUT_CONTRACT_EXAMPLES", 30))
TIMEOUT = 60.0  # seconds per call; the slowest valid call here takes well under 1


# -- every export has an entry ----------------------------------------------------------------
def exported():
    """Names of every public callable: igltut's, the operators' (and their classes' public
    methods), the viewer's (and Viewer's / Subplot's public methods)."""
    names = set()
    for mod, prefix in ((igltut, ""), (op, ""), (viewer, "")):
        for name in mod.__all__:
            obj = getattr(mod, name)
            if not callable(obj) or name in ("operators", "viewer"):
                continue
            if inspect.isclass(obj) and obj.__module__.startswith("igltut"):
                if hasattr(obj, "_fields"):      # a result NamedTuple (Isolines, PrincipalCurvature)
                    continue
                names.add(name)
                for attr, f in vars(obj).items():
                    if not attr.startswith("_") and callable(f):
                        names.add(f"{name}.{attr}")
            else:
                names.add(prefix + name)
    return names


NOT_CALLABLE_API = {"Options"}  # a TypedDict of the viewer's options: no behaviour of its own


def test_every_export_has_an_entry():
    missing = sorted(exported() - set(TABLE) - NOT_CALLABLE_API)
    assert not missing, (f"exported callables without a contract entry: {missing}; "
                         "add one line each to TABLE in tests/contract_table.py")
    stale = sorted(set(TABLE) - exported())
    assert not stale, f"contract entries for names that are not exported: {stale}"


# -- running one call in a child process ------------------------------------------------------
def isolated(fn, timeout=TIMEOUT):
    """Run ``fn()`` (returning a small picklable verdict) in a forked child; return its verdict.

    A child killed by a signal gives ``("crashed", "signal N")``; one that runs past
    ``timeout`` seconds is killed and gives ``("timeout", ...)``.
    """
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never return into pytest
        code = 0
        try:
            os.close(r)
            try:
                verdict = fn()
            except BaseException as e:  # noqa: BLE001 - reported to the parent
                verdict = ("error", f"{type(e).__name__}: {e}")
            data = pickle.dumps(verdict)
            with os.fdopen(w, "wb") as f:
                f.write(data)
        except BaseException:  # noqa: BLE001
            code = 3
        os._exit(code)
    os.close(w)
    chunks = []
    with os.fdopen(r, "rb") as f:
        ready, _, _ = select.select([f], [], [], timeout)
        if not ready:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return ("timeout", f"no answer within {timeout:g} s")
        chunks.append(f.read())
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return ("crashed", f"killed by signal {os.WTERMSIG(status)}")
    if not chunks[0]:
        return ("crashed", f"exit status {os.WEXITSTATUS(status)} without a verdict")
    return pickle.loads(chunks[0])


def argument_names(target):
    sig = inspect.signature(target.__init__ if inspect.isclass(target) else target)
    return [p for p in sig.parameters if p != "self"]


def verdict_of(entry, m, d):
    """The contract, checked in the child: ("ok", text) or ("broken", what went wrong)."""
    names = argument_names(entry.target)
    names += [str(m.extra[k]) for k in ("off", "dmat", "tgf") if k in m.extra]  # a message may name the file
    try:
        result = call(entry, m, d)
    except entry.also:
        return ("ok", "documented error")
    except (ValueError, TypeError) as e:
        text = str(e)
        if any(re.search(rf"(?<![A-Za-z_]){re.escape(n)}(?![A-Za-z_])", text) for n in names):
            return ("ok", f"{type(e).__name__}: {text[:80]}")
        return ("broken", f"{type(e).__name__} names none of {names}: {text}")
    except OSError as e:
        return ("ok", f"OSError: {e}")
    except BaseException as e:  # noqa: BLE001
        return ("broken", f"{type(e).__name__} (not a validation error): {e}")
    try:
        check_result(entry.out, result, m, entry.nonfinite, loose_rows=_loose_rows(m) if entry.loose else None)
    except AssertionError as e:
        return ("broken", f"returned, but not as documented: {e}")
    return ("ok", "returned as documented")


def _loose_rows(m):
    try:
        F = np.asarray(m.F)
        if F.dtype.kind not in "iuf" or F.ndim != 2 or not np.isfinite(F).all():
            return None
        F = F.astype(np.int64)
        if F.size and (F.min() < 0 or F.max() >= m.n):
            return None
        return np.bincount(F.reshape(-1), minlength=m.n)[:m.n] == 0
    except (ValueError, TypeError):
        return None


# -- the generated inputs ---------------------------------------------------------------------
TRIANGLE_DAMAGE = ["loose", "duplicate", "flip", "repeat", "collinear", "nonmanifold_edge",
                   "nonmanifold_vertex", "coincident", "out_of_range", "negative", "soup", "drop"]
CELL_DAMAGE = ["loose", "duplicate", "flip", "repeat", "out_of_range", "negative", "drop"]
SCALES = [1.0, 1.0, 1e-150, 1e150, 1e-300, 1e300, 1e-40, 1e40, 1e39]
V_FORMS = ["float64", "float64", "float32", "int32", "list", "fortran", "strided", "empty"]
F_FORMS = ["int64", "int64", "int32", "uint16", "list", "fortran", "strided", "float", "empty"]


def damage(V, F, how, rng):
    V, F = V.copy(), F.copy()
    n, k = len(V), F.shape[1]
    if how == "loose":
        V = np.vstack([V, V.mean(axis=0) + 2.0])
    elif how == "duplicate":
        F = np.vstack([F, F[:1]])
    elif how == "flip":
        F[0] = F[0, ::-1]
    elif how == "repeat":
        F = np.vstack([F, [F[0, 0]] * 2 + list(F[0, 2:])])
    elif how == "collinear":
        V = np.vstack([V, 0.5 * (V[F[0, 0]] + V[F[0, 1]])])
        F = np.vstack([F, [F[0, 0], F[0, 1], n]])
    elif how == "nonmanifold_edge":
        V = np.vstack([V, V[F[0, 0]] + [0.3, -0.7, 0.5]])
        F = np.vstack([F, [F[0, 0], F[0, 1], n]])
    elif how == "nonmanifold_vertex":
        V = np.vstack([V, V[F[0, 0]] + [0.5, 0.5, 0.9], V[F[0, 0]] + [0.9, 0.1, 0.5]])
        F = np.vstack([F, [F[0, 0], n, n + 1]])
    elif how == "coincident":
        V = np.vstack([V, V[F[0, 0]]])
        F = np.vstack([F, [n, F[0, 1], F[0, 2]]])
    elif how == "out_of_range":
        F[-1, -1] = n
    elif how == "negative":
        F[0, 0] = -1
    elif how == "soup":
        F = rng.integers(0, n, size=F.shape)
    elif how == "drop":
        F = F[:1]
    return V, F


def _v_form(V, form):
    if form == "float32":
        with np.errstate(over="ignore"):
            return V.astype(np.float32)
    if form == "int32":
        return np.clip(np.rint(V), -2**31, 2**31 - 1).astype(np.int32)
    if form == "list":
        return V.tolist()
    if form == "fortran":
        return np.asfortranarray(V)
    if form == "strided":
        return np.repeat(V, 2, axis=0)[::2]
    if form == "empty":
        return np.zeros((0, V.shape[1]))
    return V


def _f_form(F, form):
    if form in ("int32", "uint16"):
        return F.astype(form)  # uint16 wraps -1 to 65535: an index out of range
    if form == "list":
        return F.tolist()
    if form == "fortran":
        return np.asfortranarray(F)
    if form == "strided":
        return np.repeat(F, 2, axis=0)[::2]
    if form == "float":
        return F.astype(float)
    if form == "empty":
        return np.zeros((0, F.shape[1]), dtype=np.int64)
    return F


@st.composite
def meshes(draw, kind):
    """A small mesh of ``kind`` (see BASES), damaged, scaled and converted as a hostile caller would."""
    V, F = BASES[kind]()
    rng = np.random.default_rng(draw(st.integers(0, 2**16)))
    for how in draw(st.lists(st.sampled_from(TRIANGLE_DAMAGE if F.shape[1] == 3 and kind != "tets"
                                             else CELL_DAMAGE), max_size=3)):
        V, F = damage(V, F, how, rng)
    with np.errstate(over="ignore"):
        V = V * draw(st.sampled_from(SCALES))
    V = _v_form(V, draw(st.sampled_from(V_FORMS)))
    F = _f_form(F, draw(st.sampled_from(F_FORMS)))
    return mesh_of(kind, V, F)


OFF_TEXTS = ["OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n",
             "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n",
             "OFF\n3 2 0\n0 0 0\n1 0 0\n", "", "\x00\x01\xff", "OFF\n-1 1 0\n", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
             "OFF\n99999999999999999999 1 0\n"]
DMAT_TEXTS = ["3 1\n1\n2\n3\n", "0 0\n", "0 0\n", "2 2\n1\n2\n3\n", "1 2\nnan\ninf\n", "-1 3\n", "x y\n", "0 0\n1 1\n\x00",
              "99999999999 99999999999\n"]
TGF_TEXTS = ["1 0 0 0\n2 1 0 0\n#\n1 2\n", "1 0 0\n#\n1 2\n", "#\n", "1 0 0 0\n#\n1 5\n", "", "1 nan 0 0\n#\n"]


def files(draw, m, tmp):
    for name, texts in (("off", OFF_TEXTS), ("dmat", DMAT_TEXTS), ("tgf", TGF_TEXTS)):
        p = tmp / f"in.{name}"
        p.write_bytes(draw(st.sampled_from(texts), label=name).encode("latin-1"))
        m.extra[name] = p
    m.extra["dir"] = tmp if draw(st.booleans(), label="dir exists") else tmp / "missing"


def run_contract(name, data, tmp):
    entry = TABLE[name]
    m = data.draw(meshes(entry.mesh), label="mesh")
    files(data.draw, m, tmp)
    stream = data.draw(st.lists(st.integers(0, 63), min_size=8, max_size=8), label="arguments")
    verdict = isolated(lambda: verdict_of(entry, m, Draw(stream=stream)))
    assert verdict[0] == "ok", f"{name}: {verdict[0]}: {verdict[1]}"


VIEWER_NAMES = sorted(n for n, e in TABLE.items() if getattr(e.target, "__module__", "").startswith("igltut.viewer"))
NAMES = sorted(set(TABLE) - set(VIEWER_NAMES))  # the viewer's: tests/test_contract_viewer.py (another worker)
# make check: a fixed set of examples, reported as drawn (no shrinking: the long run shrinks)
SHORT = settings(max_examples=CHECK_EXAMPLES, deadline=None, derandomize=True, database=None,
                 suppress_health_check=list(HealthCheck), print_blob=False,
                 phases=[Phase.explicit, Phase.generate])
# make test: more examples, still derandomized (a CI run must not fail by the luck of the draw;
# IGLTUT_CONTRACT_SEED=random explores), and no shrinking (a failure is reported as drawn: shrinking
# a case through forked children can take many minutes)
LONG = settings(max_examples=LONG_EXAMPLES, deadline=None, database=None,
                derandomize=os.environ.get("IGLTUT_CONTRACT_SEED") != "random",
                suppress_health_check=list(HealthCheck), print_blob=False,
                phases=[Phase.explicit, Phase.generate])
SLOW_ENTRY = settings(LONG, max_examples=3)  # entries marked slow (a browser per call): a few, in make test


def contract(name, tmp_path, long=False):
    """Run the contract of TABLE[name] under hypothesis (the short or the long profile)."""
    profile = (SLOW_ENTRY if TABLE[name].slow else LONG) if long else SHORT
    given(data=st.data())(profile(lambda data: run_contract(name, data, tmp_path)))()


@pytest.mark.parametrize("name", [n for n in NAMES if not TABLE[n].slow])
def test_contract(name, tmp_path):
    contract(name, tmp_path)


# Found by the long run at issue 19's deadline, not yet diagnosed (see the issue's closing note).
OPEN: dict[str, str] = {}  # entry -> why its long run is xfail (none open)


@pytest.mark.slow
@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.xfail(reason=OPEN[n], strict=False))
                                  if n in OPEN else n for n in NAMES])
def test_contract_long(name, tmp_path):
    contract(name, tmp_path, long=True)


# -- class 1: a vertex in no face, the same decision for every operator -------------------------
# the operators (and solver classes) that take a mesh; their methods get the class's mesh
MESH_OPERATORS = sorted(n for n, e in TABLE.items() if e.mesh != "tets" and n in op.__all__
                        and {"V", "F"} <= set(argument_names(e.target)))
RANDOM = {"ambient_occlusion": 0.4}  # Monte Carlo: two calls differ by a few samples' worth


def _loose_verdict(name):
    """In the child: ("refused", message), ("carried", "") after the checks, or ("wrong", why)."""
    import scipy.sparse as sp
    entry = TABLE[name]
    V0, F = BASES[entry.mesh]()
    n = len(V0)
    V = np.vstack([V0, V0.mean(axis=0) + 3.0])
    try:
        out = call(entry, mesh_of(entry.mesh, V, F), Draw())
    except ValueError as e:
        return ("refused", str(e))
    base = call(entry, mesh_of(entry.mesh, V0, F), Draw())
    want, atol = entry.loose, RANDOM.get(name, 1e-12)
    if want == "refuse":
        return ("wrong", "carried through, but the entry documents a refusal")
    if want == "stays":
        if isinstance(out, list):   # frames of a flow
            out, base = out[-1], base[-1]
        if isinstance(out, tuple):  # a subdivision: (U, G), old vertices first, the new ones after
            U, G = out
            B, H = base
            ok = (np.allclose(U[:n], B[:n]) and U[n].tolist() == V[n].tolist() and np.allclose(U[n + 1:], B[n:])
                  and np.array_equal(G, np.where(H >= n, H + 1, H)))
            return ("carried", "") if ok else ("wrong", "the subdivision changed or moved the vertex in no face")
        ok = np.allclose(out[:n], base) and out[n].tolist() == V[n].tolist()
        return ("carried", "") if ok else ("wrong", f"the vertex in no face moved to {out[n].tolist()}")
    outs, bases = (out, base) if isinstance(out, tuple) else ((out,), (base,))
    for o, b in zip(outs, bases):
        if sp.issparse(o):
            A, B = o.toarray(), b.toarray()
            cols = A.shape[1] == n + 1
            rows = A.shape[0] == n + 1
            if not (np.allclose(A[:n if rows else None, :n if cols else None], B, atol=atol)):
                return ("wrong", "the other entries of the matrix changed")
            extra = np.r_[A[n] if rows else [], A[:, n] if cols else []]
            if isinstance(want, float) and not np.allclose(extra, want):
                return ("wrong", f"the row/column of the vertex in no face is {extra.tolist()}, not {want}")
            continue
        o, b = np.asarray(o), np.asarray(b)
        if o.ndim and len(o) == n + 1 and len(b) == n:   # one row per vertex
            if not np.allclose(o[:n], b, atol=atol, equal_nan=True):
                return ("wrong", "the other vertices' rows changed")
            row = np.asarray(o[n], dtype=float)
            if want == "nan" and not np.isnan(row).all():
                return ("wrong", f"the vertex in no face gives {row.tolist()}, not NaN")
            if isinstance(want, float) and not np.allclose(row, want):
                return ("wrong", f"the vertex in no face gives {row.tolist()}, not {want}")
        elif o.shape == b.shape and not np.allclose(o, b, atol=atol, equal_nan=True):
            return ("wrong", "a result not indexed by vertex changed")
    return ("carried", "")


@pytest.mark.parametrize("name", MESH_OPERATORS)
def test_vertex_in_no_face(name):
    """One vertex in no face, appended to a valid mesh: refused with a message that names V (or
    the argument that would have to fix it) and says "no face", as the entry documents; or
    carried through: every other row unchanged and its own row the documented value (a number,
    NaN, or its position kept)."""
    verdict = isolated(lambda: _loose_verdict(name))
    if TABLE[name].loose == "refuse":
        assert verdict[0] == "refused", f"{name}: {verdict}"
        assert "no face" in verdict[1] and re.search(r"\b(V|F|handles|b)\b", verdict[1]), verdict[1]
    else:
        assert verdict == ("carried", ""), f"{name}: {verdict}"
