"""Kernel time of a vertex update, igltut against K3D and a plain copy, in real kernels.

Run: ``python bench/bench_update.py [--sizes 223k,892k] [--before REV] [--repeat 3]``
(prints a table; never a timed test). K3D is measured when it imports (``pip
install k3d``; it is not an igltut dependency).

What it times: the wall time, inside an ipykernel started by jupyter_client
(so every widget message really goes through ipykernel's comm, session and
IOPub socket), of one call that a kernel-driven slider makes per frame,
best of ``--repeat`` calls after one warm-up, two vertex arrays alternating
(float64 input, as operators return):

* igltut: ``p.update_object(vertices=V)`` on ``igltut.plot(V, F, c)``;
* igltut before: the same with igltut as it was at git revision ``--before``
  (exported with ``git archive`` to a temporary directory, imported in a kernel
  of its own);
* K3D: ``mesh.vertices = V`` on ``k3d.mesh(V, F, attribute=c)`` in a plot;
* copy + send: ``w.value = np.ascontiguousarray(V, np.float32).tobytes()`` on
  an ``ipywidgets.Image`` (a Bytes trait synced as one binary buffer): roughly
  the least a widget library can do (cast, copy, send), the reference the
  others are divided by.

Meshes: the bunny upsampled by midpoint subdivision (``bench_viewer.ladder``:
3.5k -> ... -> 223k -> 892k vertices). Each kernel runs every size; the
kernels run one after the other on the same machine, so compare the ratios
printed by one run. Nothing is displayed (no front end): the messages are
sent and dropped.
"""

import argparse
import json
import os
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

SIZES = {"14k": 3, "56k": 2, "223k": 1, "892k": 0}  # rungs from the top of ladder(1.1M)

_KERNEL_CODE = r"""
import json, sys, time
sys.path.insert(0, {bench!r})
from bench_viewer import ladder
import numpy as np
if {root!r}:
    sys.path.insert(0, {root!r})
LIB = {lib!r}
meshes = ladder(1_100_000)
out = {{}}
for name, rung in {sizes!r}:
    V, F = meshes[len(meshes) - 1 - rung]
    c = V[:, 1] + 0.1 * np.sin(7 * V[:, 0])
    VV = [V * 1.01, V * 0.99]
    if LIB == "igltut":
        import igltut
        assert igltut.__file__.startswith({root!r} or {here!r}), igltut.__file__
        p = igltut.plot(V, F, c)
        p.widget
        step = lambda X: p.update_object(vertices=X)
    elif LIB == "k3d":
        import k3d
        plot = k3d.plot()
        mesh = k3d.mesh(V.astype(np.float32), F.astype(np.uint32), attribute=c.astype(np.float32),
                        color_map=k3d.colormaps.matplotlib_color_maps.Viridis)
        plot += mesh
        def step(X):
            mesh.vertices = X
    else:
        import ipywidgets
        w = ipywidgets.Image(value=np.ascontiguousarray(V, np.float32).tobytes())
        def step(X):
            w.value = np.ascontiguousarray(X, np.float32).tobytes()
    step(VV[1])
    times = []
    for k in range({repeat}):
        t0 = time.perf_counter()
        step(VV[k % 2])
        times.append(time.perf_counter() - t0)
    out[name] = [len(V), len(F), min(times)]
print("RESULT " + json.dumps(out))
"""


def run_kernel(lib, sizes, repeat, root=""):
    """{size name: [n, m, best seconds]} measured in a fresh kernel (``root``: igltut's directory)."""
    from jupyter_client.manager import start_new_kernel

    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    km, kc = start_new_kernel(kernel_name="python3", env=env)
    lines = []

    def hook(msg):
        if msg["msg_type"] == "stream":
            lines.append(msg["content"]["text"])
        elif msg["msg_type"] == "error":
            lines.append("\n".join(msg["content"]["traceback"]))

    try:
        code = _KERNEL_CODE.format(bench=str(ROOT / "bench"), root=str(root), lib=lib,
                                   sizes=[(s, SIZES[s]) for s in sizes], repeat=repeat,
                                   here=str(ROOT))
        kc.execute_interactive(code, output_hook=hook, timeout=1800)
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    text = "".join(lines)
    for line in text.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[len("RESULT "):])
    raise RuntimeError(f"{lib} kernel gave no result:\n{text}")


def export(rev, into):
    """igltut's package at git revision ``rev``, extracted under ``into``; returns ``into``."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "igltut"],
                             check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="223k,892k", help="comma list of " + ",".join(SIZES))
    ap.add_argument("--before", default="", help="git revision to measure as 'igltut before'")
    ap.add_argument("--repeat", type=int, default=3, help="timed calls per size (best is kept)")
    args = ap.parse_args(argv)
    sizes = args.sizes.split(",")
    entries = [("copy + send", "copy", "")]
    try:
        import k3d  # noqa: F401
        entries.append(("K3D", "k3d", ""))
    except ImportError:
        print("K3D is not installed: measured against the plain copy only")
    with tempfile.TemporaryDirectory() as tmp:
        if args.before:
            entries.append((f"igltut {args.before}", "igltut", str(export(args.before, tmp))))
        entries.append(("igltut", "igltut", ""))
        results = {label: run_kernel(lib, sizes, args.repeat, root) for label, lib, root in entries}
    print(f"Kernel time of one vertex update, best of {args.repeat} (ms; ratio to copy + send):")
    print(f"{'':22s}" + "".join(f"{s + ' (' + str(results['copy + send'][s][0]) + ' v)':>26s}"
                                  for s in sizes))
    base = results["copy + send"]
    for label, _, _ in entries:
        row = results[label]
        print(f"{label:22s}" + "".join(f"{1e3 * row[s][2]:17.1f} ({row[s][2] / base[s][2]:5.2f}x)"
                                       for s in sizes))
    if "K3D" in results:
        for label, _, _ in entries:
            if label.startswith("igltut"):
                ratios = [results[label][s][2] / results["K3D"][s][2] for s in sizes]
                print(f"{label} / K3D: " + ", ".join(f"{s} {r:.2f}" for s, r in zip(sizes, ratios))
                      + ("  (goal <= 2: met)" if max(ratios) <= 2 else "  (goal <= 2: MISSED)"))
    return results


if __name__ == "__main__":
    main()
