"""Re-execute notebooks in place so that their stored outputs are the expected results.

Usage: python tools/execute_notebooks.py notebooks/chapter1.ipynb [...]

Each notebook runs top to bottom on a fresh kernel of this environment, with
the notebook's folder as working directory, exactly as nbval will run it.

The file written depends only on the notebook's code and on what it computes,
so running this twice on an unchanged tree leaves ``git status`` clean
(``tests/test_execute_deterministic.py`` proves it):

- Widget model ids. ipywidgets takes each model id from its comm id, which
  ``comm`` and ``ipykernel`` draw from ``uuid.uuid4()``. Before the first cell
  the tool runs :data:`SEED_CODE` silently in the kernel (nothing is printed
  and the execution count is not advanced): it gives those two modules a
  ``uuid4`` that draws from a ``random.Random`` seeded with the notebook's file
  name, so the n-th widget of a run always gets the same id. This covers
  every widget, igltut's and ipywidgets' own (``interact`` sliders, layouts),
  without igltut knowing how it is run. The ids stay 128-bit random-looking
  version-4 UUIDs, distinct between chapters; in a user's own kernel nothing
  changes. (Deriving ids inside igltut instead would miss ipywidgets' widgets.)
- No timing: ``record_timing=False``, and stale ``metadata.execution``
  timestamps are removed.
- Closed widgets: left out of the saved state (nbclient keeps them).
- Printed text: consecutive stream outputs of a cell are merged
  (``coalesce_streams``); how the kernel's flushes cut a cell's prints
  into messages depends on timing (nbval merges them too before comparing).
- No HTML fallbacks: the kernel runs with ``IGLTUT_FALLBACK=none``, the
  choice igltut makes by itself in JupyterLab and Notebook 7 (see
  ``igltut/viewer/config.py``), so a run from VS Code's terminal stores the
  same file. The views show from the saved widget state.
- Key order: nbformat writes JSON with sorted keys, the widget state
  included. The HTML fallbacks (``igltut.viewer.html``) hold no ids or dates
  and are deflated with a fixed zlib level, so equal scenes give equal bytes.
"""

import hashlib
import os
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

#: Run in the kernel before the first cell; ``{seed}`` is an integer.
SEED_CODE = """
def _igltut_seed_comm_ids(seed):
    import random, types, uuid
    import comm.base_comm
    rng = random.Random(seed)
    ids = types.SimpleNamespace(uuid4=lambda: uuid.UUID(int=rng.getrandbits(128), version=4))
    comm.base_comm.uuid = ids
    try:
        import ipykernel.comm.comm
        ipykernel.comm.comm.uuid = ids
    except ImportError:
        pass
_igltut_seed_comm_ids({seed})
del _igltut_seed_comm_ids
"""


class _Client(NotebookClient):
    """nbclient's client, whose saved widget state leaves out the widgets the kernel closed.

    nbclient records every widget the kernel opens and ignores ``comm_close``,
    so a widget closed during the run (a view's ``close()``, the nodes of an
    object drawn again, a buffer no view uses any more) would still be
    stored in the notebook, with its buffers.
    """

    def handle_comm_msg(self, outs, msg, cell_index):
        super().handle_comm_msg(outs, msg, cell_index)
        if msg["msg_type"] == "comm_close":
            comm_id = msg["content"]["comm_id"]
            self.widget_state.pop(comm_id, None)
            self.widget_buffers.pop(comm_id, None)


def seed_for(path):
    """The id seed of a notebook: from its file name, so a copy elsewhere gets the same ids."""
    return int.from_bytes(hashlib.sha256(Path(path).name.encode()).digest()[:8], "big")


def execute(path, timeout=600):
    """Execute the notebook at ``path`` in place; return the seconds it took."""
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    client = _Client(nb, timeout=timeout, kernel_name="python3", record_timing=False,
                            store_widget_state=True, coalesce_streams=True,
                            resources={"metadata": {"path": str(path.parent)}})

    async def seed(notebook):
        reply = await client.kc.execute_interactive(SEED_CODE.format(seed=seed_for(path)),
                                                    silent=True, store_history=False,
                                                    timeout=60, output_hook=lambda msg: None)
        if reply["content"]["status"] != "ok":
            raise RuntimeError(f"seeding widget ids failed: {reply['content']}")

    client.on_notebook_start = seed
    start = time.perf_counter()
    saved = os.environ.get("IGLTUT_FALLBACK")
    os.environ["IGLTUT_FALLBACK"] = "none"  # inherited by the kernel
    os.environ["IGLTUT_PROGRESS"] = "0"  # no progress bar of a slow call in the stored outputs
    try:
        client.execute()
    finally:
        if saved is None:
            os.environ.pop("IGLTUT_FALLBACK", None)
        else:
            os.environ["IGLTUT_FALLBACK"] = saved
    seconds = time.perf_counter() - start
    nbformat.write(nb, path)
    return seconds


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for name in sys.argv[1:]:
        s = execute(name)
        print(f"{name}: executed in {s:.1f} s, {Path(name).stat().st_size / 1e6:.2f} MB")
