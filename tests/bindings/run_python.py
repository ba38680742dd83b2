#!/usr/bin/env python3
"""ctest driver for the Python binding (standard library only).

  run_python.py pytest LIBSRP SOURCE_DIR WORK   the pytest suite of bindings/python against LIBSRP
  run_python.py wheel  LIBSRP SOURCE_DIR WORK   build the libsrp wheel (offline, LIBSRP inside), install
                                                it into a fresh venv, run the pytest suite there
Exit 77 (ctest: skipped) when numpy, pytest, venv, pip, setuptools or wheel is not available to this
interpreter.
"""
import os
import shutil
import subprocess
import sys

SKIP = 77


def need(*modules):
    import importlib.util
    for m in modules:
        if importlib.util.find_spec(m) is None:
            print("skipped: %s lacks the module %s (Debian: python3-%s)" % (sys.executable, m, m))
            sys.exit(SKIP)


def run_pytest(lib, src, work):
    need("numpy", "pytest")
    import pytest
    pkg = os.path.join(src, "bindings", "python")
    os.environ.update(SRP_LIBRARY=lib, PYTHONDONTWRITEBYTECODE="1",
                      PYTHONPATH=os.pathsep.join(filter(None, [pkg, os.environ.get("PYTHONPATH")])))
    sys.path.insert(0, pkg)
    sys.dont_write_bytecode = True
    return pytest.main(["-q", "-p", "no:cacheprovider", "--basetemp", work,
                        os.path.join(src, "bindings", "python", "tests")])


def run_wheel(lib, src, work):
    """Builds the libsrp wheel (libsrp.so inside) from a copy of bindings/python, installs it into a
    fresh venv with nothing else of the checkout, and runs the pytest suite with that venv's python."""
    need("numpy", "pytest", "venv", "pip", "setuptools", "wheel")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # A copy, so that setuptools' build/ and egg-info/ never land in the source tree.
    pkg = os.path.join(work, "src")
    shutil.copytree(os.path.join(src, "bindings", "python"), pkg,
                    ignore=shutil.ignore_patterns("__pycache__", "tests", "build", "dist", "*.egg-info", "libsrp.so*"))
    env = {k: v for k, v in os.environ.items()
           if k not in ("SRP_LIBRARY", "SRP_DATA_DIR", "SRP_SOURCE_DIR", "LD_LIBRARY_PATH", "PYTHONPATH")}
    env.update(PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INDEX="1", PYTHONDONTWRITEBYTECODE="1")
    dist = os.path.join(work, "dist")
    subprocess.check_call([sys.executable, "-m", "pip", "wheel", "--no-build-isolation", "--no-deps", "-q",
                           "-w", dist, pkg], env=dict(env, SRP_WHEEL_LIBRARY=lib), cwd=work)
    wheels = [w for w in os.listdir(dist) if w.startswith("libsrp-") and w.endswith(".whl")]
    if len(wheels) != 1 or "-none-any" in wheels[0]:
        print("expected one platform wheel libsrp-*.whl, got %s" % wheels)
        return 1
    print("built", wheels[0])
    # numpy, pytest and pip itself from the system (Debian's python3-numpy, python3-pytest, python3-pip):
    # no registry needed.
    venv = os.path.join(work, "venv")
    subprocess.check_call([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", venv])
    py = os.path.join(venv, "bin", "python")
    subprocess.check_call([py, "-m", "pip", "install", "-q", "--no-deps", os.path.join(dist, wheels[0])], env=env, cwd=work)
    code = ("import os, srp, sys; print('srp', srp.version_string(), 'from', srp.library_path()); "
            "here = os.path.dirname(srp.__file__); "
            "sys.exit(0 if 'site-packages' in here and srp.library_path().startswith(here) "
            "and os.path.exists(os.path.join(here, 'py.typed')) else 1)")
    rc = subprocess.call([py, "-c", code], env=env, cwd=work)
    if rc:
        return rc
    # The checkout's tests against the installed wheel (cwd: the work folder, so nothing of the
    # checkout's bindings/python is importable; data: the repository's data/, found by conftest.py).
    return subprocess.call([py, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--basetemp",
                            os.path.join(work, "tmp"), os.path.join(src, "bindings", "python", "tests")],
                           env=env, cwd=work)


def main():
    mode, lib, src, work = sys.argv[1:5]
    return {"pytest": run_pytest, "wheel": run_wheel}[mode](lib, src, work)


if __name__ == "__main__":
    sys.exit(main())
