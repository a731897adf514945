# SPDX-License-Identifier: BSD-3-Clause
"""The error bars are honest: over 50 seeded recordings of the project's rig with the paper's noise
(0.55 cm, white), the true value lies within 3 standard errors of the estimate in at least 90 % of
them, for every fitted quantity."""
import numpy as np
import pytest

pytest.importorskip("scipy")
import nanfsmc as nf  # noqa: E402
from nanfsmc import identify as ident  # noqa: E402

TRUTH = {"C1": 0.58, "C2": 0.51, "Kp_cm3_s_V": 9.8, "delay_s": 1.0, "offset": 0.4, "x1_0": 1.0, "x2_0": 2.0}
SEEDS = range(1, 51)


def recording(seed):
    sc = nf.Scenario(name="coverage", duration_s=400.0, reference=[(0, 8.0), (100, 14.0), (200, 6.0), (300, 11.0)],
                     initial_state=[TRUTH["x1_0"], TRUTH["x2_0"]])
    rig = nf.Rig(Ts_s=0.2, substeps=4, delay_s=TRUTH["delay_s"], noise_std=0.55, seed=seed, u_min=0.0, u_max=12.0)
    plant = nf.CoupledTank(C1=TRUTH["C1"], C2=TRUTH["C2"], Kp_cm3_s_V=TRUTH["Kp_cm3_s_V"])
    r = ident.recording_from_trace(nf.simulate(plant, nf.Pid(), sc, rig))
    r["y"] = r["y"] + TRUTH["offset"]
    return r


def test_truth_within_3_stderr_in_90_percent_of_50_recordings():
    inside = {k: 0 for k in TRUTH}
    inside1 = {k: 0 for k in TRUTH}
    for seed in SEEDS:
        res = ident.identify(recording(seed), holdout=0.0, threads=0)
        for k, v in TRUTH.items():
            inside[k] += abs(res.params[k] - v) <= 3 * res.stderr[k]
            inside1[k] += abs(res.params[k] - v) <= res.stderr[k]
    share = {k: n / len(SEEDS) for k, n in inside.items()}
    share1 = {k: n / len(SEEDS) for k, n in inside1.items()}
    print(share, share1)
    assert all(s >= 0.9 for s in share.values()), share
    # and not inflated: within one standard error about 68 % of the time (a binomial 50-draw band)
    assert all(0.45 <= s <= 0.88 for s in share1.values()), share1
