# SPDX-License-Identifier: BSD-3-Clause
"""python-control: a controller as a discrete NonlinearIOSystem gives the trace of nf.simulate on
the same discretized plant; the quadruple-tank linearization as control.ss."""
import numpy as np
import pytest

import nanfsmc as nf

ct = pytest.importorskip("control")
from nanfsmc import control as nfc  # noqa: E402


@pytest.mark.parametrize("make", [nf.Nanfsmc, nf.Ansmc, lambda: nf.Pid(case=3)])
def test_siso_closed_loop_is_the_simulate_trace(make):
    Ts, n = 0.01, 1200
    sc = nf.Scenario(reference=[(0, 10), (4, 14)], duration_s=n * Ts)
    c = make()
    for _ in range(30):  # a controller with some history: its state is the system's initial state
        c.step(3.0, 1.0, Ts)
    sys, x0 = nfc.closed_loop(c, nf.CoupledTank(), Ts)
    T = np.arange(n) * Ts
    resp = ct.input_output_response(sys, T, sc.reference_at(T), x0)
    tr = nf.simulate(nf.CoupledTank(), c, sc)  # c itself: the adapter worked on a copy
    np.testing.assert_allclose(resp.outputs[1], tr.command, rtol=0, atol=1e-12)
    np.testing.assert_allclose(resp.outputs[0], tr.output_true, rtol=0, atol=1e-12)


def test_mimo_closed_loop_is_the_simulate_trace():
    Ts, n = 0.01, 600
    sc = nf.qts_benchmark(0.05)
    c = nf.MimoNanfsmc()
    sys, x0 = nfc.closed_loop(c, nf.QuadrupleTank(), Ts)
    T = np.arange(n) * Ts
    R = np.vstack([sc.reference_at(T, 0), sc.reference_at(T, 1)])
    resp = ct.input_output_response(sys, T, R, x0)
    tr = nf.simulate(nf.QuadrupleTank(), c, sc, nf.Rig(u_max=10.0))  # no delay, no noise
    np.testing.assert_allclose(resp.outputs[2:4].T, tr.command[:n], rtol=0, atol=1e-12)


def test_controller_system_state_round_trip():
    c = nf.Nanfsmc()
    c.step(10.0, 1.0, 0.01)
    sys = nfc.controller_iosystem(c, 0.01)
    x0 = nfc.initial_state(sys)
    assert sys.nstates == len(x0) == 15 + 3 + 3 + 5 and sys.ninputs == 2 and sys.noutputs == 1
    layout = nfc.state_layout(c.state())
    back = nfc.unpack(x0, layout, c.state())
    for k, v in c.state().items():
        np.testing.assert_array_equal(back[k], v)
    u_sys = sys._out(0.0, x0, [10.0, 2.0])
    u_ctrl = c.step(10.0, 2.0, 0.01)[0]
    assert u_sys[0] == u_ctrl


def test_linearization_as_state_space():
    lin = nf.quadruple_tank_linearize(nf.quadruple_tank_params("P+"), nf.quadruple_tank_v0("P+"))
    sys = nfc.linearization_ss(lin)
    np.testing.assert_allclose(ct.dcgain(sys), lin.dc_gain, rtol=1e-12)
    s = 0.3j
    np.testing.assert_allclose(sys(s), lin.transfer_matrix(s), rtol=1e-10)
    zeros = np.sort_complex(ct.zeros(sys) if hasattr(ct, "zeros") else sys.zeros())
    np.testing.assert_allclose(zeros, np.sort_complex(lin.transmission_zeros), rtol=1e-8)
