#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference values for Johansson's quadruple-tank process (IEEE TCST 8(3), 2000).

What it computes
----------------
Nonlinear model (cm, s, V):

    dh1/dt = -a1/A1*sqrt(2g h1) + a3/A1*sqrt(2g h3) + gamma1*k1/A1*v1
    dh2/dt = -a2/A2*sqrt(2g h2) + a4/A2*sqrt(2g h4) + gamma2*k2/A2*v2
    dh3/dt = -a3/A3*sqrt(2g h3) + (1-gamma2)*k2/A3*v2
    dh4/dt = -a4/A4*sqrt(2g h4) + (1-gamma1)*k1/A4*v1
    y = kc*(h1, h2)

A1=A3=28, A2=A4=32 cm^2, a1=a3=0.071, a2=a4=0.057 cm^2, kc=0.5 V/cm, g=981 cm/s^2.
Operating points:  "P-" (minimum phase)     k1=3.33, k2=3.35, gamma1=0.70, gamma2=0.60, v1=v2=3.00 V
                   "P+" (non-minimum phase) k1=3.14, k2=3.29, gamma1=0.43, gamma2=0.34, v1=v2=3.15 V

For each operating point:
  * h0: equilibrium in closed form (tanks 3,4 first, then 1,2), verified by a
    solve_ivp (DOP853, rtol=1e-11, atol=1e-12) simulation from empty tanks.
  * T_i = (A_i/a_i)*sqrt(2*h0_i/g).
  * A, B, C of the linearization in deviation variables x=h-h0, u=v-v0, exactly
    as in Johansson; A and B are also obtained by central finite differences of
    the nonlinear model and asserted to agree.
  * G0 = -C A^-1 B (also checked against the closed-form G(0)).
  * zeros: finite generalized eigenvalues of the Rosenbrock pencil
    ([[A,B],[C,0]], [[I,0],[0,0]]) (scipy.linalg.eig), checked against the
    closed form (1+sT3)(1+sT4) = (1-gamma1)(1-gamma2)/(gamma1*gamma2).
  * rga: relative gain array G0 .* inv(G0)^T, and lambda = g1*g2/(g1+g2-1)
    (asserted equal to rga[0][0]).
  * G_at: G(s) = C (sI-A)^-1 B at s = 0.01j and 0.1j (checked against the
    closed-form transfer matrix; see G_closed_form for a k1/k2 slip in the paper).
  * inverse: pump voltages v giving lower-tank levels (h1,h2) = (12,13) cm at
    equilibrium (2x2 linear system in k*v), the resulting (h3,h4), verified
    by the forward closed form.

Output: ``quadruple_tank_reference.json`` next to this script:

    {"generator": "...",
     "settings": {"P-": {...}, "P+": {...}}}

with, per setting, keys params (A1..A4, a1..a4, kc, g, k1, k2, gamma1, gamma2),
v0, h0, T, A (4x4, list of rows), B (4x2), C (2x4), G0 (2x2), zeros (list of
[re, im], sorted by real part), rga (2x2), lambda, G_at (list of
{"omega": w, "re": 2x2, "im": 2x2} for s = j*w), inverse {"h12": [12, 13],
"v": [v1, v2], "h34": [h3, h4]}.

Rerun
-----
    python3 tests/reference/make_quadruple_tank_reference.py

Needs only numpy and scipy.
"""

import json
import math
import os

import numpy as np
import scipy.linalg
from scipy.integrate import solve_ivp

GEOM = dict(A1=28.0, A2=32.0, A3=28.0, A4=32.0,
            a1=0.071, a2=0.057, a3=0.071, a4=0.057,
            kc=0.5, g=981.0)

SETTINGS = {
    "P-": dict(k1=3.33, k2=3.35, gamma1=0.70, gamma2=0.60, v0=[3.00, 3.00]),
    "P+": dict(k1=3.14, k2=3.29, gamma1=0.43, gamma2=0.34, v0=[3.15, 3.15]),
}

# Values published in Johansson (2000), Table 2 -- printed for comparison only.
PUBLISHED = {
    "P-": dict(h0=[12.4, 12.7, 1.8, 1.4], T=[62, 90, 23, 30]),
    "P+": dict(h0=[12.6, 13.0, 4.8, 4.9], T=[63, 91, 39, 56]),
}

OMEGAS = [0.01, 0.1]
INVERSE_H12 = [12.0, 13.0]

METHOD = "DOP853"
RTOL = 1e-11
ATOL = 1e-12

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = "tests/reference/" + os.path.basename(__file__)


def rhs(h, v, p):
    g = p["g"]
    s = [math.sqrt(2.0 * g * max(hi, 0.0)) for hi in h]
    g1, g2, k1, k2 = p["gamma1"], p["gamma2"], p["k1"], p["k2"]
    return np.array([
        (-p["a1"] * s[0] + p["a3"] * s[2] + g1 * k1 * v[0]) / p["A1"],
        (-p["a2"] * s[1] + p["a4"] * s[3] + g2 * k2 * v[1]) / p["A2"],
        (-p["a3"] * s[2] + (1.0 - g2) * k2 * v[1]) / p["A3"],
        (-p["a4"] * s[3] + (1.0 - g1) * k1 * v[0]) / p["A4"],
    ])


def equilibrium(v, p):
    """Closed-form equilibrium: tanks 3,4 from their own balance, then 1,2."""
    g = p["g"]
    g1, g2, k1, k2 = p["gamma1"], p["gamma2"], p["k1"], p["k2"]
    q3 = (1.0 - g2) * k2 * v[1]          # = a3*sqrt(2 g h3)
    q4 = (1.0 - g1) * k1 * v[0]          # = a4*sqrt(2 g h4)
    q1 = g1 * k1 * v[0] + q3             # = a1*sqrt(2 g h1)
    q2 = g2 * k2 * v[1] + q4             # = a2*sqrt(2 g h2)
    h = [(q1 / p["a1"]) ** 2 / (2 * g), (q2 / p["a2"]) ** 2 / (2 * g),
         (q3 / p["a3"]) ** 2 / (2 * g), (q4 / p["a4"]) ** 2 / (2 * g)]
    return np.array(h)


def simulate_equilibrium(v, p, t_end=6000.0):
    sol = solve_ivp(lambda t, h: rhs(h, v, p), (0.0, t_end), np.zeros(4),
                    method=METHOD, rtol=RTOL, atol=ATOL)
    assert sol.success, sol.message
    return np.maximum(sol.y[:, -1], 0.0)


def linearize(h0, p):
    A_ = [p["A1"], p["A2"], p["A3"], p["A4"]]
    a_ = [p["a1"], p["a2"], p["a3"], p["a4"]]
    g = p["g"]
    T = np.array([A_[i] / a_[i] * math.sqrt(2.0 * h0[i] / g) for i in range(4)])
    g1, g2, k1, k2, kc = p["gamma1"], p["gamma2"], p["k1"], p["k2"], p["kc"]
    A = np.array([
        [-1 / T[0], 0, A_[2] / (A_[0] * T[2]), 0],
        [0, -1 / T[1], 0, A_[3] / (A_[1] * T[3])],
        [0, 0, -1 / T[2], 0],
        [0, 0, 0, -1 / T[3]],
    ])
    B = np.array([
        [g1 * k1 / A_[0], 0],
        [0, g2 * k2 / A_[1]],
        [0, (1 - g2) * k2 / A_[2]],
        [(1 - g1) * k1 / A_[3], 0],
    ])
    C = np.array([[kc, 0, 0, 0], [0, kc, 0, 0]])
    return T, A, B, C


def finite_diff(h0, v0, p):
    Af = np.zeros((4, 4))
    Bf = np.zeros((4, 2))
    for j in range(4):
        d = 1e-6 * max(1.0, abs(h0[j]))
        hp, hm = h0.copy(), h0.copy()
        hp[j] += d
        hm[j] -= d
        Af[:, j] = (rhs(hp, v0, p) - rhs(hm, v0, p)) / (2 * d)
    for j in range(2):
        d = 1e-6
        vp, vm = list(v0), list(v0)
        vp[j] += d
        vm[j] -= d
        Bf[:, j] = (rhs(h0, vp, p) - rhs(h0, vm, p)) / (2 * d)
    return Af, Bf


def transmission_zeros(A, B, C):
    n, m = B.shape
    pr = C.shape[0]
    M = np.block([[A, B], [C, np.zeros((pr, m))]])
    N = np.block([[np.eye(n), np.zeros((n, m))], [np.zeros((pr, n)), np.zeros((pr, m))]])
    w, _ = scipy.linalg.eig(M, N, homogeneous_eigvals=True)
    alpha, beta = w
    keep = np.abs(beta) > 1e-10 * np.maximum(np.abs(alpha), 1.0)
    z = alpha[keep] / beta[keep]
    return np.array(sorted(z, key=lambda c: (c.real, c.imag)))


def G_of_s(s, A, B, C):
    return C @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B)


def G_closed_form(s, T, p):
    """Closed-form transfer matrix of the linearized model.

    NOTE: Johansson (2000) writes G12 = (1-gamma2)*c1/((1+sT3)(1+sT1)) and
    G21 = (1-gamma1)*c2/((1+sT4)(1+sT2)) with c1 = T1*k1*kc/A1, c2 = T2*k2*kc/A2.
    From his own A, B, C, G12 carries pump-2 gain k2 and G21 pump-1 gain k1, so
    the printed form is exact only when k1 == k2.  The correct entries are used
    here (the zeros and the RGA are unaffected: the k's cancel there).
    """
    g1, g2, k1, k2, kc = p["gamma1"], p["gamma2"], p["k1"], p["k2"], p["kc"]
    d1 = T[0] * kc / p["A1"]
    d2 = T[1] * kc / p["A2"]
    return np.array([
        [g1 * k1 * d1 / (1 + s * T[0]), (1 - g2) * k2 * d1 / ((1 + s * T[2]) * (1 + s * T[0]))],
        [(1 - g1) * k1 * d2 / ((1 + s * T[3]) * (1 + s * T[1])), g2 * k2 * d2 / (1 + s * T[1])],
    ])


def inverse_problem(h12, p):
    """v such that the equilibrium has lower-tank levels h12; returns (v, h34)."""
    g = p["g"]
    g1, g2 = p["gamma1"], p["gamma2"]
    q = np.array([p["a1"] * math.sqrt(2 * g * h12[0]), p["a2"] * math.sqrt(2 * g * h12[1])])
    M = np.array([[g1, 1 - g2], [1 - g1, g2]])   # M @ (k1 v1, k2 v2) = q
    kv = np.linalg.solve(M, q)
    v = np.array([kv[0] / p["k1"], kv[1] / p["k2"]])
    h = equilibrium(v, p)
    assert np.allclose(h[:2], h12, rtol=1e-12, atol=0), (h, h12)
    assert np.all(v > 0), v
    return v, h[2:]


def rel_close(a, b, tol):
    a, b = np.asarray(a), np.asarray(b)
    return np.all(np.abs(a - b) <= tol * np.maximum(np.abs(b), 1e-300) + 1e-15)


def cl(z):
    return [float(z.real), float(z.imag)]


def mat(M):
    return [[float(x) for x in row] for row in np.asarray(M)]


def process(name, s):
    p = dict(GEOM)
    p.update({k: s[k] for k in ("k1", "k2", "gamma1", "gamma2")})
    v0 = list(s["v0"])

    h0 = equilibrium(v0, p)
    assert np.max(np.abs(rhs(h0, v0, p))) < 1e-13
    h_sim = simulate_equilibrium(v0, p)
    assert np.max(np.abs(h_sim - h0)) < 1e-6, (h_sim, h0)

    T, A, B, C = linearize(h0, p)
    Af, Bf = finite_diff(h0, v0, p)
    assert np.max(np.abs(Af - A)) < 1e-8 * np.max(np.abs(A)), (Af, A)
    assert np.max(np.abs(Bf - B)) < 1e-8 * np.max(np.abs(B)), (Bf, B)

    G0 = -C @ np.linalg.solve(A, B)
    assert rel_close(G0, G_closed_form(0.0, T, p), 1e-12)

    z = transmission_zeros(A, B, C)
    assert len(z) == 2, z
    # closed form: (1+sT3)(1+sT4) = eta, eta=(1-g1)(1-g2)/(g1 g2)
    eta = (1 - p["gamma1"]) * (1 - p["gamma2"]) / (p["gamma1"] * p["gamma2"])
    zc = np.roots([T[2] * T[3], T[2] + T[3], 1.0 - eta])
    zc = np.array(sorted(zc, key=lambda c: (c.real, c.imag)))
    assert np.max(np.abs(z - zc)) < 1e-9 * max(1.0, np.max(np.abs(zc))), (z, zc)
    for zi in z:  # det G(z) = 0
        assert abs(np.linalg.det(G_of_s(zi, A, B, C))) < 1e-9 * abs(np.linalg.det(G0))

    rga = G0 * np.linalg.inv(G0).T
    lam = p["gamma1"] * p["gamma2"] / (p["gamma1"] + p["gamma2"] - 1.0)
    assert abs(rga[0, 0] - lam) < 1e-12 * abs(lam), (rga, lam)
    assert np.allclose(rga.sum(axis=0), 1.0) and np.allclose(rga.sum(axis=1), 1.0)

    G_at = []
    for w in OMEGAS:
        Gs = G_of_s(1j * w, A, B, C)
        assert rel_close(Gs, G_closed_form(1j * w, T, p), 1e-12)
        G_at.append({"omega": w, "re": mat(Gs.real), "im": mat(Gs.imag)})

    v_inv, h34_inv = inverse_problem(INVERSE_H12, p)

    # ---------------------------------------------------------------- report
    pub = PUBLISHED[name]
    print("=== %s ===" % name)
    print("  h0      = %s   (published %s)" % (np.array2string(h0, precision=4), pub["h0"]))
    print("  h0 sim  - h0 closed form: max |diff| = %.2e" % np.max(np.abs(h_sim - h0)))
    print("  T       = %s   (published %s)" % (np.array2string(T, precision=3), pub["T"]))
    print("  |A_fd - A|max = %.2e, |B_fd - B|max = %.2e"
          % (np.max(np.abs(Af - A)), np.max(np.abs(Bf - B))))
    print("  G0      = %s" % np.array2string(G0, precision=5).replace("\n", " "))
    print("  zeros   = %s  (%s)" % (np.array2string(z.real, precision=6),
                                    "all negative" if np.all(z.real < 0) else
                                    "%d in RHP" % int(np.sum(z.real > 0))))
    print("  RGA     = %s, lambda = %.6f" % (np.array2string(rga, precision=5).replace("\n", " "), lam))
    for ga in G_at:
        print("  G(j%.2f) re=%s im=%s" % (ga["omega"], ga["re"], ga["im"]))
    print("  inverse: h12=%s -> v=%s, h34=%s" % (INVERSE_H12, np.array2string(v_inv, precision=6),
                                               np.array2string(h34_inv, precision=6)))

    return {
        "params": {k: float(v) for k, v in p.items()},
        "v0": [float(x) for x in v0],
        "h0": [float(x) for x in h0],
        "T": [float(x) for x in T],
        "A": mat(A),
        "B": mat(B),
        "C": mat(C),
        "G0": mat(G0),
        "zeros": [cl(zi) for zi in z],
        "rga": mat(rga),
        "lambda": float(lam),
        "G_at": G_at,
        "inverse": {"h12": [float(x) for x in INVERSE_H12],
                    "v": [float(x) for x in v_inv],
                    "h34": [float(x) for x in h34_inv]},
    }


def main():
    out = {
        "generator": ("%s: Johansson (IEEE TCST 2000) quadruple-tank process; closed-form "
                      "equilibrium verified by scipy.integrate.solve_ivp %s rtol=%g atol=%g; "
                      "linearization in deviation variables (checked by central finite "
                      "differences); G0=-C A^-1 B; zeros = finite generalized eigenvalues of "
                      "the Rosenbrock pencil; rga = G0 .* inv(G0)^T; G_at = C (jwI-A)^-1 B; "
                      "units cm, s, V; params key gamma1/gamma2 = valve ratios, g = gravity"
                      % (SCRIPT, METHOD, RTOL, ATOL)),
        "settings": {},
    }
    for name in ("P-", "P+"):
        out["settings"][name] = process(name, SETTINGS[name])
    path = os.path.join(HERE, "quadruple_tank_reference.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
