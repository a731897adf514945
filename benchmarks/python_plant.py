# SPDX-License-Identifier: BSD-3-Clause
"""Cost of a plant written in Python (nf.PythonPlant) against the C++ plant, same scenario, same
controller, same rig: the coupled tank of Eq. (1) in NumPy-free Python, benchmark 2 (800 s, 80 000
samples, the paper rig: 4 rhs calls per RK4 sub-step). Prints the median of `repeats` runs of each,
interleaved, and their ratio.

    python benchmarks/python_plant.py [repeats]
"""
import math
import statistics
import sys
import time

import nanfsmc as nf


def python_tank(p=nf.CoupledTank()):
    k1 = p.b1_cm2 * p.C1
    k2 = p.b2_cm2 * p.C2
    g2 = 2 * p.g_cm_s2

    def rhs(x, u):
        q1 = k1 * math.sqrt(g2 * max(x[0], 0.0))
        q2 = k2 * math.sqrt(g2 * max(x[1], 0.0))
        return ((p.Kp_cm3_s_V * u[0] - q1) / p.A1_cm2, (q1 - q2) / p.A2_cm2)

    return nf.PythonPlant(rhs, lambda x: x[1], state_dim=2, output_unit="cm", input_unit="V")


def main() -> None:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    sc, rig = nf.benchmark(2), nf.paper_rig(1.75, 0.55, 1)
    plants = {"C++ CoupledTank": nf.CoupledTank(), "PythonPlant": python_tank()}
    times = {k: [] for k in plants}
    for _ in range(repeats):
        for name, plant in plants.items():
            t = time.perf_counter()
            nf.simulate(plant, nf.Nanfsmc(), sc, rig)
            times[name].append(time.perf_counter() - t)
    med = {k: statistics.median(v) for k, v in times.items()}
    for k, v in med.items():
        print(f"{k:16s} median {v:8.3f} s over {repeats} runs ({v / 80000 * 1e6:7.2f} us per sample)")
    print(f"ratio PythonPlant / C++: {med['PythonPlant'] / med['C++ CoupledTank']:.0f}x")


if __name__ == "__main__":
    main()
