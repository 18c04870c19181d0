"""The Fig. 2 example runs and writes a PNG."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "fig2.py"


def test_fig2_example(tmp_path):
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        pytest.skip("matplotlib is not installed")
    out = tmp_path / "fig2.png"
    p = subprocess.run([sys.executable, str(EXAMPLE), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 20_000
    print(p.stdout.strip())
    assert "geomspace(20, 2500, 400)" in p.stdout
