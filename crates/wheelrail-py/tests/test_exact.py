"""The exact contact law from Python (issue 12, docs/model/exact_law.md): the same names
as the command line (model="exact", rolling_contact(), the deck keys contact.kalker,
contact.transient = "kalker", [contact.exact])."""

import numpy as np

import wheelrail


def test_creep_exact_has_the_law_keys_and_the_diagnostics():
    c = wheelrail.creep("exact", 500.0)
    assert c.model == "exact"
    assert c.s_matrix.shape == (3, 3) and c.s_matrix.dtype == np.complex128
    assert c.load_term.shape == (3,)
    assert c.residual <= 1e-8 and c.grid.cells_per_axis == 40
    assert "exact" in wheelrail.ALL_MODELS and "exact" not in wheelrail.MODELS


def test_response_exact_and_the_kalker_factors():
    r = wheelrail.response("exact", freq_hz=[100.0, 1000.0])
    assert r.response.w_w.shape == (2,) and r.response.w_w.dtype == np.complex128
    k = wheelrail.response("exact", freq_hz=[100.0, 1000.0],
                           set={"contact.transient": "kalker", "contact.exact.harmonic_cells": 16})
    # the same steady state, a different dynamic law
    assert k.steady.qx0_n == r.steady.qx0_n
    assert not np.allclose(k.response.w_w, r.response.w_w)


def test_rolling_contact_and_solver_coefficients():
    rc = wheelrail.rolling_contact()
    n = rc.diagnostics.grid.nx * rc.diagnostics.grid.ny
    assert rc.cells.pressure_pa.shape == (n,)
    assert len(rc.cells.state) == n and set(rc.cells.state) <= {"exterior", "stick", "slip"}
    assert rc.kalker.source == "table"
    s = wheelrail.contact(set={"contact.kalker": "solver"})
    t = wheelrail.contact()
    assert abs(s.c11 / t.c11 - 1.0) < 6e-3 and s.c11 != t.c11
