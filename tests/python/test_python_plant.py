# SPDX-License-Identifier: BSD-3-Clause
"""A plant written in Python, integrated by the rig in C++; Trace.to_pandas."""
import numpy as np
import pytest

import nanfsmc as nf


def tank_in_python(p=nf.CoupledTank()):
    """Eq. (1) of the paper written in NumPy (the C++ CoupledTank's equations, for the comparison)."""
    def rhs(x, u):
        q1 = p.b1_cm2 * p.C1 * np.sqrt(2 * p.g_cm_s2 * max(x[0], 0.0))  # cascade: tank 1 drains into tank 2
        q2 = p.b2_cm2 * p.C2 * np.sqrt(2 * p.g_cm_s2 * max(x[1], 0.0))
        return [(p.Kp_cm3_s_V * u[0] - q1) / p.A1_cm2, (q1 - q2) / p.A2_cm2]

    return nf.PythonPlant(rhs, lambda x: x[1], state_dim=2, output_unit="cm", input_unit="V")


def test_python_plant_runs_on_the_rig():
    sc = nf.Scenario(reference=[(0, 10), (20, 14)], duration_s=40)
    c_py, c_cpp = nf.Nanfsmc(), nf.Nanfsmc()
    a = nf.simulate(tank_in_python(), c_py, sc, nf.Rig(noise_std=0.1, delay_s=0.5))
    b = nf.simulate(nf.CoupledTank(), c_cpp, sc, nf.Rig(noise_std=0.1, delay_s=0.5))
    assert a.output_unit == "cm" and len(a) == len(b)
    # the same equations, apart from the C++ plant's overflow projection (not reached here)
    np.testing.assert_allclose(a.output_true, b.output_true, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.command, b.command, rtol=0, atol=1e-9)


def test_python_plant_mimo_and_errors():
    qt = nf.QuadrupleTank()
    pp = nf.PythonPlant(lambda x, u: qt.derivative(x, u), lambda x: qt.output(x), state_dim=4, input_dim=2, output_dim=2)
    sc = nf.qts_benchmark(0.02)
    a = nf.simulate(pp, nf.MimoNanfsmc(), sc, nf.qts_rig())
    b = nf.simulate(qt, nf.MimoNanfsmc(), sc, nf.qts_rig())
    np.testing.assert_allclose(a.command, b.command, rtol=0, atol=1e-9)
    with pytest.raises(TypeError, match="'rhs' must be a callable"):
        nf.PythonPlant(1, lambda x: x, state_dim=1)
    with pytest.raises(ValueError, match="'state_dim' must be in 1..8"):
        nf.PythonPlant(lambda x, u: x, lambda x: x[0], state_dim=9)
    bad = nf.PythonPlant(lambda x, u: [0.0], lambda x: x[0], state_dim=2)
    with pytest.raises(ValueError, match=r"PythonPlant.rhs: argument 'return value' must have shape \(2,\)"):
        nf.simulate(bad, nf.Pid(), nf.Scenario(reference=[(0, 1)], duration_s=1))

    def boom(x, u):
        raise RuntimeError("the user's model failed")

    with pytest.raises(RuntimeError, match="the user's model failed"):
        nf.simulate(nf.PythonPlant(boom, lambda x: x[0], state_dim=1), nf.Pid(), nf.Scenario(reference=[(0, 1)], duration_s=1))


def test_trace_to_pandas():
    pd = pytest.importorskip("pandas")
    tr = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.Scenario(reference=[(0, 10)], duration_s=2))
    df = tr.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == len(tr) and df.index.name == "t_s"
    assert [f"w{j}" for j in range(15)] == [c for c in df.columns if c.startswith("w")]
    np.testing.assert_array_equal(df["w14"], tr.w[:, 14])
    np.testing.assert_array_equal(df["command"], tr.command)
    m = nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), nf.qts_benchmark(0.01), nf.qts_rig()).to_pandas()
    assert {"reference_0", "reference_1", "command_1", "w1_14"} <= set(m.columns)


@pytest.mark.parametrize("state_dim", range(1, 9))
def test_a_python_plant_takes_an_initial_state_of_its_own_size(state_dim):
    seen = []

    def rhs(x, u):
        seen.append(len(x))
        return -0.1 * x

    plant = nf.PythonPlant(rhs, lambda x: x[-1], state_dim=state_dim)
    x0 = [1.0 + i for i in range(state_dim)]
    tr = nf.simulate(plant, nf.Pid(), nf.Scenario(reference=[(0.0, 0.0)], duration_s=1.0, initial_state=x0))
    assert tr.output_true[0] == x0[-1]
    assert set(seen) == {state_dim}
    for n in (state_dim + 1,):
        with pytest.raises(ValueError, match=r"initial_state.*state_dim"):
            nf.simulate(plant, nf.Pid(), nf.Scenario(reference=[(0.0, 0.0)], duration_s=1.0, initial_state=[0.5] * n))


def test_a_python_plant_whose_state_goes_non_finite_stops_with_an_error_naming_the_time_and_state():
    """x' = x^2 from x(0) = 1 blows up at t = 1 s: the run stops there, it does not return NaN outputs."""
    plant = nf.PythonPlant(lambda x, u: x * x, lambda x: x[0], state_dim=1)
    sc = nf.Scenario(reference=[(0.0, 1.0)], duration_s=200.0, initial_state=[1.0])
    with pytest.raises(ValueError) as e:
        nf.simulate(plant, nf.Pid(), sc)
    msg = str(e.value)
    assert msg.startswith(("simulate(): the PythonPlant's state is not finite at t = ",
                           "simulate(): PythonPlant.rhs returned a non-finite dx/dt = [inf] at t = ")), msg
    t = float(msg.split("at t = ")[1].split(" s")[0])
    assert 0.9 <= t <= 1.1, msg
    assert "x = [" in msg and ("inf" in msg or "nan" in msg), msg


def test_a_python_plant_whose_rhs_or_output_returns_nan_is_named():
    nan_rhs = nf.PythonPlant(lambda x, u: [np.nan] if x[0] > 0.5 else [1.0], lambda x: x[0], state_dim=1)
    with pytest.raises(ValueError, match=r"simulate\(\): PythonPlant.rhs returned a non-finite dx/dt = \[nan\] at "
                                         r"t = 0\.[45]\d* s: x = \[0\.[45]"):
        nf.simulate(nan_rhs, nf.Pid(), nf.Scenario(reference=[(0.0, 1.0)], duration_s=10.0))
    nan_out = nf.PythonPlant(lambda x, u: [1.0], lambda x: np.nan if x[0] > 0.25 else x[0], state_dim=1)
    with pytest.raises(ValueError, match=r"simulate\(\): PythonPlant.output returned a non-finite y = \[nan\] at "
                                         r"t = 0\.2\d* s: x = \[0\.2"):
        nf.simulate(nan_out, nf.Pid(), nf.Scenario(reference=[(0.0, 1.0)], duration_s=10.0))
