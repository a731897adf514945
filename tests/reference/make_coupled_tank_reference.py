#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference trajectories and steady states for the coupled-tank plant (paper Eq. 1).

What it computes
----------------
Plant (units cm, s, V):

    x1' = (Kp*u - b1*C1*sqrt(2*g*x1)) / A1
    x2' = (b1*C1*sqrt(2*g*x1) - b2*C2*sqrt(2*g*x2)) / A2

with sqrt(max(x, 0)) and levels never negative.
A1 = A2 = 16.619 cm^2, b1 = 0.5 cm^2, b2 = 0.33 cm^2, g = 981 cm/s^2,
Kp = 10.42 cm^3/s/V, C1 = C2 = 0.55.

1. ``coupled_tank_reference.csv`` -- columns ``case,t_s,voltage_V,x1_cm,x2_cm``
   (10 significant digits, one '#' comment header line):

   case 1: x(0) = (0, 0),  u = 3 V,                      t = 0:10:300 s
   case 2: x(0) = (20, 15), u = 0 V (draining to empty), t = 0:5:120 s
   case 3: x(0) = (5, 10), u = 6 V,                      t = 0:10:200 s
   case 4: x(0) = (0, 0),  u = 4 V on [0,100), 1 V on [100,200], t = 0:10:200 s
           (the row at a switching time carries the state at that time and the
           u applied from that time on).

   Integration: scipy.integrate.solve_ivp, DOP853, rtol=1e-11, atol=1e-12,
   restarted at every output time and every input switch (so every reported
   value is a step end point, not a dense-output interpolant).  A terminal
   event stops the integration when a tank reaches 0; the level is then set to
   exactly 0 and integration resumes.  With zero inflow the empty tank has
   x' = 0 exactly, so it stays empty; with positive inflow it refills.  The
   state is also clamped at 0 after every integration piece.  Case 2, tank 1
   is checked against its closed form sqrt(x1) = sqrt(x1(0)) - b1*C1*sqrt(2g)/(2*A1)*t.

2. ``coupled_tank_steady.csv`` -- columns ``level2_cm,voltage_V,x1_cm``: steady pump
   voltage and tank-1 level for tank-2 levels 5, 10, 13, 17, 20, 22 cm, in
   closed form
       u  = b2*C2*sqrt(2*g*x2) / Kp
       x1 = x2 * (b2*C2 / (b1*C1))**2
   and verified by simulating from x = (0, 0) with that constant u for 4000 s
   (agreement asserted to 1e-6 cm).

Rerun
-----
    python3 tests/reference/make_coupled_tank_reference.py

Needs only numpy and scipy.  The output files are written next to this script.
"""

import math
import os

import numpy as np
from scipy.integrate import solve_ivp

# ---------------------------------------------------------------- parameters
A1 = 16.619   # cm^2
A2 = 16.619   # cm^2
b1 = 0.5      # cm^2
b2 = 0.33     # cm^2
g = 981.0     # cm/s^2
Kp = 10.42    # cm^3/s/V
C1 = 0.55
C2 = 0.55

METHOD = "DOP853"
RTOL = 1e-11
ATOL = 1e-12

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = "tests/reference/" + os.path.basename(__file__)


def outflow1(x1):
    return b1 * C1 * math.sqrt(2.0 * g * max(x1, 0.0))


def outflow2(x2):
    return b2 * C2 * math.sqrt(2.0 * g * max(x2, 0.0))


def rhs(t, x, u):
    q1 = outflow1(x[0])
    q2 = outflow2(x[1])
    return [(Kp * u - q1) / A1, (q1 - q2) / A2]


def _empty_event(i):
    def ev(t, x, u):
        return x[i]
    ev.terminal = True
    ev.direction = -1
    return ev


def integrate_piece(x0, t0, t1, u):
    """Integrate from t0 to t1 with constant u; handles tanks running empty."""
    x = np.array([max(v, 0.0) for v in x0], dtype=float)
    t = t0
    while t < t1:
        # only watch tanks that are currently non-empty (an empty tank with zero
        # inflow has derivative exactly 0 and cannot go negative)
        idx = [i for i in range(2) if x[i] > 0.0]
        events = [_empty_event(i) for i in idx]
        sol = solve_ivp(rhs, (t, t1), x, method=METHOD, rtol=RTOL, atol=ATOL,
                        args=(u,), events=events or None)
        if sol.status < 0:
            raise RuntimeError(sol.message)
        t = sol.t[-1]
        x = np.maximum(sol.y[:, -1], 0.0)
        if sol.status == 1:  # an event fired: set that tank to exactly 0
            for k, i in enumerate(idx):
                if sol.t_events[k].size:
                    x[i] = 0.0
            if t >= t1:
                break
        else:
            t = t1
    return x


def u_of_t(schedule, t):
    """schedule: list of (t_start, u); value applied from t_start on."""
    u = schedule[0][1]
    for ts, us in schedule:
        if t >= ts:
            u = us
    return u


def simulate(x0, schedule, t_out):
    """Return list of (t, u(t), x1, x2) at t_out; restarts at outputs and switches."""
    breaks = sorted(set(list(t_out) + [ts for ts, _ in schedule]))
    x = np.array(x0, dtype=float)
    rows = []
    tk = breaks[0]
    out_set = set(t_out)
    for tn in breaks[1:] + [None]:
        if tk in out_set:
            rows.append((tk, u_of_t(schedule, tk), x[0], x[1]))
        if tn is None:
            break
        x = integrate_piece(x, tk, tn, u_of_t(schedule, tk))
        tk = tn
    return rows


def trange(t_end, dt):
    n = int(round(t_end / dt))
    return [k * dt for k in range(n + 1)]


CASES = [
    (1, (0.0, 0.0), [(0.0, 3.0)], trange(300, 10)),
    (2, (20.0, 15.0), [(0.0, 0.0)], trange(120, 5)),
    (3, (5.0, 10.0), [(0.0, 6.0)], trange(200, 10)),
    (4, (0.0, 0.0), [(0.0, 4.0), (100.0, 1.0)], trange(200, 10)),
]

STEADY_LEVELS = [5.0, 10.0, 13.0, 17.0, 20.0, 22.0]


def fmt(v):
    return "%.10g" % v


def param_string():
    return ("A1=%g A2=%g cm^2, b1=%g b2=%g cm^2, g=%g cm/s^2, Kp=%g cm^3/s/V, C1=%g C2=%g"
            % (A1, A2, b1, b2, g, Kp, C1, C2))


def main():
    # ------------------------------------------------------------ trajectories
    all_rows = []
    for cid, x0, sched, t_out in CASES:
        rows = simulate(x0, sched, t_out)
        assert len(rows) == len(t_out)
        for r in rows:
            assert r[2] >= 0.0 and r[3] >= 0.0
        all_rows += [(cid,) + r for r in rows]

    # closed-form check for case 2, tank 1 (no inflow): sqrt(x1) linear in t
    c = b1 * C1 * math.sqrt(2.0 * g) / (2.0 * A1)
    for cid, t, u, x1, x2 in all_rows:
        if cid == 2:
            x1_exact = max(math.sqrt(20.0) - c * t, 0.0) ** 2
            assert abs(x1 - x1_exact) < 1e-8, (t, x1, x1_exact)
    t_empty1 = math.sqrt(20.0) / c

    path = os.path.join(HERE, "coupled_tank_reference.csv")
    with open(path, "w") as f:
        f.write("# generated by %s: coupled tank (paper Eq. 1), scipy.integrate.solve_ivp "
                "method=%s rtol=%g atol=%g, restarted at outputs and input switches, "
                "sqrt(max(x,0)), empty-tank event + clamp at 0; %s; units cm, s, V\n"
                % (SCRIPT, METHOD, RTOL, ATOL, param_string()))
        f.write("case,t_s,voltage_V,x1_cm,x2_cm\n")
        for cid, t, u, x1, x2 in all_rows:
            f.write("%d,%s,%s,%s,%s\n" % (cid, fmt(t), fmt(u), fmt(x1), fmt(x2)))
    print("wrote", path, "(%d rows)" % len(all_rows))
    for cid, t, u, x1, x2 in all_rows:
        if t == max(r[1] for r in all_rows if r[0] == cid) or (cid == 4 and t == 100.0):
            print("  case %d  t=%5g  u=%g  x1=%.10g  x2=%.10g" % (cid, t, u, x1, x2))
    print("  case 2: tank 1 empties analytically at t = %.6f s" % t_empty1)

    # ------------------------------------------------------------ steady state
    ratio = (b2 * C2 / (b1 * C1)) ** 2
    steady = []
    for x2 in STEADY_LEVELS:
        u = b2 * C2 * math.sqrt(2.0 * g * x2) / Kp
        x1 = x2 * ratio
        # residual of the equilibrium equations
        r = rhs(0.0, [x1, x2], u)
        assert abs(r[0]) < 1e-12 and abs(r[1]) < 1e-12, r
        # long simulation from empty tanks
        xs = integrate_piece([0.0, 0.0], 0.0, 4000.0, u)
        assert abs(xs[0] - x1) < 1e-6 and abs(xs[1] - x2) < 1e-6, (x2, xs, x1)
        steady.append((x2, u, x1, xs))

    path = os.path.join(HERE, "coupled_tank_steady.csv")
    with open(path, "w") as f:
        f.write("# generated by %s: steady state of coupled tank, closed form "
                "u=b2*C2*sqrt(2*g*x2)/Kp, x1=x2*(b2*C2/(b1*C1))^2, verified by solve_ivp "
                "%s rtol=%g atol=%g from x=(0,0) over 4000 s to 1e-6 cm; %s\n"
                % (SCRIPT, METHOD, RTOL, ATOL, param_string()))
        f.write("level2_cm,voltage_V,x1_cm\n")
        for x2, u, x1, _ in steady:
            f.write("%s,%s,%s\n" % (fmt(x2), fmt(u), fmt(x1)))
    print("wrote", path)
    print("  level2_cm        voltage_V            x1_cm      (sim x1, x2 after 4000 s)")
    for x2, u, x1, xs in steady:
        print("  %6g  %.10g  %.10g   (%.10g, %.10g)" % (x2, u, x1, xs[0], xs[1]))


if __name__ == "__main__":
    main()
