"""Hostile inputs: each must raise a clear exception naming the argument, never crash.

libigl 2.6.3 segfaults, aborts or hangs on some of these when called directly,
so every case runs in a child Python process: a crash there fails the one
case it happened in instead of killing pytest. The cases are run in batches
(one child for many cases, restarted after a crash) to keep the suite fast.
"""

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Common names for the cases: op = igltut.operators, V/F a small icosphere
# (42 vertices), n = len(V), G/GF a 5x5 flat grid, np = numpy.
SETUP = """
import sys
sys.path[:0] = [{root!r}, {tests!r}]
import numpy as np
import igltut
from igltut import operators as op
import _meshes
V, F = _meshes.icosphere(1)
n = len(V)
G, GF = _meshes.grid(5, 5)
"""

# name: (code, expected exception class, words the message must contain)
CASES = {
    # --- faces
    "F one past the last vertex": ("F2 = F.copy(); F2[0, 0] = n; op.gaussian_curvature(V, F2)", ValueError, ["F", "42"]),
    "F negative index": ("F2 = F.copy(); F2[3, 1] = -1; op.cotangent_laplacian(V, F2)", ValueError, ["F", "-1"]),
    "F very negative index": ("F2 = F.copy(); F2[0, 0] = -100000; op.cotangent_laplacian(V, F2)", ValueError, ["F"]),
    "F huge index": ("F2 = F.copy(); F2[0, 0] = 10**9; op.principal_curvature(V, F2)", ValueError, ["F"]),
    "F uint64 beyond int64": ("F2 = F.astype(np.uint64); F2[0, 0] = 2**63 + 5; op.mass_matrix(V, F2)", ValueError, ["F"]),
    "F float 1e30": ("F2 = F.astype(float); F2[0, 0] = 1e30; op.gradient(V, F2)", ValueError, ["F"]),
    "F non-integer floats": ("op.gaussian_curvature(V, F + 0.5)", TypeError, ["F", "integer"]),
    "F NaN index": ("F2 = F.astype(float); F2[0, 0] = np.nan; op.face_areas(V, F2)", TypeError, ["F"]),
    "F booleans": ("op.face_areas(V, F > 3)", TypeError, ["F"]),
    "F strings": ("op.face_areas(V, F.astype(str))", TypeError, ["F"]),
    "F wrong width": ("op.gaussian_curvature(V, np.hstack([F, F[:, :1]]))", ValueError, ["F", "(m, 3)"]),
    "F one-dimensional": ("op.gaussian_curvature(V, F.ravel())", ValueError, ["F", "shape"]),
    "F empty": ("op.mass_matrix(V, np.zeros((0, 3), int))", ValueError, ["F", "empty"]),
    "F None": ("op.cotangent_laplacian(V, None)", TypeError, ["F"]),
    "F ragged lists": ("op.gaussian_curvature(V, [[0, 1, 2], [0, 1]])", ValueError, ["F"]),
    "F face repeats a vertex": ("op.exact_geodesic(V, np.vstack([F, [[0, 0, 1]]]), 0)", ValueError, ["F", "repeat"]),
    "F repeated vertex in curvature": ("op.gaussian_curvature(V, np.vstack([F, [[5, 7, 5]]]))", ValueError, ["F", "F[80]"]),
    "F corners at one position (curvature)": ("Vc = V.copy(); Vc[F[0, 1]] = Vc[F[0, 0]]; op.principal_curvature(Vc, F)", ValueError, ["F[0]", "same position"]),
    "F corners at one position (geodesic)": ("Gc = G.copy(); Gc[6] = Gc[7]; op.exact_geodesic(Gc, GF, 0)", ValueError, ["F[", "V[6] == V[7]"]),
    # found by fuzzing libigl 2.6.3 directly: a segfault, then a call that never returns
    "F flipped faces on a flat grid (curvature)": ("rng = np.random.default_rng(25); rng.integers(0, 4); G4, F4 = _meshes.grid(4, 4); "
                                                   "flip = rng.random(len(F4)) < 0.3; F4[flip] = F4[flip][:, ::-1]; op.principal_curvature(G4, F4)",
                                                   ValueError, ["vertex", "cancel"]),
    "F two faces facing apart (curvature)": ("Q, QF = _meshes.grid(1, 1); op.principal_curvature(Q, [QF[0], QF[1, ::-1]])", ValueError, ["vertex 0", "cancel"]),
    "F flat face (curvature)": ("Vz = V.copy(); Vz[F[0, 2]] = (Vz[F[0, 0]] + Vz[F[0, 1]]) / 2; op.principal_curvature(Vz, F)", ValueError, ["F[0]", "zero area"]),
    "F flat face (geodesic)": ("S, SF = _meshes.obtuse_strip(); S[:, 2] = 0; op.exact_geodesic(S, np.vstack([SF, [[4, 3, 1], [9, 0, 13]]]), 0)",
                               ValueError, ["F[16]", "zero area"]),
    # --- vertices
    "V NaN": ("V2 = V.copy(); V2[5, 1] = np.nan; op.gaussian_curvature(V2, F)", ValueError, ["V", "row 5"]),
    "V inf": ("V2 = V.copy(); V2[0, 0] = np.inf; op.mean_curvature_flow(V2, F)", ValueError, ["V", "non-finite"]),
    "V empty": ("op.cotangent_laplacian(np.zeros((0, 3)), F)", ValueError, ["V", "empty"]),
    "V two columns": ("op.gaussian_curvature(V[:, :2], F)", ValueError, ["V", "(n, 3)"]),
    "V one-dimensional": ("op.face_areas(V.ravel(), F)", ValueError, ["V"]),
    "V strings": ("op.face_areas(V.astype(str), F)", TypeError, ["V"]),
    "V complex": ("op.face_areas(V + 1j, F)", TypeError, ["V"]),
    "V None": ("op.principal_curvature(None, F)", TypeError, ["V"]),
    "V ragged": ("op.face_areas([[0, 0, 0], [1, 0]], [[0, 1, 1]])", ValueError, ["V"]),
    # --- option strings
    "mass kind unknown": ("op.mass_matrix(V, F, kind='mixed')", ValueError, ["kind", "'voronoi'", "'barycentric'", "'mixed'"]),
    "mass kind None": ("op.mass_matrix(V, F, kind=None)", ValueError, ["kind", "'voronoi'"]),
    "mass kind upper case": ("op.mass_matrix(V, F, kind='VORONOI')", ValueError, ["kind"]),
    "normals weighting unknown": ("op.vertex_normals(V, F, weighting='cot')", ValueError, ["weighting", "'angle'"]),
    "flow kind unknown": ("op.mean_curvature_flow(V, F, kind='full')", ValueError, ["kind", "'barycentric'"]),
    # --- principal curvature radius
    "radius 1": ("op.principal_curvature(V, F, radius=1)", ValueError, ["radius", ">= 2"]),
    "radius 0": ("op.principal_curvature(V, F, radius=0)", ValueError, ["radius"]),
    "radius negative": ("op.principal_curvature(V, F, radius=-3)", ValueError, ["radius"]),
    "radius float": ("op.principal_curvature(V, F, radius=2.5)", TypeError, ["radius", "integer"]),
    "radius bool": ("op.principal_curvature(V, F, radius=True)", TypeError, ["radius"]),
    "radius string": ("op.principal_curvature(V, F, radius='5')", TypeError, ["radius"]),
    # --- flow steps and dt
    "steps negative": ("op.mean_curvature_flow(V, F, steps=-1)", ValueError, ["steps", ">= 0"]),
    "steps float": ("op.mean_curvature_flow(V, F, steps=2.5)", TypeError, ["steps", "integer"]),
    "steps None": ("op.mean_curvature_flow(V, F, steps=None)", TypeError, ["steps"]),
    "dt NaN": ("op.mean_curvature_flow(V, F, dt=float('nan'))", ValueError, ["dt", "finite"]),
    "dt inf": ("op.mean_curvature_flow(V, F, dt=np.inf)", ValueError, ["dt"]),
    "dt zero": ("op.mean_curvature_flow(V, F, dt=0)", ValueError, ["dt", "> 0"]),
    "dt negative": ("op.mean_curvature_flow(V, F, dt=-1e-3)", ValueError, ["dt"]),
    "dt string": ("op.mean_curvature_flow(V, F, dt='0.1')", TypeError, ["dt"]),
    # --- geodesics
    "source out of range": ("op.exact_geodesic(V, F, n)", ValueError, ["sources", "42"]),
    "source negative": ("op.exact_geodesic(V, F, [-1])", ValueError, ["sources"]),
    "sources empty": ("op.exact_geodesic(V, F, [])", ValueError, ["sources", "empty"]),
    "sources None": ("op.exact_geodesic(V, F, None)", TypeError, ["sources"]),
    "sources 2-D": ("op.exact_geodesic(V, F, [[0, 1]])", ValueError, ["sources", "1-D"]),
    "sources non-integer": ("op.exact_geodesic(V, F, [1.5])", TypeError, ["sources", "integer"]),
    "target out of range": ("op.exact_geodesic(V, F, 0, targets=[1, n + 5])", ValueError, ["targets", "47"]),
    "target negative": ("op.exact_geodesic(V, F, 0, targets=[-2])", ValueError, ["targets"]),
    "targets empty": ("op.exact_geodesic(V, F, 0, targets=[])", ValueError, ["targets", "empty"]),
    "source in no face": ("op.exact_geodesic(np.vstack([V, [[5, 5, 5]]]), F, [n])", ValueError, ["sources", "no face"]),
    "duplicated face": ("op.exact_geodesic(V, np.vstack([F, F[:1]]), 0)", ValueError, ["F", "edge-manifold"]),
    "flipped duplicated face": ("op.exact_geodesic(V, np.vstack([F, F[:1, ::-1]]), 0)", ValueError, ["F", "manifold"]),
    "non-manifold edge": ("op.exact_geodesic(np.vstack([G, [[0.5, 0.5, 1]]]), np.vstack([GF, [[0, 7, 36]]]), 0)", ValueError, ["F", "shared by 3"]),
    # --- helpers and I/O
    "face_vectors wrong length": ("op.face_vectors(np.zeros(7))", ValueError, ["g", "3 m"]),
    "read_mesh face index out of range": ("open('x.off', 'w').write('OFF\\n3 1 0\\n0 0 0\\n1 0 0\\n0 1 0\\n3 0 1 7\\n'); igltut.read_mesh('x.off')", ValueError, ["x.off", "vertex 7"]),
    "read_mesh huge header": ("open('h.off', 'w').write('OFF\\n100000000000 1 0\\n0 0 0\\n'); igltut.read_mesh('h.off')", ValueError, ["h.off", "truncated"]),
    "read_mesh obj index 0": ("open('z.obj', 'w').write('v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 0 1 2\\n'); igltut.read_mesh('z.obj')", ValueError, ["z.obj", "start at 1"]),
    "read_mesh ply": ("open('a.ply', 'w').write('ply\\n'); igltut.read_mesh('a.ply')", ValueError, ["a.ply", ".off"]),
    "data_path unknown": ("igltut.data_path('bunny.off')", LookupError, ["bunny.off", "bunny_small.off"]),
    # --- chapters 3 and 7: deformation and skinning
    "harmonic vertex in no face": ("op.harmonic(np.vstack([V, [[5, 5, 5]]]), F, [0, 1], [0.0, 1.0])", ValueError, ["harmonic", "vertex 42", "fixed"]),
    "harmonic piece without a fixed vertex": ("op.harmonic(np.vstack([V, V + 5]), np.vstack([F, F + n]), [0, 1], [0.0, 1.0], k=2)", ValueError, ["harmonic", "piece"]),
    "harmonic bc of the wrong length": ("op.harmonic(V, F, [0, 1, 2], [0.0, 1.0])", ValueError, ["bc", "3 rows"]),
    "harmonic b out of range": ("op.harmonic(V, F, [0, n], [0.0, 1.0])", ValueError, ["b", "42"]),
    "harmonic k not an integer": ("op.harmonic(V, F, [0, 1], [0.0, 1.0], k=1.5)", TypeError, ["k"]),
    "ARAP piece without a handle": ("op.ARAP(np.vstack([V, V + 5]), np.vstack([F, F + n]), [0, 1])", ValueError, ["ARAP", "piece"]),
    "ARAP handles out of range": ("op.ARAP(V, F, [0, -1])", ValueError, ["handles", "-1"]),
    "ARAP NaN handle positions": ("op.ARAP(V, F, [0, 1]).solve([[0, 0, np.nan], [1, 1, 1]])", ValueError, ["handle_positions", "non-finite"]),
    "skinning weights not summing to one": ("op.linear_blend_skinning(V, np.full((n, 2), 0.4), np.zeros((2, 3, 4)))", ValueError, ["W", "sum to 1", "row 0"]),
    "skinning transforms of the wrong shape": ("op.rigid_skinning(V, np.full((n, 2), 0.5), np.zeros((2, 4, 4)))", ValueError, ["T", "(#bones, 3, 4)"]),
    "DDM vertex in no face": ("op.DirectDeltaMush(np.vstack([V, [[5, 5, 5]]]), F, np.ones((n + 1, 1)))", ValueError, ["vertex 42", "no face"]),
}

# Valid but unusual input: must work and give the stated result (printed by the child).
VALID = {
    "int32 faces, float32 vertices": ("r = op.gaussian_curvature(V.astype(np.float32), F.astype(np.int32)); print(abs(r.sum() - 4 * np.pi) < 1e-9)", "True"),
    "nested lists": ("print(abs(op.mass_matrix(V.tolist(), F.tolist()).diagonal().sum() - op.face_areas(V, F).sum()) < 1e-12)", "True"),
    "integer-valued float faces": ("print(op.cotangent_laplacian(V, F.astype(float)).shape)", "(42, 42)"),
    "steps zero": ("print(len(op.mean_curvature_flow(V, F, steps=0)))", "1"),
    "numpy integer steps": ("print(len(op.mean_curvature_flow(V, F, steps=np.int32(2))))", "3"),
    "scalar source, scalar target": ("print(op.exact_geodesic(G, GF, 0, targets=35).round(6).tolist())", f"[{2 ** 0.5:.6f}]"),
    "unreachable target is inf": ("Vd = np.vstack([V, V + 3]); Fd = np.vstack([F, F + n]); print(op.exact_geodesic(Vd, Fd, 0, targets=[n + 1]).tolist())", "[inf]"),
    "vertex in no face": ("V2 = np.vstack([V, [[5, 5, 5]]]); print(op.principal_curvature(V2, F).bad.tolist(), op.mass_matrix(V2, F).shape)", "[42] (43, 43)"),
}


def run_cases(cases, tmp_path, timeout=60):
    """Run ``{name: code}`` in as few child processes as possible; return ``{name: result dict}``.

    A child prints a JSON line before and after each case. If it dies, the case
    it started last is reported as a crash (its return code, or "timeout" if
    the batch ran longer than ``timeout`` seconds) and a new child runs the rest.
    """
    results = {}
    todo = list(cases)
    child = textwrap.dedent("""
        import json, sys, traceback
        cases = json.loads(sys.stdin.read())
        for name, code in cases:
            print(json.dumps({"start": name}), flush=True)
            out = {"name": name, "raised": None, "mro": [], "message": ""}
            try:
                exec(code, dict(globals()))
            except BaseException as e:
                out.update(raised=type(e).__name__, mro=[c.__name__ for c in type(e).__mro__], message=str(e))
            print(json.dumps(out), flush=True)
    """)
    script = SETUP.format(root=str(ROOT), tests=str(ROOT / "tests")) + child
    while todo:
        payload = json.dumps([(name, cases[name]) for name in todo])
        try:
            p = subprocess.run([sys.executable, "-c", script], input=payload, capture_output=True,
                               text=True, cwd=tmp_path, timeout=timeout)
            stdout, stderr, returncode = p.stdout, p.stderr, p.returncode
        except subprocess.TimeoutExpired as e:  # the child was killed: a case never returned
            stdout = (e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
            stderr, returncode = f"no result after {timeout} s (killed)", "timeout"
        started = None
        for line in stdout.splitlines():
            if not line.startswith("{"):
                results.setdefault("_stdout", []).append(line)
                continue
            record = json.loads(line)
            if "start" in record:
                started = record["start"]
            else:
                results[record["name"]] = record
                started = None
        if returncode != 0:
            if started is None:  # died in the set-up
                raise RuntimeError(f"child failed before any case (rc={returncode}): {stderr[-2000:]}")
            results[started] = {"crash": returncode, "stderr": stderr[-2000:]}
        todo = [name for name in todo if name not in results]
    return results


@pytest.fixture(scope="module")
def hostile_results(tmp_path_factory):
    return run_cases({k: v[0] for k, v in CASES.items()}, tmp_path_factory.mktemp("hostile"))


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_input_raises_a_clear_error(name, hostile_results):
    code, expected, words = CASES[name]
    r = hostile_results[name]
    assert "crash" not in r, f"the child process died (return code {r.get('crash')}): {r.get('stderr')}"
    assert r["raised"] is not None, f"no exception for: {code}"
    assert expected.__name__ in r["mro"], f"expected {expected.__name__}, got {r['raised']}: {r['message']}"
    for word in words:
        assert word in r["message"], f"{word!r} not in message {r['message']!r}"


@pytest.mark.parametrize("name", list(VALID))
def test_unusual_but_valid_input_works(name, tmp_path):
    code, expected = VALID[name]
    script = SETUP.format(root=str(ROOT), tests=str(ROOT / "tests")) + code
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.strip().splitlines()[-1] == expected


@pytest.mark.slow
def test_the_runner_attributes_a_crash_or_a_hang_to_its_case(tmp_path):
    crash = "import os, signal; os.kill(os.getpid(), signal.SIGSEGV)"
    hang = "import time; time.sleep(60)"
    cases = {"fine before": "1 / 0", "crashes": crash, "hangs": hang, "fine after": "int('x')"}
    results = run_cases(cases, tmp_path, timeout=5)
    assert results["fine before"]["raised"] == "ZeroDivisionError"
    assert results["crashes"]["crash"] == -11
    assert results["hangs"]["crash"] == "timeout"
    assert results["fine after"]["raised"] == "ValueError"


def test_there_are_enough_hostile_cases():
    assert len(CASES) >= 30


FUZZ = """
rng = np.random.default_rng({seed})
if {seed} % 2:  # random triangles over random points, sometimes flat, sometimes with a duplicated point
    nv = int(rng.integers(3, 12))
    Vr = rng.standard_normal((nv, 3))
    if rng.random() < 0.3: Vr[:, 2] = 0
    if rng.random() < 0.3: Vr[1] = Vr[0]
    Fr = np.array([rng.choice(nv, 3, replace=False) for _ in range(int(rng.integers(1, 20)))])
else:  # a good mesh, damaged
    Vr, Fr = [_meshes.icosphere(1), _meshes.grid(4, 4), _meshes.torus(8, 5), _meshes.obtuse_strip()][({seed} // 2) % 4]
    k = rng.integers(0, 4)
    if k == 0:
        i, j = rng.choice(len(Vr), 2, replace=False); Vr[i] = Vr[j]
    elif k == 1:
        Fr = Fr[rng.random(len(Fr)) > 0.3]
    elif k == 2:
        flip = rng.random(len(Fr)) < 0.3; Fr[flip] = Fr[flip][:, ::-1]
    else:
        Fr = np.vstack([Fr, [rng.choice(len(Vr), 3, replace=False) for _ in range(3)]])
    if rng.random() < 0.3: Vr[:, 2] = 0
calls = [lambda: op.principal_curvature(Vr, Fr), lambda: op.exact_geodesic(Vr, Fr, [int(Fr[0, 0])]),
         lambda: op.mean_curvature_flow(Vr, Fr, 2, 1e-2), lambda: op.mean_curvature(Vr, Fr),
         lambda: op.laplacian_from_gradient(Vr, Fr), lambda: op.gaussian_curvature(Vr, Fr)]
for call in calls:
    try:
        call()
    except (ValueError, TypeError) as e:  # a clear refusal is fine; anything else, or a crash, is not
        pass
"""


@pytest.mark.slow
def test_random_and_damaged_meshes_never_crash(tmp_path):
    """Fuzzing libigl 2.6.3 through igltut: 240 random or damaged meshes through six operators."""
    cases = {f"seed {seed}": FUZZ.format(seed=seed) for seed in range(240)}
    results = run_cases(cases, tmp_path)
    crashed = {k: r["crash"] for k, r in results.items() if "crash" in r}
    raised = {k: f"{r['raised']}: {r['message']}" for k, r in results.items()
              if not k.startswith("_") and "crash" not in r and r["raised"]}
    assert not crashed, f"child process died: {crashed}"
    assert not raised, f"unexpected exceptions: {raised}"


def test_scalar_validators_for_options():
    import math
    import numpy as np
    from igltut import _validate as v
    assert v.boolean(np.bool_(True), "b") is True
    for bad in ("no", 0, 1, None):
        with pytest.raises(TypeError, match="b must be True or False"):
            v.boolean(bad, "b")
    assert v.number_in(np.float32(0.5), "x", 0, 1) == 0.5
    with pytest.raises(ValueError, match=r"x must be a number of degrees in 1..170, got 0"):
        v.number_in(0, "x", 1, 170, "degrees")
    assert v.whole_number_in(300.0, "w", 16, 8192, "pixels") == 300
    with pytest.raises(ValueError, match="w must be a number of pixels in 16..8192, got 300.5"):
        v.whole_number_in(300.5, "w", 16, 8192, "pixels")
    assert v.size(None, "s", none_ok=True) is None and v.size(2, "s") == 2.0
    for bad in (0, -1, math.inf, math.nan, True, "1"):
        with pytest.raises(ValueError, match="s must be a positive number"):
            v.size(bad, "s")
    assert v.value_range([None, 3], "r") == (None, 3.0) and v.value_range(None, "r") == (None, None)
    with pytest.raises(ValueError, match="r needs vmin <= vmax"):
        v.value_range([2, 1], "r")
    img = v.image(np.zeros((2, 3)), "t")
    assert img.shape == (2, 3, 4) and img.dtype == np.uint8 and (img[..., 3] == 255).all()
    np.testing.assert_array_equal(v.image(np.full((1, 1, 3), 0.5), "t")[0, 0], [128, 128, 128, 255])
