"""`make lab` starts JupyterLab, also as root, on localhost behind a token.

The recipe signs the tutorial's chapters (`jupyter trust`, see the Makefile)
before it starts the server, and opens on chapter 0.

The test reads the recipe that `make lab` would run from the Makefile itself
(`make -n`, with the venv stamp taken as up to date), so the command tested
and the command users run cannot drift apart. It starts that command on a
free port with isolated Jupyter directories, waits for the server's info
file, then checks: the API answers with the token, refuses (403) without it
or with a wrong one, and listens on 127.0.0.1 only. The server is stopped
(its whole process group) at the end.
"""

import json
import os
import shlex
import shutil
import signal
import socket
import subprocess
import time
import urllib.error
import urllib.request
from pathlib import Path

import sys

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv"
sys.path.insert(0, str(ROOT / "tests" / "browser"))
from browser_harness import make_recipe  # noqa: E402  (one reading of make -n for both tests)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def lab_command(port):
    """The shell command `make lab` runs, as the Makefile writes it (LAB_PORT, --no-browser added):
    its recipe's lines joined with &&, the server last."""
    lines = make_recipe("lab", ROOT, VENV, port, "--no-browser")
    assert lines[-1].startswith(f"{VENV}/bin/jupyter lab "), lines
    return " && ".join(lines)


def _status(port, token):
    url = f"http://127.0.0.1:{port}/api/status" + (f"?token={token}" if token is not None else "")
    try:
        with urllib.request.urlopen(url, timeout=5) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code


def test_lab_command_is_localhost_and_root_safe():
    cmd = shlex.split(lab_command(8888).split(" && ")[-1])
    assert "--port=8888" in cmd
    assert "--ip=127.0.0.1" in cmd
    assert not any("token=" in a.lower() and a.endswith("=") for a in cmd), "token disabled"
    assert ("--allow-root" in cmd) == (os.geteuid() == 0), cmd


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
def test_make_lab_serves_with_token_only(tmp_path):
    if not (VENV / "bin" / "jupyter").exists():
        pytest.skip(f"no {VENV}/bin/jupyter: run make lab once to create the venv")
    port = _free_port()
    cmd = lab_command(port)
    env = dict(os.environ)
    for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR",
                 "JUPYTERLAB_SETTINGS_DIR", "JUPYTERLAB_WORKSPACES_DIR", "IPYTHONDIR"):
        (tmp_path / name).mkdir()
        env[name] = str(tmp_path / name)
    env.pop("JUPYTER_TOKEN", None)
    log = open(tmp_path / "lab.log", "wb")
    proc = subprocess.Popen(cmd, shell=True, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)
    try:
        deadline, info = time.monotonic() + 120, None
        while info is None:
            assert proc.poll() is None, (f"`{cmd}` exited with {proc.returncode}:\n"
                                         + (tmp_path / "lab.log").read_text(errors="replace")[-3000:])
            assert time.monotonic() < deadline, "JupyterLab did not start within 120 s"
            files = list((tmp_path / "JUPYTER_RUNTIME_DIR").glob("jpserver-*.json"))
            if files:
                try:
                    info = json.loads(files[0].read_text())
                except json.JSONDecodeError:  # being written
                    pass
            time.sleep(0.5)
        assert info["port"] == port and info["hostname"] in ("127.0.0.1", "localhost"), info
        token = info["token"]
        assert len(token) >= 32, "the server runs without a (random) token"
        deadline = time.monotonic() + 60
        while _status(port, token) != 200:
            assert time.monotonic() < deadline, "the server never answered with the token"
            time.sleep(0.5)
        assert _status(port, None) == 403
        assert _status(port, "0" * len(token)) == 403
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()


@pytest.mark.parametrize("target, server", [("lab", "jupyter lab"), ("notebook", "jupyter notebook")])
def test_recipe_trusts_the_tutorial_chapters_only_then_opens_chapter0(target, server):
    """Both recipes sign exactly the chapters git tracks (a notebook of the user's, even one named
    like a chapter, keeps its own trust), install the settings defaults, then start on chapter 0."""
    lines = make_recipe(target, ROOT, VENV, 8888)
    trust = [shlex.split(x) for x in lines if " trust " in x]
    assert len(trust) == 1 and trust[0][:2] == [f"{VENV}/bin/jupyter", "trust"], lines
    tracked = subprocess.run(["git", "ls-files", "notebooks/chapter*.ipynb"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout.split()
    assert sorted(trust[0][2:]) == sorted(tracked) and len(tracked) >= 8, (trust, tracked)
    assert lines.index(next(x for x in lines if " trust " in x)) < len(lines) - 1
    serve = shlex.split(lines[-1])
    assert " ".join(serve[:2]) == f"{VENV}/bin/{server}", lines
    assert any(a.endswith("default_url=" + ("/lab/tree" if target == "lab" else "/notebooks")
                          + "/chapter0.ipynb") for a in serve), serve
    # the settings defaults reach the venv whenever binder/overrides.json is newer
    overrides = json.loads((ROOT / "binder" / "overrides.json").read_text())
    assert overrides["@jupyterlab/apputils-extension:notification"]["fetchNews"] == "false"


@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_recipe_leaves_an_untracked_chapter_lookalike_alone(tmp_path):
    """A user's own `notebooks/chapter1-Copy1.ipynb` (JupyterLab's name for a duplicate) is not signed."""
    shutil.copy(ROOT / "Makefile", tmp_path / "Makefile")
    shutil.copytree(ROOT / "binder", tmp_path / "binder")
    (tmp_path / "notebooks").mkdir()
    for name in ("chapter0.ipynb", "chapter1.ipynb", "chapter1-Copy1.ipynb"):
        (tmp_path / "notebooks" / name).write_text("{}")
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run(["git", "add", "Makefile", "notebooks/chapter0.ipynb", "notebooks/chapter1.ipynb"],
                   cwd=tmp_path, check=True)
    trust = next(x for x in make_recipe("lab", tmp_path, VENV, 8888) if " trust " in x)
    assert shlex.split(trust)[2:] == ["notebooks/chapter0.ipynb", "notebooks/chapter1.ipynb"], trust
