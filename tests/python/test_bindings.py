# SPDX-License-Identifier: BSD-3-Clause
"""The module: classes, keywords with the paper defaults, per-step interface, simulate, metrics."""
import math

import numpy as np
import pytest

import nanfsmc as nf


# ---- defaults are the paper preset -------------------------------------------------------------

def test_nanfsmc_defaults_are_the_paper_preset():
    p = nf.Nanfsmc().params
    assert p["k1"] == 0.1 and p["k_e2"] == pytest.approx(1 / 30) and p["k_e2dot"] == pytest.approx(1 / 30)
    assert p["Q_inv"] == 0.012 and p["form"] == "per_sample" and p["form"] is nf.AdaptationForm.per_sample
    assert p["startup_duration_s"] == 11 and p["startup_Q_inv"] == 0.046 and p["startup_delta_bar"] == 0.3
    np.testing.assert_allclose(p["rho"] ** 2, np.full(15, 0.35))
    assert p["centres"].shape == (2, 15)
    np.testing.assert_allclose(np.unique(p["centres"][0]), [-1, -0.5, 0, 0.5, 1])
    np.testing.assert_allclose(np.unique(p["centres"][1]), [-0.1, 0, 0.1])
    assert p["e"].shape == (16,) and p["e"][0] == 0 and p["e"][-1] == 4
    assert p["delta_bar"][0] == 0.04 and p["delta_bar"][-1] == 0.6
    assert p["gamma"] == 0 and p["u_min"] == 0 and p["u_max"] == 12
    assert "rho2" not in p  # an alias, not part of params


def test_ansmc_and_pid_defaults():
    assert nf.Ansmc().params["delta_bar"] == 0.1
    p = nf.Pid().params
    assert (p["kp"], p["ki"], p["kd"]) == (1.0, 0.0458, 1.2)
    assert p["anti_windup"] == "none"
    for k, g in enumerate(nf.paper.PID_CASES, start=1):
        q = nf.Pid(case=k).params
        assert (q["kp"], q["ki"], q["kd"]) == (g["kp"], g["ki"], g["kd"])
    assert nf.Pid(case=2, kd=1.5).params["kd"] == 1.5


def test_params_round_trip_and_keywords():
    c = nf.Nanfsmc(k1=0.2, rho2=0.5, form="continuous", boundary_layer=0.01, order=nf.UpdateOrder.output_then_update)
    p = c.params
    assert p["k1"] == 0.2 and p["form"] == "continuous" and p["order"] == "output_then_update"
    np.testing.assert_allclose(p["rho"], np.sqrt(0.5))
    d = nf.Nanfsmc(**p)
    for k, v in p.items():
        np.testing.assert_array_equal(d.params[k], v)
    assert nf.Pid(**nf.Pid(case=4, anti_windup="clamping").params).params["kd"] == 1.3


def test_rig_plant_scenario():
    r = nf.Rig()
    assert (r.Ts_s, r.substeps, r.delay_s, r.noise_std, r.seed, r.u_min, r.u_max) == (0.01, 1, 0, 0, 1, 0, 12)  # paper rig
    assert r.replace(delay_s=1.5).delay_samples == 150
    assert nf.paper_rig(1.0, 0.2, 3).params == nf.Rig(delay_s=1.0, noise_std=0.2, seed=3, substeps=1).params  # paper::kRigSubsteps
    t = nf.CoupledTank()
    assert (t.A1_cm2, t.b1_cm2, t.b2_cm2, t.C1, t.Kp_cm3_s_V) == (16.619, 0.5, 0.33, 0.55, 10.42)
    x = t.equilibrium(3.0)
    np.testing.assert_allclose(t.derivative(x, 3.0), [0, 0], atol=1e-9)
    assert t.steady_voltage_V(x[1]) == pytest.approx(3.0)
    b2 = nf.benchmark(2)
    assert b2.reference == [(0, 10), (200, 17), (400, 20), (600, 13)]
    assert b2.disturbances == [(300, 1, 7), (500, 1, 7)] and b2.duration_s == 800
    assert b2.event_times_s == [0, 200, 300, 400, 500, 600]
    np.testing.assert_array_equal(b2.reference_at([0, 199.9, 200, 799]), [10, 10, 17, 13])
    s = nf.Scenario(reference=[(0, 5), (50, 8)], disturbances=[(20, 0, 2.0)], duration_s=100, name="mine")
    assert s.name == "mine" and s.reference == [(0, 5), (50, 8)]


# ---- per-step interface --------------------------------------------------------------------------

@pytest.mark.parametrize("make", [nf.Nanfsmc, nf.Ansmc, nf.Pid])
def test_step_in_own_loop_gives_simulate_commands(make):
    """step() fed with the measurements simulate() recorded gives exactly simulate()'s commands."""
    rig = nf.Rig(delay_s=0.5, noise_std=0.1, seed=2)
    sc = nf.Scenario(reference=[(0, 10), (20, 12)], duration_s=40)
    tr = nf.simulate(nf.CoupledTank(), make(), sc, rig)
    c = make()
    us, sts = [], []
    for r, y in zip(tr.reference, tr.output_measured):
        u, st = c.step(r, y, rig.Ts_s)
        us.append(u)
        sts.append(st)
    np.testing.assert_array_equal(np.asarray(us), tr.command)
    np.testing.assert_array_equal(np.asarray(sts), tr.status)
    assert c.diagnostics.command == us[-1]


def test_step_status_and_diagnostics():
    c = nf.Nanfsmc()
    u, st = c.step(10.0, 0.0, 0.01)
    assert st == 0 and u > 0 and c.in_startup
    d = c.diagnostics
    assert d.delta_bar == 0.3 and d.Q_inv == 0.046 and d.e2 == 10
    assert d.command == pytest.approx(d.u_hat + d.u_sd)
    assert c.weights.shape == (15,) and np.any(c.weights != 0)
    u2, st2 = c.step(10.0, float("nan"), 0.01)
    assert u2 == u and nf.Status(st2) & nf.Status.measurement_invalid and nf.is_fault(st2)
    pid = nf.Pid(u_max=1.0)
    u3, st3 = pid.step(20.0, 0.0, 0.01)
    assert nf.Status(st3) == nf.Status.saturated_high
    pd = pid.diagnostics
    assert type(pd).__name__ == "PidDiagnostics" and pd.e2 == 20 and pd.command == u3 == 1.0
    assert pd.raw_command == pytest.approx(pd.p + pd.i + pd.d) and pd.raw_command > 1.0
    assert pd.p == pytest.approx(pid.params["kp"] * 20) and pd.i == pytest.approx(pid.params["ki"] * 20 * 0.01)
    assert not hasattr(pd, "u_hat")
    c.reset()
    assert c.elapsed_s == 0 and np.all(c.weights == 0)
    np.testing.assert_allclose(c.delta_bar_of([0.0, 0.1, 4.0, 10.0]), [0.04, 0.06, 0.6, 0.6])
    assert nf.Ansmc().delta_bar_of(3.0) == 0.1
    assert c.activations(0.0, 0.0).shape == (15,)


# ---- simulate ------------------------------------------------------------------------------------

def test_simulate_returns_numpy_columns(rig_noisy):
    tr = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(2), rig_noisy)
    n = 80000
    assert len(tr) == n and tr.n_weights == 15
    for k in ["t_s", "reference", "output_true", "output_measured", "command", "u_hat", "u_sd", "S", "delta_bar"]:
        a = tr[k]
        assert isinstance(a, np.ndarray) and a.shape == (n,) and a.dtype == np.float64, k
        assert not a.flags.writeable
    assert tr.w.shape == (n, 15) and tr.status.dtype == np.uint16
    assert set(tr.keys()) == set(tr.to_dict())
    np.testing.assert_allclose(tr.t_s[:3], [0, 0.01, 0.02])
    assert np.all(tr.command >= 0) and np.all(tr.command <= 12)
    np.testing.assert_allclose(tr.command, np.clip(tr.u_hat + tr.u_sd, 0, 12), atol=1e-12)
    # the disturbance: +7 cm into tank 2 at 300 s
    d = np.diff(tr.output_true)
    k = int(np.argmax(d))
    assert d[k] == pytest.approx(7.0, abs=0.05) and tr.t_s[k + 1] == pytest.approx(300.0)
    assert tr.output_unit == "cm" and tr.input_unit == "V"
    pid = nf.simulate(nf.CoupledTank(), nf.Pid(), nf.benchmark(1))
    assert pid.w.shape == (n, 0)
    assert np.all(pid.u_hat == 0) and np.all(pid.u_sd == 0) and np.all(pid.S == 0) and np.all(pid.delta_bar == 0)


def test_simulate_is_deterministic_and_matches_the_study_engine(rig_noisy):
    a = nf.simulate(nf.CoupledTank(), nf.Ansmc(), nf.benchmark(1), rig_noisy)
    b = nf.run_batch([{"controller": "ansmc", "scenario": "benchmark1", "rig.delay_s": 1.0, "rig.noise_std": 0.2,
                       "rig.seed": 3, "keep_trace": True}])[0]
    assert b["error"] == ""
    np.testing.assert_array_equal(a.command, b["trace"].command)
    np.testing.assert_array_equal(a.output_measured, b["trace"].output_measured)
    m = nf.error_indices(a.t_s, a.reference, a.output_measured)
    assert (m.IAE, m.MAE, m.ITAE, m.ISE) == (b["iae_measured"], b["mae_measured"], b["itae_measured"], b["ise_measured"])
    assert nf.total_variation(a.command) == b["tv"]
    tt = nf.transients(a.t_s, a.reference, a.output_true, nf.benchmark(1).event_times_s, 0.5)
    ours = [b[f"ev{j + 1}_settling_s"] for j in range(len(tt))]
    assert all(math.isnan(x) and math.isnan(y) or x == y for x, y in zip([t.settling_s for t in tt], ours))
    assert f"ev{len(tt) + 1}_t" not in b


def test_simulate_continues_from_controller_state():
    c = nf.Nanfsmc()
    sc = nf.Scenario(reference=[(0, 10)], duration_s=5)
    nf.simulate(nf.CoupledTank(), c, sc)
    assert c.elapsed_s == pytest.approx(5.0) and np.any(c.weights != 0)


def test_metrics_simple():
    t = np.arange(5) * 0.5
    m = nf.error_indices(t, np.ones(5), np.zeros(5))
    assert (m.IAE, m.ISE, m.MAE, m.ITAE, m.samples) == (2.5, 2.5, 1.0, 2.5, 5)
    assert nf.error_indices(t, np.ones(5), np.zeros(5), begin=1, end=3).samples == 2
    assert nf.total_variation([0, 1, 0, 2]) == 4.0
    assert nf.improvement_pct(90, 100) == pytest.approx(10)


def test_paper_tables():
    assert nf.paper.TABLE4[0] == {"IAE": 444.0404, "MAE": 0.7518, "ITAE": 2.6225e6}
    assert nf.paper.TABLE5[2]["MAE"] == 1.1601 and len(nf.paper.TABLE3) == 7
    assert nf.paper.CONTROLLERS == ("NANFSMC", "ANSMC", "PID")
    assert len(nf.paper.TRANSIENTS) == 15 and nf.paper.TRANSIENTS[0]["peak"] == 21.4


def test_calibrate_progress_and_threads():
    grid = nf.CalibrationGrid(delay_s=[0.0, 1.0], noise_std=[0.1], seeds=[1])
    seen = []
    r = nf.calibrate(grid, threads=2, progress=lambda d, n: seen.append((d, n)))
    assert seen and seen[-1] == (14, 14) and all(n == 14 for _, n in seen)
    assert len(r.points) == 2 and r.best.objective == min(p.objective for p in r.points)
    r1 = nf.calibrate(grid, threads=1)
    assert [p.objective for p in r1.points] == [p.objective for p in r.points]
    assert r.best.mae.shape == (7,) and r.best_points(1)[0].objective == r.best.objective


def test_calibrate_progress_exception_propagates():
    def boom(done, total):
        raise RuntimeError("stop")

    with pytest.raises(RuntimeError, match="stop"):
        nf.calibrate(nf.CalibrationGrid(delay_s=[0.0], noise_std=[0.0]), progress=boom)
