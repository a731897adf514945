# SPDX-License-Identifier: BSD-3-Clause
"""The 800 s benchmark-2 run in plain Python and in NumPy against the library, same model, same rig,
same controller: the coupled tank of Eq. (1), the paper rig (Ts = 0.01 s, RK4 with the rig's
sub-steps, zero-order hold, transport delay 1.75 s, seeded Gaussian sensor noise sigma = 0.55 cm from
the rig's own generator, pump limits [0, 12] V, the +7 cm disturbances at 300 s and 500 s) and the
paper's NANFSMC (15 Gaussian RBF neurons Eq. (8), per-sample adaptive law Eq. (26), u_hat Eq. (6),
the TS table Eq. (30) evaluated by interpolation, the sliding-mode term Eq. (28), the 11 s start-up
schedule, derivative filter tau = 1 s).

  (a) plain Python: math module and lists, one function, locals only;
  (b) NumPy: the same loop, the neuron-wise parts (Eq. (8), (26), (6)) as array operations per step;
  (c) nf.simulate through the module (the C++ run plus the binding and the trace's NumPy arrays);
  (d) the C++ run alone: `closed_loop/benchmark2` of bench_step (Google Benchmark, in-process time),
      which records the whole trace (every signal and the 15 weights of every sample);
  (e) the same C++ run keeping only the command of each sample, as (a) and (b) do:
      `closed_loop/benchmark2_commands`. The goal's ratio is (a) / (e): the same work.

Each Python version is first checked against nf.simulate: the command trace must agree to
COMMAND_TOL (the exponentials differ by up to 1 ulp: Eq. (8) uses the library's lane exp, Python
math.exp, and the dot product sums in another order). The noise is the rig's own generator
(xoshiro256** and the polar method, written out below), so every version sees the same sequence.
Then the four are timed in interleaved rounds, by CPU time (every version runs on one thread; on a
shared machine CPU time is what load disturbs least); medians and ratios of the same run are
printed, and a Markdown table is written with --markdown FILE.

    python benchmarks/python_loop.py [--rounds N] [--bench-step PATH] [--markdown FILE]
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import nanfsmc as nf

COMMAND_TOL = 1e-9  # [V], max |u_python - u_module| over the 80 000 samples
MASK = (1 << 64) - 1

# ---- the paper's numbers (Table I, Sec. III-IV, Fig. 5, Fig. 7) --------------------------------
TANK = dict(A1=16.619, A2=16.619, b1=0.5, b2=0.33, C1=0.55, C2=0.55, g=981.0, Kp=10.42, height=30.0)
CENTRES = [(a, b) for a in (-1.0, -0.5, 0.0, 0.5, 1.0) for b in (-0.1, 0.0, 0.1)]  # 5 x 3 grid, Fig. 5
RHO2 = 0.35
TABLE_E = [0, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.6, 0.8, 1.2, 1.6, 2, 2.5, 3, 4]
TABLE_D = [0.04, 0.06, 0.08, 0.1, 0.2, 0.23, 0.24, 0.25, 0.26, 0.3, 0.34, 0.38, 0.42, 0.46, 0.5, 0.6]
K1, K_E2, K_E2DOT = 0.1, 1.0 / 30.0, 1.0 / 30.0
Q_INV, STARTUP_S, STARTUP_Q_INV, STARTUP_DELTA = 0.012, 11.0, 0.046, 0.3
TAU_D, U_MIN, U_MAX = 1.0, 0.0, 12.0


class Noise:
    """The rig's noise generator (sim/gaussian_noise.hpp): SplitMix64 seeding, xoshiro256**, polar method."""

    def __init__(self, seed):
        z = seed
        self.s = []
        for _ in range(4):
            z = (z + 0x9E3779B97F4A7C15) & MASK
            x = z
            x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK
            x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK
            self.s.append(x ^ (x >> 31))
        self.spare = None

    def uniform(self):
        s0, s1, s2, s3 = self.s
        r = ((s1 * 5) & MASK)
        r = (((r << 7) | (r >> 57)) & MASK) * 9 & MASK
        t = (s1 << 17) & MASK
        s2 ^= s0
        s3 ^= s1
        s1 ^= s2
        s0 ^= s3
        s2 ^= t
        s3 = ((s3 << 45) | (s3 >> 19)) & MASK
        self.s = [s0, s1, s2, s3]
        return (r >> 11) * 2.0 ** -53

    def normal(self):
        if self.spare is not None:
            v, self.spare = self.spare, None
            return v
        while True:
            u = 2.0 * self.uniform() - 1.0
            v = 2.0 * self.uniform() - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        f = math.sqrt(-2.0 * math.log(s) / s)
        self.spare = v * f
        return u * f


def scenario_lists(sc):
    """Reference steps and disturbances of a Scenario as plain lists."""
    steps = [(float(t), float(v)) for t, v in sc.reference]  # one channel: (t_s, value) pairs
    dist = sorted((float(t), int(i), float(d)) for t, i, d in sc.disturbances)
    return steps, dist, sc.duration_s


def run_plain(sc, rig):
    """Plain Python: the rig and NANFSMC, one sample at a time. Returns the command list."""
    steps, dist, duration = scenario_lists(sc)
    Ts, sub = rig.Ts_s, rig.substeps
    n = int(math.floor(duration / Ts + 0.5))
    A1, A2, H = TANK["A1"], TANK["A2"], TANK["height"]
    k1q, k2q, g2, Kp = TANK["b1"] * TANK["C1"], TANK["b2"] * TANK["C2"], 2.0 * TANK["g"], TANK["Kp"]
    c0 = [c[0] for c in CENTRES]
    c1 = [c[1] for c in CENTRES]
    inv2r = 1.0 / (2.0 * math.sqrt(RHO2) * math.sqrt(RHO2))
    N = len(CENTRES)
    w = [0.0] * N
    x1 = x2 = 0.0
    nd = int(round(rig.delay_s / Ts))
    line = [x2] * (nd + 1)
    head = 0
    noise, sigma = Noise(rig.seed), rig.noise_std
    e_prev = d_prev = 0.0
    primed = False
    elapsed = carry = 0.0
    h = [0.0] * N
    out = []
    nxt = 0
    hs = Ts / sub

    def deriv(a, b, u):
        q1 = k1q * math.sqrt(g2 * (a if a > 0.0 else 0.0))
        q2 = k2q * math.sqrt(g2 * (b if b > 0.0 else 0.0))
        return (Kp * u - q1) / A1, (q1 - q2) / A2

    for k in range(n):
        t = k * Ts
        ref = steps[0][1]
        for ts, v in steps:
            if ts <= t:
                ref = v
        line[head] = x2  # transport delay: ring buffer of nd + 1 samples
        head = (head + 1) % (nd + 1)
        y = line[head]
        if sigma > 0.0:
            y += sigma * noise.normal()
        # NANFSMC step
        e2 = ref - y                                                    # Eq. (17)
        e2d = (TAU_D * d_prev + (e2 - e_prev)) / (TAU_D + Ts) if primed else 0.0
        eb, ebd = K_E2 * e2, K_E2DOT * e2d
        S = ebd + K1 * eb                                               # Eq. (16)
        for i in range(N):                                              # Eq. (8)
            da, db = c0[i] - eb, c1[i] - ebd
            h[i] = math.exp(-(da * da + db * db) * inv2r)
        startup = elapsed < STARTUP_S
        g = (STARTUP_Q_INV if startup else Q_INV) * S
        u_hat = 0.0
        for i in range(N):                                              # Eq. (26), then (6)
            w[i] += g * h[i]
            u_hat += h[i] * w[i]
        if startup:
            delta = STARTUP_DELTA
        else:                                                           # Eq. (30) by interpolation
            a = -e2 if e2 < 0.0 else e2
            if a >= TABLE_E[-1]:
                delta = TABLE_D[-1]
            else:
                j = 0
                while TABLE_E[j + 1] <= a:
                    j += 1
                delta = TABLE_D[j] + (a - TABLE_E[j]) * (TABLE_D[j + 1] - TABLE_D[j]) / (TABLE_E[j + 1] - TABLE_E[j])
        u = u_hat + (delta if S > 0.0 else (-delta if S < 0.0 else 0.0))  # Eqs. (28), (13)
        u = U_MAX if u > U_MAX else (U_MIN if u < U_MIN else u)
        e_prev, d_prev, primed = e2, e2d, True
        yk = Ts - carry                                                 # start-up clock (compensated sum)
        tk = elapsed + yk
        carry = (tk - elapsed) - yk
        elapsed = tk
        u = rig.u_max if u > rig.u_max else (rig.u_min if u < rig.u_min else u)  # the rig's limits
        out.append(u)
        for _ in range(sub):                                            # RK4, zero-order hold, Eq. (1)
            a1, b1 = deriv(x1, x2, u)
            a2, b2 = deriv(x1 + 0.5 * hs * a1, x2 + 0.5 * hs * b1, u)
            a3, b3 = deriv(x1 + 0.5 * hs * a2, x2 + 0.5 * hs * b2, u)
            a4, b4 = deriv(x1 + hs * a3, x2 + hs * b3, u)
            x1 += hs / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
            x2 += hs / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
            x1 = min(max(x1, 0.0), H)
            x2 = min(max(x2, 0.0), H)
        tn = (k + 1) * Ts
        while nxt < len(dist) and dist[nxt][0] <= tn + 1e-9:
            if dist[nxt][1] == 0:
                x1 = min(max(x1 + dist[nxt][2], 0.0), H)
            else:
                x2 = min(max(x2 + dist[nxt][2], 0.0), H)
            nxt += 1
    return out


def run_numpy(sc, rig):
    """NumPy: the same loop, Eqs. (8), (26), (6) over the 15 neurons as array operations."""
    steps, dist, duration = scenario_lists(sc)
    Ts, sub = rig.Ts_s, rig.substeps
    n = int(math.floor(duration / Ts + 0.5))
    A1, A2, H = TANK["A1"], TANK["A2"], TANK["height"]
    kq = np.array([TANK["b1"] * TANK["C1"], TANK["b2"] * TANK["C2"]])
    g2, Kp = 2.0 * TANK["g"], TANK["Kp"]
    C = np.array(CENTRES)
    c0, c1 = C[:, 0].copy(), C[:, 1].copy()
    inv2r = 1.0 / (2.0 * math.sqrt(RHO2) * math.sqrt(RHO2))
    te, td = np.array(TABLE_E, dtype=float), np.array(TABLE_D, dtype=float)
    w = np.zeros(len(CENTRES))
    x = np.zeros(2)
    nd = int(round(rig.delay_s / Ts))
    line = np.zeros(nd + 1)
    head = 0
    noise, sigma = Noise(rig.seed), rig.noise_std
    e_prev = d_prev = 0.0
    primed = False
    elapsed = carry = 0.0
    out = np.empty(n)
    nxt = 0
    hs = Ts / sub
    st_t = np.array([s[0] for s in steps])
    st_v = np.array([s[1] for s in steps])

    def deriv(x, u):
        q = kq * np.sqrt(g2 * np.maximum(x, 0.0))
        return np.array([(Kp * u - q[0]) / A1, (q[0] - q[1]) / A2])

    for k in range(n):
        t = k * Ts
        ref = st_v[np.searchsorted(st_t, t, side="right") - 1]
        line[head] = x[1]
        head = (head + 1) % (nd + 1)
        y = line[head]
        if sigma > 0.0:
            y += sigma * noise.normal()
        e2 = ref - y
        e2d = (TAU_D * d_prev + (e2 - e_prev)) / (TAU_D + Ts) if primed else 0.0
        eb, ebd = K_E2 * e2, K_E2DOT * e2d
        S = ebd + K1 * eb
        h = np.exp(-((c0 - eb) ** 2 + (c1 - ebd) ** 2) * inv2r)      # Eq. (8)
        startup = elapsed < STARTUP_S
        w += ((STARTUP_Q_INV if startup else Q_INV) * S) * h            # Eq. (26)
        u_hat = float(h @ w)                                            # Eq. (6)
        delta = STARTUP_DELTA if startup else float(np.interp(abs(e2), te, td))  # Eq. (30)
        u = u_hat + delta * float(np.sign(S))
        u = min(max(u, U_MIN), U_MAX)
        e_prev, d_prev, primed = e2, e2d, True
        yk = Ts - carry
        tk = elapsed + yk
        carry = (tk - elapsed) - yk
        elapsed = tk
        u = min(max(u, rig.u_min), rig.u_max)
        out[k] = u
        for _ in range(sub):
            k1v = deriv(x, u)
            k2v = deriv(x + 0.5 * hs * k1v, u)
            k3v = deriv(x + 0.5 * hs * k2v, u)
            k4v = deriv(x + hs * k3v, u)
            x = np.clip(x + hs / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v), 0.0, H)
        tn = (k + 1) * Ts
        while nxt < len(dist) and dist[nxt][0] <= tn + 1e-9:
            x[dist[nxt][1]] += dist[nxt][2]
            x = np.clip(x, 0.0, H)
            nxt += 1
    return out


def run_module(sc, rig):
    return nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), sc, rig).command


CPP_RUNS = ("closed_loop/benchmark2", "closed_loop/benchmark2_commands")


def bench_step_ms(path):
    """One in-process timing of each of CPP_RUNS by bench_step [ms of CPU per run]."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "closed_loop.json")
        subprocess.run([path, "--benchmark_filter=^closed_loop/benchmark2(_commands)?$", "--benchmark_min_time=0.5",
                        f"--benchmark_out={out}", "--benchmark_out_format=json"], capture_output=True, text=True, check=True)
        with open(out) as f:
            runs = {x["run_name"]: x for x in json.load(f)["benchmarks"]}
    unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    return {n: runs[n]["cpu_time"] * unit[runs[n]["time_unit"]] for n in CPP_RUNS}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=3, help="interleaved timing rounds (median over them)")
    ap.add_argument("--bench-step", default=None, help="path of bench_step (default: build/benchmarks/bench_step)")
    ap.add_argument("--markdown", default=None, help="write the table (Markdown) to this file")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    bench_step = args.bench_step or os.path.join(root, "build", "benchmarks", "bench_step")

    sc, rig = nf.benchmark(2), nf.paper_rig(1.75, 0.55, 1)
    ref = np.asarray(run_module(sc, rig))
    checks = {}
    for name, f in (("plain Python", run_plain), ("NumPy", run_numpy)):
        u = np.asarray(f(sc, rig))
        err = float(np.max(np.abs(u - ref)))
        checks[name] = err
        print(f"check {name:12s}: max |u - u_module| = {err:.2e} V over {len(u)} samples (tolerance {COMMAND_TOL:g} V)")
        if not err <= COMMAND_TOL:
            sys.exit(f"{name} does not reproduce nf.simulate's command trace")

    cases = [("plain Python loop (math, lists)", lambda: run_plain(sc, rig)),
             ("NumPy loop (vectorized over neurons)", lambda: run_numpy(sc, rig)),
             ("nf.simulate (module)", lambda: run_module(sc, rig))]
    times = {name: [] for name, _ in cases}
    have_cpp = os.path.exists(bench_step)
    cpp_name = "C++ run, whole trace (bench_step closed_loop/benchmark2)"
    cpp_cmd_name = "C++ run, commands only (bench_step closed_loop/benchmark2_commands)"
    if have_cpp:
        times[cpp_name] = []
        times[cpp_cmd_name] = []
    for _ in range(args.rounds):
        for name, f in cases:
            t0 = time.process_time()
            f()
            times[name].append((time.process_time() - t0) * 1e3)
        if have_cpp:
            t = bench_step_ms(bench_step)
            times[cpp_name].append(t[CPP_RUNS[0]])
            times[cpp_cmd_name].append(t[CPP_RUNS[1]])
    med = {k: statistics.median(v) for k, v in times.items()}
    base = med[cpp_cmd_name] if have_cpp else med["nf.simulate (module)"]
    base_name = "the C++ run (commands only)" if have_cpp else "nf.simulate"
    lines = [f"| version | median CPU time [ms] | per sample [us] | x {base_name} |", "|---|---|---|---|"]
    for k, v in med.items():
        lines.append(f"| {k} | {v:.1f} | {v / 80.0:.3f} | {v / base:.1f} |")
    load = os.getloadavg()
    lines.append("")
    lines.append(f"Medians of {args.rounds} interleaved rounds (CPU time of one thread); load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; "
                 f"{rig.substeps} RK4 sub-step(s) per sample; commands checked equal to nf.simulate's within "
                 f"{COMMAND_TOL:g} V (plain {checks['plain Python']:.1e} V, NumPy {checks['NumPy']:.1e} V).")
    if have_cpp:
        r = med[cases[0][0]] / base
        lines.append(f"Plain Python / C++, the same work (commands only): **{r:.0f}x** "
                     f"(goal >= 100x: {'met' if r >= 100 else 'NOT met'}); "
                     f"plain Python / C++ with the whole trace: {med[cases[0][0]] / med[cpp_name]:.0f}x; "
                     f"plain Python / nf.simulate: **{med[cases[0][0]] / med['nf.simulate (module)']:.0f}x**; "
                     f"NumPy / C++: {med[cases[1][0]] / base:.0f}x.")
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
