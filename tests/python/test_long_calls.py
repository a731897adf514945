# SPDX-License-Identifier: BSD-3-Clause
"""Long calls from Python: Ctrl-C stops every long call within 0.5 s, also when one sample is long
(many RK4 sub-steps, a tiny Ts, a slow Python plant), and the process then exits at once; a
controller that simulate() runs is locked against other threads, the trace's memory is checked
before it is recorded, and the trace keeps all 16 Status bits."""
import copy
import csv
import select
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import nanfsmc as nf

LONG = "nf.Scenario(reference=[(0.0, 10.0)], duration_s=1e6)"  # 1e8 samples: minutes of work
KILO = "nf.Scenario(reference=[(0.0, 10.0)], duration_s=1000.0)"
TINY_TS = "{'plant': 'coupled_tank', 'controller': 'pid', 'scenario': 'benchmark1', 'rig.Ts_s': 1e-6}"
SLOW_RHS = """
import numpy as np
def rhs(x, u):
    np.linalg.svd(np.ones((120, 120)))  # a few ms in C, no bytecode
    return [0.01 * (float(u[0]) - x[0])]
"""

#: Every long call, each with a sample (or a run) made expensive: many RK4 sub-steps, a tiny Ts, a slow
#: Python plant. (setup, call): the call must raise KeyboardInterrupt within 0.5 s of SIGINT. The
#: setup imports what the call would import (pandas, optuna), so that SIGINT falls inside the call.
LONG_CALLS = {
    "simulate SISO, 1e8 samples": ("", f"nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), {LONG}, nf.Rig(record_every=100000))"),
    "simulate MIMO, 1e8 samples": ("", "nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), nf.qts_benchmark(1000.0), "
                                       "nf.Rig(record_every=100000))"),
    "simulate SISO, substeps 1e5": ("", f"nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), {KILO}, nf.Rig(substeps=10**5))"),
    "simulate SISO, substeps 1e9": ("", f"nf.simulate(nf.CoupledTank(), nf.Pid(), {KILO}, nf.Rig(substeps=10**9))"),
    "simulate MIMO, substeps 1e9": ("", "nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), nf.qts_benchmark(), "
                                        "nf.Rig(substeps=10**9))"),
    "simulate PythonPlant, slow rhs": (SLOW_RHS, f"nf.simulate(nf.PythonPlant(rhs, lambda x: x[0], state_dim=1), "
                                                 f"nf.Pid(), {KILO})"),
    "simulate PythonPlant, substeps 1e9": ("", "nf.simulate(nf.PythonPlant(lambda x, u: -x, lambda x: x[0], "
                                               f"state_dim=1), nf.Pid(), {KILO}, nf.Rig(substeps=10**9))"),
    "run_batch, Ts 1e-6": ("", f"nf.run_batch([{TINY_TS}])"),
    "run_batch, 2 threads": ("", f"nf.run_batch([{TINY_TS}] * 4, threads=2)"),
    "study.run, local": ("import pandas, nanfsmc.study as study", f"study.run([{TINY_TS}, {{**{TINY_TS}, 'rig.seed': 2}}], "
                                                           "threads=1, progress=False)"),
    "qts_run, substeps 1e9": ("", "nf.qts_run('P-', rig=nf.qts_rig().replace(substeps=10**9))"),
    "paper_study": ("", "nf.paper_study(quick=True, seeds=1, threads=1)"),
    "calibrate": ("", "nf.calibrate(threads=1)"),
    "qts_table": ("", "nf.qts_table(threads=1)"),
    "tune_controller, Ts 1e-5": ("import optuna, nanfsmc.tuning as tuning",
                                 "tuning.tune_controller('nanfsmc', tuning.core_evaluator(1), trials=50, "
                                 "rig={'rig.Ts_s': 1e-5})"),
}


def _interrupt(tmp_path, setup: str, call: str, *, wait_s: float = 1.0, prologue: str = "", epilogue: str = ""):
    """Runs call in a child, sends SIGINT wait_s into it; returns (latency to KeyboardInterrupt, time
    from SIGINT to the child's exit)."""
    script = tmp_path / "long.py"
    body = textwrap.indent(f"{prologue}\ntry:\n    {call}\nexcept KeyboardInterrupt:\n"
                           f"    print('interrupted', flush=True)\n    code = 3\n{epilogue}", "    ")
    script.write_text(f"import sys, time, nanfsmc as nf\n{textwrap.dedent(setup)}\n"
                      f"def main():\n    code = 0\n{body}\n    return code\n"
                      f"print('start', flush=True)\nsys.exit(main())\n")
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline().strip()
        assert line == "start", p.stderr.read()
        time.sleep(wait_s)  # well inside the call
        assert p.poll() is None, f"the call ended before SIGINT: {p.stdout.read()} {p.stderr.read()}"
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        ready, _, _ = select.select([p.stdout], [], [], 10.0)
        assert ready, "no KeyboardInterrupt 10 s after SIGINT"
        line = p.stdout.readline().strip()
        latency = time.monotonic() - sent
        assert line == "interrupted", f"{line!r}: {p.stderr.read()[-2000:]}"
        try:
            assert p.wait(timeout=10) == 3
        except subprocess.TimeoutExpired:
            pytest.fail(f"KeyboardInterrupt after {latency:.3f} s, but the process still runs 10 s after SIGINT")
        exited = time.monotonic() - sent
    finally:
        p.kill()
        p.wait()
    return latency, exited


@pytest.mark.parametrize("name", sorted(LONG_CALLS))
def test_ctrl_c_interrupts_every_long_call_within_half_a_second(tmp_path, name):
    setup, call = LONG_CALLS[name]
    latency, exited = _interrupt(tmp_path, setup, call)
    assert latency < 0.5, f"{name}: KeyboardInterrupt {latency:.3f} s after SIGINT"
    assert exited < 1.5, f"{name}: the process exited {exited:.3f} s after SIGINT"


def test_ctrl_c_cancels_the_running_batches_of_a_thread_pool_study(tmp_path):
    """The interrupt stops the batches the pool's threads are running: the process exits at once."""
    latency, exited = _interrupt(
        tmp_path, "import concurrent.futures as cf, pandas, nanfsmc.study as study",
        f"study.run([{{**{TINY_TS}, 'rig.seed': s}} for s in range(1, 9)], executor=ex, batch_size=1, progress=False)",
        prologue="ex = cf.ThreadPoolExecutor(2)", epilogue="ex.shutdown(wait=True)")
    assert latency < 0.5, f"KeyboardInterrupt {latency:.3f} s after SIGINT"
    assert exited < 1.5, f"the process exited {exited:.3f} s after SIGINT"


class _CtrlCInside:
    """An argument whose own conversion is where Ctrl-C lands."""

    def __float__(self):
        raise KeyboardInterrupt

    def __index__(self):
        raise KeyboardInterrupt

    def __array__(self, dtype=None, copy=None):
        raise KeyboardInterrupt


@pytest.mark.parametrize("call", [
    lambda: nf.Scenario(reference=[(0.0, 10.0)], duration_s=_CtrlCInside()),     # a number: __float__
    lambda: nf.Rig(seed=_CtrlCInside()),                                          # an integer: __index__
    lambda: nf.simulate(nf.PythonPlant(lambda x, u: _CtrlCInside(), lambda x: x[0], state_dim=1),
                        nf.Pid(), nf.Scenario(reference=[(0.0, 10.0)], duration_s=10.0)),  # an array
], ids=["real number", "integer", "array"])
def test_ctrl_c_during_an_arguments_conversion_stays_a_keyboard_interrupt(call):
    """Not a TypeError saying the argument is of the wrong kind."""
    with pytest.raises(KeyboardInterrupt):
        call()


def test_a_cancelled_run_of_a_batch_is_marked_cancelled():
    """A run stopped inside (by the cancel flag) gives the row error 'cancelled', not half a metric."""
    import threading as th
    c = nf._core.BatchControl()
    s = nf._core.RunSpec()
    s.plant, s.controller, s.scenario = "coupled_tank", "pid", "benchmark1"
    s.set("rig.Ts_s", 1e-6)
    th.Timer(0.3, c.cancel).start()
    t0 = time.monotonic()
    rows = nf._core._run_batch([s], 1, c)
    assert time.monotonic() - t0 < 1.0
    assert rows[0].error == "cancelled"


def test_a_controller_in_use_by_simulate_is_locked_against_other_threads():
    plant, rig = nf.CoupledTank(), nf.Rig(record_every=1000)
    sc = nf.Scenario(reference=[(0.0, 10.0), (1000.0, 15.0)], duration_s=40000.0)  # 4e6 samples
    c = nf.Nanfsmc()
    twin = copy.copy(c)
    out = []
    worker = threading.Thread(target=lambda: out.append(nf.simulate(plant, c, sc, rig)))
    worker.start()
    locked = False
    while worker.is_alive() and not locked:  # state() only reads: harmless before the lock is taken
        try:
            c.state()
        except RuntimeError as e:
            assert "in use by another simulate()" in str(e)
            locked = True
    assert locked, "the run ended before the lock was seen: make the scenario longer"
    short = nf.benchmark(1)
    for call in (lambda: nf.simulate(plant, c, short), lambda: c.step(10.0, 5.0, 0.01), lambda: c.reset(),
                 lambda: c.set_state(twin.state()), lambda: c.weights, lambda: c.elapsed_s,
                 lambda: copy.copy(c)):
        with pytest.raises(RuntimeError, match="controller is in use by another simulate"):
            call()
    worker.join()
    assert len(out) == 1 and len(out[0]) == 4000
    # nothing raced: the run equals the same run on the untouched twin
    ref = nf.simulate(plant, twin, sc, rig)
    np.testing.assert_array_equal(out[0].command, ref.command)
    np.testing.assert_array_equal(c.weights, twin.weights)
    c.step(10.0, 5.0, 0.01)  # free again


def test_the_trace_memory_is_checked_before_recording():
    plant, c = nf.CoupledTank(), nf.Nanfsmc()
    with pytest.raises(ValueError, match=r"simulate\(\): the trace would take .* MiB \(100000000 samples\), "
                       r"more than max_trace_bytes = 1024 MiB; pass a larger max_trace_bytes="):
        nf.simulate(plant, c, nf.Scenario(reference=[(0.0, 10.0)], duration_s=1e6))
    assert np.all(c.weights == 0)  # nothing ran
    # the estimate is the memory the columns take: exact at the boundary
    sc = nf.Scenario(reference=[(0.0, 10.0)], duration_s=5.0)
    for ctrl, plant, run in ((nf.Nanfsmc(), nf.CoupledTank(), sc), (nf.Pid(), nf.CoupledTank(), sc),
                             (nf.MimoNanfsmcCross(), nf.QuadrupleTank(), nf.qts_benchmark(0.003))):
        tr = nf.simulate(plant, copy.copy(ctrl), run)
        used = sum(tr[k].nbytes for k in tr.keys())
        assert len(nf.simulate(plant, copy.copy(ctrl), run, max_trace_bytes=used)) == len(tr)
        with pytest.raises(ValueError, match="max_trace_bytes"):
            nf.simulate(plant, copy.copy(ctrl), run, max_trace_bytes=used - 1)
    with pytest.raises(ValueError, match="argument 'max_trace_bytes' must be >= 0, got -1"):
        nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), sc, max_trace_bytes=-1)


def test_the_trace_keeps_the_high_status_bits(tmp_path):
    tr = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(guard_reference_max=15.0), nf.benchmark(1))
    assert tr.status.dtype == np.uint16
    clamped = (tr.status & int(nf.Status.reference_clamped)) != 0
    np.testing.assert_array_equal(clamped, tr.reference > 15.0)  # 17 and 22 cm are clamped, 10 and 13 not
    assert not nf.is_fault(tr.status).any()  # information, not a fault
    tr.to_csv(str(tmp_path / "t.csv"))
    with open(tmp_path / "t.csv") as f:
        status = np.array([int(r["status"]) for r in csv.DictReader(f)])
    np.testing.assert_array_equal(status, tr.status)

    held = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(guard_measurement_max=5.0, guard_hold_timeout_s=1.0),
                       nf.benchmark(1))
    timeout = (held.status & int(nf.Status.hold_timeout)) != 0
    assert timeout.any()
    assert nf.is_fault(held.status[timeout]).all()  # a hold time-out follows rejected samples
