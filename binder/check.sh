#!/usr/bin/env bash
# Proves the Binder environment is complete: a fresh virtual environment built
# from binder/requirements.txt alone (plus the test runner) executes chapter 1
# under strict nbval, and has the widget front-end extensions the views need.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
env_dir=$(mktemp -d /tmp/igltut-binder.XXXXXX)
trap 'rm -rf "$env_dir"' EXIT
work=$(mktemp -d /tmp/igltut-binder-src.XXXXXX)
trap 'rm -rf "$env_dir" "$work"' EXIT
# repo2docker copies the repository and installs from its root; do the same
# from a clean copy of the tracked files, so nothing from this checkout leaks in.
git ls-files -z | tar --null -T - -cf - | tar -xf - -C "$work"
cd "$work"
"$PYTHON" -m venv "$env_dir"
"$env_dir/bin/python" -m pip install --quiet --upgrade pip
"$env_dir/bin/python" -m pip install --quiet -r binder/requirements.txt
"$env_dir/bin/python" -m pip install --quiet "pytest>=8,<10" "nbval>=0.11,<0.12"
extensions=$("$env_dir/bin/jupyter" labextension list 2>&1)
for ext in jupyter-threejs @jupyter-widgets/jupyterlab-manager; do
    if ! grep -q "$ext.*enabled.*OK" <<<"$extensions"; then
        echo "binder check: JupyterLab extension $ext missing or broken" >&2
        echo "$extensions" >&2
        exit 1
    fi
done
"$env_dir/bin/python" -m pytest -p no:cacheprovider --nbval --nbval-current-env \
    --nbval-sanitize-with notebooks/sanitize.cfg notebooks/chapter1.ipynb
echo "binder check: chapter 1 passes nbval in a fresh environment built from binder/"
