"""Re-execute notebooks in place so that their stored outputs are the expected results.

Usage: python tools/execute_notebooks.py notebooks/chapter1.ipynb [...]

Each notebook runs top to bottom on a fresh kernel of this environment, with
the notebook's folder as working directory, exactly as nbval will run it.
"""

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient


def execute(path):
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    start = time.perf_counter()
    client.execute()
    seconds = time.perf_counter() - start
    nbformat.write(nb, path)
    print(f"{path}: executed in {seconds:.1f} s, {path.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for name in sys.argv[1:]:
        execute(name)
