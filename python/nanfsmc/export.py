# SPDX-License-Identifier: BSD-3-Clause
"""A tuned controller as a firmware preset: a C++ header with a ``constexpr`` parameter set that
``Controller::Verified<P>`` checks at compile time (``presets/paper_constexpr.hpp``: the paper's
``kNanfsmc`` / ``kAnsmc`` with the tuned fields changed).

The parameters come from a TOML file: a ``[controller]`` table of controller keys (``Q_inv = 0.02``),
or ``"controller.*"`` keys at the top or in ``[base]`` (a study file, or the ``params`` of
:func:`nanfsmc.tuning.load_tuned`). ``python -m nanfsmc export --controller nanfsmc --params TUNED.toml
--out my_preset.hpp``."""
from __future__ import annotations

import math
import numbers
import os
import re
from typing import Any, Dict, List, Mapping


__all__ = ["export_header", "read_params", "EXPORTABLE"]

# controller key -> member path in the ConstexprParams (the field names of studies/params.hpp)
_MEMBERS: Dict[str, str] = {
    "k1": "surface.k1", "k_e2": "surface.k_e2", "k_e2dot": "surface.k_e2dot",
    "derivative_tau_s": "derivative.tau_s", "Q_inv": "law.Q_inv", "w_max": "law.w_max", "sigma": "law.sigma",
    "nu": "law.nu", "dead_zone": "law.dead_zone", "gamma": "smc.gamma", "b_lower": "smc.b_lower",
    "boundary_layer": "smc.boundary_layer", "startup_duration_s": "startup.duration_s",
    "startup_Q_inv": "startup.Q_inv", "startup_delta_bar": "startup.delta_bar", "u_min": "u_min", "u_max": "u_max",
}
#: The keys each controller's export takes.
EXPORTABLE: Dict[str, List[str]] = {
    "nanfsmc": sorted(_MEMBERS) + ["rho", "rho2", "delta_bar_scale", "delta_bar[i]", "e[i]"],
    "ansmc": sorted(_MEMBERS) + ["rho", "rho2", "delta_bar"],
}
_PRESET = {"nanfsmc": ("kNanfsmc", "NanfsmcController"), "ansmc": ("kAnsmc", "AnsmcController")}


def read_params(path: str) -> Dict[str, float]:
    """The controller keys of a TOML file (without the ``controller.`` prefix)."""
    from .study import _toml_file

    doc = _toml_file(path, "read_params()", needed_by="nanfsmc export")
    out: Dict[str, Any] = {}
    for table in (doc, doc.get("base", {}) if isinstance(doc.get("base"), dict) else {}):
        for k, v in table.items():
            if isinstance(k, str) and k.startswith("controller."):
                out[k[len("controller."):]] = v
    if isinstance(doc.get("controller"), dict):
        out.update(doc["controller"])
    return out


def _literal(v: float, scalar: str) -> str:
    if math.isinf(v):
        return ("-" if v < 0 else "") + f"std::numeric_limits<{scalar}>::infinity()"
    text = repr(float(v))
    if "e" not in text and "." not in text:
        text += ".0"
    return text + ("f" if scalar == "float" else "")


def export_header(controller: str, params: Mapping[str, Any], name: str = "my_preset", scalar: str = "float") -> str:
    """The header's text: namespace ``name`` with ``kParams`` (the preset with ``params`` changed), the
    controller type ``Controller`` and a ``static_assert`` that ``Controller::verify(kParams)`` passes (a bad
    value fails the build, named). Raises ValueError naming an unknown key or a bad value."""
    where = "export_header()"
    if not isinstance(controller, str):
        raise TypeError(f"{where}: argument 'controller' must be a str ({', '.join(_PRESET)}), got "
                        f"{type(controller).__name__}")
    if not isinstance(scalar, str):
        raise TypeError(f"{where}: argument 'scalar' must be 'float' or 'double', got {type(scalar).__name__}")
    if controller not in _PRESET:
        raise ValueError(f"{where}: argument 'controller' must be one of {', '.join(_PRESET)} (PID has no constexpr "
                         f"preset), got {controller!r}")
    if scalar not in ("float", "double"):
        raise ValueError(f"{where}: argument 'scalar' must be 'float' or 'double', got {scalar!r}")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
        raise ValueError(f"{where}: argument 'name' must be a C++ identifier, got {name!r}")
    if not isinstance(params, Mapping):
        raise TypeError(f"{where}: argument 'params' must be a dict of controller keys, got {type(params).__name__}")
    lines: List[str] = []
    for key, v in params.items():
        key = str(key)
        if key.startswith("controller."):
            key = key[len("controller."):]
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or math.isnan(float(v)):
            raise ValueError(f"{where}: parameter {key!r} must be a number, got {v!r}")
        x = float(v)
        m = re.fullmatch(r"(delta_bar|e)\[(\d+)\]", key)
        if key in _MEMBERS:
            lines.append(f"  p.{_MEMBERS[key]} = {_literal(x, scalar)};")
        elif key in ("rho", "rho2"):
            if not (x > 0 and math.isfinite(x)):
                raise ValueError(f"{where}: parameter {key!r} must be finite and > 0, got {x!r}")
            rho = math.sqrt(x) if key == "rho2" else x
            lines.append(f"  p.rbf.set_equal_width({_literal(rho, scalar)});  // {key} = {x!r}")
        elif key == "delta_bar_scale" and controller == "nanfsmc":
            if not (x >= 0 and math.isfinite(x)):
                raise ValueError(f"{where}: parameter 'delta_bar_scale' must be a finite number >= 0, got {x!r}")
            lines.append(f"  for (auto& d : p.gain.delta_bar) d *= {_literal(x, scalar)};")
        elif key == "delta_bar" and controller == "ansmc":
            lines.append(f"  p.gain.delta_bar = {_literal(x, scalar)};")
        elif m and controller == "nanfsmc":
            lines.append(f"  p.gain.{m.group(1)}[{int(m.group(2))}] = {_literal(x, scalar)};")
        else:
            raise ValueError(f"{where}: unknown parameter {key!r} of {controller} (exportable: "
                             f"{', '.join(EXPORTABLE[controller])})")
    preset, ctype = _PRESET[controller]
    body = "\n".join(lines) if lines else "  // the paper preset unchanged"
    return f"""// SPDX-License-Identifier: BSD-3-Clause
// Generated by `python -m nanfsmc export --controller {controller}`: the paper's {preset} (Sec. IV) with the
// tuned parameters below, as a constexpr parameter set for the firmware. Configure with
//   {name}::Controller c; c.configure({name}::Controller::Verified<{name}::kParams>{{}});
// (Verified<P> runs configure()'s checks at compile time: a bad value fails the build, named).
#pragma once
#include <limits>

#include <nanfsmc/presets/paper_constexpr.hpp>

namespace {name} {{

/// The controller type the parameters are for ({scalar}).
using Controller = nanfsmc::paper::{ctype}<{scalar}>;

/// The tuned parameter set.
inline constexpr Controller::ConstexprParams kParams = [] {{
  auto p = nanfsmc::paper::{preset}<{scalar}>;
{body}
  return p;
}}();

static_assert(Controller::verify(kParams).ok(), "{name}::kParams: a parameter fails the controller's checks");

}}  // namespace {name}
"""


def write_header(controller: str, params_path: str, out: str, name: str = "", scalar: str = "float") -> str:
    """Reads the parameters of ``params_path`` and writes the header to ``out``; returns ``out``."""
    if not os.path.isfile(params_path):
        raise ValueError(f"nanfsmc export: parameter file {params_path!r} does not exist")
    if not name:
        name = re.sub(r"\W", "_", os.path.splitext(os.path.basename(out))[0]) or "my_preset"
        if name[0].isdigit():
            name = "_" + name
    text = export_header(controller, read_params(params_path), name=name, scalar=scalar)
    d = os.path.dirname(os.path.abspath(out))
    os.makedirs(d, exist_ok=True)
    tmp = f"{out}.tmp-{os.getpid()}"  # written whole or not at all
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return out

