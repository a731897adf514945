# SPDX-License-Identifier: BSD-3-Clause
"""Long calls from Python: Ctrl-C stops simulate() promptly, a controller that simulate() runs is
locked against other threads, the trace's memory is checked before it is recorded, and the trace
keeps all 16 Status bits."""
import copy
import csv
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


@pytest.mark.parametrize("case", [
    "nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), {long}, nf.Rig(record_every=100000))",
    "nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), nf.qts_benchmark(1000.0), "
    "nf.Rig(record_every=100000))",
])
def test_ctrl_c_interrupts_a_long_simulate_within_half_a_second(tmp_path, case):
    script = tmp_path / "long.py"
    script.write_text(textwrap.dedent(f"""
        import sys, nanfsmc as nf
        print("start", flush=True)
        try:
            {case.format(long=LONG)}
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        print("finished", flush=True)
    """))
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "start"
        time.sleep(1.0)  # well inside the run
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        line = p.stdout.readline().strip()
        latency = time.monotonic() - sent
        assert line == "interrupted"
        assert p.wait(timeout=30) == 3
    finally:
        p.kill()
        p.wait()
    assert latency < 0.5, f"KeyboardInterrupt {latency:.3f} s after SIGINT"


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
