"""nanfsmc: adaptive neural fuzzy sliding-mode control of a coupled tank (Python interface).

Everything numerical runs in the C++ library (``nanfsmc._core``, pybind11); this package adds
names, the paper's figures (:mod:`nanfsmc.plots`) and the ``nanfsmc paper`` command
(:mod:`nanfsmc.cli`), and the quadruple-tank MIMO study (``qts_run``, ``qts_table``, ``nanfsmc qts``).

Quick start::

    import nanfsmc as nf
    trace = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(1), nf.Rig(delay_s=1.0))
    trace.t_s, trace.output_true, trace.command        # NumPy arrays
"""
from __future__ import annotations

import enum as _enum

from . import _core
from ._core import (
    Ansmc,
    BenchmarkRuns,
    CalibrationGrid,
    CalibrationPoint,
    CalibrationResult,
    CoupledTank,
    Diagnostics,
    ErrorIndices,
    Nanfsmc,
    Pid,
    Rig,
    RunResult,
    Scenario,
    Spread,
    Trace,
    Transient,
    benchmark,
    best_points,
    calibrate,
    calibration_objective,
    error_indices,
    improvement_pct,
    is_fault,
    paper,
    paper_rig,
    reproduce,
    run,
    run_controller,
    simulate,
    total_variation,
    transients,
)

# the quadruple tank (issue 4: MIMO on the same core)
from ._core import (
    QTS_CONTROLLERS,
    QTS_SETTINGS,
    QtsMetrics,
    QtsTable,
    QtsTableRow,
    QuadrupleTank,
    QuadrupleTankLinearization,
    QuadrupleTankOperatingPoint,
    qts_benchmark,
    qts_linearization_summary,
    qts_metrics,
    qts_pairing,
    qts_rig,
    qts_run,
    qts_table,
    quadruple_tank_equilibrium,
    quadruple_tank_linearize,
    quadruple_tank_minimum_phase,
    quadruple_tank_nonminimum_phase,
    quadruple_tank_operating_point,
    quadruple_tank_params,
    quadruple_tank_v0,
)

__version__ = "0.1.0"

#: Status bits of one control step (``step`` and ``Trace.status``); values from the C++ enum.
Status = _enum.IntFlag("Status", dict(_core.STATUS_FLAGS))  # type: ignore[misc]
Status.__doc__ = "Status bits of one control step (nanfsmc/core/status.hpp)."

__all__ = [
    "Ansmc",
    "BenchmarkRuns",
    "CalibrationGrid",
    "CalibrationPoint",
    "CalibrationResult",
    "CoupledTank",
    "Diagnostics",
    "ErrorIndices",
    "Nanfsmc",
    "Pid",
    "Rig",
    "RunResult",
    "Scenario",
    "Spread",
    "Status",
    "Trace",
    "Transient",
    "benchmark",
    "best_points",
    "calibrate",
    "calibration_objective",
    "error_indices",
    "improvement_pct",
    "is_fault",
    "paper",
    "paper_rig",
    "reproduce",
    "run",
    "run_controller",
    "simulate",
    "total_variation",
    "transients",
    "QTS_CONTROLLERS",
    "QTS_SETTINGS",
    "QtsMetrics",
    "QtsTable",
    "QtsTableRow",
    "QuadrupleTank",
    "QuadrupleTankLinearization",
    "QuadrupleTankOperatingPoint",
    "qts_benchmark",
    "qts_linearization_summary",
    "qts_metrics",
    "qts_pairing",
    "qts_rig",
    "qts_run",
    "qts_table",
    "quadruple_tank_equilibrium",
    "quadruple_tank_linearize",
    "quadruple_tank_minimum_phase",
    "quadruple_tank_nonminimum_phase",
    "quadruple_tank_operating_point",
    "quadruple_tank_params",
    "quadruple_tank_v0",
]
