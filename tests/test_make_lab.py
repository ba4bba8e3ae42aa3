"""`make lab` starts JupyterLab, also as root, on localhost behind a token.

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

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv"


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def lab_command(port):
    """The shell command `make lab` runs, as the Makefile writes it (LAB_PORT, --no-browser added)."""
    out = subprocess.run(
        ["make", "--no-print-directory", "-n", "-o", str(VENV / ".igltut-installed"), "lab",
         f"VENV={VENV}", f"LAB_PORT={port}", "LAB_ARGS=--no-browser"],
        cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip().splitlines()
    assert len(out) == 1, f"make lab runs more than one command: {out}"
    return out[0]


def _status(port, token):
    url = f"http://127.0.0.1:{port}/api/status" + (f"?token={token}" if token is not None else "")
    try:
        with urllib.request.urlopen(url, timeout=5) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code


def test_lab_command_is_localhost_and_root_safe():
    cmd = shlex.split(lab_command(8888))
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
