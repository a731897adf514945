"""The paper reproduction as one call: calibrate the rig on Table III, then run the benchmarks.

Orchestration only; every run and every number comes from the C++ study
(``nanfsmc/studies/paper_study.hpp``), the same functions the C++ example
``02_paper_reproduction`` calls, so both give the same numbers for the same settings.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence, Tuple

from . import _core

ProgressFn = Callable[[int, int], None]


@dataclass
class Reproduction:
    """Everything one reproduction produced (input of :mod:`nanfsmc.report` and :mod:`nanfsmc.plots`)."""

    grid: _core.CalibrationGrid
    calibration: _core.CalibrationResult
    rig: _core.Rig
    seeds: List[int]
    runs: List[_core.BenchmarkRuns]
    pid_cases: List[_core.RunResult] = field(default_factory=list)
    settling_band: float = 0.5
    #: [(CalibrationPoint, 6 BenchmarkRuns over seeds 1, 2)] at the 5 best grid points
    sensitivity: List[Tuple[_core.CalibrationPoint, List[_core.BenchmarkRuns]]] = field(default_factory=list)
    #: [(name, [[IAE, TV] of benchmark 1, [IAE, TV] of benchmark 2])], means over the seeds
    variants: List[Tuple[str, List[List[float]]]] = field(default_factory=list)

    @property
    def best(self) -> _core.CalibrationPoint:
        """The calibrated grid point (delay_s, noise_std)."""
        return self.calibration.best

    def benchmark_runs(self, benchmark: int) -> List[_core.BenchmarkRuns]:
        """The three BenchmarkRuns (NANFSMC, ANSMC, PID) of benchmark 1 or 2."""
        if benchmark not in (1, 2):
            raise ValueError(f"benchmark must be 1 or 2, got {benchmark!r}")
        return self.runs[3 * (benchmark - 1): 3 * benchmark]

    def traces(self, benchmark: int) -> dict:
        """{'NANFSMC': Trace, 'ANSMC': Trace, 'PID': Trace} of seed ``seeds[0]`` on a benchmark."""
        return {b.controller: b.runs[0].trace for b in self.benchmark_runs(benchmark)}


def reproduce_paper(
    *,
    quick: bool = False,
    seeds: int = 5,
    threads: int = 0,
    settling_band: float = 0.5,
    calibration_progress: Optional[ProgressFn] = None,
    grid: Optional[_core.CalibrationGrid] = None,
) -> Reproduction:
    """Calibrate the rig's delay and noise on Table III, then run NANFSMC, ANSMC and PID case 1 on
    both benchmarks for seeds 1..``seeds`` (the C++ example's ``--quick``/``--seeds``/``--threads``),
    and PID cases 1..7 on benchmark 1 of the calibrated rig (seed 1, for Fig. 10).

    calibration_progress(done, total) is called about every 0.1 s during the calibration.
    """
    if isinstance(seeds, bool) or not isinstance(seeds, int):
        raise TypeError(f"reproduce_paper(): argument 'seeds' must be an int, got {type(seeds).__name__}")
    if seeds < 1:
        raise ValueError(f"reproduce_paper(): argument 'seeds' must be >= 1, got {seeds}")
    if grid is None:
        grid = _core.CalibrationGrid.quick() if quick else _core.CalibrationGrid.standard()
    cal = _core.calibrate(grid, threads=threads, progress=calibration_progress)
    rig = _core.paper_rig(cal.best.delay_s, cal.best.noise_std, 1)
    seed_list = list(range(1, seeds + 1))
    runs = _core.reproduce(rig, seeds=seed_list, settling_band=settling_band, keep_trace=True, threads=threads)
    pid_cases = [
        _core.run("pid", 1, rig, pid_case=k, settling_band=settling_band, keep_trace=True) for k in range(1, 8)
    ]
    # the same predictions at the next-best calibration points (the C++ example's section 3)
    sensitivity = [(p, list(_core.reproduce(_core.paper_rig(p.delay_s, p.noise_std, 1), seeds=[1, 2], keep_trace=False,
                                            threads=threads)))
                   for p in _core.best_points(cal, 5)]
    # options beyond the paper next to the faithful NANFSMC (section 4)
    variants = [(name, [list(b1), list(b2)])
                for name, (b1, b2) in _core.compare_option_variants(rig, seeds=seed_list, threads=threads)]
    return Reproduction(grid, cal, rig, seed_list, list(runs), pid_cases, settling_band, sensitivity, variants)


__all__: Sequence[str] = ["Reproduction", "reproduce_paper"]
