"""The shipped data: checksums, data_path from a checkout and from an installed wheel."""

import hashlib
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import igltut
from igltut import data

ROOT = Path(__file__).resolve().parent.parent

# from ../shared/data/SOURCES.md
SHA256 = {
    "2triangles.off": "6b73483dd4cf602332373adcc73338706815bfab25855a4b3d50001b51e5850c",
    "beetle.off": "aaddee826c2ebec84ab5da51e3fbec47def4909db18cdfd7000d7b5d9c635cf1",
    "bump-domain.obj": "7d54236fbd604c758951cb8a0665f9bad7acf2c4fc0289655cd5c4a848afbfd4",
    "bumpy.off": "03d8c8ab6f80616b3615d7432f6d390c4ade3e9aacc4cc65d5cb2594b3809101",
    "bunny_small.off": "dda85ca6dc03ed83a0b754611d5c0b1a3c8ba5234e690479ac4a04063e6a7d4d",
    "camelhead.off": "bdafbd6330d698483b7b12945bbeee689a1bf998882e7baa61e00de963afd301",
    "cheburashka-scalar.dmat": "f853fb74c66ff8a811f89b8c065347b273ed6d08061e82619cfdf5e1734be569",
    "cheburashka.off": "f9b087181fbc0c407ab1ae0df4441cc83f31717ab98a0c99e436d35cef8151b1",
    "cow.off": "8834713b505f9bf78c7f7c8b719d51d885d7d059952698da006813d292d84e95",
    "decimated-knight-selection.dmat": "ae6781c52719a835b51305be4f165846014934aa2bb32a7ed16f7de417970409",
    "decimated-knight.off": "40aa1c53a81d6ad3b0f42023b1d78144488ff0a42afe3821e034d890ad9cffe2",
    "decimated-max-selection.dmat": "a3ec6fa98e1804f7d490549247975497ff2f64dd748a18055804b82a2e5adc7a",
    "decimated-max.obj": "e7489f9987a384f582c632ba19d8e6185e749909ef197215eb0c768597678532",
    "elephant-anim.dmat": "687bed9d8fe8c168dc8e3517ffcf25cfbee4fd564146bd5f5e716419bc66f676",
    "elephant-weights.dmat": "0ce708c9ccf171f25b4714caea0aff4e86254ce5c6247a74e43daeaa3b2fe4e7",
    "elephant.obj": "f1038147fa61efd8b3213d119c682279ffea3cf06cc1713ae2a8ff81e68ba671",
    "elephant.tgf": "3196da8be2f597e616701d069c994fffecb393a9fb123cf16d21c51c07933994",
    "fandisk.off": "05bd799a78e7feece372b5b19787b7bc56c5f5e46888f998db23eaf30be2e443",
    "fertility.off": "145fdfb007c8d5d09ba60943f14f4ddc9edd4327c7956fe379c624adeb59dc5b",
    "horse_quad.obj": "f266409b006dd339125dab91c3ca6aefe7289a03c7cf5848b985fcb19ae3de93",
    "inspired_mesh_quads_Conjugate.off": "1ef89805916a18b27d6e2df17fa5dded82927c74821071863cd118442b41b285",
    "bunny.mesh": "3add2c28af88bb94ab759fb703514266903241477ca434123c4f23a16eea6d32",
    "hand.mesh": "7178db13e578ce00983eef71674879463e5c9dc532d39dfabf84fbd809b983ea",
    "octopus-low.mesh": "90da27283d1cb765cf383ff4c286b3bd8ad4c28c04af6087e499485beba4ff37",
    "arm-weights.dmat": "0980e8079f0910e4ddb80c594e9697d1410c96b8d18d5812b8928e56680b0ab1",  # issue 21 (403, 404, 407)
    "arm.obj": "b7493c060434374a443501b2b5acb71288cbcaf6a3c42a52fcfc09f4dc5ef57c",  # issue 21 (403, 404, 407)
    "arm.tgf": "6c00fba7858a35c688bd30b1ed39bc74cc6680ad2d5ac29657b5af934ad192bb",  # issue 21 (403, 404, 407)
    "hand-pose.dmat": "a4c2e77a8235c5706881acd212303ddaa46397c2b4bf4483d7b50d516213c0b9",  # issue 21 (403, 404, 407)
    "hand.tgf": "188aaf6a8a3b371b35f1b0517321ad67fac9462a30065480ef135d32c69e5315",  # issue 21 (403, 404, 407)
}


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@pytest.mark.parametrize("name", sorted(SHA256))
def test_shipped_file_is_unchanged(name):
    path = igltut.data_path(name)
    assert path.is_file()
    assert sha256(path) == SHA256[name]


def test_available_lists_exactly_the_shipped_files():
    assert data.available() == sorted(SHA256)


def test_checkout_data_folder_is_used_in_a_checkout():
    assert igltut.data_path("cow.off") == ROOT / "data" / "cow.off"


def test_unknown_name_lists_the_available_ones():
    with pytest.raises(LookupError) as e:
        igltut.data_path("bunny.off")
    assert isinstance(e.value, FileNotFoundError)
    assert isinstance(e.value, data.DataNotFoundError)
    for name in SHA256:
        assert name in str(e.value)


@pytest.mark.parametrize("name", ["../pyproject.toml", "README.md", "", "cow"])
def test_only_shipped_files_are_found(name):
    with pytest.raises(data.DataNotFoundError):
        igltut.data_path(name)


def test_name_must_be_a_string():
    with pytest.raises(TypeError, match="name"):
        igltut.data_path(Path("cow.off"))


def test_data_readme_credits_the_sources():
    text = (ROOT / "data" / "README.md").read_text()
    for name in SHA256:
        assert name in text
    assert "Stanford" in text and "libigl" in text


def test_pyproject_puts_data_into_the_wheel():
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert config["tool"]["hatch"]["build"]["targets"]["wheel"]["force-include"]["data"] == "igltut/data"


CHECK_INSTALLED = """
import hashlib, json, sys
import igltut
p = igltut.data_path("bunny_small.off")
print(json.dumps({"module": igltut.__file__, "path": str(p),
                  "sha": hashlib.sha256(p.read_bytes()).hexdigest()}))
"""


def run_installed(site, tmp_path):
    """Import igltut from ``site`` only (not from the checkout) and locate a data file."""
    env = dict(os.environ, PYTHONPATH=str(site))
    p = subprocess.run([sys.executable, "-I", "-c", f"import sys; sys.path.insert(0, {str(site)!r})\n" + CHECK_INSTALLED],
                       capture_output=True, text=True, cwd=tmp_path, env=env, timeout=60)
    assert p.returncode == 0, p.stderr
    import json

    return json.loads(p.stdout.strip().splitlines()[-1])


def test_data_path_in_an_installed_layout(tmp_path):
    """The wheel's layout, built by hand: igltut/ with data/ inside and no checkout around it."""
    site = tmp_path / "site"
    shutil.copytree(ROOT / "igltut", site / "igltut", ignore=shutil.ignore_patterns("__pycache__", "data"))
    shutil.copytree(ROOT / "data", site / "igltut" / "data")
    out = run_installed(site, tmp_path)
    assert Path(out["module"]).is_relative_to(site)
    assert Path(out["path"]) == site / "igltut" / "data" / "bunny_small.off"
    assert out["sha"] == SHA256["bunny_small.off"]


@pytest.mark.slow
def test_data_path_from_a_real_wheel(tmp_path):
    """Build the wheel with pip (hatchling), unpack it, and find the data inside the package."""
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)],
                           capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stderr[-3000:]
    (wheel,) = tmp_path.glob("igltut-*.whl")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        z.extractall(site)
    for name in SHA256:
        assert f"igltut/data/{name}" in names
    out = run_installed(site, tmp_path)
    assert Path(out["path"]) == site / "igltut" / "data" / "bunny_small.off"
    assert out["sha"] == SHA256["bunny_small.off"]
