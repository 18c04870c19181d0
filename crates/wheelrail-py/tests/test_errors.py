"""Bad input raises wheelrail.DeckError with the command line's message."""

from __future__ import annotations

import numpy as np
import pytest

import wheelrail
from conftest import deck_args, run_cli


def cli_error(cli, args, cwd=None):
    p = run_cli(cli, args, cwd=cwd)
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert p.stderr.startswith("error: ")
    return p.stderr[len("error: "):].rstrip("\n")


@pytest.mark.parametrize(
    "kw",
    [
        dict(set={"contact.conformity": -3}),
        dict(set={"contact.conformity": "abc"}),
        dict(set={"contact.conformty": 21}),
        dict(set={"frequency.points": 2.5}),
        dict(set={"support.pad": "medium"}),
        dict(set={"contact.friction": True}),
        dict(set={"two_point.offset_b_m": -0.02}),
        dict(preset="paper-1998"),
    ],
    ids=["range", "type", "unknown-key", "int", "choice", "bool", "relation", "preset"],
)
def test_deck_error_matches_cli(cli, kw):
    expected = cli_error(cli, deck_args(**kw) + ["contact"])
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.contact(**kw)
    assert str(e.value) == expected
    assert isinstance(e.value, ValueError)


def test_file_error_matches_cli(cli, tmp_path):
    (tmp_path / "bad.toml").write_text("[contact]\nconformity = 51\nload_n = -5\n")
    expected = cli_error(cli, ["--deck", "bad.toml", "contact"], cwd=tmp_path)
    import os

    old = os.getcwd()
    os.chdir(tmp_path)
    try:
        with pytest.raises(wheelrail.DeckError) as e:
            wheelrail.contact(deck="bad.toml")
    finally:
        os.chdir(old)
    assert str(e.value) == expected
    assert "bad.toml:3:10" in expected
    # invalid TOML, unknown table, missing file
    for text, name in [("[contact\n", "t1.toml"), ("[contct]\nx = 1\n", "t2.toml")]:
        p = tmp_path / name
        p.write_text(text)
        with pytest.raises(wheelrail.DeckError) as e:
            wheelrail.contact(deck=p)
        assert str(e.value) == cli_error(cli, ["--deck", str(p), "contact"])
    missing = str(tmp_path / "missing.toml")
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.contact(deck=missing)
    assert str(e.value) == cli_error(cli, ["--deck", missing, "contact"])


def test_dict_deck_error_points_at_the_value():
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.contact(deck={"contact": {"conformity": -3}})
    msg = str(e.value)
    assert msg.startswith("`contact.conformity` = -3 is out of range")
    assert "<deck dict>:2:14" in msg
    with pytest.raises(wheelrail.DeckError, match="unknown table `contct`"):
        wheelrail.contact(deck={"contct": {"x": 1}})
    with pytest.raises(wheelrail.DeckError, match="must be a number, a bool, a str or a dict"):
        wheelrail.contact(deck={"contact": {"conformity": None}})


def test_argument_errors_match_cli(cli):
    for spec in ["20:2500", "a:2500:5", "20:10:5", "20:2500:1"]:
        with pytest.raises(wheelrail.DeckError) as e:
            wheelrail.receptance(spec)
        assert str(e.value) == cli_error(cli, ["receptance", "--freq", spec])
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.creep("high-spin", -1.0)
    assert str(e.value) == cli_error(cli, ["creep", "--freq-hz=-1"])
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.stability(max_freq_hz=5.0)
    assert str(e.value) == cli_error(cli, ["stability", "--max-freq-hz", "5"])
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.sweep({"contact.conformity": "20:100"})
    assert str(e.value) == cli_error(cli, ["sweep", "--vary", "contact.conformity=20:100", "--out", "/nonexistent/x"])
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.sweep({"frequency.points": "1,2"})
    assert str(e.value) == cli_error(cli, ["sweep", "--vary", "frequency.points=1,2", "--out", "/nonexistent/x"])


def test_python_only_argument_errors():
    with pytest.raises(wheelrail.DeckError, match="unknown model `mid-spin`"):
        wheelrail.response("mid-spin")
    with pytest.raises(wheelrail.DeckError, match=r"freq_hz\[1\] = -5"):
        wheelrail.response(freq_hz=[10.0, -5.0])
    with pytest.raises(wheelrail.DeckError, match="freq_hz is empty"):
        wheelrail.receptance(np.array([]))
    with pytest.raises(wheelrail.DeckError, match="one-dimensional"):
        wheelrail.receptance(np.ones((2, 2)))
    with pytest.raises(wheelrail.DeckError, match="freq_linear"):
        wheelrail.receptance([100.0], freq_linear=True)
    with pytest.raises(wheelrail.DeckError, match="set= value"):
        wheelrail.contact(set={"contact.conformity": [1, 2]})
    with pytest.raises(wheelrail.DeckError, match="deck= must be"):
        wheelrail.contact(deck=3)
    with pytest.raises(wheelrail.DeckError, match="unknown quantity `w`"):
        wheelrail.sweep_cases({"contact.conformity": "20:30:2"}, quantity="w")
    # a sweep's list must be strictly increasing (issue 11 §3), as the command line's
    with pytest.raises(wheelrail.DeckError, match="strictly increasing") as e:
        wheelrail.sweep_cases({"contact.conformity": "20:30:2"}, freq_hz=[200.0, 100.0])
    assert "100 Hz is not above frequency 1 = 200 Hz" in str(e.value)
    with pytest.raises(wheelrail.DeckError, match="strictly increasing"):
        wheelrail.sweep_cases({"contact.conformity": "20:30:2"}, freq_hz="100,100")
    with pytest.raises(wheelrail.DeckError, match="at least one"):
        wheelrail.sweep({})
    cases = wheelrail.sweep_cases({"contact.conformity": "20:30:2"}, freq_hz="100:200:2")
    with pytest.raises(IndexError):
        wheelrail.solve_case(cases, 2)


def test_case_deck_error_names_the_case():
    # relations between keys are checked per case, as on the command line
    cases = wheelrail.sweep_cases({"two_point.offset_b_m": [0.01, -0.05]}, freq_hz="100:200:2")
    wheelrail.solve_case(cases, 0)
    with pytest.raises(wheelrail.DeckError, match=r"^case 1 \(two_point.offset_b_m=-0.05\)"):
        wheelrail.solve_case(cases, 1)
