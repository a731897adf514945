"""The reproduction's tables as Markdown and CSV, in the exact format of the C++ example
``examples/02_paper_reproduction.cpp`` (same numbers, same digits: the files can be diffed).

Formatting only; the numbers come from :func:`nanfsmc.study.reproduce_paper`.
"""
from __future__ import annotations

import math
from typing import List

from . import _core
from .study import Reproduction

_INDEX_NAMES = ("IAE", "MAE", "ITAE")


def _pm(s: _core.Spread, fmt: str) -> str:
    return (fmt % s.mean) + " ± " + (fmt % s.std)


def tables_markdown(rep: Reproduction) -> str:
    """tables.md: calibration, Tables III-V side by side with the paper, improvements, transients."""
    out: List[str] = []
    w = out.append
    g, b = rep.grid, rep.best
    n_seeds = len(rep.seeds)
    w("# NANFSMC paper reproduction\n\n")
    w("## Rig calibration on Table III (PID cases only)\n\n")
    w("Grid: delay %g..%g s (%d values), noise sigma %g..%g cm (%d values), seeds %d; objective = mean over the 7 "
      "cases of ln(MAE_ours/MAE_paper)^2 on benchmark 1.\n\n"
      % (g.delay_s[0], g.delay_s[-1], len(g.delay_s), g.noise_std[0], g.noise_std[-1], len(g.noise_std),
         len(g.seeds)))
    w("**Calibrated rig: transport delay = %.2f s, sensor noise sigma = %.2f cm** (objective %.4f; C1 = C2 = 0.55, "
      "Ts = 0.01 s)\n\n" % (b.delay_s, b.noise_std, b.objective))
    w("### Table III: PID cases (benchmark 1)\n\n")
    w("| case | kp | ki | kd | MAE ours [cm] | MAE paper | IAE ours [cm s] | IAE paper | IAE ratio to case 1, ours | paper |\n")
    w("|---|---|---|---|---|---|---|---|---|---|\n")
    t3 = _core.paper.TABLE3
    mae, iae = b.mae, b.iae
    for k in range(7):
        c = _core.paper.PID_CASES[k]
        w("| %d | %g | %g | %g | %.3f | %.3f | %.1f | %.3f | %.3f | %.3f |\n"
          % (k + 1, c["kp"], c["ki"], c["kd"], mae[k], t3[k]["mae"], iae[k], t3[k]["iae"], iae[k] / iae[0],
             t3[k]["iae"] / t3[0]["iae"]))

    for bench in (1, 2):
        pub = _core.paper.TABLE4 if bench == 1 else _core.paper.TABLE5
        r = rep.benchmark_runs(bench)
        w("\n## Table %s: benchmark %d%s (%d seeds, mean ± std; indices on the measured level)\n\n"
          % ("IV" if bench == 1 else "V", bench, " with disturbances at 300 s and 500 s" if bench == 2 else "", n_seeds))
        w("| index | NANFSMC ours | NANFSMC paper | ANSMC ours | ANSMC paper | PID ours | PID paper |\n|---|---|---|---|---|---|---|\n")
        w("| IAE [cm s] | %s | %.4f | %s | %.4f | %s | %.4f |\n"
          % (_pm(r[0].iae, "%.1f"), pub[0]["iae"], _pm(r[1].iae, "%.1f"), pub[1]["iae"], _pm(r[2].iae, "%.1f"), pub[2]["iae"]))
        w("| MAE [cm] | %s | %.4f | %s | %.4f | %s | %.4f |\n"
          % (_pm(r[0].mae, "%.4f"), pub[0]["mae"], _pm(r[1].mae, "%.4f"), pub[1]["mae"], _pm(r[2].mae, "%.4f"), pub[2]["mae"]))
        w("| ITAE [cm s²] | %s | %.4g | %s | %.4g | %s | %.4g |\n"
          % (_pm(r[0].itae, "%.4g"), pub[0]["itae"], _pm(r[1].itae, "%.4g"), pub[1]["itae"], _pm(r[2].itae, "%.4g"),
             pub[2]["itae"]))
        w("| ISE [cm² s] | %s | - | %s | - | %s | - |\n" % (_pm(r[0].ise, "%.1f"), _pm(r[1].ise, "%.1f"), _pm(r[2].ise, "%.1f")))
        w("| TV(u) [V] | %s | - | %s | - | %s | - |\n" % (_pm(r[0].tv, "%.0f"), _pm(r[1].tv, "%.0f"), _pm(r[2].tv, "%.0f")))
        w("\nImprovement of NANFSMC (100 (other - NANFSMC) / other, on the means):\n\n")
        w("| index | vs ANSMC ours | vs ANSMC paper | vs PID ours | vs PID paper |\n|---|---|---|---|---|\n")
        ours = [[x.iae.mean, x.mae.mean, x.itae.mean] for x in r]
        theirs = [[p["iae"], p["mae"], p["itae"]] for p in pub]
        imp = _core.improvement_pct
        for i, name in enumerate(_INDEX_NAMES):
            w("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n"
              % (name, imp(ours[0][i], ours[1][i]), imp(theirs[0][i], theirs[1][i]), imp(ours[0][i], ours[2][i]),
                 imp(theirs[0][i], theirs[2][i])))
        wins = sum(r[0].runs[s].indices.iae < r[1].runs[s].indices.iae for s in range(n_seeds))
        w("\nNANFSMC IAE below ANSMC's on %d of %d seeds.\n" % (wins, n_seeds))

        w("\n### Transients, benchmark %d (seed 1, true level; band ±%.1f cm)\n\n" % (bench, rep.settling_band))
        w("| event t [s] | target [cm] | controller | peak ours [cm] | peak paper | trough ours [cm] | trough paper | settling ours [s] | settling paper |\n")
        w("|---|---|---|---|---|---|---|---|---|\n")
        for c in range(3):
            for t in r[c].runs[0].transients:
                pt = None
                for p in _core.paper.TRANSIENTS:
                    if p["benchmark"] == bench and p["t_event_s"] == t.t_event_s and p["controller"] == r[c].controller:
                        pt = p
                pk = tg = st = "-"
                if pt:
                    pk = "%.1f" % pt["peak"]
                    tg = "%.1f" % pt["trough"]
                    st = "%s%.0f" % (">" if pt["at_least"] else "", pt["settling_s"])
                sv = "not settled" if math.isnan(t.settling_s) else "%.1f" % t.settling_s
                w("| %.0f | %.0f | %s | %.2f | %s | %.2f | %s | %s | %s |\n"
                  % (t.t_event_s, t.target, r[c].controller, t.peak, pk, t.trough, tg, sv, st))

    if rep.sensitivity:
        w("\n## Sensitivity to the calibration (the %d best grid points, seeds 1-2, IAE mean)\n\n" % len(rep.sensitivity))
        w("| delay [s] | noise sigma [cm] | objective | B1 NANFSMC | B1 ANSMC | B1 PID | B2 NANFSMC | B2 ANSMC | B2 PID |\n")
        w("|---|---|---|---|---|---|---|---|---|\n")
        for p, rr in rep.sensitivity:
            w("| %.2f | %.2f | %.4f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n"
              % ((p.delay_s, p.noise_std, p.objective) + tuple(x.iae.mean for x in rr)))
    if rep.variants:
        w("\n## NANFSMC options beyond the paper (calibrated rig, seeds 1-%d, means)\n\n" % n_seeds)
        w("| variant | B1 IAE | B1 TV(u) [V] | B2 IAE | B2 TV(u) [V] |\n|---|---|---|---|---|\n")
        for name, m in rep.variants:
            w("| %s | %.1f | %.0f | %.1f | %.0f |\n" % (name, m[0][0], m[0][1], m[1][0], m[1][1]))
    return "".join(out)


def tables_csv(rep: Reproduction) -> str:
    """tables.csv: one row per table, benchmark, controller and index (ours: mean, std, min, max; paper)."""
    lines = ["table,benchmark,controller,index,ours_mean,ours_std,ours_min,ours_max,paper"]
    for bench in (1, 2):
        pub = _core.paper.TABLE4 if bench == 1 else _core.paper.TABLE5
        for c, r in enumerate(rep.benchmark_runs(bench)):
            for name, sp in zip(_INDEX_NAMES, (r.iae, r.mae, r.itae)):
                lines.append("%s,%d,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g" % ("IV" if bench == 1 else "V", bench, r.controller, name,
                                                                      sp.mean, sp.std, sp.min, sp.max, pub[c][name.lower()]))
    return "\n".join(lines) + "\n"


def calibration_csv(rep: Reproduction) -> str:
    """calibration.csv: every grid point with its objective and the MAE of PID cases 1..7."""
    lines = ["delay_s,noise_std,objective" + "".join(",mae_case%d_cm" % k for k in range(1, 8))]
    for p in rep.calibration.points:
        lines.append("%g,%g,%.6g" % (p.delay_s, p.noise_std, p.objective) + "".join(",%.6g" % m for m in p.mae))
    return "\n".join(lines) + "\n"


__all__ = ["tables_markdown", "tables_csv", "calibration_csv"]
