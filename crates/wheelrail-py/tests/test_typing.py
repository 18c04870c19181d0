"""The type stubs match the native module, and the package type-checks (mypy)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1]


def _mypy():
    if os.environ.get("WHEELRAIL_TEST_STRICT"):
        import mypy  # noqa: F401
    else:
        pytest.importorskip("mypy")


def test_stubs_match_the_native_module():
    _mypy()
    p = subprocess.run([sys.executable, "-m", "mypy.stubtest", "wheelrail._wheelrail"],
                       capture_output=True, text=True, cwd=PKG)
    assert p.returncode == 0, p.stdout + p.stderr


def test_package_and_example_type_check():
    _mypy()
    p = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "python/wheelrail", "examples/fig2.py"],
                       capture_output=True, text=True, cwd=PKG)
    assert p.returncode == 0, p.stdout + p.stderr
