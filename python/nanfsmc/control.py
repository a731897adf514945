# SPDX-License-Identifier: BSD-3-Clause
"""python-control adapters (the ``control`` extra: ``pip install nanfsmc[control]``).

- :func:`controller_iosystem`: a controller (Nanfsmc, Ansmc, Pid or a Mimo* controller) as a
  discrete-time :class:`control.NonlinearIOSystem`. Its state vector is the controller's state
  (``state()`` flattened, :func:`state_layout`); update and output are the controller's functional
  step ``next(state, reference, measurement, dt)``: the command of sample k depends on the inputs of
  sample k (direct feed-through, no extra sample of delay), as in ``nf.simulate``.
- :func:`plant_iosystem`: a plant (CoupledTank, DcMotorArm, QuadrupleTank) discretized the way the
  rig does it (``step_zoh``: zero-order hold, RK4 sub-steps).
- :func:`closed_loop`: the two connected, reference in, (output, command) out.
- :func:`linearization_ss`: a quadruple-tank linearization as :func:`control.ss`.

Every number comes from the C++ core; this module only arranges python-control's objects.
"""
from __future__ import annotations

import copy
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _core

try:
    import control as _ct
except ImportError as e:  # pragma: no cover - the extra is missing
    raise ImportError("nanfsmc.control needs python-control: pip install nanfsmc[control]") from e

Layout = List[Tuple[Tuple[Any, ...], str, Tuple[int, ...]]]


def state_layout(state: Dict[str, Any]) -> Layout:
    """The (path, name, shape) of every entry of a state() dict, in the order of the state vector."""
    out: Layout = []

    def walk(d: Dict[str, Any], path: Tuple[Any, ...], prefix: str) -> None:
        for k, v in d.items():
            if isinstance(v, list):
                for i, sub in enumerate(v):
                    walk(sub, path + (k, i), f"{prefix}{k}{i}.")
            else:
                out.append((path + (k,), prefix + k, np.shape(v)))

    walk(state, (), "")
    return out


def _names(layout: Layout) -> List[str]:
    names = []
    for _, name, shape in layout:
        n = int(np.prod(shape)) if shape else 1
        names += [name] if not shape else [f"{name}[{i}]" for i in range(n)]
    return names


def pack(state: Dict[str, Any], layout: Layout) -> np.ndarray:
    """The state vector of a state() dict (booleans as 0.0 / 1.0)."""
    parts = []
    for path, _, _ in layout:
        v: Any = state
        for p in path:
            v = v[p]
        parts.append(np.atleast_1d(np.asarray(v, dtype=float)).ravel())
    return np.concatenate(parts)


def unpack(x: Sequence[float], layout: Layout, template: Dict[str, Any]) -> Dict[str, Any]:
    """The state() dict of a state vector (the inverse of :func:`pack`)."""
    d = copy.deepcopy(template)
    x = np.asarray(x, dtype=float)
    i = 0
    for path, _, shape in layout:
        n = int(np.prod(shape)) if shape else 1
        holder: Any = d
        for p in path[:-1]:
            holder = holder[p]
        old = holder[path[-1]]
        if shape:
            holder[path[-1]] = x[i:i + n].reshape(shape).copy()
        elif isinstance(old, bool):
            holder[path[-1]] = bool(x[i] != 0.0)
        else:
            holder[path[-1]] = float(x[i])
        i += n
    return d


def controller_iosystem(controller: Any, dt: float, name: str = "controller") -> "_ct.NonlinearIOSystem":
    """``controller`` as a discrete-time NonlinearIOSystem with sample time ``dt`` [s].

    Inputs: the references, then the measurements (one each per channel); outputs: the commands
    (per plant input); states: the flattened ``controller.state()``, whose value now is the
    system's initial state (``x0`` of :func:`initial_state`). The controller itself is not changed.
    """
    c = copy.deepcopy(controller)
    template = c.state()
    layout = state_layout(template)
    n = getattr(type(c), "channels", 1)

    def step(x, u):
        u = np.asarray(u, dtype=float)
        ref, meas = (u[0], u[1]) if n == 1 else (u[:n], u[n:2 * n])
        return c.next(unpack(x, layout, template), ref, meas, dt)

    def updfcn(t, x, u, params):
        return pack(step(x, u)[2], layout)

    def outfcn(t, x, u, params):
        return np.atleast_1d(np.asarray(step(x, u)[0], dtype=float))

    ins = ["reference", "measurement"] if n == 1 else [f"reference[{i}]" for i in range(n)] + [f"measurement[{i}]" for i in range(n)]
    outs = ["command"] if n == 1 else [f"command[{i}]" for i in range(n)]
    sys = _ct.NonlinearIOSystem(updfcn, outfcn, inputs=ins, outputs=outs, states=_names(layout), dt=dt, name=name)
    sys.nanfsmc_x0 = pack(template, layout)  # type: ignore[attr-defined]
    return sys


def initial_state(sys: "_ct.NonlinearIOSystem") -> np.ndarray:
    """The state vector of the controller when :func:`controller_iosystem` made ``sys``."""
    return np.array(sys.nanfsmc_x0)


def plant_iosystem(plant: Any, dt: float, substeps: Optional[int] = None, name: str = "plant") -> "_ct.NonlinearIOSystem":
    """``plant`` discretized as the rig does it: x_{k+1} = step_zoh(x_k, u_k, dt, substeps), y_k = h(x_k);
    substeps defaults to the rig's (``Rig().substeps``)."""
    p = copy.deepcopy(plant)
    if substeps is None:
        substeps = _core.Rig().substeps
    nx, nu, ny = type(p).state_dim, type(p).input_dim, type(p).output_dim

    def updfcn(t, x, u, params):
        return p.step_zoh(np.asarray(x, dtype=float), np.asarray(u, dtype=float), dt, substeps)

    def outfcn(t, x, u, params):
        return p.output(np.asarray(x, dtype=float))

    return _ct.NonlinearIOSystem(updfcn, outfcn, inputs=[f"u[{i}]" for i in range(nu)],
                                 outputs=[f"y[{i}]" for i in range(ny)], states=[f"x[{i}]" for i in range(nx)],
                                 dt=dt, name=name)


def closed_loop(controller: Any, plant: Any, dt: float, substeps: Optional[int] = None) -> Tuple["_ct.InterconnectedSystem", np.ndarray]:
    """Controller and plant in closed loop, measurement = plant output (no delay, no noise), the
    plant input = the command (the controller's limits apply). Inputs: the references; outputs: the
    plant outputs, then the commands. Returns (system, initial state: controller state, zero levels)."""
    ctrl = controller_iosystem(controller, dt)
    pl = plant_iosystem(plant, dt, substeps)
    ny, nu = type(plant).output_dim, type(plant).input_dim
    meas = ["controller.measurement"] if ny == 1 else [f"controller.measurement[{i}]" for i in range(ny)]
    refs = ["controller.reference"] if ny == 1 else [f"controller.reference[{i}]" for i in range(ny)]
    cmds = ["controller.command"] if nu == 1 else [f"controller.command[{i}]" for i in range(nu)]
    conns = [[f"plant.u[{i}]", cmds[i]] for i in range(nu)] + [[meas[i], f"plant.y[{i}]"] for i in range(ny)]
    sys = _ct.interconnect([ctrl, pl], connections=conns, inplist=refs,
                           outlist=[f"plant.y[{i}]" for i in range(ny)] + cmds, dt=dt)
    x0 = np.concatenate([initial_state(ctrl), np.zeros(type(plant).state_dim)])
    return sys, x0


def linearization_ss(lin: Any) -> "_ct.StateSpace":
    """A QuadrupleTankLinearization as control.ss(A, B, C, 0): states x = h - h0 [cm], inputs
    u = v - v0 [V], outputs y = kc (h1, h2) [V] (deviation variables, continuous time)."""
    return _ct.ss(lin.A, lin.B, lin.C, np.zeros((2, 2)), inputs=["v1", "v2"], outputs=["y1", "y2"],
                  states=["h1", "h2", "h3", "h4"], name="quadruple_tank")
