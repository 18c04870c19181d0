"""The bounds of the keys that had open ranges, and of the frequencies, as the command
line has them (issue 16; docs/model/deck_bounds.md). Before: ``contact.friction=1e-300``
raised a ComputationError from the wear modes ("non-finite number in output"),
``max_freq_hz=1e300`` a ComputationError from the polynomial root finder, and a swept
``contact.location_rad`` with the two-point model the core's message about ``offset_b``."""

from __future__ import annotations

import pytest

import wheelrail
from conftest import deck_args, run_cli


@pytest.mark.parametrize(
    "key,value,allowed",
    [
        ("contact.friction", 1e-300, "≥ 0.001"),
        ("contact.load_n", 1e-300, "≥ 1 N"),
        ("contact.speed_m_s", 1e-300, "≥ 0.001 m/s"),
        ("rail.mass_kg_per_m", 1e300, "≤ 6000 kg/m"),
    ],
)
def test_extreme_values_are_refused_as_the_cli_does(cli, key, value, allowed):
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.wear_modes(set={key: value}, freq_hz="20:2500:3")
    assert key in str(e.value) and allowed in str(e.value)
    p = run_cli(cli, deck_args(set={key: value}) + ["wear-modes", "--freq", "20:2500:3"])
    assert p.returncode == 2, p.stderr
    first = next(l for l in p.stderr.splitlines() if l.startswith("error: "))
    # the same message (the value echoed as each side spelt it: 1e300 / 1e+300)
    tail = str(e.value).splitlines()[0].split(" is out of range")[1]
    assert first.startswith(f"error: `{key}` = ") and first.endswith(" is out of range" + tail)


def test_frequencies_above_1e12_hz_are_refused():
    with pytest.raises(wheelrail.DeckError, match=r"--max-freq-hz 1e300 must be > 10 Hz and ≤ 1e12 Hz"):
        wheelrail.stability(max_freq_hz=1e300)
    with pytest.raises(wheelrail.DeckError, match=r"STOP above 1e12 Hz"):
        wheelrail.receptance(freq_hz="1:1e300:3")
    with pytest.raises(wheelrail.DeckError, match=r"≤ 1e12 Hz"):
        wheelrail.receptance(freq_hz=[1.0, 1e13])
    r = wheelrail.stability(model="high-spin", set={"contact.speed_m_s": 1e-3}, max_freq_hz=1e7)
    assert r is not None


def test_swept_location_with_two_point_gives_the_decks_message():
    cases = wheelrail.sweep_cases(
        {"contact.location_rad": [0.9, 0.95]}, model="two-point", freq_hz="20:2500:3"
    )
    with pytest.raises(wheelrail.DeckError) as e:
        wheelrail.solve_cases(cases)
    msg = str(e.value)
    assert "`contact.location_rad` = 0.95 rad" in msg and "0.94936 rad" in msg, msg
    assert "offset_b`" not in msg, msg
