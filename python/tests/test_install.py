"""`cmake --install build --component python` installs a package that works on its own: here
into a staging root (DESTDIR), imported from there with the build tree out of sight."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import BASELINE, SOURCE

BUILD = os.environ.get("SLASIM_BUILD_DIR")
SITE = os.environ.get("SLASIM_PYTHON_INSTALL_DIR")


@pytest.mark.skipif(not BUILD or not SITE, reason="run by ctest, which names the build tree")
def test_the_installed_package_imports_analyses_and_optimizes(tmp_path):
    env = dict(os.environ, DESTDIR=str(tmp_path))
    subprocess.run(["cmake", "--install", BUILD, "--component", "python"], check=True, env=env, capture_output=True)
    site = pathlib.Path(str(tmp_path) + SITE)
    installed = sorted(p.name for p in (site / "slasim").iterdir())
    assert "__init__.py" in installed and "__init__.pyi" in installed and "py.typed" in installed
    assert any(n.startswith("_slasim.cpython-") for n in installed) and "libslasim_ceres.so" in installed
    script = f"""
import slasim, sys
assert slasim.__file__.startswith({str(site)!r}), slasim.__file__
r = slasim.analyze({str(BASELINE)!r})
o = slasim.optimize({str(BASELINE)!r}, {str(SOURCE / 'targets' / 'fsae_improved.json')!r})
ceres = [l.split()[-1] for l in open('/proc/self/maps') if 'libslasim_ceres' in l]
print(round(r['summary']['camber_gain'], 4), o['all_met'], o['stages'][-1]['termination'], ceres[0])
"""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", script], check=True, env=env, capture_output=True, text=True, cwd=tmp_path).stdout
    gain, met, termination, ceres = out.split()
    assert (gain, met) == ("-1.221", "True")
    assert termination != "UNAVAILABLE"
    assert ceres == str(site / "slasim" / "libslasim_ceres.so")  # beside the extension, not the build tree's
