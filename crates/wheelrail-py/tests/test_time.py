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
