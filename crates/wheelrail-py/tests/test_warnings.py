"""Warnings: values that look like a unit slip give the command line's `warning:` line
as a ``wheelrail.UnitWarning``; too many sweep threads give a ``RuntimeWarning`` (issue
16). Before: the Python package said nothing and started every thread asked for."""

from __future__ import annotations

import warnings

import pytest

import wheelrail
from conftest import deck_args, run_cli


def cli_warnings(cli, kw):
    p = run_cli(cli, deck_args(**kw) + ["contact"])
    assert p.returncode == 0, p.stderr
    return [l[len("warning: "):] for l in p.stderr.splitlines() if l.startswith("warning: ")]


@pytest.mark.parametrize(
    "kw",
    [
        dict(set={"contact.speed_m_s": 160}),
        dict(set={"material.youngs_modulus_pa": 207}),
        dict(set={"contact.load_n": 50, "contact.speed_m_s": 180}),
        dict(deck={"contact": {"load_n": 50.0}}),
    ],
    ids=["speed", "modulus", "two", "dict-deck"],
)
def test_unit_slips_warn_as_the_cli_does(cli, kw):
    expected = cli_warnings(cli, {k: v for k, v in kw.items() if k != "deck"}) if "deck" not in kw else None
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        wheelrail.contact(**kw)
    got = [x for x in w if issubclass(x.category, wheelrail.UnitWarning)]
    assert got, "a UnitWarning"
    assert all(issubclass(x.category, UserWarning) for x in got)
    assert all(x.filename == __file__ for x in got), [x.filename for x in got]
    if expected is not None:
        assert [str(x.message) for x in got] == expected
    else:
        assert "contact.load_n" in str(got[0].message)


def test_reference_deck_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        wheelrail.contact()
        wheelrail.response("high-spin", freq_hz="20:2500:3")


def test_unit_warning_can_be_an_error():
    with warnings.catch_warnings():
        warnings.simplefilter("error", wheelrail.UnitWarning)
        with pytest.raises(wheelrail.UnitWarning):
            wheelrail.contact(set={"contact.speed_m_s": 160})


def test_too_many_threads_are_capped_with_a_warning():
    cases = wheelrail.sweep_cases({"contact.conformity": [20, 30]}, freq_hz="20:2500:3")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        r = wheelrail.solve_cases(cases, threads=100000)
    assert len(r) == 2
    msgs = [str(x.message) for x in w if issubclass(x.category, RuntimeWarning)]
    assert len(msgs) == 1 and msgs[0].startswith("threads=100000 is more than 8 per core: using "), msgs
