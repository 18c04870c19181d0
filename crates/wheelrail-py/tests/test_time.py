"""The time-domain functions (issue 13): ``simulate`` equals ``response`` on the causal deck
(docs/model/time_domain.md 10.1) and ``corrugate`` writes the command line's files."""

import numpy as np

import wheelrail

SMALL = {
    "support.damping": "causal",
    "ripple.displacement_m": 5e-8,
    "ripple.rotation_rad": 3.3e-6,
}


def test_simulate_harmonic_equals_response_on_the_causal_deck():
    s = wheelrail.simulate("full-slip", set=SMALL)
    h = s["harmonic"]
    assert abs(h["freq_hz"] - 556.0) < 1e-9
    r = wheelrail.response("high-spin", freq_hz=[556.0, 600.0], set=SMALL)
    for k in ["p_n", "qx_n", "qy_n", "r_theta_m", "w_w"]:
        t, f = h[k], complex(r["response"][k][0])
        assert isinstance(t, complex), k
        assert abs(abs(t) / abs(f) - 1) < 0.01, k
        assert abs(np.degrees(np.angle(t / f))) < 1.0, k


def test_corrugate_writes_the_files(tmp_path):
    out = tmp_path / "c"
    o = wheelrail.corrugate(
        out, set={"corrugate.passes": 200, "corrugate.update_every": 100, "corrugate.run_in_m": 1}
    )
    assert o["passes_done"] == 200
    for f in ["manifest.json", "state.json", "spectrum.csv", "growth.csv"]:
        assert (out / f).exists(), f


def third_octave_levels_db(x_m, d_m, centres_m):
    """Independent numpy third-octave analysis: Hann-windowed FFT of the sampled profile,
    one-sided power normalised by the window's mean square, summed over each band
    [lc 10^(-1/20), lc 10^(1/20)] of wavelength, in dB re 1 um."""
    n = len(d_m)
    dx = x_m[1] - x_m[0]
    w = np.hanning(n + 1)[:-1]
    spec = np.fft.rfft(d_m * w)
    power = 2.0 * np.abs(spec) ** 2 / n**2 / np.mean(w**2)
    k = np.fft.rfftfreq(n, dx)
    out = []
    for lc in centres_m:
        lo, hi = 1.0 / (lc * 10**0.05), 1.0 / (lc * 10**-0.05)
        sel = (k >= lo) & (k < hi) & (k > 0)
        out.append(10.0 * np.log10(power[sel].sum() / 1e-12))
    return np.array(out)


def test_spectrum_roughness_returns_its_levels(tmp_path):
    # docs/model/time_domain.md 5.1: the generated profile's third-octave spectrum equals
    # the file's levels within 0.1 dB; the same seed gives the same profile.
    centres = [0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125]
    levels = [-10.0, -8.0, -3.0, 0.0, 2.0, -1.0, 4.0]
    f = tmp_path / "s.csv"
    f.write_text(
        "wavelength_m,level_db_re_1um\n"
        + "".join(f"{c},{l}\n" for c, l in zip(centres, levels))
    )
    keys = {"roughness.kind": "spectrum", "roughness.file": str(f), "roughness.seed": 3}
    x = np.arange(2**17) * 1e-3
    r = wheelrail.roughness(x, set=keys)
    got = third_octave_levels_db(x, np.asarray(r["displacement_m"]), centres)
    assert np.max(np.abs(got - np.array(levels))) < 0.1, got
    again = wheelrail.roughness(x[:1000], set=keys)
    assert np.array_equal(again["displacement_m"], np.asarray(r["displacement_m"])[:1000])
    other = wheelrail.roughness(x[:1000], set={**keys, "roughness.seed": 4})
    assert not np.array_equal(other["displacement_m"], again["displacement_m"])


def test_profile_roughness_is_read_relative_to_the_deck(tmp_path):
    (tmp_path / "p.csv").write_text(
        "x_m,displacement_m,rotation_rad\n"
        + "".join(f"{i * 1e-3},{1e-6 * i},0\n" for i in range(11))
    )
    deck = tmp_path / "deck.toml"
    deck.write_text('[roughness]\nkind = "profile"\nfile = "p.csv"\n')
    r = wheelrail.roughness([0.0, 0.0025, 0.01], deck=str(deck))
    assert np.allclose(r["displacement_m"], [0.0, 2.5e-6, 1e-5], rtol=1e-12, atol=0)
    (tmp_path / "p.csv").write_text("x_m,displacement_m,rotation_rad\n0,0,0\n0.001,nan,0\n")
    try:
        wheelrail.roughness([0.0], deck=str(deck))
    except wheelrail.DeckError as e:
        assert "p.csv:3:7" in str(e) and "not finite" in str(e), str(e)
    else:
        raise AssertionError("a NaN in the profile was accepted")


def test_simulate_takes_the_fastsim_iteration_key():
    # docs/model/time_domain.md 4.1, 10.1: simulate.fastsim_iteration passes through
    # ``set``: the single evaluation runs one law evaluation per step (the chord
    # iteration about 2 on this pass) and its harmonic agrees with the default's
    # (measured on the histories: <= 6.4e-8 P0; tolerance 1e-4 P0 = 5 N).
    d = wheelrail.simulate("fastsim", 0.005)
    s = wheelrail.simulate(
        "fastsim",
        0.005,
        set={"simulate.fastsim_form": "fused", "simulate.fastsim_iteration": "linearised"},
    )
    assert s["deck"]["simulate"]["fastsim_iteration"] == "linearised"
    assert d["deck"]["simulate"]["fastsim_iteration"] == "chord"
    assert d["summary"]["mean_iterations"] > 1.5
    assert s["summary"]["mean_iterations"] < 1.1
    for k in ["p_n", "qx_n", "qy_n"]:
        assert abs(s["harmonic"][k] - d["harmonic"][k]) < 5.0, k
