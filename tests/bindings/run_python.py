#!/usr/bin/env python3
"""ctest driver for the Python binding (standard library only).

  run_python.py pytest LIBSRP SOURCE_DIR WORK   the pytest suite of bindings/python against LIBSRP
  run_python.py pip    LIBSRP SOURCE_DIR WORK   pip install bindings/python (offline) into a venv
                                                and import it with libsrp found in the venv prefix
Exit 77 (ctest: skipped) when numpy, pytest, venv or pip is not available to this interpreter.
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
    os.environ.update(SRP_LIBRARY=lib, SRP_SOURCE_DIR=src, PYTHONDONTWRITEBYTECODE="1",
                      PYTHONPATH=os.pathsep.join(filter(None, [pkg, os.environ.get("PYTHONPATH")])))
    sys.path.insert(0, pkg)
    sys.dont_write_bytecode = True
    return pytest.main(["-q", "-p", "no:cacheprovider", "--basetemp", work,
                        os.path.join(src, "bindings", "python", "tests")])


def run_pip(lib, src, work):
    need("numpy", "venv", "pip", "setuptools")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # A copy, so that setuptools' build/ and egg-info/ never land in the source tree.
    pkg = os.path.join(work, "src")
    shutil.copytree(os.path.join(src, "bindings", "python"), pkg,
                    ignore=shutil.ignore_patterns("__pycache__", "tests", "build", "*.egg-info"))
    venv = os.path.join(work, "venv")
    subprocess.check_call([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", venv])
    py = os.path.join(venv, "bin", "python")
    env = {k: v for k, v in os.environ.items() if k not in ("SRP_LIBRARY", "LD_LIBRARY_PATH", "PYTHONPATH")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    subprocess.check_call([py, "-m", "pip", "install", "--no-index", "-q", pkg], env=env, cwd=work)
    # The library "installed" into the venv's prefix, where srp._lib looks after SRP_LIBRARY.
    os.makedirs(os.path.join(venv, "lib"), exist_ok=True)
    shutil.copy(os.path.realpath(lib), os.path.join(venv, "lib", "libsrp.so.0"))
    code = ("import srp, sys; print('srp', srp.version_string(), 'from', srp.library_path()); "
            "sys.exit(0 if srp.library_path().startswith(sys.prefix) and 'site-packages' in srp.__file__ else 1)")
    return subprocess.call([py, "-c", code], env=env, cwd=work)


def main():
    mode, lib, src, work = sys.argv[1:5]
    return {"pytest": run_pytest, "pip": run_pip}[mode](lib, src, work)


if __name__ == "__main__":
    sys.exit(main())
