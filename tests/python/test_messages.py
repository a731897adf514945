# SPDX-License-Identifier: BSD-3-Clause
"""Errors that help: a call that fits no signature says what fits (never pybind11's overload dump),
names the argument as the user wrote it, and what it expects; values that would be silently
truncated, wrapped or misread are refused with a named error."""
import inspect
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest

import nanfsmc as nf

SHORT = nf.Scenario(reference=[(0.0, 10.0)], duration_s=2.0)


def one_line(e: pytest.ExceptionInfo) -> str:
    msg = str(e.value)
    assert "\n" not in msg and "incompatible" not in msg and "Invoked with" not in msg, msg
    assert len(msg) < 700, msg
    return msg


# ---- what fits, instead of the overload dump ------------------------------------------------------

def test_simulate_with_a_controller_the_plant_does_not_take_says_which_plant_takes_which():
    with pytest.raises(TypeError) as e:
        nf.simulate(nf.CoupledTank(), nf.MimoNanfsmc(), SHORT)
    msg = one_line(e)
    assert msg.startswith("simulate(): a CoupledTank plant takes controller Nanfsmc, Ansmc or Pid, got MimoNanfsmc")
    assert "QuadrupleTank -> MimoNanfsmc, MimoAnsmc, DecentralizedPid, MimoNanfsmcCross" in msg
    with pytest.raises(TypeError) as e:
        nf.simulate(nf.QuadrupleTank(), nf.Pid(), SHORT)
    assert "a QuadrupleTank plant takes controller MimoNanfsmc" in one_line(e)


def test_simulate_with_something_that_is_no_plant_names_the_plants():
    with pytest.raises(TypeError) as e:
        nf.simulate("tank", nf.Pid(), SHORT)
    assert one_line(e) == ("simulate(): argument 'plant' must be CoupledTank, DcMotorArm, QuadrupleTank or "
                           "PythonPlant, got str 'tank'")
    with pytest.raises(TypeError) as e:
        nf.simulate(nf.CoupledTank(), nf.Pid(), "benchmark1")
    assert "argument 'scenario' must be Scenario, got str 'benchmark1'" in one_line(e)


def test_simulate_with_an_unknown_keyword_lists_the_valid_ones():
    with pytest.raises(TypeError) as e:
        nf.simulate(nf.CoupledTank(), nf.Pid(), SHORT, max_trace_byte=10)
    assert one_line(e) == ("simulate() got an unexpected keyword argument 'max_trace_byte' "
                           "(valid: plant, controller, scenario, rig, max_trace_bytes)")


@pytest.mark.parametrize("call, exc, message", [
    (lambda: nf.Nanfsmc(0.012), TypeError,
     "Nanfsmc() takes keyword arguments only, got 1 positional argument (float 0.012); its keywords: k1, k_e2,"),
    (lambda: nf.Rig(0.01), TypeError, "Rig() takes keyword arguments only, got 1 positional argument (float 0.01)"),
    (lambda: nf.CoupledTank(1, 2), TypeError, "CoupledTank() takes keyword arguments only, got 2 positional"),
    (lambda: nf.Pid(3), TypeError, "Pid() takes keyword arguments only"),
    (lambda: nf.Scenario(), TypeError, "Scenario(): argument 'reference' is required"),
    (lambda: nf.Scenario([(0, 1)]), TypeError, "Scenario() takes keyword arguments only"),
    (lambda: nf.Pid().step(10, 8), TypeError, "Pid.step() missing required argument 'dt_s'"),
    (lambda: nf.Nanfsmc().step(10, 8, 0.01, 4), TypeError,
     "Nanfsmc.step() takes at most 3 positional arguments (reference, measurement, dt_s), got 4"),
    (lambda: nf.Nanfsmc().step(reference=1, measurment=2, dt_s=0.01), TypeError,
     "Nanfsmc.step() got an unexpected keyword argument 'measurment' (valid: reference, measurement, dt_s)"),
    (lambda: nf.paper_rig("1"), TypeError, "paper_rig(): argument 'delay_s' must be a real number, got str"),
    (lambda: nf.paper_rig(seed=-1), ValueError, "paper_rig(): argument 'seed' is out of range: -1"),
    (lambda: nf.qts_rig(seed=2**64), ValueError, "qts_rig(): argument 'seed' is out of range"),
    (lambda: nf.dc_motor_arm_rig(1.5), TypeError, "dc_motor_arm_rig(): argument 'seed' must be an integer"),
    (lambda: nf.CoupledTank().step_zoh([0, 0], 1.0, 0.01, 2**31), ValueError,
     "CoupledTank.step_zoh(): argument 'substeps' must be in 1..2147483647, got 2147483648"),
    (lambda: nf.CoupledTank().step_zoh([0, 0], 1.0, "0.01"), TypeError,
     "CoupledTank.step_zoh(): argument 'dt_s' must be a real number, got str"),
    (lambda: nf.CoupledTank().steady_voltage_V("10"), TypeError,
     "CoupledTank.steady_voltage_V(): argument 'level2_cm' must be a real number, got str '10'"),
    (lambda: nf.CalibrationGrid.standard(3), TypeError, "CalibrationGrid.standard() takes no arguments, got 1"),
])
def test_a_call_that_fits_no_signature_names_the_argument(call, exc, message):
    with pytest.raises(exc) as e:
        call()
    assert message in one_line(e)


def test_to_csv_takes_any_path(tmp_path):
    import pathlib

    tr = nf.simulate(nf.CoupledTank(), nf.Pid(), SHORT)
    tr.to_csv(tmp_path / "a.csv")
    tr.to_csv(str(tmp_path / "b.csv"))
    assert pathlib.Path(tmp_path / "a.csv").read_text() == pathlib.Path(tmp_path / "b.csv").read_text()
    with pytest.raises(TypeError, match="Trace.to_csv\\(\\): argument 'path' must be a path \\(str or os.PathLike\\)"):
        tr.to_csv(3)


def test_the_long_calls_show_no_internal_argument():
    for f in (nf.paper_study, nf.calibrate, nf.qts_table, nf.run_batch):
        assert "control" not in inspect.signature(f).parameters, f
    # the compiled calls that take the internal BatchControl are private to the module
    for name in ("run_batch", "calibrate", "paper_study", "qts_table"):
        assert not hasattr(nf._core, name) and hasattr(nf._core, "_" + name)


def test_a_mismatch_inside_a_call_is_not_taken_for_the_call_s_own():
    def rhs(x, u):
        nf._core.improvement_pct("a", 1.0)  # a compiled call's mismatch inside a callback: reported as it is

    plant = nf.PythonPlant(rhs, lambda x: float(x[0]), state_dim=1)
    with pytest.raises(TypeError, match="improvement_pct\\(\\): incompatible function arguments"):
        nf.simulate(plant, nf.Pid(), SHORT)


def test_results_and_other_errors_pass_through_unchanged():
    c = nf.Pid()
    u, s = c.step(10.0, 8.0, 0.01)
    assert u > 0 and s == nf.Status(0)
    with pytest.raises(TypeError, match="'measurement' must be a real number"):
        c.step(1.0, "0", 0.01)  # the binding's own message
    assert nf.simulate.__doc__ == nf._core.simulate.__doc__
    assert pickle.loads(pickle.dumps(nf.simulate)) is nf.simulate  # e.g. submitted to a process pool
    assert pickle.loads(pickle.dumps(nf.Pid.step)) is nf.Pid.step


# ---- the names in messages -------------------------------------------------------------------------

def test_a_guard_error_names_the_keyword():
    with pytest.raises(ValueError) as e:
        nf.Nanfsmc(guard_measurement_min=5.0, guard_measurement_max=1.0)
    assert "invalid argument 'guard_measurement_max' = 1: must be > guard_measurement_min" in str(e.value)
    with pytest.raises(ValueError, match="'guard_hold_timeout_s'"):
        nf.Pid(guard_hold_timeout_s=-1.0)
    with pytest.raises(ValueError, match=r"'channel\[1\].guard_reference_max'"):
        nf.MimoNanfsmc(channel=[{}, {"guard_reference_min": 5.0, "guard_reference_max": 1.0}])


def test_step_zoh_names_substeps_and_dt_separately():
    p = nf.CoupledTank()
    with pytest.raises(ValueError, match="argument 'substeps' must be in 1..2147483647, got 0"):
        p.step_zoh([0, 0], 1.0, 0.01, substeps=0)
    with pytest.raises(ValueError, match="argument 'dt_s' must be finite and > 0, got 0"):
        p.step_zoh([0, 0], 1.0, 0.0)
    with pytest.raises(TypeError, match="argument 'substeps' must be an integer, got float"):
        p.step_zoh([0, 0], 1.0, 0.01, substeps=2.0)


@pytest.mark.parametrize("pairing, exc, message", [
    ((math.nan, 1), TypeError, r"MimoNanfsmc\(\): argument 'pairing\[0\]' must be an integer, got float"),
    ((1.9, 0.2), TypeError, r"argument 'pairing\[0\]' must be an integer, got float"),
    ((0,), ValueError, r"argument 'pairing' must hold 2 plant inputs, got 1"),
    ("01", TypeError, r"argument 'pairing' must be a sequence of 2 integers, got str"),
    ((0, 2**40), ValueError, r"argument 'pairing\[1\]' is out of range: 1099511627776"),
])
def test_pairing_takes_integers_only(pairing, exc, message):
    with pytest.raises(exc, match=message) as e:
        nf.MimoNanfsmc(pairing=pairing)
    assert "2.147" not in str(e.value) and "-2147483648" not in str(e.value)


def test_pairing_of_integers_is_taken():
    assert nf.MimoNanfsmc(pairing=(1, 0)).params["pairing"] == (1, 0)
    assert nf.MimoNanfsmc(pairing=np.array([1, 0])).params["pairing"] == (1, 0)


# ---- values no longer silently accepted ------------------------------------------------------------

@pytest.mark.parametrize("seed", [0, 1, 2**53 + 1, 2**60, 2**60 + 1, 2**63 - 1, 2**63, 2**64 - 1])
def test_a_seed_is_any_uint64_exactly(seed):
    r = nf.Rig(seed=seed, noise_std=0.1)
    assert r.seed == seed and type(r.seed) is int
    assert pickle.loads(pickle.dumps(r)).seed == seed
    assert nf.Rig(**r.params).seed == seed
    assert r.replace(delay_s=0.5).seed == seed


@pytest.mark.parametrize("seed", [-1, 2**64, 2**70])
def test_a_seed_outside_uint64_is_refused(seed):
    with pytest.raises(ValueError, match=f"Rig\\(\\): argument 'seed' is out of range: {seed} \\(0..18446744073709551615\\)"):
        nf.Rig(seed=seed)


def test_neighbouring_seeds_give_different_noise():
    def noise(seed):
        return nf.simulate(nf.CoupledTank(), nf.Pid(), SHORT, nf.Rig(noise_std=0.1, seed=seed)).output_measured.copy()

    assert not np.array_equal(noise(2**60), noise(2**60 + 1))
    assert not np.array_equal(noise(2**64 - 1), noise(2**64 - 2))
    assert np.array_equal(noise(2**60 + 1), noise(2**60 + 1))


def test_a_seed_is_exact_in_the_rig_presets_and_specs():
    assert nf.paper_rig(seed=2**64 - 1).seed == 2**64 - 1
    assert nf.qts_rig(seed=2**60 + 1).seed == 2**60 + 1
    spec = {"controller": "pid", "scenario.time_scale": 0.01, "rig.noise_std": 0.1}
    a, b, c = nf.run_batch([{**spec, "rig.seed": 2**60}, {**spec, "rig.seed": 2**60 + 1},
                            {**spec, "rig.seed": 2**64}])
    assert a["error"] == b["error"] == "" and a["iae_measured"] != b["iae_measured"]
    assert "rig.seed" in c["error"] and "out of range" in c["error"]


def test_a_bool_is_no_number_in_a_spec():
    rows = nf.run_batch([{"controller": "pid", "scenario.time_scale": 0.01, "rig.delay_s": True},
                         {"controller": "pid", "scenario.time_scale": True},
                         {"controller": "nanfsmc", "scenario.time_scale": 0.01, "controller.clip_normalized": True},
                         {"plant": "quadruple_tank_minimum_phase", "controller": "pid", "scenario": "benchmark",
                          "scenario.time_scale": 0.01,
                          "controller.channel[1].kp": False}])
    assert "delay_s = true: must be a number, got a bool" in rows[0]["error"]
    assert "scenario.time_scale = true: must be a number, got a bool" in rows[1]["error"]
    assert rows[2]["error"] == ""  # a flag takes a bool
    assert "channel[1]: invalid parameter kp = false: must be a number, got a bool" in rows[3]["error"]


@pytest.mark.parametrize("value", [np.array("12.5"), np.str_("12.5"), np.array(["12.5"]), np.array(True),
                                   np.array(12.5 + 0j), np.array(None, dtype=object), b"12.5"])
def test_a_string_or_non_numeric_array_is_no_number(value):
    c = nf.Pid()
    with pytest.raises(TypeError, match="Pid.step\\(\\): argument 'reference' must be a real number"):
        c.step(value, 8.0, 0.01)
    with pytest.raises(TypeError, match="argument 'k1' must be a real number"):
        nf.Nanfsmc(k1=value)
    assert nf.Pid().step(np.array(12.5), 8.0, 0.01)[0] == nf.Pid().step(12.5, 8.0, 0.01)[0]  # a 0-d number array


def test_paper_study_runs_takes_the_seeds_paper_study_takes():
    assert nf.paper_study_runs(quick=True, seeds=2) > 0
    for bad in (-1, 0, 1001):
        with pytest.raises(ValueError, match=f"paper_study_runs\\(\\): argument 'seeds' must be in 1..1000, got {bad}"):
            nf.paper_study_runs(seeds=bad)
    with pytest.raises(TypeError, match="argument 'seeds' must be an integer"):
        nf.paper_study_runs(seeds=2.0)


@pytest.mark.parametrize("cls", [nf.Rig, nf.CoupledTank, nf.DcMotorArm, nf.QuadrupleTank])
def test_parameter_objects_are_equal_by_their_params(cls):
    a, b = cls(), cls()
    assert a == b and not (a != b) and hash(a) == hash(b) and len({a, b}) == 1
    assert cls(**a.params) == a and pickle.loads(pickle.dumps(a)) == a
    key = next(k for k, v in a.params.items() if isinstance(v, float) and v > 0)
    c = a.replace(**{key: a.params[key] * 1.5})
    assert c != a and a != c
    assert (a == "x") is False and a != 3


@pytest.mark.parametrize("cls", [nf.Nanfsmc, nf.Ansmc, nf.Pid, nf.MimoNanfsmc, nf.DecentralizedPid, nf.MimoNanfsmcCross])
def test_controllers_are_equal_by_params_and_state(cls):
    import copy

    a = cls()
    assert a == cls() and cls(**a.params) == a and copy.copy(a) == a and pickle.loads(pickle.dumps(a)) == a
    b = copy.copy(a)
    y = 8.0 if a.params.get("channel") is None else [8.0, 9.0]
    r = 10.0 if a.params.get("channel") is None else [10.0, 11.0]
    b.step(r, y, 0.01)
    assert b != a  # the state differs
    a.step(r, y, 0.01)
    assert a == b  # the same steps, the same state
    with pytest.raises(TypeError, match="unhashable"):
        hash(a)
    assert (a == "x") is False


# ---- MIMO scenarios from Python ---------------------------------------------------------------------

def test_a_mimo_scenario_built_in_python_runs_on_the_quadruple_tank():
    sc = nf.Scenario(references=[[(0.0, 10.0), (20.0, 12.0)], [(0.0, 11.0)]], duration_s=40.0,
                     disturbances=[(30.0, 2, 1.0)], name="two levels")
    assert sc.channels == 2 and sc.references == [[(0.0, 10.0), (20.0, 12.0)], [(0.0, 11.0)]]
    assert sc.reference_at(25.0, channel=0) == 12.0 and sc.reference_at(25.0, channel=1) == 11.0
    tr = nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), sc, nf.qts_rig(noise_std=0.0, delay_s=0.0))
    assert tr.channels == 2 and tr.reference.shape == (len(tr), 2)
    t = tr.t_s
    assert np.all(tr.reference[t < 20, 0] == 10.0) and np.all(tr.reference[t >= 20, 0] == 12.0)
    assert np.all(tr.reference[:, 1] == 11.0) and np.all(np.isfinite(tr.command))
    # the same as the C++ benchmark's scenario, rebuilt from its references
    q = nf.qts_benchmark(time_scale=0.02)
    rebuilt = nf.Scenario(references=q.references, disturbances=q.disturbances, duration_s=q.duration_s,
                          initial_state=q.initial_state if len(q.initial_state) else None)
    r1 = nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), q, nf.qts_rig())
    r2 = nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), rebuilt, nf.qts_rig())
    assert np.array_equal(r1.output_true, r2.output_true)


@pytest.mark.parametrize("kw, exc, message", [
    (dict(reference=[(0, 1)], references=[[(0, 1)]]), TypeError, "give 'reference' or 'references', not both"),
    (dict(references=[]), ValueError, "'references' must hold one reference per output channel, got none"),
    (dict(references=[(0, 1)]), ValueError, r"'references\[0\]' must be a sequence of \(t_s, value\) pairs"),
    (dict(references="ab"), TypeError, "'references' must be a sequence"),
])
def test_a_bad_mimo_scenario_names_the_argument(kw, exc, message):
    with pytest.raises(exc, match=message):
        nf.Scenario(**kw)


def test_a_mimo_scenario_on_a_siso_plant_is_refused_by_name():
    sc = nf.Scenario(references=[[(0.0, 10.0)], [(0.0, 11.0)]], duration_s=2.0)
    with pytest.raises(ValueError, match="reference.size"):
        nf.simulate(nf.CoupledTank(), nf.Pid(), sc)


def test_the_trace_memory_error_names_what_exists():
    with pytest.raises(ValueError) as e:
        nf.simulate(nf.CoupledTank(), nf.Pid(), SHORT, max_trace_bytes=10)
    msg = str(e.value)
    assert "keep_trace=False" not in msg and "run_batch(specs)" in msg and "without 'keep_trace'" in msg
    assert "keep_trace" not in inspect.signature(nf.run_batch).parameters  # a spec key, not a keyword


# ---- studies ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("dist, message", [
    (("uniform", 0.6), r"\('uniform', lo, hi\) takes 2 arguments after the kind, got 1"),
    (("normal", 1, 2, 3), r"\('normal', mean, std\) takes 2 arguments after the kind, got 3"),
    (("uniform", "a", 1), r"argument 'lo' must be a finite number, got 'a'"),
    (("uniform", 1, math.nan), r"argument 'hi' must be a finite number, got nan"),
    (("uniform", 2, 1), r"lo must be <= hi"),
    (("integers", 1, 2.5), r"argument 'hi' must be an integer, got 2.5"),
    (("loguniform", 0, 1), r"must be > 0"),
    (("normal", 1, -1), r"argument 'std' must be >= 0"),
    (("choice", "pid"), r"\('choice', values\) takes a sequence of values.*got 'pid'"),
    (("choice", []), r"needs at least one value"),
    (("choice",), r"takes 1 argument after the kind, got 0"),
    ("uniform", r"must be a sequence \(kind, ...\)"),
    (("beta", 1, 2), r"unknown distribution 'beta'"),
])
def test_random_draws_names_the_distribution_and_its_arguments(dist, message):
    from nanfsmc import study

    with pytest.raises(ValueError, match=message) as e:
        study.random_draws({}, {"plant.C1": dist}, 2, seed=0)
    assert "'plant.C1'" in str(e.value)


def test_random_draws_choice_draws_whole_values():
    from nanfsmc import study

    d = study.random_draws({}, {"controller": ("choice", ["pid", "nanfsmc"])}, 20, seed=1)
    assert {s["controller"] for s in d} == {"pid", "nanfsmc"}


def test_run_refuses_an_empty_out(tmp_path, monkeypatch):
    pytest.importorskip("pandas")
    from nanfsmc import study

    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match="run\\(\\): argument 'out' must be a directory path, got ''"):
        study.run([{"controller": "pid", "scenario.time_scale": 0.01}], out="", progress=False)
    with pytest.raises(TypeError, match="argument 'out' must be a directory path"):
        study.run([], out=3, progress=False)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("text, where, problem", [
    ('name = "x"\n[base]\nplant = "coupled_tank\n', ":3:", "invalid TOML"),
    ('[base]\nplant = "coupled_tank"\n[random]\nn = 2\nseed = 1\n"plant.C1" = ["uniform", 0.6]\n', ":6:",
     "('uniform', lo, hi) takes 2 arguments after the kind, got 1"),
    ('[random]\nn = 2\nseed = 1\n"controller" = ["choice", "pid"]\n', ":4:", "takes a sequence of values"),
    ('[grid]\ncontroller = "pid"\n', ":2:", "[grid] 'controller' must be a list of values"),
    ('[bogus]\nx = 1\n', ":1:", "unknown table(s) ['bogus']"),
    ('[random]\nn = 2\n', ":1:", "[random] needs n and seed"),
    ('[base]\n"rig.delay_s" = [1, 2]\n', ":1:", "'rig.delay_s' must be a number, a bool or a str"),
])
def test_a_bad_study_file_is_one_line_with_file_line_and_problem(tmp_path, text, where, problem):
    from nanfsmc import cli, study

    f = tmp_path / "bad.toml"
    f.write_text(text)
    with pytest.raises(study.StudyFileError) as e:
        study.from_file(str(f))
    assert str(e.value).startswith(f"{f}{where}") and problem in str(e.value) and "\n" not in str(e.value)
    r = subprocess.run([sys.executable, "-m", "nanfsmc", "study", str(f), "--out", str(tmp_path / "o"),
                        "--no-figures", "--no-progress"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert r.stderr.strip().splitlines() == [f"nanfsmc study: error: {e.value}"]
    assert cli.main(["study", str(f), "--out", str(tmp_path / "o"), "--no-figures", "--no-progress"]) == 2
