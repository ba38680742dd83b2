"""Bundles libsrp.so into the wheel (the metadata is in pyproject.toml).

SRP_WHEEL_LIBRARY names the libsrp.so to bundle (default: ../../build/lib/libsrp.so, the build of
this checkout); it is copied to srp/libsrp.so.<major>, where srp._lib looks first, and the wheel is
tagged for this platform. With SRP_WHEEL_LIBRARY=none the wheel is pure Python and finds libsrp at
run time (SRP_LIBRARY, the install prefix, the system loader).
"""
import os
import re
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py

try:
    from wheel.bdist_wheel import bdist_wheel
except ImportError:  # no wheel package: sdists and in-place builds still work
    bdist_wheel = None

HERE = os.path.dirname(os.path.abspath(__file__))


def bundled_library():
    path = os.environ.get("SRP_WHEEL_LIBRARY", os.path.join(HERE, "..", "..", "build", "lib", "libsrp.so"))
    if path == "none":
        return None
    if not os.path.exists(path):
        raise SystemExit("libsrp.so not found at %s: build libsrp first (scripts/build.sh) or set "
                         "SRP_WHEEL_LIBRARY to its path (or to 'none' for a wheel without it)" % path)
    return os.path.realpath(path)


def major_version():
    with open(os.path.join(HERE, "srp", "_ffi.py")) as f:
        return int(re.search(r"^SRP_VERSION_MAJOR = (\d+)", f.read(), re.M).group(1))


class BuildPy(build_py):
    """Copies libsrp.so into the built package as libsrp.so.<major> (its SONAME)."""

    def run(self):
        super().run()
        lib = bundled_library()
        if lib:
            target = os.path.join(self.build_lib, "srp", "libsrp.so.%d" % major_version())
            shutil.copyfile(lib, target)
            os.chmod(target, 0o755)


cmdclass = {"build_py": BuildPy}
if bdist_wheel is not None:
    class BdistWheel(bdist_wheel):
        """A platform wheel when libsrp.so is inside (py3-none-<platform>: ctypes, no extension module)."""

        def finalize_options(self):
            super().finalize_options()
            self.root_is_pure = bundled_library() is None

        def get_tag(self):
            python, abi, plat = super().get_tag()
            return ("py3", "none", plat) if not self.root_is_pure else (python, abi, plat)

    cmdclass["bdist_wheel"] = BdistWheel

setup(cmdclass=cmdclass)
