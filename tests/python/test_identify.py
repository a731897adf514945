# SPDX-License-Identifier: BSD-3-Clause
"""nanfsmc.identify on synthetic recordings with known hidden parameters: from the project's rig
(nf.simulate: PID closed loop, transport delay, seeded noise, quantization, limits) and, for irregular
stamps and gaps, from an independent solve_ivp integration of Eq. (1) with the command held between
stamps. Each defect of a real recording and each refusal has its own test."""
import math
import os

import numpy as np
import pytest

pytest.importorskip("scipy")
import nanfsmc as nf  # noqa: E402
from nanfsmc import identify as ident  # noqa: E402

TRUTH = {"C1": 0.62, "C2": 0.48, "Kp_cm3_s_V": 9.3}
KEYS = ("C1", "C2", "Kp_cm3_s_V")
REFS = [(0, 8.0), (150, 14.0), (300, 6.0), (420, 12.0), (520, 9.0)]


def rig_recording(Ts=0.1, duration=600.0, delay=1.0, noise=0.0, seed=1, offset=0.7, u_max=12.0, quantization=0.0,
                  truth=TRUTH):
    """A recording of the project's rig with hidden plant parameters `truth` (PID closed loop)."""
    sc = nf.Scenario(name="id", duration_s=duration, reference=REFS, initial_state=[1.0, 2.0])
    rig = nf.Rig(Ts_s=Ts, substeps=4, delay_s=delay, noise_std=noise, seed=seed, u_min=0.0, u_max=u_max,
                 quantization=quantization)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a rig narrower than the PID's range: clipping is the point
        tr = nf.simulate(nf.CoupledTank(**truth), nf.Pid(), sc, rig)
    r = ident.recording_from_trace(tr)
    r["y"] = r["y"] + offset
    return r


def ivp_recording(t, u, delay=1.2, x0=(1.5, 2.5), truth=TRUTH, offset=0.0):
    """Eq. (1) integrated by solve_ivp (rtol 1e-10) with u[k] held on [t_k, t_k+1): y at t_k - delay."""
    from scipy.integrate import solve_ivp

    p = nf.identify.plant_preset("coupled_tank")
    p.update(truth)
    g = p["g_cm_s2"]

    def f(_, x, v):
        q1 = p["b1_cm2"] * p["C1"] * math.sqrt(2 * g * max(x[0], 0.0))
        q2 = p["b2_cm2"] * p["C2"] * math.sqrt(2 * g * max(x[1], 0.0))
        return [(p["Kp_cm3_s_V"] * v - q1) / p["A1_cm2"], (q1 - q2) / p["A2_cm2"]]

    queries = t - delay
    y = np.empty(t.size)
    x = np.array(x0, float)
    y[queries <= t[0]] = x[1]
    for k in range(t.size - 1):
        sol = solve_ivp(f, (t[k], t[k + 1]), x, args=(u[k],), rtol=1e-10, atol=1e-10, dense_output=True)
        inside = (queries > t[k]) & (queries <= t[k + 1])
        if inside.any():
            y[inside] = sol.sol(queries[inside])[1]
        x = sol.y[:, -1]
    return {"t": t, "u": u, "y": y + offset}


def steps_command(t, seed=0):
    rng = np.random.default_rng(seed)
    levels = rng.uniform(1.5, 3.5, size=int(t[-1] // 40) + 2)
    return levels[(t // 40).astype(int)]


def rel(a, b):
    return abs(a - b) / abs(b)


# ---- accuracy ---------------------------------------------------------------------------------------

def test_noise_free_recovers_to_1e_6():
    res = ident.identify(rig_recording(), holdout=0.0)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-6, (k, res.params[k])
    assert abs(res.params["delay_s"] - 1.0) < 1e-6
    assert abs(res.params["offset"] - 0.7) < 1e-6
    assert abs(res.params["x1_0"] - 1.0) < 1e-5 and abs(res.params["x2_0"] - 2.0) < 1e-6
    assert res.not_identifiable == []
    assert res.noise_std < 1e-6


def test_paper_noise_within_2_percent_delay_one_sample_sigma_10_percent():
    res = ident.identify(rig_recording(noise=0.55, seed=3), holdout=0.0)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 0.02, (k, res.params[k])
        assert 0 < res.stderr[k] < 0.02 * TRUTH[k]
    assert abs(res.params["delay_s"] - 1.0) < 0.1  # one sample period
    assert rel(res.noise_std, 0.55) < 0.10
    assert res.noise_tau_s == 0.0  # the rig's noise is white
    c = np.asarray(res.correlation)
    assert c.shape == (len(res.names), len(res.names))
    assert np.allclose(np.diag(c), 1.0) and np.allclose(c, c.T)
    assert np.all(np.abs(c) <= 1 + 1e-9)


def test_another_plant_family_by_field_names():
    # the DC motor arm: any plant field by its name, the measured output y = theta
    t = np.arange(0.0, 20.0, 0.01)
    u = np.where((t // 2).astype(int) % 2 == 0, 3.0, -2.0)
    truth = {"B_Nms_rad": 0.0021, "J_kgm2": 0.0031}
    sig = ident.simulate_recording("dc_motor_arm", t, u, truth, x0=[0.0, 0.0])
    rec = {"t": t, "u": u, "y": sig[:, 0]}
    res = ident.identify(rec, "dc_motor_arm", free=["B_Nms_rad", "J_kgm2"], delay=0.0, offset=False, x0=[0.0, 0.0],
                         holdout=0.0)
    for k, v in truth.items():
        assert rel(res.params[k], v) < 1e-5, (k, res.params)


# ---- real-recording defects -------------------------------------------------------------------------

def test_jittered_irregular_stamps_command_held_between_them():
    rng = np.random.default_rng(4)
    t = np.cumsum(rng.uniform(0.3, 0.7, size=1000))  # 0.5 s +- 40 % jitter
    u = steps_command(t)
    rec = ivp_recording(t, u)
    res = ident.identify(rec, holdout=0.0, max_step_s=0.05)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-4, (k, res.params[k])
    assert abs(res.params["delay_s"] - 1.2) < 1e-3
    # what a grid-assuming fit would do instead: the same data on an assumed regular grid is biased
    grid = dict(rec, t=np.arange(t.size) * float(np.median(np.diff(t))) + t[0])
    off = ident.identify(grid, holdout=0.0, max_step_s=0.05)
    assert max(rel(off.params[k], TRUTH[k]) for k in KEYS) > 10 * max(rel(res.params[k], TRUTH[k]) for k in KEYS)


def test_gaps_in_the_stamps():
    t = np.arange(0.0, 500.0, 0.5)
    keep = ~(((t > 100) & (t < 130)) | ((t > 300) & (t < 360)))  # two logger stalls, the command still held
    t = t[keep]
    rec = ivp_recording(t, steps_command(t, 1))
    res = ident.identify(rec, holdout=0.0, max_step_s=0.05)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-4, (k, res.params[k])


def test_nan_and_missing_readings_are_skipped():
    rec = rig_recording()
    rng = np.random.default_rng(5)
    y = rec["y"].copy()
    y[rng.random(y.size) < 0.15] = np.nan
    y[1000:1200] = np.nan  # a dropout
    rec["y"] = y
    u = rec["u"].copy()
    u[2000] = np.nan  # a missing command: the previous one is still held
    u[2000] = u[1999]
    res = ident.identify(rec, holdout=0.0)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-6, (k, res.params[k])
    assert res.samples == int(np.isfinite(y).sum())


def test_missing_command_holds_the_last_one():
    rec = rig_recording()
    full = ident.identify(rec, holdout=0.0)
    u = rec["u"].copy()
    u[3001:3004] = np.nan
    rec2 = dict(rec, u=np.where(np.isnan(u), u[3000], u))
    rec_nan = dict(rec, u=u)
    a = ident.identify(rec2, holdout=0.0)
    b = ident.identify(rec_nan, holdout=0.0)
    for k in KEYS:
        assert a.params[k] == pytest.approx(b.params[k], rel=1e-9)
    assert full.success


def test_quantised_readings():
    res = ident.identify(rig_recording(quantization=0.2), holdout=0.0)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 0.01, (k, res.params[k])
    assert res.noise_std == pytest.approx(0.2 / math.sqrt(12), rel=0.15)  # the ADC step's uniform noise


def test_level_sensor_offset():
    res = ident.identify(rig_recording(offset=-2.5), holdout=0.0)
    assert res.params["offset"] == pytest.approx(-2.5, abs=1e-6)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-6


def test_outliers_are_dropped():
    rec = rig_recording(noise=0.2, seed=7)
    rng = np.random.default_rng(8)
    y = rec["y"].copy()
    idx = rng.choice(y.size, size=60, replace=False)
    y[idx] += rng.choice([-1, 1], size=idx.size) * rng.uniform(8, 20, size=idx.size)
    rec["y"] = y
    res = ident.identify(rec, holdout=0.0)
    kept = ident.identify(rec, holdout=0.0, outliers=None)
    assert res.outliers_dropped >= 60
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 0.01, (k, res.params[k])
    assert kept.noise_std > 2 * res.noise_std  # the spikes would have been taken as noise


def test_command_logged_before_saturation():
    rec = rig_recording(u_max=5.0)
    u = rec["u"].copy()
    sat = u >= 5.0 - 1e-12
    assert sat.sum() > 50  # the limit is reached
    rng = np.random.default_rng(9)
    u[sat] = 5.0 + rng.uniform(0.5, 6.0, size=int(sat.sum()))  # what the controller asked for
    rec["u"] = u
    res = ident.identify(rec, holdout=0.0, u_min=0.0, u_max=5.0)
    for k in KEYS:
        assert rel(res.params[k], TRUTH[k]) < 1e-6, (k, res.params[k])
    assert res.rig["u_max"] == 5.0
    unclipped = ident.identify(rec, holdout=0.0)
    assert unclipped.noise_std > 100 * max(res.noise_std, 1e-9)


# ---- honesty and refusals ---------------------------------------------------------------------------

def test_constant_command_is_refused():
    t = np.arange(0.0, 100.0, 0.1)
    with pytest.raises(ident.NotIdentifiableError, match="'u' is constant"):
        ident.identify({"t": t, "u": np.full(t.size, 4.0), "y": np.full(t.size, 10.0)})


def test_command_constant_after_the_limits_is_refused():
    t = np.arange(0.0, 100.0, 0.1)
    with pytest.raises(ident.NotIdentifiableError, match="constant"):
        ident.identify({"t": t, "u": 13 + np.sin(t), "y": np.full(t.size, 10.0)}, u_max=12.0)


def test_time_not_increasing_names_the_column():
    rec = rig_recording(duration=60)
    t = rec["t"].copy()
    t[100] = t[99]
    with pytest.raises(ValueError, match="time column 't' must increase strictly: row 100"):
        ident.identify(dict(rec, t=t))
    rec2 = dict(rec, time=rec["t"][::-1].copy())
    with pytest.raises(ValueError, match="'time'"):
        ident.identify(rec2, time="time")


def test_all_nan_column_names_the_column():
    rec = rig_recording(duration=60)
    with pytest.raises(ValueError, match="measured column 'y' has no finite value"):
        ident.identify(dict(rec, y=np.full(rec["y"].size, np.nan)))
    with pytest.raises(ValueError, match="command column 'u' has no finite value"):
        ident.identify(dict(rec, u=np.full(rec["u"].size, np.nan)))


def test_unknown_column_names_the_column():
    rec = rig_recording(duration=60)
    for kw, name in (({"output": "level"}, "level"), ({"command": "pump"}, "pump"), ({"time": "time_s"}, "time_s")):
        with pytest.raises(ValueError, match=f"no column '{name}' in the recording"):
            ident.identify(rec, **kw)


def test_bad_arguments_name_themselves():
    rec = rig_recording(duration=60)
    with pytest.raises(ValueError, match="unknown plant parameter 'C3'"):
        ident.identify(rec, free=["C3"])
    with pytest.raises(ValueError, match="'plant'"):
        ident.identify(rec, "tank")
    with pytest.raises(ValueError, match="'holdout'"):
        ident.identify(rec, holdout=1.5)
    with pytest.raises(ValueError, match="'u_max'"):
        ident.identify(rec, u_min=5.0, u_max=1.0)
    with pytest.raises(TypeError, match="'recording'"):
        ident.identify(42)
    with pytest.raises(ValueError, match="unknown signal 'x9'"):
        ident.identify(rec, measures=["x9"])


def test_sensor_gain_with_c1_c2_kp_is_flagged_not_identifiable():
    # y = g x2: (Kp, C1, C2, g) -> (g Kp, sqrt(g) C1, sqrt(g) C2, 1) gives the same readings (Eq. (1) scales)
    res = ident.identify(rig_recording(noise=0.1), holdout=0.0, gain=True)
    flagged = set(res.not_identifiable)
    assert "gain" in flagged and {"C1", "C2", "Kp_cm3_s_V"} & flagged
    good = ident.identify(rig_recording(noise=0.1), holdout=0.0)
    assert good.not_identifiable == []


def test_parameter_without_effect_is_flagged():
    # the levels stay far below the overflow height: the recording says nothing about it
    res = ident.identify(rig_recording(), holdout=0.0, free=["C1", "C2", "Kp_cm3_s_V", "height_cm"])
    assert res.not_identifiable == ["height_cm"]
    assert rel(res.params["C1"], TRUTH["C1"]) < 1e-6


def test_only_a_steady_state_flags_what_it_cannot_tell():
    # at rest (x0 the equilibrium of a constant command), a tiny command wiggle: only Kp/C2 shows
    p = ident.plant_preset("coupled_tank")
    p.update(TRUTH)
    u0 = 4.0
    q = p["Kp_cm3_s_V"] * u0
    x0 = [q * q / (p["b1_cm2"] * TRUTH["C1"]) ** 2 / (2 * p["g_cm_s2"]), q * q / (p["b2_cm2"] * TRUTH["C2"]) ** 2 / (2 * p["g_cm_s2"])]
    t = np.arange(0.0, 200.0, 0.1)
    u = u0 + 1e-6 * np.sin(t)
    y = ident.simulate_recording("coupled_tank", t, u, TRUTH, x0=x0)[:, 0]
    y = y + np.random.default_rng(1).normal(0, 0.05, t.size)
    res = ident.identify({"t": t, "u": u, "y": y}, holdout=0.0, delay=0.0, offset=False, x0=x0)
    assert set(res.not_identifiable) >= {"C1"}


# ---- validation, the rig file, the command ----------------------------------------------------------

def test_validation_on_held_out_data():
    res = ident.identify(rig_recording(noise=0.3, seed=2, duration=700.0), holdout=0.3)
    v = res.validate()
    assert res.fit_rows < len(v.t)
    assert v.fit_percent > 60
    assert v.fit_percent > v.baseline_fit_percent  # the nonlinear model beats the linear one
    assert v.acf[0] == pytest.approx(1.0)
    assert v.acf_band == pytest.approx(2.58 / math.sqrt(len(v.t) - res.fit_rows), rel=1e-9)
    assert v.acf_outside < 0.2  # white sensor noise: the residuals are nearly white
    assert "ARX" in v.baseline["name"]
    # a badly wrong model fails the same checks
    wrong = ident.identify(rig_recording(noise=0.3, seed=2, duration=700.0), holdout=0.3, free=["C1"],
                           fixed={"C2": 0.8})
    assert wrong.validation.fit_percent < v.fit_percent - 5
    assert wrong.validation.acf_outside > v.acf_outside


def test_validate_on_another_recording_and_figure(tmp_path):
    pytest.importorskip("matplotlib")
    res = ident.identify(rig_recording(noise=0.3, seed=2), holdout=0.0)
    other = rig_recording(noise=0.3, seed=11, duration=400.0)
    v = res.validate(other, figure=str(tmp_path / "v.png"))
    assert v.fit_percent > 70
    assert (tmp_path / "v.png").stat().st_size > 10000


def test_fit_percent_and_autocorrelation():
    y = np.array([1.0, 2.0, 3.0, 4.0])
    assert ident.fit_percent(y, y) == 100.0
    assert ident.fit_percent(y, np.full(4, 2.5)) == pytest.approx(0.0)
    e = np.random.default_rng(0).normal(size=5000)
    acf, band = ident.autocorrelation(e, 10)
    assert acf[0] == pytest.approx(1.0) and np.mean(np.abs(acf[1:]) > band) <= 0.2


def test_rig_toml_is_read_by_simulate_and_studies(tmp_path):
    res = ident.identify(rig_recording(noise=0.55, seed=4), holdout=0.2)
    path = res.save(str(tmp_path / "rig.toml"))
    text = open(path).read()
    assert text.startswith("# SPDX-License-Identifier: BSD-3-Clause")
    rig = ident.load_rig(path)
    assert rig.spec["plant.C1"] == pytest.approx(res.params["C1"])
    assert rig.spec["rig.delay_s"] == pytest.approx(res.params["delay_s"])
    # nf.simulate takes the identified plant and rig
    tr = nf.simulate(rig.plant(), nf.Nanfsmc(), nf.benchmark(1), rig.rig())
    assert len(tr.t_s) > 1000
    assert rig.plant().params["C1"] == pytest.approx(res.params["C1"])
    # the study layer reads the file: three controllers on the identified rig
    from nanfsmc import study

    specs, meta = study.from_file(path)
    assert sorted(s["controller"] for s in specs) == ["ansmc", "nanfsmc", "pid"]
    df = study.run(specs, progress=False)
    assert (df["error"] == "").all(), df["error"].tolist()
    assert (df["iae"] > 0).all()


def test_cli_identify_writes_rig_report_figure(tmp_path):
    pd = pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    from nanfsmc import cli

    rec = rig_recording(noise=0.3, seed=6)
    csv = tmp_path / "rec.csv"
    pd.DataFrame({"time": rec["t"], "pump_V": rec["u"], "level_cm": rec["y"]}).to_csv(csv, index=False)
    out = tmp_path / "id"
    rc = cli.main(["identify", str(csv), "--time", "time", "--command", "pump_V", "--output", "level_cm",
                   "--plant", "coupled_tank", "--out", str(out), "--quiet"])
    assert rc == 0
    assert {"rig.toml", "report.md", "validation.png"} <= set(os.listdir(out))
    report = (out / "report.md").read_text()
    assert "| C1 |" in report and "ARX" in report
    rc = cli.main(["identify", str(csv), "--output", "nope", "--out", str(out), "--quiet"])
    assert rc == 2


def test_cli_identify_parquet(tmp_path):
    pd = pytest.importorskip("pandas")
    pytest.importorskip("pyarrow")
    rec = rig_recording(duration=300.0)
    pq = tmp_path / "rec.parquet"
    pd.DataFrame(rec).to_parquet(pq)
    res = ident.identify(str(pq), holdout=0.0)
    assert rel(res.params["C2"], TRUTH["C2"]) < 1e-6


def test_public_functions_raise_clean_errors_on_odd_arguments():
    import itertools

    from nanfsmc import export

    odd = [None, 1, -1.5, float("nan"), "x", [], [1.0], {}, {"t": [1, 2]}, object(), True, np.zeros(3)]
    funcs = [ident.identify, ident.signals, ident.plant_preset, ident.simulate_recording, ident.fit_percent,
             ident.autocorrelation, ident.load_rig, ident.report, ident.recording_from_trace, ident.arx_fit,
             export.export_header, export.read_params]
    for f in funcs:
        for n in (1, 2):
            for args in itertools.product(odd, repeat=n):
                try:
                    f(*args)
                except (TypeError, ValueError):
                    pass


def test_quadruple_tank_two_commands_two_measured_columns():
    t = np.arange(0, 600, 0.5)
    rng = np.random.default_rng(0)
    u1 = 3 + rng.uniform(-1, 1, t.size // 60 + 1)[(t // 30).astype(int)]
    u2 = 3 + rng.uniform(-1, 1, t.size // 60 + 1)[(t // 45).astype(int)]
    truth = {"gamma1": 0.65, "gamma2": 0.6, "k1_cm3_Vs": 3.2}
    plant = "quadruple_tank_minimum_phase"
    sig = ident.simulate_recording(plant, t, np.column_stack([u1, u2]), truth, x0=[12.0, 12.0, 1.5, 1.5], delay_s=1.0)
    rec = {"t": t, "u1": u1, "u2": u2, "h1": sig[:, 0] + 0.3, "h2": sig[:, 1]}
    res = ident.identify(rec, plant, command=["u1", "u2"], output=["h1", "h2"], free=list(truth), holdout=0.2)
    for k, v in truth.items():
        assert rel(res.params[k], v) < 1e-6, (k, res.params)
    assert res.params["offset_h1"] == pytest.approx(0.3, abs=1e-6) and abs(res.params["offset_h2"]) < 1e-6
    assert res.params["x3_0"] == pytest.approx(1.5, rel=1e-6)  # an unmeasured upper tank
    assert res.validation.fit_percent > 99.9
    assert res.plant_object().params["gamma1"] == pytest.approx(0.65, rel=1e-6)


def test_noise_colour_from_the_residuals():
    sc = nf.Scenario(name="id", duration_s=600.0, reference=REFS, initial_state=[1.0, 2.0])
    rig = nf.Rig(Ts_s=0.1, substeps=4, delay_s=1.0, noise_std=0.3, noise_tau_s=1.0, seed=2, u_min=0.0, u_max=12.0)
    rec = ident.recording_from_trace(nf.simulate(nf.CoupledTank(**TRUTH), nf.Pid(), sc, rig))
    res = ident.identify(rec, holdout=0.0)
    assert res.noise_tau_s == pytest.approx(1.0, rel=0.3)
    assert res.rig["noise_tau_s"] == res.noise_tau_s
    assert res.noise_std == pytest.approx(0.3, rel=0.2)


def test_study_command_runs_rig_toml(tmp_path):
    pytest.importorskip("pandas")
    pytest.importorskip("pyarrow")
    from nanfsmc import cli

    res = ident.identify(rig_recording(noise=0.3, seed=5), holdout=0.0)
    path = res.save(str(tmp_path / "rig.toml"))
    rc = cli.main(["study", path, "--out", str(tmp_path / "study"), "--no-figures", "--quiet", "--no-progress"])
    assert rc == 0
    assert (tmp_path / "study" / "results.parquet").is_file()
