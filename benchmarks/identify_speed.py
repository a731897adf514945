# SPDX-License-Identifier: BSD-3-Clause
"""Speed of nanfsmc.identify on an 80 000-sample recording against the same fit written by hand: the
coupled tank of Eq. (1) in Python, integrated by scipy.integrate.solve_ivp in the loop of the same
scipy.optimize.least_squares. Both fit C1, C2, Kp, the sensor offset, the delay and the initial levels
(x1_0, x2_0) from the same start; the recording is the paper's PID (Table II case 1) tracking five level
steps over 800 s on the paper's rig (Ts = 0.01 s, delay 1.75 s, noise 0.55 cm, one RK4 step per
sample) of a plant with hidden C1 = 0.60, C2 = 0.50, Kp = 9.8 from levels (1, 2) cm, read with a
0.5 cm offset. Prints the median of `repeats` runs of the C++ fit, the Python fit
(once: it is slow), their ratio and the estimates of both.

    python benchmarks/identify_speed.py [--repeats 3] [--python-max-nfev N] [--markdown FILE]

--python-max-nfev caps the Python fit's residual evaluations (its time is then given per evaluation
as well, and the ratio is per evaluation: a fit never takes fewer evaluations by being slower).
"""
import argparse
import math
import statistics
import time

import numpy as np

import nanfsmc as nf
from nanfsmc import identify as ident

TRUTH = {"C1": 0.60, "C2": 0.50, "Kp_cm3_s_V": 9.8}
OFFSET = 0.5


def recording():
    rig = nf.Rig(Ts_s=0.01, substeps=1, delay_s=1.75, noise_std=0.55, seed=1, u_min=0.0, u_max=12.0)
    sc = nf.Scenario(name="steps", duration_s=800.0, reference=[(0, 8.0), (150, 14.0), (300, 6.0), (450, 12.0), (600, 9.0)],
                     initial_state=[1.0, 2.0])
    tr = nf.simulate(nf.CoupledTank(**TRUTH), nf.Pid(), sc, rig)
    r = ident.recording_from_trace(tr)
    r["y"] = r["y"] + OFFSET
    return r, rig


def python_fit(rec, max_nfev=None, diff_step=None):
    """The hand-written fit: Eq. (1) in Python, solve_ivp (RK45) with the command held between stamps
    (max_step one sample so that no command change is stepped over), the reading at t - delay."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import least_squares

    p = ident.plant_preset("coupled_tank")
    t, u, y = rec["t"], rec["u"], rec["y"]
    dt = float(np.median(np.diff(t)))
    g2 = 2 * p["g_cm_s2"]

    def simulate(th):
        c1, c2, kp, off, delay, x10, x20 = th

        def f(tt, x):
            k = min(max(int(np.searchsorted(t, tt, side="right")) - 1, 0), t.size - 1)
            q1 = p["b1_cm2"] * c1 * math.sqrt(g2 * max(x[0], 0.0))
            q2 = p["b2_cm2"] * c2 * math.sqrt(g2 * max(x[1], 0.0))
            return [(kp * u[k] - q1) / p["A1_cm2"], (q1 - q2) / p["A2_cm2"]]

        q = t - delay
        later = q > t[0]  # before the first stamp the plant rests at its initial state
        out = np.full(t.size, x20)
        sol = solve_ivp(f, (t[0], t[-1]), [x10, x20], t_eval=q[later], max_step=dt, rtol=1e-6, atol=1e-8)
        out[later] = sol.y[1]
        return out + off

    th0 = np.array([0.55, 0.55, 10.42, 0.0, dt, y[0] * (0.33 / 0.5) ** 2, y[0]])
    lo = [0, 0, 0, -np.inf, 0, -np.inf, -np.inf]
    hi = [np.inf, np.inf, np.inf, np.inf, 80.0, np.inf, np.inf]
    scale = [0.55, 0.55, 10.42, 1.0, dt, 1.0, 1.0]
    sol = least_squares(lambda th: y - simulate(th), th0, bounds=(lo, hi), x_scale=scale, max_nfev=max_nfev,
                        diff_step=diff_step)
    return sol, simulate, th0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--python-max-nfev", type=int, default=None)
    ap.add_argument("--diff-step", type=float, default=None,
                    help="relative finite-difference step of the Python fit (default scipy's; solve_ivp's "
                         "adaptive steps make the default Jacobian noisy: 1e-4 is the careful choice)")
    ap.add_argument("--markdown", default=None, help="also write the results as a Markdown table (scripts/bench.sh)")
    a = ap.parse_args()
    rec, rig = recording()
    print(f"recording: {rec['t'].size} samples; truth C1 {TRUTH['C1']}, C2 {TRUTH['C2']}, Kp {TRUTH['Kp_cm3_s_V']}, "
          f"offset {OFFSET}, delay {rig.delay_s} s")
    cpp = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        res = ident.identify(rec, holdout=0.0, max_step_s=rig.Ts_s / rig.substeps)
        cpp.append(time.perf_counter() - t0)
    med = statistics.median(cpp)
    print(f"nanfsmc.identify (C++ plant): median {med:.2f} s of {a.repeats} ({', '.join(f'{x:.2f}' for x in cpp)}), "
          f"{res.nfev} evaluations + Jacobians")
    for k in ("C1", "C2", "Kp_cm3_s_V", "offset", "delay_s", "x1_0", "x2_0"):
        print(f"  {k:12s} {res.params[k]:.5g} +- {res.stderr[k]:.2g}")
    t0 = time.perf_counter()
    sol, py_sim, th0 = python_fit(rec, a.python_max_nfev, a.diff_step)
    py = time.perf_counter() - t0
    # one simulation of each, the same parameters, in this run (medians of 3 for C++, 1 for Python)
    cpp_sim = []
    for _ in range(3):
        t1 = time.perf_counter()
        ident.simulate_recording("coupled_tank", rec["t"], rec["u"], TRUTH, x0=[1.0, 2.0], delay_s=rig.delay_s,
                                 max_step_s=rig.Ts_s)
        cpp_sim.append(time.perf_counter() - t1)
    t1 = time.perf_counter()
    py_sim(th0)
    py_one = time.perf_counter() - t1
    cpp_one = statistics.median(cpp_sim)
    print(f"one simulation of the recording: C++ {1e3 * cpp_one:.1f} ms, solve_ivp {py_one:.1f} s: {py_one / cpp_one:.0f}x")
    evals = sol.nfev + sol.njev * sol.x.size  # residual evaluations, the 2-point Jacobian's included
    print(f"solve_ivp in the loop: {py:.1f} s, {sol.nfev} evaluations + {sol.njev} Jacobians ({evals} simulations), "
          f"{py / evals:.2f} s per simulation, {'converged' if sol.status > 0 else 'stopped at max_nfev'}")
    print("  estimates " + ", ".join(f"{v:.5g}" for v in sol.x))
    print(f"ratio (solve_ivp fit / C++ fit, same run): {py / med:.0f}x")
    if a.markdown:
        names = ("C1", "C2", "Kp_cm3_s_V", "offset", "delay_s", "x1_0", "x2_0")
        truth = [TRUTH["C1"], TRUTH["C2"], TRUTH["Kp_cm3_s_V"], OFFSET, rig.delay_s, 1.0, 2.0]
        rows = ["| fit | wall time [s] | simulations | estimates (C1, C2, Kp, offset, delay, x1_0, x2_0) |", "|---|---|---|---|",
                f"| nanfsmc.identify, C++ plant (median of {a.repeats}) | {med:.2f} | {res.nfev} + Jacobians | "
                + ", ".join(f"{res.params[k]:.4g}" for k in names) + " |",
                f"| least_squares + solve_ivp, Python plant | {py:.1f} | {evals} "
                f"({'converged' if sol.status > 0 else 'capped'}) | " + ", ".join(f"{v:.4g}" for v in sol.x) + " |",
                f"| truth | | | " + ", ".join(f"{v:.4g}" for v in truth) + " |", "",
                f"{rec['t'].size} samples; goal: the C++ fit under 10 s: {'met' if med < 10 else 'NOT met'}; "
                f"solve_ivp fit / C++ fit (same run): **{py / med:.0f}x**; one simulation of the recording: C++ "
                f"{1e3 * cpp_one:.1f} ms, solve_ivp {py_one:.1f} s ({py_one / cpp_one:.0f}x)."]
        with open(a.markdown, "w") as f:
            f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
