# SPDX-License-Identifier: BSD-3-Clause
"""One run of the quadruple-tank (QTS) benchmark: the plant and controller presets of a setting on
the QTS rig, simulated by ``simulate`` (wholly in C++). Convenience only: every number (presets,
pairing, scenario, rig) comes from the C++ presets through ``nanfsmc._core``."""
from __future__ import annotations

import math
import operator
from typing import Any, Optional, Sequence

import numpy as np

from . import _core

#: The controller class of each QTS controller word (the keys of ``QTS_CONTROLLERS``).
_CLASSES = {"nanfsmc": _core.MimoNanfsmc, "ansmc": _core.MimoAnsmc, "pid": _core.DecentralizedPid,
            "nanfsmc_cross": _core.MimoNanfsmcCross}


def _word(value: Any, where: str, arg: str, words: Sequence[str]) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{where}: argument '{arg}' must be a str, got {type(value).__name__}")
    if value not in words:
        raise ValueError(f"{where}: argument '{arg}' must be one of {', '.join(map(repr, words))}, got {value!r}")
    return value


def _real(value: Any, where: str, arg: str) -> float:
    if isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating)) or not hasattr(value, "__float__"):
        raise TypeError(f"{where}: argument '{arg}' must be a real number, got {type(value).__name__}")
    return float(value)


def _integer(value: Any, where: str, arg: str) -> int:
    if isinstance(value, (bool, np.bool_, float)) or not hasattr(value, "__index__"):
        raise TypeError(f"{where}: argument '{arg}' must be an integer, got {type(value).__name__}")
    return operator.index(value)


def qts_run(setting: str = "P-", controller: str = "nanfsmc", seed: Optional[int] = None, pairing: str = "rga", *,
            time_scale: float = 1.0, rig: Optional[_core.Rig] = None) -> _core.Trace:
    """One run of the QTS benchmark, simulated wholly in C++ (simulate): setting 'P-' or 'P+'; controller
    'nanfsmc', 'ansmc', 'pid' or 'nanfsmc_cross' (NANFSMC+x, the other channel's error as a third RBF
    input), each with its preset for the setting; pairing 'rga' (diagonal in P-, swapped in P+), 'diagonal'
    or 'swapped'. rig: None for qts_rig() (1 s delay, 0.1 cm noise); seed (default: 1, or rig.seed when a
    rig is given) replaces the rig's noise seed. time_scale < 1 shortens the benchmark
    (qts_benchmark(time_scale)).
    Returns a Trace with channels = inputs = 2, one row per 0.1 s: reference, output_true,
    output_measured, u_hat, u_sd, S, delta_bar of shape (N, 2) [channel c = output y_c]; command (N, 2)
    [column i = pump i, after the pairing]; w (N, 2, n_weights) (15 per channel, 45 for nanfsmc_cross, 0
    for PID)."""
    where = "qts_run()"
    _word(setting, where, "setting", _core.QTS_SETTINGS)
    names = {**{k: k for k in _core.QTS_CONTROLLERS}, **{v: k for k, v in _core.QTS_CONTROLLERS.items()}}
    key = names[_word(controller, where, "controller", list(names))]
    _word(pairing, where, "pairing", _core.QTS_PAIRINGS)
    k = _real(time_scale, where, "time_scale")
    if not (math.isfinite(k) and k > 0):
        raise ValueError(f"{where}: argument 'time_scale' must be finite and > 0, got {k:.9g}")
    if rig is not None and not isinstance(rig, _core.Rig):
        raise TypeError(f"{where}: argument 'rig' must be a Rig or None, got {type(rig).__name__}")
    r = _core.qts_rig() if rig is None else rig
    if seed is not None:
        s = _integer(seed, where, "seed")
        if s < 0:
            raise ValueError(f"{where}: argument 'seed' must be >= 0, got {s}")
        r = r.replace(seed=s)
    c = _CLASSES[key](setting=setting, pairing=_core.qts_pairing(setting, pairing))
    return _core.simulate(_core.quadruple_tank_params(setting), c, _core.qts_benchmark(k), r)
