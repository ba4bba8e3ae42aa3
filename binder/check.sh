#!/usr/bin/env bash
# Proves the Binder environment is complete: a fresh virtual environment built
# from binder/requirements.txt alone (plus the test runner) executes chapter 1
# under strict nbval, and has the widget front-end extensions the views need;
# after binder/postBuild (run as repo2docker runs it, for a user with empty
# Jupyter directories) a server of that environment opens every chapter trusted
# (so its stored views show) with the news prompt off.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
env_dir=$(mktemp -d /tmp/igltut-binder.XXXXXX)
trap 'rm -rf "$env_dir"' EXIT
work=$(mktemp -d /tmp/igltut-binder-src.XXXXXX)
home=$(mktemp -d /tmp/igltut-binder-home.XXXXXX)
trap 'rm -rf "$env_dir" "$work" "$home"' EXIT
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

# repo2docker's last step: postBuild, from the repository's root, with the
# environment first on PATH, as the user who will run the server (here: one
# whose Jupyter directories are empty).
export JUPYTER_CONFIG_DIR="$home/config" JUPYTER_DATA_DIR="$home/data" \
    JUPYTER_RUNTIME_DIR="$home/runtime" JUPYTERLAB_SETTINGS_DIR="$home/lab-settings" \
    JUPYTERLAB_WORKSPACES_DIR="$home/lab-workspaces"
unset JUPYTER_PATH JUPYTER_CONFIG_PATH JUPYTER_TOKEN
PATH="$env_dir/bin:$PATH" ./binder/postBuild
# A server of the environment, asked what its front ends get: every code cell of
# every chapter marked trusted (the front ends render widget views of trusted
# cells only) and fetchNews "false" as the settings default.
"$env_dir/bin/python" - <<'EOF'
import glob, json, os, socket, subprocess, sys, time, urllib.request
from pathlib import Path

with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
cmd = [f"{sys.prefix}/bin/jupyter", "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}"]
if os.geteuid() == 0:
    cmd.append("--allow-root")
log = open(Path(os.environ["JUPYTER_RUNTIME_DIR"]).parent / "server.log", "w")
proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
try:
    deadline = time.monotonic() + 120
    while True:
        assert proc.poll() is None, f"the Binder environment's server exited with {proc.returncode}"
        assert time.monotonic() < deadline, "the Binder environment's server did not start"
        info = glob.glob(os.path.join(os.environ["JUPYTER_RUNTIME_DIR"], "jpserver-*.json"))
        try:
            token = json.loads(Path(info[0]).read_text())["token"]
            def get(path):
                req = urllib.request.Request(f"http://127.0.0.1:{port}{path}",
                                             headers={"Authorization": f"token {token}"})
                with urllib.request.urlopen(req, timeout=30) as r:
                    return json.load(r)
            get("/api/status")
            break
        except (IndexError, ValueError, KeyError, OSError):
            time.sleep(0.5)
    problems = []
    for path in sorted(glob.glob("notebooks/chapter*.ipynb")):
        cells = [c for c in get(f"/api/contents/{path}?content=1")["content"]["cells"]
                 if c["cell_type"] == "code"]
        untrusted = sum(not c["metadata"].get("trusted") for c in cells)
        if untrusted:
            problems.append(f"{path}: {untrusted} of {len(cells)} code cells untrusted")
    schema = get("/lab/api/settings/@jupyterlab/apputils-extension:notification")["schema"]
    if schema["properties"]["fetchNews"].get("default") != "false":
        problems.append(f"fetchNews defaults to {schema['properties']['fetchNews'].get('default')!r}")
    if problems:
        sys.exit("binder check: " + "; ".join(problems))
    print(f"binder check: after postBuild, {len(glob.glob('notebooks/chapter*.ipynb'))} chapters "
          "open trusted and the news prompt is off")
finally:
    proc.terminate()
    proc.wait(timeout=30)
EOF
