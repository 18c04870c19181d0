"""Sweeps: equal to the command line's `wheelrail sweep`, and the same on any executor."""

from __future__ import annotations

import csv
import json
import multiprocessing
import os
import pickle
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import wheelrail
from conftest import assert_same, deck_args, run_cli

VARY = {"contact.conformity": "20:100:5", "support.pad": "soft,hard"}
VARY_CLI = ["--vary", "contact.conformity=20:100:5", "--vary", "support.pad=soft,hard"]


def optional_import(name):
    """Import, or skip, unless WHEELRAIL_TEST_STRICT is set (scripts/test sets it)."""
    if os.environ.get("WHEELRAIL_TEST_STRICT"):
        return __import__(name, fromlist=["_"])
    return pytest.importorskip(name)


@pytest.mark.parametrize(
    "model,kw,quantity",
    [
        ("high-spin", dict(), None),
        ("two-point", dict(preset="paper-1997", set={"contact.friction": 0.3}), ["w_w", "pa_n"]),
    ],
)
def test_sweep_equals_cli_csv(cli, tmp_path, model, kw, quantity):
    out = tmp_path / "sweep"
    args = deck_args(**kw) + ["sweep", *VARY_CLI, "--model", model, "--freq", "100:2000:12",
                              "--out", str(out), "--quiet", "--threads", "2"]
    if quantity:
        args += ["--quantity", ",".join(quantity)]
    p = run_cli(cli, args)
    assert p.returncode == 0, p.stderr
    s = wheelrail.sweep(VARY, model=model, freq_hz="100:2000:12", quantity=quantity, **kw)
    cases = wheelrail.sweep_cases(VARY, model=model, freq_hz="100:2000:12", quantity=quantity, **kw)
    manifest = json.loads((out / "sweep.json").read_text())
    assert json.loads(cases.plan) == manifest["plan"]
    assert manifest["cases"] == len(cases) == 10
    assert s.varied_keys == manifest["varied_keys"]
    freqs = list(s.frequency_hz)
    assert manifest["frequencies"] == len(freqs) == 12
    # the base deck (preset and file, before set=) is the command line's
    base = wheelrail.deck(**{k: v for k, v in kw.items() if k != "set"})
    assert json.loads(json.dumps(base)) == manifest["base_deck"]
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    seen = {}
    for row in rows:
        i = int(row["case"])
        q = row["quantity"]
        j = freqs.index(float(row["frequency_hz"]))
        z = s.response[q][i, j]
        assert float(row["re"]) == z.real and float(row["im"]) == z.imag, (i, q, j)
        assert float(row["contact.conformity"]) == s.varied["contact.conformity"][i]
        assert row["support.pad"] == s.varied["support.pad"][i]
        seen[(i, q, j)] = True
    n_q = len(s.response)
    assert len(seen) == len(rows) == 10 * n_q * 12
    if quantity:
        assert sorted(s.response) == sorted(quantity)


def test_sweep_with_a_frequency_list_equals_cli_csv(cli, tmp_path):
    # issue 11 §3: `sweep --freq 100,500,1650` and freq_hz="100,500,1650" (or the array)
    # give the same plan and the same numbers (bit for bit: one code path)
    out = tmp_path / "sweep"
    p = run_cli(cli, ["sweep", *VARY_CLI, "--freq", "100,500,1650", "--out", str(out),
                      "--quiet", "--threads", "2"])
    assert p.returncode == 0, p.stderr
    manifest = json.loads((out / "sweep.json").read_text())
    assert manifest["plan"]["frequency"] == {"list_hz": [100.0, 500.0, 1650.0]}
    s = wheelrail.sweep(VARY, freq_hz="100,500,1650")
    for f in ("100,500,1650", np.array([100.0, 500.0, 1650.0])):
        cases = wheelrail.sweep_cases(VARY, freq_hz=f)
        assert json.loads(cases.plan) == manifest["plan"]
    np.testing.assert_array_equal(s.frequency_hz, [100.0, 500.0, 1650.0])
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert len(rows) == 10 * len(s.response) * 3
    for row in rows:
        i, j = int(row["case"]), [100.0, 500.0, 1650.0].index(float(row["frequency_hz"]))
        z = s.response[row["quantity"]][i, j]
        assert float(row["re"]) == z.real and float(row["im"]) == z.imag


def test_cases_are_indexed_pure_and_picklable():
    cases = wheelrail.sweep_cases(VARY, freq_hz="100:2000:12", set={"contact.friction": 0.3})
    assert len(cases) == 10
    assert cases.case(0) == {"contact.conformity": 20.0, "support.pad": "soft"}
    assert cases.case(9) == {"contact.conformity": 100.0, "support.pad": "hard"}
    assert cases.case(-1) == cases.case(9)
    assert cases.sets(3) == ["contact.friction=0.3", "contact.conformity=40.0", 'support.pad="hard"']
    assert cases.frequency_hz.shape == (12,) and cases.n_frequencies == 12
    assert cases.model == "high-spin" and cases.varied_keys == ["contact.conformity", "support.pad"]
    assert any(s.startswith("contact.conformity=") for s in cases.base_sets)
    back = pickle.loads(pickle.dumps(cases))
    assert back.plan == cases.plan and back.base_sets == cases.base_sets and len(back) == 10
    a = wheelrail.solve_case(cases, 7)
    b = wheelrail.solve_case(back, 7)
    wheelrail.solve_case(cases, 2)  # no state carried between calls
    assert_same(dict(a), dict(wheelrail.solve_case(cases, 7)))
    assert_same(dict(a), dict(b))
    assert a.case == 7 and a.varied == cases.case(7)
    # self-contained: a deck file is read once, when the cases are made
    ref = wheelrail.response(freq_hz="100:2000:12",
                             set={"contact.friction": 0.3, "contact.conformity": 40.0, "support.pad": "hard"})
    assert_same(dict(wheelrail.solve_case(cases, 3).response), dict(ref.response))


def test_combine_any_order():
    cases = wheelrail.sweep_cases(VARY, freq_hz="100:2000:6")
    results = [wheelrail.solve_case(cases, i) for i in reversed(range(len(cases)))]
    assert_same(dict(wheelrail.combine(cases, results)), dict(wheelrail.sweep(VARY, freq_hz="100:2000:6")))
    with pytest.raises(ValueError, match="no result"):
        wheelrail.combine(cases, results[1:])
    with pytest.raises(ValueError, match="two results"):
        wheelrail.combine(cases, results + results[:1])


def test_sweep_threads_do_not_change_results():
    a = wheelrail.sweep(VARY, freq_hz="100:2000:6", threads=1)
    b = wheelrail.sweep(VARY, freq_hz="100:2000:6", threads=2)
    c = wheelrail.sweep(VARY, freq_hz="100:2000:6")
    assert_same(dict(a), dict(b))
    assert_same(dict(a), dict(c))


EXEC_VARY = {"contact.conformity": "20:100:6", "contact.friction": [0.3, 0.5]}
EXEC_KW = dict(model="high-spin", freq_hz="50:2500:40", set={"contact.speed_m_s": 30.0})


@pytest.fixture(scope="module")
def exec_cases():
    return wheelrail.sweep_cases(EXEC_VARY, **EXEC_KW)


@pytest.fixture(scope="module")
def in_process(exec_cases):
    return dict(wheelrail.sweep(EXEC_VARY, **EXEC_KW))


def test_futures_processes(exec_cases, in_process):
    n = len(exec_cases)
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as ex:
        results = list(ex.map(wheelrail.solve_case, [exec_cases] * n, range(n)))
        pids = set(ex.map(_pid, range(4)))
    assert os.getpid() not in pids
    assert_same(dict(wheelrail.combine(exec_cases, results)), in_process)


def _pid(_):
    return os.getpid()


def test_futures_threads(exec_cases, in_process):
    n = len(exec_cases)
    with ThreadPoolExecutor(max_workers=2) as ex:
        futs = [ex.submit(wheelrail.solve_case, exec_cases, i) for i in range(n)]
        results = [f.result() for f in futs]
    assert_same(dict(wheelrail.combine(exec_cases, results)), in_process)


def test_dask_local_cluster(exec_cases, in_process):
    distributed = optional_import("distributed")
    n = len(exec_cases)
    with distributed.LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        worker_pids = set(client.run(os.getpid).values())
        assert len(worker_pids) == 2 and os.getpid() not in worker_pids
        [cases_f] = client.scatter([exec_cases], broadcast=True)
        futures = client.map(wheelrail.solve_case, [cases_f] * n, range(n))
        results = client.gather(futures)
    assert_same(dict(wheelrail.combine(exec_cases, results)), in_process)
