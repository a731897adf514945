# SPDX-License-Identifier: BSD-3-Clause
"""Time from SIGINT to KeyboardInterrupt in a long call: a child process starts a run of 10^8
samples (SISO: the coupled tank with NANFSMC; MIMO: the quadruple tank with MimoNanfsmc), a run
whose every sample takes 10^9 RK4 sub-steps (substeps), a batch of 2000 benchmark-1 runs on one
thread (batch) or one batch run of 8 10^8 samples (batch Ts 1e-6: stopped inside the run), the
parent sends SIGINT 1 s into it and times until the child reports KeyboardInterrupt. Prints the
median and the maximum of `repeats` runs of each.

    python benchmarks/interrupt_latency.py [repeats]
"""
import signal
import statistics
import subprocess
import sys
import time

CASES = {
    "SISO": "nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.Scenario(reference=[(0.0, 10.0)], duration_s=1e6), "
            "nf.Rig(record_every=100000))",
    "MIMO": "nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), nf.qts_benchmark(1000.0), nf.Rig(record_every=100000))",
    "substeps": "nf.simulate(nf.CoupledTank(), nf.Pid(), nf.Scenario(reference=[(0.0, 10.0)], duration_s=1000.0), "
                "nf.Rig(substeps=10**9))",
    "batch": "nf.run_batch([{'controller': 'nanfsmc', 'rig.seed': s} for s in range(1, 2001)], threads=1)",
    "batch Ts 1e-6": "nf.run_batch([{'controller': 'pid', 'rig.Ts_s': 1e-6}], threads=1)",
}
CHILD = """import nanfsmc as nf
print("start", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def latency(call: str) -> float:
    p = subprocess.Popen([sys.executable, "-c", CHILD.format(call=call)], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "start"
        time.sleep(1.0)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        assert p.stdout.readline().strip() == "interrupted"
        return time.monotonic() - sent
    finally:
        p.kill()
        p.wait()


def main() -> None:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    for name, call in CASES.items():
        t = [latency(call) for _ in range(repeats)]
        print(f"{name}: median {1e3 * statistics.median(t):.1f} ms, max {1e3 * max(t):.1f} ms over {repeats} runs")


if __name__ == "__main__":
    main()
