# SPDX-License-Identifier: MIT
"""`cmake --install` into a scratch prefix, then the module imported from there by /usr/bin/python3 -I (no
PYTHONPATH, no user site) with only that prefix's package directory on sys.path; and the configured prefix's
package directory is one the interpreter reads by itself."""
import os
import pathlib
import subprocess

SCRIPT = """
import sys
sys.path.insert(0, {site!r})
import gouge
assert gouge.__file__.startswith({site!r}), gouge.__file__
s = gouge.slider.solve(gouge.slider.SpringBlock(gouge.friction.Power(0.3, 0.2, 0.3), gouge.friction.LengthFree(1.0)))
assert s["status"] == "stopped" and len(s.t) == 2001
print(s)
"""


def test_installed_module_imports_in_isolated_mode(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ["GOUGE_CMAKE"], "--install", os.environ["GOUGE_BUILD_DIR"], "--prefix", prefix,
                    "--component", "python"], check=True, capture_output=True)
    install_dir = pathlib.Path(os.environ["GOUGE_PYTHON_INSTALL_DIR"])
    site = install_dir if install_dir.is_absolute() else prefix / install_dir
    assert (site / "gouge" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    p = subprocess.run([os.environ.get("GOUGE_PYTHON", "/usr/bin/python3"), "-I", "-c", SCRIPT.format(site=str(site))],
                       capture_output=True, text=True, env=env, cwd=tmp_path, check=False)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("Solution(status='stopped'")


def test_the_configured_install_directory_is_on_the_interpreters_path():
    install_dir = pathlib.Path(os.environ["GOUGE_PYTHON_INSTALL_DIR"])
    site = install_dir if install_dir.is_absolute() else pathlib.Path(os.environ["GOUGE_INSTALL_PREFIX"]) / install_dir
    p = subprocess.run([os.environ.get("GOUGE_PYTHON", "/usr/bin/python3"), "-I", "-c", "import sys; print(sys.path)"],
                       capture_output=True, text=True, check=True)
    assert repr(str(site)) in p.stdout, (site, p.stdout)
