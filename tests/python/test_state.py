# SPDX-License-Identifier: BSD-3-Clause
"""Controllers as data: state() / set_state(), the functional step next(), copy, deepcopy, pickle,
and a warm start (weights learned, saved, restored into a new controller give the same commands)."""
import copy
import inspect
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import nanfsmc as nf

SISO = [nf.Nanfsmc, nf.Ansmc, nf.Pid]
MIMO = [nf.MimoNanfsmc, nf.MimoAnsmc, nf.DecentralizedPid, nf.MimoNanfsmcCross]


def drive(c, n=300, start=0):
    """n steps of a made-up loop (a first-order lag); returns the commands and statuses."""
    y, out = 0.0, []
    for k in range(start, start + n):
        u, st = c.step(10.0 + 3.0 * (k > 150), y, 0.01)
        y += 0.01 * (0.8 * u - 0.05 * y)
        out.append((u, st))
    return out


def same_state(a, b):
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])


@pytest.mark.parametrize("cls", SISO)
def test_state_round_trip_and_warm_start(cls):
    a = cls()
    drive(a)
    s = a.state()
    b = cls(**a.params)
    b.set_state(s)
    same_state(b.state(), s)
    assert drive(a, 200, 300) == drive(b, 200, 300)  # the same commands and statuses, exactly
    if cls is not nf.Pid:
        assert np.abs(s["w"]).max() > 0 and s["elapsed_s"] == pytest.approx(3.0)


@pytest.mark.parametrize("cls", SISO)
def test_next_is_the_step_without_side_effects(cls):
    a = cls()
    drive(a, 120)
    s0 = a.state()
    u, st, s1 = a.next(s0, 12.0, 4.0, 0.01)
    same_state(a.state(), s0)  # unchanged
    assert isinstance(st, nf.Status)
    assert (u, st) == a.step(12.0, 4.0, 0.01)
    same_state(a.state(), s1)
    # a rejected sample: the control state back, the last command held; the guard counts the hold
    u2, st2, s2 = a.next(s1, 12.0, float("nan"), 0.01)
    assert nf.Status.measurement_invalid in st2 and u2 == u
    same_state({k: v for k, v in s2.items() if not k.startswith("guard_")},
               {k: v for k, v in s1.items() if not k.startswith("guard_")})
    assert s2["guard_held_s"] == s1["guard_held_s"] + 0.01


@pytest.mark.parametrize("cls", SISO + MIMO)
def test_copy_deepcopy_pickle(cls):
    a = cls()
    ref = [10.0, 11.0] if cls in MIMO else 10.0
    meas = [1.0, 2.0] if cls in MIMO else 1.0
    for _ in range(50):
        a.step(ref, meas, 0.01)
    for b in (copy.copy(a), copy.deepcopy(a), pickle.loads(pickle.dumps(a))):
        assert type(b) is type(a) and b is not a
        assert repr(b) == repr(a)
        r1, r2 = a.next(a.state(), ref, meas, 0.01), b.step(ref, meas, 0.01)
        np.testing.assert_array_equal(r1[0], r2[0])
    c = copy.deepcopy(a)
    c.step(ref, meas, 0.01)
    assert not np.array_equal(np.asarray(a.last_command), np.asarray(c.last_command)) or cls is nf.DecentralizedPid


def _run_remote(c):
    return nf.simulate(nf.CoupledTank(), c, nf.benchmark(1)).command[-1], c.state()


def test_a_process_pool_receives_a_controller():
    c = nf.Nanfsmc(k1=0.12)
    drive(c, 50)
    local = copy.deepcopy(c)
    with ProcessPoolExecutor(1) as ex:
        u_remote, s_remote = ex.submit(_run_remote, c).result()
    u_local = nf.simulate(nf.CoupledTank(), local, nf.benchmark(1)).command[-1]
    assert u_remote == u_local
    same_state(s_remote, local.state())


def test_set_state_is_validated_and_atomic():
    c = nf.Nanfsmc()
    drive(c, 50)
    s = c.state()
    bad = dict(s, w=np.full(15, np.nan))
    with pytest.raises(ValueError, match=r"invalid state 'w\[0\]' = nan"):
        c.set_state(bad)
    same_state(c.state(), s)
    with pytest.raises(ValueError, match=r"shape \(15,\)"):
        c.set_state(dict(s, w=np.zeros(3)))
    with pytest.raises(ValueError, match="u_last"):
        c.set_state(dict(s, u_last=99.0))
    with pytest.raises(ValueError, match="unknown key 'integral'"):
        c.set_state(dict(s, integral=0.0))
    with pytest.raises(ValueError, match="lacks 'elapsed_s'"):
        c.set_state({k: v for k, v in s.items() if k != "elapsed_s"})
    with pytest.raises(TypeError, match="'state' must be a dict"):
        c.set_state([1, 2])
    m = nf.MimoNanfsmc()
    ms = m.state()
    ms["channel"][1]["elapsed_s"] = -1.0
    with pytest.raises(ValueError, match=r"channel\[1\].elapsed_s"):
        m.set_state(ms)


def test_mimo_state_and_channels():
    m = nf.MimoNanfsmc(setting="P+")
    assert m.params["pairing"] == (1, 0) and len(m.params["channel"]) == 2
    u, st, chs = m.step([10.0, 11.0], [0.0, 0.0], 0.01)
    assert u.shape == (2,) and isinstance(st, nf.Status) and len(chs) == 2
    s = m.state()
    n = nf.MimoNanfsmc(**m.params)
    n.set_state(s)
    np.testing.assert_array_equal(n.last_command, m.last_command)
    np.testing.assert_array_equal(n.step([10.0, 11.0], [0.5, 0.5], 0.01)[0], m.step([10.0, 11.0], [0.5, 0.5], 0.01)[0])
    x = nf.MimoNanfsmcCross()
    assert x.weights(0).shape == (45,) and x.params["cross"] == [(1,), (0,)]
    p = nf.DecentralizedPid(channel={"kp": 3.0})
    assert [c["kp"] for c in p.params["channel"]] == [3.0, 3.0]
    with pytest.raises(ValueError, match=r"channel\[1\].k1"):
        nf.MimoNanfsmc(channel=[{}, {"k1": -1.0}])
    with pytest.raises(ValueError, match="pairing"):
        nf.MimoAnsmc(pairing=[0, 0])


def test_every_plant_with_every_controller_that_fits():
    b = nf.benchmark(1)
    short = nf.Scenario(reference=[(0, 10)], duration_s=5)
    for c in (nf.Nanfsmc(), nf.Ansmc(), nf.Pid()):
        assert len(nf.simulate(nf.CoupledTank(), copy.deepcopy(c), short)) == 500
    arm = nf.dc_motor_arm_benchmark(0.05)
    for c in (nf.dc_motor_arm_nanfsmc(), nf.dc_motor_arm_ansmc(), nf.dc_motor_arm_pid()):
        tr = nf.simulate(nf.DcMotorArm(), c, arm, nf.dc_motor_arm_rig())
        assert tr.output_unit == "deg" and abs(tr.output_true[-1] - (-45)) < 10
    qts = nf.qts_benchmark(0.05)
    for c in (nf.MimoNanfsmc(), nf.MimoAnsmc(), nf.DecentralizedPid(), nf.MimoNanfsmcCross()):
        tr = nf.simulate(nf.QuadrupleTank(), c, qts, nf.qts_rig())
        assert tr.channels == 2 and tr.command.shape[1] == 2
    # the same run as the C++ preset runner
    a = nf.simulate(nf.QuadrupleTank(), nf.MimoNanfsmc(), qts, nf.qts_rig())
    r = nf.qts_run("P-", "nanfsmc", time_scale=0.05)
    np.testing.assert_array_equal(a.command, r.command)
    with pytest.raises(TypeError):
        nf.simulate(nf.QuadrupleTank(), nf.Pid(), b)  # a SISO controller does not fit the MIMO plant
    with pytest.raises(TypeError):
        nf.simulate(nf.CoupledTank(), nf.DecentralizedPid(), b)


def test_signatures_and_reprs():
    sig = inspect.signature(nf.Nanfsmc)
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in sig.parameters.values())
    assert sig.parameters["k1"].default == 0.1 and sig.parameters["form"].default == "per_sample"
    assert list(inspect.signature(nf.Pid).parameters)[:2] == ["case", "kp"]
    assert inspect.signature(nf.Rig).parameters["Ts_s"].default == 0.01
    assert inspect.signature(nf.CoupledTank).parameters["C1"].default == 0.55
    assert repr(nf.Pid(kp=2.0)).startswith("Pid(kp=2.0, ki=0.0458, kd=1.2,")
    assert "k1=0.2" in repr(nf.Nanfsmc(k1=0.2)) and "form='per_sample'" in repr(nf.Nanfsmc())
    assert "delta_bar=0.1" in repr(nf.Ansmc())
    assert repr(nf.MimoNanfsmc()).startswith("MimoNanfsmc(pairing=(0, 1), channel=[dict(k1=0.8")
    assert nf.Nanfsmc(order=nf.UpdateOrder.output_then_update).params["order"] is nf.UpdateOrder.output_then_update
    assert nf.Pid(anti_windup=nf.AntiWindup.clamping).params["anti_windup"] == "clamping"
    st = nf.Pid().step(1.0, float("nan"), 0.01)[1]
    assert st == nf.Status.measurement_invalid and nf.is_fault(int(st))


def test_no_two_keywords_differ_only_by_case():
    for cls in (nf.Nanfsmc, nf.Ansmc, nf.Pid, nf.Rig, nf.CoupledTank, nf.QuadrupleTank, nf.DcMotorArm):
        names = list(inspect.signature(cls).parameters)
        assert len({n.lower() for n in names}) == len(names), cls
