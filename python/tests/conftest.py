"""Shared fixtures.  The package is imported from python/ (the directory
above this one) unless an installed one comes first on sys.path."""

import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import adem  # noqa: E402


@pytest.fixture
def test_pair():
    """A high-entropy pair (2.385, not 1): unequal spheres of two materials,
    as in tests/test_jkr.c."""
    def make(w=0.030):
        b = adem.Material(E=2.385e8, nu=0.21, rho=1870)
        return adem.pair(1.385e-6, 0.917e-6, adem.Material(), b, w)
    return make


def pytest_sessionstart(session):
    """Stops the session at once if a ctypes struct's size differs from the
    C one (test_layout.py then says which field): every other test would
    call the library with the wrong struct, and may hang rather than fail."""
    import subprocess
    from adem import _lib
    path = os.environ.get("ADEM_LAYOUT_PROBE")
    if not path:
        return
    out = subprocess.run([path], check=True, capture_output=True, text=True).stdout
    wrong = []
    for line in out.splitlines():
        kind, name, value = line.split()
        if kind == "size" and name in _lib.STRUCTS:
            import ctypes
            if ctypes.sizeof(_lib.STRUCTS[name]) != int(value):
                wrong.append("%s is %d bytes in adem/_lib.py, %s in C"
                             % (name, ctypes.sizeof(_lib.STRUCTS[name]), value))
    if wrong:
        pytest.exit("the ctypes declarations do not match include/adem/*.h: "
                    + "; ".join(wrong) + " (python/tests/test_layout.py "
                    "names the fields)", returncode=1)
