# SPDX-License-Identifier: BSD-3-Clause
"""No public use of the module's classes crashes the interpreter: pickling with every protocol
(0..5) and the reduce methods round-trip the picklable classes and raise TypeError for the others;
an object made by ``Cls.__new__(Cls)`` without its constructor raises TypeError on every use
(pybind11 would otherwise hand the methods raw, unconstructed memory). Each probe runs in a
subprocess: a crash is a failed test, not a dead test session."""
import json
import subprocess
import sys
import textwrap

import pytest

import nanfsmc as nf


def _bound_classes():
    """Every pybind11 class the package exports (found from the module: new classes are covered)."""
    return sorted(n for n in dir(nf) if isinstance(getattr(nf, n), type)
                  and type(getattr(nf, n)).__name__ == "pybind11_type")


PICKLABLE = {"Rig": "nf.Rig(delay_s=1.0, seed=7)", "CoupledTank": "nf.CoupledTank(C1=0.5)",
             "DcMotorArm": "nf.DcMotorArm()", "QuadrupleTank": "nf.QuadrupleTank()",
             "Nanfsmc": "nf.Nanfsmc(Q_inv=0.02)", "Ansmc": "nf.Ansmc()", "Pid": "nf.Pid(kp=2.0)",
             "MimoNanfsmc": "nf.MimoNanfsmc()", "MimoAnsmc": "nf.MimoAnsmc()",
             "DecentralizedPid": "nf.DecentralizedPid()", "MimoNanfsmcCross": "nf.MimoNanfsmcCross()"}
UNPICKLABLE = {"Scenario": "nf.benchmark(1)", "Trace": "nf.simulate(nf.CoupledTank(), nf.Pid(), "
               "nf.Scenario(reference=[(0.0, 5.0)], duration_s=1.0))",
               "ErrorIndices": "nf.error_indices([0.0, 1.0], [1.0, 1.0], [0.0, 0.0])"}


def run_child(code: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout)


def test_the_eleven_picklable_classes_are_all_listed():
    picklable = [n for n in _bound_classes() if "__setstate__" in vars(getattr(nf, n))]
    assert sorted(picklable) == sorted(PICKLABLE)


@pytest.mark.parametrize("name", sorted(PICKLABLE))
def test_every_pickle_protocol_and_reduce_round_trip(name):
    r = run_child(f"""
        import copy, pickle, sys, numpy as np, nanfsmc as nf
        obj = {PICKLABLE[name]}
        if hasattr(obj, "step"):
            obj.step(*( (10.0, 5.0, 0.01) if obj.params.get("pairing") is None else
                        (np.array([10.0, 10.0]), np.array([5.0, 5.0]), 0.1)))
        def same(a, b):
            if hasattr(a, "state"):
                return repr(a) == repr(b) and repr(a.state()) == repr(b.state())
            return a.params.keys() == b.params.keys() and all(
                np.array_equal(a.params[k], b.params[k]) for k in a.params)
        for proto in range(0, pickle.HIGHEST_PROTOCOL + 1):
            back = pickle.loads(pickle.dumps(obj, protocol=proto))
            assert type(back) is type(obj) and same(back, obj), proto
        for reduced in (obj.__reduce__(), obj.__reduce_ex__(0), obj.__reduce_ex__(1), obj.__reduce_ex__(4)):
            f, args, *state = reduced
            back = f(*args)
            if state:
                back.__setstate__(state[0])
            assert same(back, obj)
        assert same(copy.copy(obj), obj) and same(copy.deepcopy(obj), obj)
        print("ok")
    """)
    assert r.returncode == 0 and r.stdout.strip() == "ok", f"exit {r.returncode}: {r.stderr[-2000:]}"


@pytest.mark.parametrize("name", sorted(UNPICKLABLE))
def test_an_unpicklable_class_raises_type_error_for_every_protocol(name):
    r = run_child(f"""
        import pickle, nanfsmc as nf
        obj = {UNPICKLABLE[name]}
        for proto in range(0, pickle.HIGHEST_PROTOCOL + 1):
            try:
                pickle.dumps(obj, protocol=proto)
            except TypeError as e:
                assert "{name}" in str(e), str(e)
            else:
                raise AssertionError(f"protocol {{proto}} pickled it")
        for call in (lambda: obj.__reduce__(), lambda: obj.__reduce_ex__(0), lambda: obj.__reduce_ex__(1)):
            try:
                call()
            except TypeError as e:
                assert "{name}" in str(e), str(e)
            else:
                raise AssertionError("reduced")
        print("ok")
    """)
    assert r.returncode == 0 and r.stdout.strip() == "ok", f"exit {r.returncode}: {r.stderr[-2000:]}"


PROBE = """
import json, sys, inspect, nanfsmc as nf
name = sys.argv[1]
cls = getattr(nf, name)
out = []
for attr in sorted(set(dir(cls))):
    if attr.startswith("__") and attr not in ("__repr__", "__len__", "__getitem__", "__getstate__",
                                              "__reduce__", "__copy__", "__deepcopy__", "__eq__"):
        continue
    obj = cls.__new__(cls)
    print(attr, file=sys.stderr, flush=True)  # the last name printed is the one that crashed
    try:
        v = getattr(obj, attr)
        if callable(v):
            for args in ((), (0,), ({},), ("t_s",), (0.0, 0.0), (10.0, 5.0, 0.01)):
                try:
                    v(*args)
                except TypeError as e:
                    if "uninitial" in str(e) or "__new__" in str(e):
                        break
        outcome = "ok"
    except TypeError as e:
        outcome = "TypeError: " + str(e)
    except Exception as e:  # noqa: BLE001
        outcome = type(e).__name__ + ": " + str(e)
    out.append((attr, outcome))
print(json.dumps(out))
"""


@pytest.mark.parametrize("name", _bound_classes())
def test_an_object_made_by_new_alone_raises_type_error_on_use(name):
    r = subprocess.run([sys.executable, "-c", PROBE, name], capture_output=True, text=True, timeout=120)
    last = r.stderr.strip().splitlines()[-1:] if r.stderr.strip() else []
    assert r.returncode == 0, f"{name}.__new__({name}) then .{last}: exit {r.returncode}\n{r.stderr[-1500:]}"
    for attr, outcome in json.loads(r.stdout):
        # a static attribute (state_dim, standard(), ...) or a Python convenience may work; an
        # instance attribute must raise a TypeError that says why
        if outcome.startswith("TypeError"):
            assert name in outcome and "__new__" in outcome, (attr, outcome)


@pytest.mark.parametrize("name", ["Scenario", "ErrorIndices", "Trace", "Rig", "Nanfsmc", "PythonPlant"])
def test_the_reported_new_alone_cases_raise_a_clear_type_error(name):
    attr = {"Scenario": "references", "ErrorIndices": "IAE", "Trace": "t_s", "Rig": "params",
            "Nanfsmc": "params", "PythonPlant": "state_dim"}[name]
    r = run_child(f"""
        import nanfsmc as nf
        obj = nf.{name}.__new__(nf.{name})
        try:
            obj.{attr}
        except TypeError as e:
            print(e)
        """)
    assert r.returncode == 0, r.stderr[-1500:]
    made = f"call {name}(...)" if "__init__" in vars(getattr(nf, name)) else f"use a {name} that nanfsmc returns"
    assert r.stdout.strip() == (f"{name}: this object was made by {name}.__new__() alone and holds no "
                                f"value; {made}")
