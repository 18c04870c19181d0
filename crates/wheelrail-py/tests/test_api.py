"""Shapes, dtypes and names of every function's result."""

from __future__ import annotations

import numpy as np
import pytest

import wheelrail

F = np.geomspace(20, 2500, 7)


def complex_keys(d, prefix=""):
    """Dotted paths of the complex arrays in a result."""
    out = set()
    for k, v in d.items():
        p = f"{prefix}{k}"
        if isinstance(v, dict):
            out |= complex_keys(v, p + ".")
        elif isinstance(v, np.ndarray) and v.dtype == np.complex128:
            out.add(p)
    return out


def test_version_and_exports():
    assert wheelrail.__version__
    assert issubclass(wheelrail.DeckError, ValueError)
    assert issubclass(wheelrail.ComputationError, RuntimeError)
    assert wheelrail.DeckError.__module__ == "wheelrail"
    for name in wheelrail.__all__:
        assert hasattr(wheelrail, name), name


def test_contact_scalars():
    c = wheelrail.contact()
    assert isinstance(c, wheelrail.Result)
    for k in ["conformity", "a_m", "b_m", "g", "c_m", "p0_pa", "hertz_stiffness_n_per_m", "c11", "c22", "c23"]:
        assert isinstance(c[k], float), k
    assert c.a_m == c["a_m"]
    assert set(c.two_point_circle) == {"load_n", "a_m", "p0_pa", "delta0_m", "hertz_stiffness_n_per_m"}
    assert c.conformity == 51.0
    assert wheelrail.contact(set={"contact.conformity": 21}).conformity == 21.0
    with pytest.raises(AttributeError, match="no key"):
        c.no_such_key


def test_receptance():
    r = wheelrail.receptance(F)
    assert r.frequency_hz.dtype == np.float64 and r.frequency_hz.shape == (7,)
    np.testing.assert_array_equal(r.frequency_hz, F)
    assert complex_keys(r) == set(wheelrail.COMPLEX_KEYS["receptance"])
    for k in ["H22", "H33", "H44", "H24"]:
        assert r[k].shape == (7,)
    assert r.units["H44"] == "rad/(N m)"
    assert r.lateral_cut_on_hz.dtype == np.float64
    assert isinstance(r.web_stiffness_factor, float)
    # grids as on the command line
    g = wheelrail.receptance("20:2500:5")
    assert g.frequency_hz[0] == 20.0 and g.frequency_hz[-1] == 2500.0 and g.frequency_hz.size == 5
    lin = wheelrail.receptance("100:500:5", freq_linear=True)
    np.testing.assert_allclose(lin.frequency_hz, [100, 200, 300, 400, 500])
    d = wheelrail.receptance()
    assert d.frequency_hz.size == wheelrail.deck().frequency.points
    one = wheelrail.receptance(1000.0)
    assert one.H33.shape == (1,)
    assert wheelrail.receptance([100, 200]).H33.shape == (2,)


@pytest.mark.parametrize("model", wheelrail.MODELS)
def test_creep(model):
    c = wheelrail.creep(model, 500.0)
    assert c.model == model and c.freq_hz == 500.0
    laws = [c.a, c.b] if model == "two-point" else [c]
    for law in laws:
        assert law.s_matrix.shape == (3, 3) and law.s_matrix.dtype == np.complex128
        assert law.load_term.shape == (3,) and law.load_term.dtype == np.complex128
        assert isinstance(law.qx0_n, float)
        assert law.s_matrix_units == [["N", "N", "N m"], ["N", "N", "N m"], ["N m", "N m", "N m^2"]]
    got = {k.split(".")[-1] for k in complex_keys(c)}
    assert got == set(wheelrail.COMPLEX_KEYS["creep"])


SINGLE = {"w2_m", "w3_m", "phi_rad", "theta_rad", "p_n", "qx_n", "qy_n", "mz_nm", "r_theta_m",
          "xi_x", "xi_y", "xi_s", "t_n", "n_n", "m_nm", "w_w", "w_term_qx0_xix", "w_term_qx_xix0",
          "w_term_qy0_xiy", "w_term_qy_xiy0", "w_term_mz0_xis", "w_term_mz_xis0"}
TWO = {"w2_m", "w3_m", "phi_rad", "pa_n", "pb_n", "qxa_n", "qya_n", "qxb_n", "qyb_n", "xi_ya",
       "xi_yb", "t_n", "n_n", "m_nm", "wa_w", "wb_w", "w_w"}


@pytest.mark.parametrize("model", wheelrail.MODELS)
def test_response(model):
    r = wheelrail.response(model, freq_hz=F)
    assert set(r) == {"model", "deck", "steady", "frequency_hz", "input", "response",
                      "response_displacement", "response_rotation", "units", "verdict",
                      "verdict_displacement", "verdict_rotation", "layout"}
    assert set(r.units) == set(r.response)
    if model != "two-point":
        assert r.units["xi_s"] == "1/m" and r.units["xi_x"] == "-" and r.units["mz_nm"] == "N m"
    assert r.model == model
    names = TWO if model == "two-point" else SINGLE
    for group in ["response", "response_displacement", "response_rotation"]:
        assert set(r[group]) == names
        for q, z in r[group].items():
            assert z.dtype == np.complex128 and z.shape == (7,), q
    for q in names:
        np.testing.assert_allclose(
            r.response[q], r.response_displacement[q] + r.response_rotation[q], rtol=1e-12, atol=0
        )
    assert set(r.verdict) <= {"grows", "decays", "translates"}
    assert len(r.verdict) == 7 and isinstance(r.verdict[0], str)
    assert r.input.displacement_m == 5e-6
    assert r.deck.contact.conformity == 51.0
    assert isinstance(r.deck.frequency.points, int)


def test_wear_modes():
    w = wheelrail.wear_modes(F)
    assert complex_keys(w) == set(wheelrail.COMPLEX_KEYS["wear_modes"])
    for k in wheelrail.COMPLEX_KEYS["wear_modes"]:
        assert w[k].shape == (7,)
    assert len(w.mode_names) == 2


def test_stability():
    s = wheelrail.stability("high-spin")
    assert isinstance(s.all_stable, bool)
    assert len(s.cases) == 1
    c = s.cases[0]
    assert isinstance(c, wheelrail.Result)
    assert c.model == "high-spin" and c.overrides == []
    assert isinstance(c.unstable_roots, int) and isinstance(c.margin, float)
    assert [x.model for x in wheelrail.stability().cases] == list(wheelrail.MODELS)
    assert len(wheelrail.stability(["low-spin", "two-point"]).cases) == 2


def test_deck_forms_agree(tmp_path):
    """A dict deck, a TOML file and set= give the same model."""
    f = tmp_path / "d.toml"
    f.write_text("[contact]\nconformity = 21\nfriction = 0.3\n")
    a = wheelrail.contact(deck=f)
    b = wheelrail.contact(deck=str(f))
    c = wheelrail.contact(deck={"contact": {"conformity": 21, "friction": 0.3}})
    d = wheelrail.contact(deck={"contact.conformity": 21, "contact.friction": 0.3})
    e = wheelrail.contact(set={"contact.conformity": 21, "contact.friction": "0.3"})
    g = wheelrail.contact(set=["contact.conformity=21", "contact.friction=0.3"])
    assert a == b == c == d == e == g
    assert a.conformity == 21.0
    assert wheelrail.deck(preset="paper-1997").contact.hertz_compliance_factor == 2.0
    assert "conformity" in wheelrail.deck_toml(set={"contact.conformity": 21})
    assert wheelrail.presets()[0][0] == "paper-1997"
    # np scalars as set values
    assert wheelrail.contact(set={"contact.conformity": np.float64(21)}).conformity == 21.0
    assert wheelrail.deck(set={"frequency.points": np.int64(7)}).frequency.points == 7


def test_sweep_shapes():
    s = wheelrail.sweep({"contact.conformity": [20, 51.0], "support.pad": "soft,hard"},
                        freq_hz="100:1000:4", quantity=["w_w", "r_theta_m"])
    assert s.model == "high-spin"
    assert s.varied_keys == ["contact.conformity", "support.pad"]
    np.testing.assert_array_equal(s.case, np.arange(4))
    assert s.case.dtype == np.int64
    assert s.varied["contact.conformity"].dtype == np.float64
    assert list(s.varied["contact.conformity"]) == [20.0, 20.0, 51.0, 51.0]
    assert list(s.varied["support.pad"]) == ["soft", "hard", "soft", "hard"]
    assert s.frequency_hz.shape == (4,)
    assert sorted(s.response) == ["r_theta_m", "w_w"] and sorted(s.quantity) == ["r_theta_m", "w_w"]
    for z in s.response.values():
        assert z.dtype == np.complex128 and z.shape == (4, 4)
    # case 2 of the sweep is the response of its deck
    r = wheelrail.response(freq_hz="100:1000:4", set={"contact.conformity": 51.0, "support.pad": "soft"})
    np.testing.assert_array_equal(s.response.w_w[2], r.response.w_w)
