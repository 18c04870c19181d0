"""Issue 11 through Python: the layout and wheel keys, ``freq_hz="F1,F2,..."`` lists,
``response(positions=...)`` and ``receptance``'s ``pinned_pinned_hz``, equal to the command
line's JSON (tests/test_cli_equality.py checks the defaults)."""

from __future__ import annotations

import numpy as np
import pytest

import wheelrail

DISCRETE = {"support.layout": "discrete", "wheel.model": "rigid"}


def test_freq_list_equals_the_array():
    a = wheelrail.response("high-spin", "100,500,1650")
    b = wheelrail.response("high-spin", np.array([100.0, 500.0, 1650.0]))
    np.testing.assert_array_equal(a.frequency_hz, [100.0, 500.0, 1650.0])
    np.testing.assert_array_equal(a.response["w_w"], b.response["w_w"])


def test_pinned_pinned_and_discrete_receptance():
    r = wheelrail.receptance("200,1000", set={"support.layout": "discrete", "support.position_m": 0.3})
    assert 800.0 < r.pinned_pinned_hz["vertical"] < 1200.0
    assert r.layout["support"] == "discrete"
    assert np.all(r.H33.imag < 0.0)


def test_positions():
    v = wheelrail.response("high-spin", "300,1000", positions="0:0.6:5", set=DISCRETE)
    np.testing.assert_allclose(v.positions_m, [0.0, 0.15, 0.3, 0.45, 0.6])
    assert len(v.at) == 5
    assert v.at[2].response["w_w"].dtype == np.complex128
    re = np.array([p.response["w_w"].real for p in v.at])
    want = (0.5 * re[0] + re[1:4].sum(axis=0) + 0.5 * re[4]) / 4.0
    np.testing.assert_allclose(v.bay_average["re_w_w"], want, rtol=1e-12)


def test_bad_input_names_the_key():
    with pytest.raises(wheelrail.DeckError, match="support.spacing_m"):
        wheelrail.receptance("100", set={"support.spacing_m": 0})
    with pytest.raises(wheelrail.DeckError, match="--positions"):
        wheelrail.response("high-spin", "100", positions="0:0.9:3", set=DISCRETE)
    with pytest.raises(wheelrail.DeckError, match="freq"):
        wheelrail.response("high-spin", "100,-1")
