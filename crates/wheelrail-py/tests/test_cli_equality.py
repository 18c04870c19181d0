"""Every function equals the command line's JSON for the same deck, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import wheelrail
from conftest import assert_same, cli_json, convert, deck_args

DECK_TOML = """\
[contact]
conformity = 40
friction = 0.35

[support]
pad = "hard"
"""


@pytest.fixture(scope="module")
def deck_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("deck") / "deck.toml"
    p.write_text(DECK_TOML)
    return p


CASES = [
    dict(),
    dict(preset="paper-1997"),
    dict(set={"contact.conformity": 21, "contact.load_term": "size-only"}),
    "file",
]


def _kw(case, deck_file):
    if case == "file":
        return dict(deck=deck_file, set={"contact.speed_m_s": 25.0}, preset="paper-1997")
    return case


@pytest.mark.parametrize("case", CASES, ids=["reference", "preset", "set", "file+preset+set"])
def test_contact_and_deck(cli, case, deck_file):
    kw = _kw(case, deck_file)
    args = deck_args(**kw)
    assert_same(wheelrail.contact(**kw), convert(cli_json(cli, args + ["contact", "--json"])))
    assert_same(wheelrail.deck(**kw), convert(cli_json(cli, args + ["deck", "--json"])))


@pytest.mark.parametrize("case", CASES, ids=["reference", "preset", "set", "file+preset+set"])
def test_receptance(cli, case, deck_file):
    kw = _kw(case, deck_file)
    args = deck_args(**kw)
    assert_same(
        wheelrail.receptance("20:2500:40", **kw),
        convert(cli_json(cli, args + ["receptance", "--freq", "20:2500:40", "--json"])),
    )


def test_receptance_deck_grid_linear(cli):
    assert_same(
        wheelrail.receptance(freq_linear=True, set={"frequency.points": 30}),
        convert(cli_json(cli, ["--set", "frequency.points=30", "receptance", "--freq-linear", "--json"])),
    )


@pytest.mark.parametrize("model", wheelrail.MODELS)
def test_creep(cli, model, deck_file):
    kw = dict(deck=deck_file)
    assert_same(
        wheelrail.creep(model, 750.0, **kw),
        convert(cli_json(cli, deck_args(**kw) + ["creep", "--model", model, "--freq-hz", "750", "--json"])),
    )


@pytest.mark.parametrize("model", wheelrail.MODELS)
@pytest.mark.parametrize("case", CASES[:2] + CASES[3:], ids=["reference", "preset", "file+preset+set"])
def test_response(cli, model, case, deck_file):
    kw = _kw(case, deck_file)
    py = wheelrail.response(model, "20:2500:60", **kw)
    ref = convert(cli_json(cli, deck_args(**kw) + ["response", "--model", model, "--freq", "20:2500:60", "--json"]))
    assert_same(py, ref)


def test_response_given_frequencies(cli):
    """Frequencies given as an array equal the command line's grid with the same values."""
    ref = convert(cli_json(cli, ["response", "--freq", "20:2500:400", "--json"]))
    py = wheelrail.response("high-spin", freq_hz=np.array(ref["frequency_hz"]))
    assert_same(py, ref)


def test_wear_modes(cli, deck_file):
    kw = dict(deck=deck_file, set={"contact.friction": 0.4})
    assert_same(
        wheelrail.wear_modes("50:2000:30", **kw),
        convert(cli_json(cli, deck_args(**kw) + ["wear-modes", "--freq", "50:2000:30", "--json"])),
    )


def test_stability(cli):
    assert_same(wheelrail.stability(), convert(cli_json(cli, ["stability", "--json"])))
    assert_same(
        wheelrail.stability("two-point", max_freq_hz=5000.0, set={"contact.conformity": 30}),
        convert(cli_json(cli, ["--set", "contact.conformity=30", "stability", "--model", "two-point",
                               "--max-freq-hz", "5000", "--json"])),
    )


def test_stability_sweep(cli):
    assert_same(
        wheelrail.stability("high-spin", sweep=True),
        convert(cli_json(cli, ["stability", "--model", "high-spin", "--sweep", "--json"])),
    )
