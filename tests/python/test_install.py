# `cmake --install` puts the package where Debian's python3 looks, and it imports from there.
import os
import pathlib
import subprocess
import sys


def test_install_location_and_import(tmp_path):
    build, rel = os.environ["GIRDLE_BUILD_DIR"], os.environ["GIRDLE_PYTHON_INSTALL_DIR"]
    prefix = os.environ["GIRDLE_INSTALL_PREFIX"]
    site = subprocess.run(["/usr/bin/python3", "-c", "import sys; print('\\n'.join(sys.path))"],
                          capture_output=True, text=True, check=True, env={}).stdout.split()
    if prefix in ("/usr", "/usr/local"):
        assert str(pathlib.Path(prefix) / rel) in site, (prefix, rel, site)
    subprocess.run([os.environ["GIRDLE_CMAKE"], "--install", build, "--prefix", str(tmp_path), "--component", "python"], check=True,
                   capture_output=True)
    package = tmp_path / rel / "girdle"
    assert (package / "__init__.py").is_file() and list(package.glob("_core*.so"))
    run = subprocess.run([sys.executable, "-c", "import girdle; print(girdle.__file__); print(girdle.builtin_models())"],
                         capture_output=True, text=True, env={"PYTHONPATH": str(tmp_path / rel)})
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith(str(package)) and "quental2012" in run.stdout
