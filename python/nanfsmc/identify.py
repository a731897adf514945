# SPDX-License-Identifier: BSD-3-Clause
"""Grey-box identification of a plant and its rig from a user's recording.

A *recording* is a table (a pandas DataFrame, a dict of arrays, or a CSV or Parquet file) with a time
column, one command column per plant input and one measured column per measured signal: any of the
plant's outputs and states (``y``, ``x1``, ... of :func:`signals`). :func:`identify` fits, by
simulation error, the named plant parameters (by their field names, the ``plant.*`` keys of a study
spec), the rig's transport delay, a sensor offset (and gain), and the initial state, with the plant
family's C++ model in the loop (``studies/recording.hpp``: the command of each stamp held until the
next stamp and clipped to the actuator limits, RK4 between events, the measurement taken
``delay_s`` earlier) and ``scipy.optimize.least_squares`` as the optimizer. The noise level and
colour come from the residuals; each estimate has a standard error from the Jacobian at the optimum
and the correlation matrix says which estimates trade off. A held-out final part of the recording
validates the model like MATLAB's ``compare`` and ``resid``: fit %, the residuals' autocorrelation
with its 99 % band, and a first- or second-order ARX model as a linear baseline
(:meth:`Identification.validate`). The result saves as a study file (``rig.toml``) that
``python -m nanfsmc study`` runs and :func:`load_rig` reads back.

scipy and pandas are the ``identify`` extra: ``pip install 'nanfsmc[identify]'``.
"""
from __future__ import annotations

import math
import numbers
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core, _extras

__all__ = ["identify", "Identification", "Validation", "IdentifiedRig", "load_rig", "signals", "plant_preset",
           "simulate_recording", "recording_from_trace", "arx_fit", "autocorrelation", "fit_percent", "report", "NotIdentifiableError"]


class NotIdentifiableError(ValueError):
    """The recording cannot identify anything (e.g. a constant command)."""


def _require() -> None:
    _extras.require("nanfsmc.identify", ["scipy"])


def _plant_kind(plant: Any, where: str) -> str:
    if not isinstance(plant, str):
        raise TypeError(f"{where}: argument 'plant' must be a str (one of {', '.join(_core.plant_kinds())}), "
                        f"got {type(plant).__name__}")
    if plant not in _core.plant_kinds():
        raise ValueError(f"{where}: argument 'plant' must be one of {', '.join(_core.plant_kinds())}, got {plant!r}")
    return plant


def signals(plant: str = "coupled_tank") -> List[str]:
    """The signal names a measured column can stand for: the outputs (``y``, or ``y1``, ``y2``, ...),
    then the states (``x1``, ``x2``, ...), in the order of :func:`simulate_recording`'s columns."""
    return list(_core._recording_signals(_plant_kind(plant, "signals()")))


def plant_preset(plant: str = "coupled_tank") -> Dict[str, float]:
    """The plant family's preset parameters by field name (what :func:`identify` starts from)."""
    return dict(_core._plant_preset(_plant_kind(plant, "plant_preset()")))


# ---- the recording ---------------------------------------------------------------------------------

def _names(arg: Any, what: str, where: str) -> List[str]:
    if isinstance(arg, str):
        return [arg]
    if isinstance(arg, (list, tuple)) and arg and all(isinstance(a, str) for a in arg):
        return list(arg)
    raise TypeError(f"{where}: argument '{what}' must be a column name or a non-empty list of names, got {arg!r}")


def _table(recording: Any, where: str) -> Mapping[str, Any]:
    if isinstance(recording, (str, os.PathLike)):
        path = os.fspath(recording)
        if not os.path.isfile(path):
            raise ValueError(f"{where}: recording file {path!r} does not exist")
        _extras.require(where, ["pandas"])
        import pandas as pd

        if path.lower().endswith((".parquet", ".pq")):
            _extras.require(where, ["pyarrow"])
            return pd.read_parquet(path)
        return pd.read_csv(path)
    if hasattr(recording, "columns") and hasattr(recording, "__getitem__"):  # a DataFrame
        return recording
    if isinstance(recording, Mapping):
        return recording
    raise TypeError(f"{where}: argument 'recording' must be a DataFrame, a dict of columns or a CSV/Parquet path, "
                    f"got {type(recording).__name__}")


def _column(table: Mapping[str, Any], name: str, where: str) -> np.ndarray:
    cols = list(table.columns) if hasattr(table, "columns") else list(table.keys())
    if name not in cols:
        raise ValueError(f"{where}: no column {name!r} in the recording (columns: {', '.join(map(str, cols))})")
    try:
        a = np.asarray(table[name], dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{where}: column {name!r} must hold numbers") from None
    return a


class _Recording:
    """The checked columns: stamps, commands (held over NaN), measured columns (NaN: missing)."""

    def __init__(self, recording: Any, plant: str, time: Any, command: Any, output: Any, measures: Any,
                 u_min: Any, u_max: Any, where: str):
        table = _table(recording, where)
        self.plant = plant
        if not isinstance(time, str):
            raise TypeError(f"{where}: argument 'time' must be a column name, got {time!r}")
        self.time_name = time
        self.command_names = _names(command, "command", where)
        self.output_names = _names(output, "output", where)
        nu = _core._recording_inputs(plant)
        if len(self.command_names) != nu:
            raise ValueError(f"{where}: the plant {plant!r} has {nu} input(s): argument 'command' must name {nu} "
                             f"column(s), got {self.command_names}")
        sig = signals(plant)
        if measures is None:
            outs = [s for s in sig if s.startswith("y")]
            measures = outs[: len(self.output_names)] if len(self.output_names) <= len(outs) else None
            if measures is None:
                raise ValueError(f"{where}: {len(self.output_names)} measured columns but the plant has {len(outs)} "
                                 f"output(s): say which signal each is with measures= (of {', '.join(sig)})")
        measures = _names(measures, "measures", where)
        if len(measures) != len(self.output_names):
            raise ValueError(f"{where}: argument 'measures' needs one signal per measured column "
                             f"({len(self.output_names)}), got {measures}")
        for m in measures:
            if m not in sig:
                raise ValueError(f"{where}: argument 'measures': unknown signal {m!r} of {plant!r} (one of {', '.join(sig)})")
        self.measures = measures
        self.signal_index = [sig.index(m) for m in measures]

        t = _column(table, time, where)
        if t.size < 2:
            raise ValueError(f"{where}: time column {time!r} needs at least 2 stamps, got {t.size}")
        bad = np.flatnonzero(~np.isfinite(t))
        if bad.size:
            raise ValueError(f"{where}: time column {time!r} has a non-finite stamp at row {bad[0]}")
        dt = np.diff(t)
        bad = np.flatnonzero(~(dt > 0))
        if bad.size:
            k = int(bad[0]) + 1
            raise ValueError(f"{where}: time column {time!r} must increase strictly: row {k} has {t[k]!r} "
                             f"after {t[k - 1]!r}")
        self.t = t
        u = np.empty((t.size, nu))
        for i, name in enumerate(self.command_names):
            c = _column(table, name, where)
            if c.size != t.size:
                raise ValueError(f"{where}: column {name!r} has {c.size} rows, the time column {t.size}")
            finite = np.isfinite(c)
            if not finite.any():
                raise ValueError(f"{where}: command column {name!r} has no finite value")
            # a missing command: the last one sent is still held (the first known before it)
            idx = np.where(finite, np.arange(c.size), 0)
            np.maximum.accumulate(idx, out=idx)
            first = int(np.argmax(finite))
            c = np.where(np.arange(c.size) < first, c[first], c[idx])
            u[:, i] = c
        self.u = u
        self.u_min = self._limits(u_min, "u_min", nu, where)
        self.u_max = self._limits(u_max, "u_max", nu, where)
        if self.u_min and self.u_max and not all(b > a for a, b in zip(self.u_min, self.u_max)):
            raise ValueError(f"{where}: argument 'u_max' must be > 'u_min', got {self.u_max} and {self.u_min}")
        lo = self.u_min or [-math.inf] * nu
        hi = self.u_max or [math.inf] * nu
        self.u_applied = np.clip(u, lo, hi)
        y = np.empty((t.size, len(self.output_names)))
        for j, name in enumerate(self.output_names):
            c = _column(table, name, where)
            if c.size != t.size:
                raise ValueError(f"{where}: column {name!r} has {c.size} rows, the time column {t.size}")
            c = np.where(np.isfinite(c), c, np.nan)
            if not np.isfinite(c).any():
                raise ValueError(f"{where}: measured column {name!r} has no finite value")
            y[:, j] = c
        self.y = y

    @staticmethod
    def _limits(v: Any, name: str, nu: int, where: str) -> List[float]:
        if v is None:
            return []
        vals = [v] if isinstance(v, numbers.Real) and not isinstance(v, bool) else v
        try:
            out = [float(x) for x in vals]
        except (TypeError, ValueError):
            raise TypeError(f"{where}: argument '{name}' must be a number or one per input, got {v!r}") from None
        if isinstance(v, bool) or len(out) != nu or not all(math.isfinite(x) for x in out):
            raise ValueError(f"{where}: argument '{name}' must be {nu} finite number(s), got {v!r}")
        return out

    def check_excitation(self, rows: np.ndarray, where: str) -> None:
        for i, name in enumerate(self.command_names):
            seg = self.u_applied[rows, i]
            if not (np.ptp(seg) > 0):
                raise NotIdentifiableError(
                    f"{where}: the command column {name!r} is constant ({seg[0]:.6g} after the actuator limits) over "
                    f"the fitted part: nothing is identifiable from it (record a command that moves the plant)")


def simulate_recording(plant: str, t_s: Any, command: Any, params: Optional[Mapping[str, float]] = None, *,
                       x0: Optional[Sequence[float]] = None, delay_s: float = 0.0,
                       u_min: Optional[Sequence[float]] = None, u_max: Optional[Sequence[float]] = None,
                       max_step_s: Optional[float] = None) -> np.ndarray:
    """The plant's signals (:func:`signals` order) at every stamp ``t_k - delay_s``, the command of each
    stamp held until the next one and clipped to ``[u_min, u_max]``; ``params`` by field name over the
    family's preset; ``x0`` the state at the first stamp (default zeros); ``max_step_s`` the longest RK4
    step (default a quarter of the median stamp interval, the rig's 4 sub-steps)."""
    where = "simulate_recording()"
    plant = _plant_kind(plant, where)
    t = np.ascontiguousarray(t_s, dtype=float).ravel()
    nu = _core._recording_inputs(plant)
    u = np.ascontiguousarray(command, dtype=float).reshape(t.size, nu) if np.size(command) == t.size * nu else None
    if u is None:
        raise ValueError(f"{where}: argument 'command' must have {t.size} x {nu} values")
    nx = len([s for s in signals(plant) if s.startswith("x")])
    x0 = [0.0] * nx if x0 is None else [float(v) for v in x0]
    p = [(str(k), float(v)) for k, v in (params or {}).items()]
    step = _default_step(t) if max_step_s is None else float(max_step_s)
    lo = [] if u_min is None else [float(v) for v in np.atleast_1d(u_min)]
    hi = [] if u_max is None else [float(v) for v in np.atleast_1d(u_max)]
    (err, out), = _core._simulate_recording(plant, t, u, lo, hi, [(p, x0, float(delay_s))], step, 0)
    if err:
        raise ValueError(f"{where}: {err}")
    return out


def _default_step(t: np.ndarray) -> float:
    return float(np.median(np.diff(t))) / 4.0 if t.size > 1 else 1.0


def recording_from_trace(trace: Any, *, time: str = "t", command: str = "u", output: str = "y") -> Dict[str, np.ndarray]:
    """A recording (dict of columns) from a :class:`nanfsmc.Trace` of the virtual rig: the stamps, the applied
    command(s) and the measured output(s) (delayed, noisy), as a rig's logger would have them. Several
    inputs or outputs get the suffixes 1, 2, ... (``u1``, ``u2``)."""
    if not all(hasattr(trace, a) for a in ("t_s", "command", "output_measured")):
        raise TypeError(f"recording_from_trace(): argument 'trace' must be a nanfsmc.Trace, got {type(trace).__name__}")
    t = np.asarray(trace.t_s, dtype=float)
    u = np.asarray(trace.command, dtype=float).reshape(t.size, -1)
    y = np.asarray(trace.output_measured, dtype=float).reshape(t.size, -1)
    out: Dict[str, np.ndarray] = {time: t}
    for name, a in ((command, u), (output, y)):
        for j in range(a.shape[1]):
            out[name if a.shape[1] == 1 else f"{name}{j + 1}"] = a[:, j].copy()
    return out


# ---- the fit ---------------------------------------------------------------------------------------

def fit_percent(y: np.ndarray, y_hat: np.ndarray) -> float:
    """100 (1 - ||y - y_hat|| / ||y - mean(y)||) over the finite samples (MATLAB's ``compare``)."""
    y = np.asarray(y, dtype=float).ravel()
    y_hat = np.asarray(y_hat, dtype=float).ravel()
    if y.shape != y_hat.shape:
        raise ValueError(f"fit_percent(): y and y_hat must have the same length, got {y.size} and {y_hat.size}")
    ok = np.isfinite(y) & np.isfinite(y_hat)
    if ok.sum() < 2:
        return math.nan
    d = np.linalg.norm(y[ok] - y.mean(where=ok))
    return float(100.0 * (1.0 - np.linalg.norm(y[ok] - y_hat[ok]) / d)) if d > 0 else math.nan


def autocorrelation(e: np.ndarray, lags: int = 25) -> Tuple[np.ndarray, float]:
    """The normalized autocorrelation of e at lags 0..lags (NaN samples skipped) and the half-width of its
    99 % confidence band for white noise, 2.58 / sqrt(N) (MATLAB's ``resid``)."""
    try:
        e = np.asarray(e, dtype=float)
    except (TypeError, ValueError) as err:
        raise TypeError(f"autocorrelation(): argument 'e' must be a 1-D array of real numbers ({err})") from None
    if e.ndim != 1:
        raise ValueError(f"autocorrelation(): argument 'e' must be 1-D, got shape {e.shape}")
    if isinstance(lags, bool) or not isinstance(lags, numbers.Integral) or lags < 0:
        raise ValueError(f"autocorrelation(): argument 'lags' must be an integer >= 0, got {lags!r}")
    ok = np.isfinite(e)
    e = np.where(ok, e - (e[ok].mean() if ok.any() else 0.0), 0.0)
    n = int(ok.sum())
    r0 = float(e @ e)
    lags = max(0, min(int(lags), e.size - 1))
    acf = np.array([float(e[: e.size - k] @ e[k:]) / r0 if r0 > 0 else math.nan for k in range(lags + 1)])
    return acf, 2.58 / math.sqrt(max(n, 1))


class _Model:
    """The parameter vector theta: plant fields, delay, per-column offsets and gains, initial states."""

    def __init__(self, rec: _Recording, free: List[str], fixed: Dict[str, float], delay: Any, offset: bool,
                 gain: bool, x0: Any, delay_max_s: float, where: str):
        self.rec = rec
        preset = plant_preset(rec.plant)
        for k in list(free) + list(fixed):
            if k not in preset:
                raise ValueError(f"{where}: unknown plant parameter {k!r} of {rec.plant!r} (valid: {', '.join(preset)})")
        self.base = {**preset, **fixed}
        self.free = list(free)
        sig = signals(rec.plant)
        self.state_names = [s for s in sig if s.startswith("x")]
        ny = len(rec.output_names)
        names: List[str] = [*self.free]
        self.delay_free = delay is True or delay is None
        self.delay_fixed = 0.0 if self.delay_free else float(delay)
        if self.delay_free:
            names.append("delay_s")
        suffix = [""] if ny == 1 else [f"_{c}" for c in rec.output_names]
        self.offset_names = [f"offset{s}" for s in suffix] if offset else []
        self.gain_names = [f"gain{s}" for s in suffix] if gain else []
        names += self.offset_names + self.gain_names
        self.x0_free = x0 is None
        if not self.x0_free:
            self.x0_fixed = [float(v) for v in x0]
            if len(self.x0_fixed) != len(self.state_names):
                raise ValueError(f"{where}: argument 'x0' must have {len(self.state_names)} values, got {x0!r}")
        else:
            names += [f"{s}_0" for s in self.state_names]
        self.names = names
        self.delay_max_s = delay_max_s

    def n_sim(self) -> int:
        """Parameters that need a simulation for their Jacobian column (offsets and gains do not)."""
        return len(self.free) + self.delay_free + (len(self.state_names) if self.x0_free else 0)

    def sim_index(self) -> List[int]:
        k = len(self.free) + self.delay_free
        x = list(range(len(self.names) - len(self.state_names), len(self.names))) if self.x0_free else []
        return list(range(k)) + x

    def unpack(self, th: np.ndarray):
        i = 0
        plant = dict(self.base)
        for k in self.free:
            plant[k] = float(th[i])
            i += 1
        delay = self.delay_fixed
        if self.delay_free:
            delay = float(th[i])
            i += 1
        ny = len(self.rec.output_names)
        off = np.zeros(ny)
        gain = np.ones(ny)
        if self.offset_names:
            off = np.asarray(th[i:i + ny], dtype=float)
            i += ny
        if self.gain_names:
            gain = np.asarray(th[i:i + ny], dtype=float)
            i += ny
        x0 = [float(v) for v in th[i:i + len(self.state_names)]] if self.x0_free else self.x0_fixed
        return plant, delay, off, gain, x0

    def spec(self, th: np.ndarray):
        plant, delay, _, _, x0 = self.unpack(th)
        return ([(k, float(v)) for k, v in plant.items()], x0, delay)


def _guess_x0(plant: str, params: Dict[str, float], rec: _Recording, offsets: np.ndarray) -> List[float]:
    sig = signals(plant)
    nx = len([s for s in sig if s.startswith("x")])
    y0 = []
    for j in range(rec.y.shape[1]):
        col = rec.y[:, j]
        y0.append(float(col[np.isfinite(col)][0]) - float(offsets[j]))
    x = [0.0] * nx
    if plant == "coupled_tank":
        level = y0[0] if rec.measures[0] in ("y", "x2") else 0.0
        r = (params["b2_cm2"] * params["C2"]) / (params["b1_cm2"] * params["C1"])
        x = [max(level, 0.0) * r * r, max(level, 0.0)]  # at rest: equal outflows of both tanks
    elif plant.startswith("quadruple_tank"):
        # the unmeasured (upper) tanks where the first command would settle them: the plant run with it
        # held for half the recording from the measured levels
        x = [float(np.mean(y0))] * nx
        span = float(rec.t[-1] - rec.t[0])
        tt = np.array([0.0, 0.5 * span])
        uu = np.vstack([rec.u_applied[0], rec.u_applied[0]])
        out = simulate_recording(plant, tt, uu, params, x0=x, max_step_s=max(span / 2000.0, 1e-3))
        ny = len([s for s in sig if s.startswith("y")])
        x = [max(float(v), 0.0) for v in out[-1, ny:]]
    for j, m in enumerate(rec.measures):  # a measured state starts where it was read
        if m.startswith("x"):
            x[int(m[1:]) - 1] = y0[j]
        elif plant.startswith("quadruple_tank") and m in ("y1", "y2"):
            x[int(m[1:]) - 1] = y0[j]
        elif plant == "dc_motor_arm":
            x[0] = y0[j]
    return x


class Identification:
    """What :func:`identify` found.

    ``params``: name -> estimate of every fitted quantity (plant fields, ``delay_s``, ``offset``, ``gain``,
    ``x1_0``, ...); ``stderr``: name -> standard error (from the Jacobian at the optimum); ``correlation``:
    their correlation matrix (rows and columns in the order of ``names``); ``not_identifiable``: the names the
    recording cannot determine (a flat or degenerate direction of the Jacobian, or a standard error as large
    as the value); ``noise_std`` and ``noise_tau_s``: the residuals' level and colour (first-order time
    constant from their lag-1 autocorrelation, 0 when white); ``plant_params``: every plant field;
    ``rig``: the ``rig.*`` keys (``Ts_s``, ``delay_s``, ``noise_std``, ``noise_tau_s``, ``u_min``, ``u_max``)."""

    def __init__(self, **kw: Any):
        self.__dict__.update(kw)

    def __repr__(self) -> str:
        body = ", ".join(f"{k}={v:.6g}±{self.stderr[k]:.2g}" for k, v in self.params.items())
        return f"<nanfsmc.identify.Identification {self.plant}: {body}>"

    # -- what the rest of the library takes
    def spec(self) -> Dict[str, Any]:
        """A study spec base: ``{"plant": ..., "plant.C1": ..., "rig.delay_s": ..., ...}``."""
        out: Dict[str, Any] = {"plant": self.plant}
        out.update({f"plant.{k}": float(v) for k, v in self.plant_params.items()})
        out.update({f"rig.{k}": v for k, v in self.rig.items()})
        return out

    def plant_object(self) -> Any:
        """The identified plant as a ``nanfsmc`` plant object (``nf.CoupledTank(C1=..., ...)``)."""
        return IdentifiedRig(self.spec()).plant()

    def rig_object(self) -> Any:
        """The identified rig as ``nf.Rig(...)``."""
        return IdentifiedRig(self.spec()).rig()

    def save(self, path: str) -> str:
        """Writes the identified plant and rig as a study file (TOML): ``[base]`` holds the spec, ``[grid]``
        the three controllers, comments the standard errors; ``python -m nanfsmc study`` runs it and
        :func:`load_rig` reads it. Returns the path."""
        lines = ["# SPDX-License-Identifier: BSD-3-Clause",
                 f"# Identified from a recording by nanfsmc.identify ({self.samples} samples, plant {self.plant}).",
                 "# estimate +- standard error (from the Jacobian at the optimum):"]
        for k, v in self.params.items():
            flag = "  NOT IDENTIFIABLE from this recording" if k in self.not_identifiable else ""
            lines.append(f"#   {k} = {v:.9g} +- {self.stderr[k]:.3g}{flag}")
        off = {k: v for k, v in self.params.items() if k.startswith(("offset", "gain"))}
        if off:
            lines.append("# the sensor's offset and gain are the recording's, not the rig's: subtract them from readings")
        if self.validation is not None:
            v = self.validation
            lines.append(f"# held-out fit: {v.fit_percent:.2f} % (linear ARX baseline: {v.baseline_fit_percent:.2f} %)")
        lines += [f'name = "identified {self.plant}"', "", "[base]"]
        for k, val in self.spec().items():
            lines.append(f'"{k}" = ' + (f'"{val}"' if isinstance(val, str) else repr(float(val))))
        lines += ["", "[grid]", 'controller = ["nanfsmc", "ansmc", "pid"]', ""]
        d = os.path.dirname(os.path.abspath(path))
        os.makedirs(d, exist_ok=True)
        tmp = f"{path}.tmp-{os.getpid()}"  # written whole or not at all
        try:
            with open(tmp, "w", encoding="utf-8") as f:
                f.write("\n".join(lines))
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        return path

    # -- simulation and validation
    def simulate(self, recording: Any = None) -> np.ndarray:
        """The model's prediction of the measured columns (gain and offset applied) at the stamps of the
        fitted recording, or of another ``recording`` with the same column names (its initial state is
        then estimated from it, the other parameters kept)."""
        if recording is None:
            return self._y_sim.copy()
        return self.validate(recording).y_sim

    def validate(self, recording: Any = None, figure: Optional[str] = None, lags: int = 25) -> "Validation":
        """The model on the held-out part of the fitted recording (or on another recording: then its initial
        state is re-estimated and all of it is held out): fit %, the residuals' autocorrelation with its 99 %
        band, and the same fit % of the ARX baseline fitted on the fitting part. ``figure``: a path to draw
        measured vs simulated output and the autocorrelation (needs matplotlib)."""
        if recording is None:
            v = self.validation
            if v is None:
                raise ValueError("validate(): identify() was called with holdout=0: pass a recording to validate on")
        else:
            v = _validate_other(self, recording, lags)
        if figure is not None:
            v.figure(figure)
        return v


class Validation:
    """Held-out validation: ``fit_percent`` (per measured column in ``fit_percent_per_column``), ``acf`` and
    ``acf_band`` (the residuals' autocorrelation at lags 0.. in samples, and the 99 % band), ``acf_outside``
    (the share of lags >= 1 outside the band), ``baseline_fit_percent`` and ``baseline`` (the ARX model),
    and the series ``t``, ``y``, ``y_sim``, ``y_baseline``, ``holdout_start_s``."""

    def __init__(self, **kw: Any):
        self.__dict__.update(kw)

    def __repr__(self) -> str:
        return (f"<nanfsmc.identify.Validation fit {self.fit_percent:.2f} % (ARX {self.baseline_fit_percent:.2f} %), "
                f"{100 * self.acf_outside:.0f} % of residual lags outside the 99 % band>")

    def figure(self, path: str) -> str:
        """Measured vs simulated output (and the ARX baseline) over time, the held-out part shaded, and the
        residual autocorrelation with its band; written to ``path`` (format from its suffix)."""
        _extras.require("Validation.figure()", ["matplotlib"])
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        ny = self.y.shape[1]
        fig, axes = plt.subplots(ny + 1, 1, figsize=(9, 3 + 2.4 * ny), constrained_layout=True)
        for j in range(ny):
            ax = axes[j]
            ax.plot(self.t, self.y[:, j], ".", ms=1.5, color="0.6", label="measured")
            ax.plot(self.t, self.y_sim[:, j], lw=1.2, label=f"nonlinear model (held-out fit {self.fit_percent_per_column[j]:.1f} %)")
            ax.plot(self.t, self.y_baseline[:, j], lw=1.0, ls="--",
                    label=f"{self.baseline['name']} (held-out fit {self.baseline_fit_per_column[j]:.1f} %)")
            ax.axvspan(self.holdout_start_s, self.t[-1], color="0.9", zorder=0, label="held out")
            ax.set_ylabel(self.columns[j])
            ax.legend(loc="best", fontsize=8)
        axes[ny - 1].set_xlabel("t [s]")
        ax = axes[ny]
        lag = np.arange(self.acf.size)
        ax.vlines(lag, 0, self.acf, color="C0")
        ax.axhspan(-self.acf_band, self.acf_band, color="C1", alpha=0.25, label="99 % band (white residuals)")
        ax.set_xlabel("lag [samples]")
        ax.set_ylabel("residual autocorrelation")
        ax.legend(loc="best", fontsize=8)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        return path


def arx_fit(t: np.ndarray, u: np.ndarray, y: np.ndarray, rows: np.ndarray, delay_s: float = 0.0) -> Dict[str, Any]:
    """A linear baseline: ARX models y_k + a_1 y_{k-1} + ... = b_1 u_{k-n_k} + ... + c of orders 1 and 2 (one per
    measured column, every input) fitted by least squares (numpy.linalg.lstsq) on the stamps ``rows`` of a
    uniform grid (the median stamp interval, at most 500 points over the fitted part; the measurement and
    the command averaged over each interval), with the input delay n_k from ``delay_s``; returns the order whose
    free-run simulation fits the fitted part best, with its simulation on the stamps ``t`` (``y_sim``)."""
    t = np.asarray(t, float)
    u = np.asarray(u, float).reshape(t.size, -1)
    y = np.asarray(y, float).reshape(t.size, -1)
    span = t[rows][-1] - t[rows][0]
    dt = max(float(np.median(np.diff(t))), span / 500.0)
    grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
    bins = np.clip(((t - t[0]) / dt).astype(int), 0, grid.size - 1)  # the grid interval of each stamp

    def binned(v: np.ndarray) -> np.ndarray:  # the mean over each interval, interpolated where none
        ok = np.isfinite(v)
        cnt = np.bincount(bins[ok], minlength=grid.size)
        tot = np.bincount(bins[ok], weights=v[ok], minlength=grid.size)
        have = cnt > 0
        mean = np.where(have, tot / np.maximum(cnt, 1), np.nan)
        return np.interp(grid, grid[have], mean[have])

    ug = np.column_stack([binned(u[:, i]) for i in range(u.shape[1])])
    fit_end = np.searchsorted(grid, t[rows][-1], side="right")
    fit_start = np.searchsorted(grid, t[rows][0], side="left")
    nk = max(1, int(round(delay_s / dt)) + 1)
    best: Optional[Dict[str, Any]] = None
    for order in (1, 2):
        ysim_all = np.empty((t.size, y.shape[1]))
        coefs = []
        for j in range(y.shape[1]):
            yg = binned(y[:, j])
            k0 = fit_start + max(order, nk + order - 1)
            ks = np.arange(k0, fit_end)
            cols = [-yg[ks - i] for i in range(1, order + 1)]
            for i in range(u.shape[1]):
                cols += [ug[ks - nk - m, i] for m in range(order)]
            cols.append(np.ones(ks.size))
            A = np.column_stack(cols)
            theta = np.linalg.lstsq(A, yg[ks], rcond=None)[0]
            a = theta[:order]
            b = theta[order:-1].reshape(u.shape[1], order)
            c = theta[-1]
            ys = yg.copy()  # free run from the measured start
            for k in range(max(order, nk + order - 1), grid.size):
                v = c - sum(a[i - 1] * ys[k - i] for i in range(1, order + 1))
                v += sum(b[i, m] * ug[k - nk - m, i] for i in range(u.shape[1]) for m in range(order))
                ys[k] = v
            ysim_all[:, j] = np.interp(t, grid, ys)
            coefs.append({"a": a.tolist(), "b": b.tolist(), "c": float(c)})
        score = np.mean([fit_percent(y[rows, j], ysim_all[rows, j]) for j in range(y.shape[1])])
        cand = {"name": f"ARX({order},{order}) n_k={nk}", "order": order, "nk": nk, "dt_s": dt, "coefficients": coefs,
                "y_sim": ysim_all, "fit_percent_fitted": float(score)}
        if best is None or (math.isfinite(score) and not score <= best["fit_percent_fitted"]):
            best = cand
    assert best is not None
    return best


def _validation(res: Identification, rec: _Recording, y_sim: np.ndarray, hold: np.ndarray, fit_rows: np.ndarray,
                lags: int) -> Validation:
    ny = rec.y.shape[1]
    fits = [fit_percent(rec.y[hold, j], y_sim[hold, j]) for j in range(ny)]
    e = (rec.y[hold] - y_sim[hold])
    acfs = [autocorrelation(e[:, j], lags) for j in range(ny)]
    acf, band = acfs[0]
    base = arx_fit(rec.t, rec.u_applied, rec.y, fit_rows, res.params.get("delay_s", res.rig.get("delay_s", 0.0)))
    bfits = [fit_percent(rec.y[hold, j], base["y_sim"][hold, j]) for j in range(ny)]
    outside = float(np.mean(np.abs(acf[1:]) > band)) if acf.size > 1 else math.nan
    return Validation(fit_percent=float(np.mean(fits)), fit_percent_per_column=fits, acf=acf, acf_band=band,
                      acf_outside=outside, baseline=base, baseline_fit_percent=float(np.mean(bfits)),
                      baseline_fit_per_column=bfits, t=rec.t, y=rec.y, y_sim=y_sim, y_baseline=base["y_sim"],
                      holdout_start_s=float(rec.t[hold][0]), columns=rec.output_names)


def _validate_other(res: Identification, recording: Any, lags: int) -> Validation:
    where = "Identification.validate()"
    _require()
    rec = _Recording(recording, res.plant, res.columns["time"], res.columns["command"], res.columns["output"],
                     res.columns["measures"], res.rig.get("u_min") if res.limits else None,
                     res.rig.get("u_max") if res.limits else None, where)
    fixed = dict(res.plant_params)
    kw = dict(fixed=fixed, free=[], delay=res.params.get("delay_s", res.rig["delay_s"]), holdout=0.0, outliers=None,
              max_step_s=res.max_step_s)
    sensor = {k: v for k, v in res.params.items() if k.startswith(("offset", "gain"))}
    x0 = _fit(rec, res.plant, sensor_fixed=sensor, where=where, **kw)
    rows = np.arange(rec.t.size)
    return _validation(res, rec, x0._y_sim, rows, rows, lags)


def identify(recording: Any, plant: str = "coupled_tank", *, time: str = "t", command: Union[str, Sequence[str]] = "u",
             output: Union[str, Sequence[str]] = "y", measures: Optional[Union[str, Sequence[str]]] = None,
             free: Sequence[str] = ("C1", "C2", "Kp_cm3_s_V"), fixed: Optional[Mapping[str, float]] = None,
             delay: Union[bool, float] = True, delay_max_s: Optional[float] = None, offset: bool = True,
             gain: bool = False, x0: Optional[Sequence[float]] = None, u_min: Any = None, u_max: Any = None,
             holdout: float = 0.25, outliers: Optional[float] = 5.0, max_step_s: Optional[float] = None,
             threads: int = 0) -> Identification:
    """Identifies the named plant parameters and the rig from a recording by simulation error.

    ``recording``: a DataFrame, a dict of columns, or a CSV / Parquet path with the columns named by
    ``time``, ``command`` (one per plant input) and ``output`` (one or more measured columns, each one of the
    plant's signals given by ``measures``: ``y``, ``x1``, ...; default the outputs in order). ``free``: the
    plant fields to fit (``plant.*`` keys without the prefix); ``fixed``: plant fields to set otherwise
    (default the family's preset). ``delay``: True to fit the measurement delay in [0, ``delay_max_s``]
    (default a tenth of the recording), or its known value [s]. ``offset`` / ``gain``: fit a sensor offset /
    gain per measured column (the gain trades off exactly against the coupled tank's C1, C2 and Kp: its scale
    is not identifiable together with them). ``x0``: the initial state, fitted when None. ``u_min``,
    ``u_max``: the actuator limits (the command column is what was sent before saturation; the plant gets it
    clipped). ``holdout``: the final share of the recording kept out of the fit for :meth:`~Identification.validate`.
    ``outliers``: readings further than this many robust standard deviations (1.4826 MAD) from the first fit
    are dropped and the fit repeated (None: keep all). Missing readings (NaN) are skipped, a missing command
    holds the previous one. Raises ValueError naming the column for unusable data and
    :class:`NotIdentifiableError` for a constant command."""
    where = "identify()"
    _require()
    plant = _plant_kind(plant, where)
    if not isinstance(free, (list, tuple)) or not all(isinstance(f, str) for f in free):
        raise TypeError(f"{where}: argument 'free' must be a list of plant field names, got {free!r}")
    if len(set(free)) != len(free):
        raise ValueError(f"{where}: argument 'free' names a parameter twice: {list(free)}")
    fixed_d: Dict[str, float] = {}
    if fixed is not None:
        if not isinstance(fixed, Mapping):
            raise TypeError(f"{where}: argument 'fixed' must be a dict of plant fields, got {type(fixed).__name__}")
        for k, v in fixed.items():
            if not isinstance(v, numbers.Real) or isinstance(v, bool) or not math.isfinite(float(v)):
                raise ValueError(f"{where}: argument 'fixed': {k!r} must be a finite number, got {v!r}")
            fixed_d[str(k)] = float(v)
    if not (isinstance(delay, bool) or (isinstance(delay, numbers.Real) and math.isfinite(delay) and delay >= 0)):
        raise ValueError(f"{where}: argument 'delay' must be True (fit it) or a known delay >= 0 [s], got {delay!r}")
    if delay is False:
        delay = 0.0
    if not isinstance(holdout, numbers.Real) or isinstance(holdout, bool) or not (0 <= float(holdout) < 0.9):
        raise ValueError(f"{where}: argument 'holdout' must be a share in [0, 0.9), got {holdout!r}")
    if outliers is not None and (not isinstance(outliers, numbers.Real) or isinstance(outliers, bool) or not outliers > 0):
        raise ValueError(f"{where}: argument 'outliers' must be None or a number > 0, got {outliers!r}")
    for name, v in (("offset", offset), ("gain", gain)):
        if not isinstance(v, bool):
            raise TypeError(f"{where}: argument '{name}' must be a bool, got {v!r}")
    if max_step_s is not None and (not isinstance(max_step_s, numbers.Real) or not (0 < float(max_step_s) < math.inf)):
        raise ValueError(f"{where}: argument 'max_step_s' must be None or a number > 0, got {max_step_s!r}")
    if not isinstance(threads, numbers.Integral) or isinstance(threads, bool) or threads < 0:
        raise ValueError(f"{where}: argument 'threads' must be an integer >= 0, got {threads!r}")
    if delay_max_s is not None and (not isinstance(delay_max_s, numbers.Real) or not (0 < float(delay_max_s) < math.inf)):
        raise ValueError(f"{where}: argument 'delay_max_s' must be None or a number > 0, got {delay_max_s!r}")
    rec = _Recording(recording, plant, time, command, output, measures, u_min, u_max, where)
    return _fit(rec, plant, free=list(free), fixed=fixed_d, delay=delay, delay_max_s=delay_max_s, offset=offset,
                gain=gain, x0=x0, holdout=float(holdout), outliers=outliers, max_step_s=max_step_s,
                threads=int(threads), where=where)


def _fit(rec: _Recording, plant: str, *, free: List[str], fixed: Dict[str, float], delay: Any, holdout: float,
         outliers: Optional[float], max_step_s: Optional[float], where: str, delay_max_s: Optional[float] = None,
         offset: bool = True, gain: bool = False, x0: Any = None, threads: int = 0,
         sensor_fixed: Optional[Dict[str, float]] = None) -> Identification:
    from scipy.optimize import least_squares

    n = rec.t.size
    n_fit = n if holdout == 0 else max(2, int(round(n * (1.0 - holdout))))
    fit_rows = np.arange(n_fit)
    rec.check_excitation(fit_rows, where)
    duration = float(rec.t[-1] - rec.t[0])
    dmax = float(delay_max_s) if delay_max_s is not None else 0.1 * duration
    if sensor_fixed is not None:  # validation on another recording: only x0 is fitted
        offset = gain = False
    model = _Model(rec, free, fixed, delay, offset, gain, x0, dmax, where)
    step = _default_step(rec.t) if max_step_s is None else float(max_step_s)
    ny = rec.y.shape[1]
    sens_off = np.zeros(ny)
    sens_gain = np.ones(ny)
    if sensor_fixed:
        for j, s in enumerate([""] if ny == 1 else [f"_{c}" for c in rec.output_names]):
            sens_off[j] = sensor_fixed.get(f"offset{s}", 0.0)
            sens_gain[j] = sensor_fixed.get(f"gain{s}", 1.0)

    # the starting point and the bounds
    th0: List[float] = [model.base[k] for k in free]
    lo: List[float] = [0.0 if model.base[k] > 0 else -np.inf for k in free]
    hi: List[float] = [np.inf] * len(free)
    typ: List[float] = [max(abs(model.base[k]), 1e-6) for k in free]
    dt_med = float(np.median(np.diff(rec.t)))
    if model.delay_free:
        th0.append(min(dt_med, dmax))
        lo.append(0.0)
        hi.append(dmax)
        typ.append(dt_med)
    yscale = [max(float(np.nanstd(rec.y[:, j])), 1e-6) for j in range(ny)]
    th0 += [0.0] * len(model.offset_names)
    lo += [-np.inf] * len(model.offset_names)
    hi += [np.inf] * len(model.offset_names)
    typ += yscale[: len(model.offset_names)]
    th0 += [1.0] * len(model.gain_names)
    lo += [0.0] * len(model.gain_names)
    hi += [np.inf] * len(model.gain_names)
    typ += [1.0] * len(model.gain_names)
    if model.x0_free:
        xg = _guess_x0(plant, model.base, rec, sens_off)
        th0 += xg
        levels = plant == "coupled_tank" or plant.startswith("quadruple_tank")  # a tank holds no negative level
        xg[:] = [max(v, 0.0) for v in xg] if levels else xg
        th0[-len(xg):] = xg
        lo += [0.0 if levels else -np.inf] * len(xg)
        hi += [np.inf] * len(xg)
        typ += [max(abs(v), 1.0) for v in xg]
    th0a = np.clip(np.asarray(th0, float), np.asarray(lo) + 1e-12 * np.asarray(typ), hi)
    lo_a, hi_a, typ_a = np.asarray(lo), np.asarray(hi), np.asarray(typ)
    sim_idx = model.sim_index()
    t_arr = np.ascontiguousarray(rec.t[:n_fit])
    u_arr = np.ascontiguousarray(rec.u[:n_fit])
    sig = rec.signal_index
    mask = np.isfinite(rec.y[:n_fit])
    cache: Dict[bytes, Any] = {}

    def run(thetas: List[np.ndarray], t: np.ndarray, u: np.ndarray) -> List[np.ndarray]:
        res = _core._simulate_recording(plant, t, u, rec.u_min, rec.u_max, [model.spec(th) for th in thetas], step,
                                        threads)
        out = []
        for err, a in res:
            if err:
                raise ValueError(f"{where}: {err}")
            out.append(a[:, sig])
        return out

    def predict(th: np.ndarray, s: np.ndarray) -> np.ndarray:
        _, _, off, g, _ = model.unpack(th)
        if sensor_fixed is not None:
            off, g = sens_off, sens_gain
        return g * s + off

    def residual(th: np.ndarray) -> np.ndarray:
        key = th.tobytes()
        if key not in cache:
            cache.clear()
            cache[key] = run([th], t_arr, u_arr)[0]
        s = cache[key]
        return (rec.y[:n_fit] - predict(th, s))[mask]

    def jac(th: np.ndarray) -> np.ndarray:
        s0 = cache.get(th.tobytes())
        if s0 is None:
            residual(th)
            s0 = cache[th.tobytes()]
        J = np.zeros((int(mask.sum()), th.size))
        thetas, hs = [], []
        for i in sim_idx:
            # the delay's step well above the event snapping of the simulation (1e-11 of the time span)
            h = (1e-4 if model.delay_free and i == len(free) else 1e-7) * typ_a[i]
            if th[i] + h > hi_a[i]:
                h = -h
            tp = th.copy()
            tp[i] += h
            thetas.append(tp)
            hs.append(h)
        sims = run(thetas, t_arr, u_arr) if thetas else []
        p0 = predict(th, s0)
        for i, h, s in zip(sim_idx, hs, sims):
            J[:, i] = (-(predict(th, s) - p0) / h)[mask]
        _, _, off, g, _ = model.unpack(th)
        i = len(free) + model.delay_free
        if sensor_fixed is None:
            for j in range(len(model.offset_names)):
                col = np.zeros_like(s0)
                col[:, j] = -1.0
                J[:, i] = col[mask]
                i += 1
            for j in range(len(model.gain_names)):
                col = np.zeros_like(s0)
                col[:, j] = -s0[:, j]
                J[:, i] = col[mask]
                i += 1
        return J

    def solve(th_start: np.ndarray):
        return least_squares(residual, th_start, jac=jac, bounds=(lo_a, hi_a), x_scale=typ_a, method="trf",
                             ftol=1e-12, xtol=1e-12, gtol=1e-12, max_nfev=200)

    sol = solve(th0a)
    if model.delay_free and dmax > 0:
        # a scan of the delay with the rest at the first fit: the cost can have a local minimum in it
        grid = np.linspace(0.0, dmax, 41)
        thetas = []
        for d in grid:
            tp = sol.x.copy()
            tp[len(free)] = d
            thetas.append(tp)
        sims = run(thetas, t_arr, u_arr)
        costs = [float(np.sum(((rec.y[:n_fit] - predict(tp, s))[mask]) ** 2)) for tp, s in zip(thetas, sims)]
        k = int(np.argmin(costs))
        if costs[k] < 0.99 * 2.0 * sol.cost:
            sol2 = solve(thetas[k])
            if sol2.cost < sol.cost:
                sol = sol2
    dropped = 0
    if outliers is not None:
        for _ in range(3):
            r = rec.y[:n_fit] - predict(sol.x, run([sol.x], t_arr, u_arr)[0])
            med = np.nanmedian(r, axis=0)
            mad = 1.4826 * np.nanmedian(np.abs(r - med), axis=0)
            bad = mask & (np.abs(r - med) > outliers * np.maximum(mad, 1e-12))
            if not bad.any():
                break
            mask = mask & ~bad
            dropped += int(bad.sum())
            cache.clear()
            sol = solve(sol.x)

    th = sol.x
    r = residual(th)
    J = jac(th)
    m, p = J.shape
    dof = max(m - p, 1)
    s2 = float(r @ r) / dof
    # the covariance s^2 (J^T J)^-1 through the SVD of the column-scaled Jacobian (pinv where singular)
    norms = np.linalg.norm(J, axis=0)
    scale = np.where(norms > 0, norms, 1.0)
    U, sv, Vt = np.linalg.svd(J / scale, full_matrices=False)
    tol = max(m, p) * np.finfo(float).eps * (sv[0] if sv.size else 0.0) * 1e3
    inv = np.where(sv > tol, 1.0 / np.where(sv > 0, sv, 1.0) ** 2, 0.0)
    cov = (Vt.T * inv) @ Vt / np.outer(scale, scale) * s2
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(se, se)
    names = model.names
    flat = set()
    for i in range(p):  # no effect at all, or on a (near) null direction of the Jacobian
        if norms[i] <= 1e-12 * max(norms.max(), 1e-300):
            flat.add(names[i])
    for k, s in enumerate(sv):
        if s <= 1e-6 * sv[0]:
            for i in np.flatnonzero(np.abs(Vt[k]) > 0.1):
                flat.add(names[int(i)])
    for i, nme in enumerate(names):
        size = abs(th[i]) if nme in free or nme.startswith("gain") else typ_a[i] + abs(th[i])
        if not se[i] < 0.5 * size:
            flat.add(nme)
    params = {nme: float(v) for nme, v in zip(names, th)}
    stderr = {nme: (float(v) if nme not in flat or math.isfinite(v) else math.inf) for nme, v in zip(names, se)}
    for nme in flat:
        if stderr[nme] == 0.0:
            stderr[nme] = math.inf
    plant_p, delay_v, _, _, x0_v = model.unpack(th)

    # the noise: level and colour of the residuals (over the whole fitted part, in stamp order)
    full_y_sim = predict(th, run([th], np.ascontiguousarray(rec.t), np.ascontiguousarray(rec.u))[0])
    e = (rec.y[:n_fit] - full_y_sim[:n_fit])
    e = np.where(mask, e, np.nan)
    sigma = math.sqrt(s2)
    acf1, _ = autocorrelation(e[:, 0], 1)
    rho = float(acf1[1]) if acf1.size > 1 else 0.0
    tau = float(-dt_med / math.log(rho)) if 0.05 < rho < 1 else 0.0  # below 0.05: white within its band
    rig: Dict[str, Any] = {"Ts_s": dt_med, "delay_s": float(delay_v), "noise_std": sigma, "noise_tau_s": tau}
    if rec.u_min:
        rig["u_min"] = rec.u_min[0]
    if rec.u_max:
        rig["u_max"] = rec.u_max[0]
    res = Identification(
        plant=plant, params=params, stderr=stderr, names=names, correlation=corr, covariance=cov,
        not_identifiable=sorted(flat, key=names.index), noise_std=sigma, noise_tau_s=tau, plant_params=plant_p,
        rig=rig, x0=x0_v, samples=int(mask.sum()), outliers_dropped=dropped, cost=float(sol.cost),
        success=bool(sol.success), nfev=int(sol.nfev), max_step_s=step, limits=bool(rec.u_min or rec.u_max),
        columns={"time": rec.time_name, "command": rec.command_names, "output": rec.output_names,
                 "measures": rec.measures},
        fit_rows=n_fit, validation=None, _y_sim=full_y_sim)
    if n_fit < n:
        res.validation = _validation(res, rec, full_y_sim, np.arange(n_fit, n), fit_rows, 25)
    return res


# ---- rig.toml --------------------------------------------------------------------------------------

class IdentifiedRig:
    """An identified plant and rig as a study spec (``spec``), read from ``rig.toml`` by :func:`load_rig`."""

    def __init__(self, spec: Mapping[str, Any]):
        if not isinstance(spec, Mapping):
            raise TypeError(f"IdentifiedRig(): argument 'spec' must be a mapping of study keys, got {type(spec).__name__}")
        self.spec = dict(spec)

    def __repr__(self) -> str:
        return f"<nanfsmc.identify.IdentifiedRig {self.spec.get('plant')}: {len(self.spec) - 1} keys>"

    def plant(self) -> Any:
        """The plant object with the identified parameters (``nf.CoupledTank(C1=..., ...)`` etc.)."""
        import nanfsmc as nf

        kind = self.spec.get("plant", "coupled_tank")
        kw = {k[6:]: v for k, v in self.spec.items() if k.startswith("plant.")}
        if kind == "coupled_tank":
            return nf.CoupledTank(**kw)
        if kind == "dc_motor_arm":
            return nf.DcMotorArm(**kw)
        return nf.QuadrupleTank(**kw)

    def rig(self) -> Any:
        """``nf.Rig`` with the identified delay, noise and limits (the other fields at their defaults)."""
        import nanfsmc as nf

        kw = {k[4:]: v for k, v in self.spec.items() if k.startswith("rig.")}
        return nf.Rig(**kw)


def load_rig(path: str) -> IdentifiedRig:
    """Reads a ``rig.toml`` written by :meth:`Identification.save` (or any study file's ``[base]``)."""
    from .study import _toml_file

    doc = _toml_file(path, "load_rig()")
    base = doc.get("base")
    if not isinstance(base, dict) or "plant" not in base:
        raise ValueError(f"load_rig(): {path}: no [base] table with a plant")
    return IdentifiedRig(base)


def report(res: Identification) -> str:
    """The identification as Markdown: estimates with standard errors (flagged when not identifiable), the
    strongest correlations, the noise, and the held-out validation against the ARX baseline."""
    if not isinstance(res, Identification):
        raise TypeError(f"report(): argument 'res' must be an Identification, got {type(res).__name__}")
    lines = [f"# Identification of {res.plant}", "",
             f"{res.samples} readings fitted ({res.outliers_dropped} outliers dropped), {res.nfev} evaluations, "
             f"optimizer {'converged' if res.success else 'did NOT converge'}.", "",
             "| parameter | estimate | standard error | relative | identifiable |", "|---|---|---|---|---|"]
    for k, v in res.params.items():
        se = res.stderr[k]
        rel = f"{100 * se / abs(v):.3g} %" if abs(v) > se and math.isfinite(se) else "-"
        lines.append(f"| {k} | {v:.6g} | {se:.3g} | {rel} | {'no' if k in res.not_identifiable else 'yes'} |")
    pairs = []
    n = len(res.names)
    for i in range(n):
        for j in range(i + 1, n):
            c = res.correlation[i, j]
            if math.isfinite(c):
                pairs.append((abs(c), res.names[i], res.names[j], c))
    pairs.sort(reverse=True)
    if pairs:
        lines += ["", "Strongest correlations of the estimates: " +
                  ", ".join(f"{a}/{b} {c:+.3f}" for _, a, b, c in pairs[:4]) + "."]
    lines += ["", f"Noise: sigma = {res.noise_std:.4g} (residual standard deviation), colour: first-order time constant "
              f"{res.noise_tau_s:.3g} s (0: white).",
              f"Rig: {', '.join(f'rig.{k} = {v:.6g}' for k, v in res.rig.items())}."]
    v = res.validation
    if v is not None:
        lines += ["", f"## Validation on the held-out part (from t = {v.holdout_start_s:.6g} s)", "",
                  "| model | fit % |", "|---|---|", f"| nonlinear {res.plant} (this fit) | {v.fit_percent:.2f} |",
                  f"| linear {v.baseline['name']} | {v.baseline_fit_percent:.2f} |", "",
                  f"Residual autocorrelation: {100 * v.acf_outside:.0f} % of lags 1..{v.acf.size - 1} outside the 99 % "
                  f"band +-{v.acf_band:.3g} (white residuals: about 1 %)."]
    return "\n".join(lines) + "\n"
