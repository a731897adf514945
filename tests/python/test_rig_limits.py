# SPDX-License-Identifier: BSD-3-Clause
"""A rig whose command range is narrower than the controller's is said before the run (a
RigLimitsWarning naming both limits), and every sample it clips carries Status.actuator_clipped."""
import warnings

import numpy as np
import pytest

import nanfsmc as nf


def _clipped(trace):
    return int(np.count_nonzero(np.asarray(trace.status).astype(np.int64) & int(nf.Status.actuator_clipped)))


def test_a_narrower_rig_is_warned_about_and_its_clipping_is_in_the_status():
    with pytest.warns(nf.RigLimitsWarning, match=r"rig's u_max = 5 is below the controller's u_max = 12"):
        trace = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(1), nf.Rig(u_max=5.0))
    assert _clipped(trace) > 0
    assert float(np.max(trace.command)) <= 5.0


def test_matching_limits_say_nothing_and_clip_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error", nf.RigLimitsWarning)
        trace = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(1), nf.Rig())
    assert _clipped(trace) == 0


def test_the_keyword_form_is_checked_too():
    with pytest.warns(nf.RigLimitsWarning, match="u_min"):
        nf.simulate(plant=nf.CoupledTank(), controller=nf.Pid(u_min=-12.0), scenario=nf.benchmark(1), rig=nf.Rig())


def test_the_paper_qts_and_arm_setups_do_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error", nf.RigLimitsWarning)
        nf.qts_run("P-", "nanfsmc", 1, "rga")
        nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(2), nf.paper_rig(1.75, 0.55, seed=1))
