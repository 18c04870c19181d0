"""Shared fixtures: the command-line binary, run with the same deck arguments."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]


def _cli_path() -> Path:
    env = os.environ.get("WHEELRAIL_CLI")
    if env:
        return Path(env)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    exe = target / "debug" / "wheelrail"
    if not exe.exists():
        subprocess.run(
            ["cargo", "build", "-q", "-p", "wheelrail-cli", "--bin", "wheelrail"],
            cwd=ROOT,
            check=True,
        )
    return exe


@pytest.fixture(scope="session")
def cli() -> Path:
    """Path of the real `wheelrail` binary (target/debug/wheelrail, built if missing)."""
    exe = _cli_path()
    assert exe.exists(), exe
    return exe


def deck_args(deck: Any = None, preset: str | None = None, set: dict | None = None) -> list[str]:
    """The command-line deck arguments equivalent to deck=/preset=/set=."""
    args: list[str] = []
    if preset is not None:
        args += ["--preset", preset]
    if deck is not None:
        args += ["--deck", str(deck)]
    for k, v in (set or {}).items():
        text = str(v).lower() if isinstance(v, bool) else str(v)
        args += ["--set", f"{k}={text}"]
    return args


def run_cli(exe: Path, args: Sequence[str], cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(exe), *args], capture_output=True, text=True, cwd=cwd)


def cli_json(exe: Path, args: Sequence[str]) -> Any:
    p = run_cli(exe, args)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def _shape(v: Any) -> tuple | None:
    """Shape of a rectangular all-number nested list, else None."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return ()
    if isinstance(v, list):
        shapes = [_shape(x) for x in v]
        inner: set[tuple] = set()
        for sh in shapes:
            if sh is None:
                return None
            inner.add(sh)
        if len(inner) > 1:
            return None
        return (len(v),) + (inner.pop() if inner else ())
    return None


def _leaves(v: Any) -> list:
    return [y for x in v for y in _leaves(x)] if isinstance(v, list) else [v]


def convert(v: Any) -> Any:
    """The documented rule, implemented independently of the package: lists of [re, im]
    pairs -> complex128, lists of numbers -> float64 (int64 if all ints), objects ->
    dicts, other lists (strings, objects, empty) -> lists."""
    if isinstance(v, dict):
        return {k: convert(x) for k, x in v.items()}
    if isinstance(v, list):
        shape = _shape(v)
        if v and shape is not None:
            if len(shape) >= 2 and shape[-1] == 2:
                a = np.array(v, dtype=np.float64)
                z = np.empty(shape[:-1], dtype=np.complex128)
                z.real = a[..., 0]
                z.imag = a[..., 1]
                return z
            if all(isinstance(x, int) for x in _leaves(v)):
                return np.array(v, dtype=np.int64)
            return np.array(v, dtype=np.float64)
        return [convert(x) for x in v]
    return v


def assert_same(a: Any, b: Any, path: str = "") -> None:
    """Exact equality: same keys, same types, same dtypes and shapes, same bits."""
    if isinstance(b, dict):
        assert isinstance(a, dict), f"{path}: {type(a)} is not a dict"
        assert list(a.keys()) == list(b.keys()), f"{path}: keys {list(a)} != {list(b)}"
        for k in b:
            assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(b, np.ndarray):
        assert isinstance(a, np.ndarray), f"{path}: {type(a)} is not an array"
        assert a.dtype == b.dtype, f"{path}: dtype {a.dtype} != {b.dtype}"
        assert a.shape == b.shape, f"{path}: shape {a.shape} != {b.shape}"
        assert np.array_equal(a, b), f"{path}: values differ"
        if a.dtype.kind in "fc":
            assert a.tobytes() == b.tobytes(), f"{path}: bits differ"
    elif isinstance(b, list):
        assert isinstance(a, list), f"{path}: {type(a)} is not a list"
        assert len(a) == len(b), f"{path}: length {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    else:
        assert type(a) is type(b), f"{path}: {type(a)} != {type(b)}"
        assert a == b, f"{path}: {a!r} != {b!r}"
