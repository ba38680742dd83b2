"""Installs the `srp` package (pure Python: ctypes + numpy; libsrp.so is found at run time).

    python3 -m venv --system-site-packages venv && venv/bin/pip install ./bindings/python

There is deliberately no pyproject.toml: without one pip builds with the setuptools already
installed (Debian python3-setuptools) instead of fetching it into an isolated environment, so the
install works offline.
"""
from setuptools import setup

setup(
    name="srp",
    version="0.1.0",
    description="Python binding of libsrp (Semantic Robot Programming), ctypes over include/srp/srp.h",
    license="BSD-3-Clause",
    packages=["srp"],
    python_requires=">=3.8",
    install_requires=["numpy"],
)
