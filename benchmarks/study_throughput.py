# SPDX-License-Identifier: BSD-3-Clause
"""Throughput of the study engine (a benchmark, not a test): runs per second per core for an 800 s run of
benchmark 2 (NANFSMC, calibrated rig), locally and through Dask; a study of N runs, wall time; the
scaling of the Dask path from 1 to 2 workers; the overhead per Dask task; the lane engine (runs on SIMD
lanes, include/nanfsmc/lanes/) against the scalar engine on the same study of --lane-runs runs (seeds 1..N),
timed in the same run, the scalar path forced by run_batch(..., lanes=False).

    .venv/bin/python benchmarks/study_throughput.py [--runs 10000] [--repeats 3] [--out docs/study_throughput.md]
    .venv/bin/python benchmarks/study_throughput.py --lanes-only [--lane-runs 2000]   (the lane comparison alone)

Medians of --repeats measurements; the machine is shared, so read ratios measured in the same run.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time


def _specs(n: int, time_scale: float = 1.0):
    return [{"plant": "coupled_tank", "controller": "nanfsmc", "scenario": "benchmark2", "rig.seed": 1 + i,
             "scenario.time_scale": time_scale} for i in range(n)]


def _median_time(fn, repeats: int) -> float:
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=10000, help="size of the big study (default 10000)")
    ap.add_argument("--probe", type=int, default=40, help="runs per throughput probe (default 40)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=None, help="also write the Markdown table here")
    ap.add_argument("--lane-runs", type=int, default=2000, help="size of the lane-vs-scalar study (default 2000)")
    ap.add_argument("--lanes-only", action="store_true", help="only the lane engine against the scalar engine")
    a = ap.parse_args(argv)

    import nanfsmc as nf

    # The lane engine against the scalar engine: the same specs, both cores, interleaved repeats.
    lane_specs = _specs(a.lane_runs)
    t_lane, t_scalar = [], []
    for _ in range(a.repeats):
        for lanes, ts in ((False, t_scalar), (True, t_lane)):
            t0 = time.perf_counter()
            rows_l = nf.run_batch(lane_specs, threads=2, lanes=lanes)
            ts.append(time.perf_counter() - t0)
            assert all(r["error"] == "" for r in rows_l)
    t_lane_m, t_scalar_m = statistics.median(t_lane), statistics.median(t_scalar)
    lane_lines = [f"Lane engine against the scalar engine: {a.lane_runs} runs of benchmark 2 (NANFSMC, 800 s at 100 Hz, "
                  f"seeds 1..{a.lane_runs}), 2 threads, medians of {a.repeats}:", "",
                  "| engine | wall time [s] | runs/s |", "|---|---|---|",
                  f"| scalar (`lanes=False`) | {t_scalar_m:.2f} | {a.lane_runs / t_scalar_m:.0f} |",
                  f"| lanes | {t_lane_m:.2f} | {a.lane_runs / t_lane_m:.0f} |", "",
                  f"- lanes / scalar: {t_scalar_m / t_lane_m:.2f}x"]
    if a.lanes_only:
        text = "\n".join(lane_lines) + "\n"
        print(text)
        if a.out:
            with open(a.out, "w", encoding="utf-8") as f:
                f.write(text)
        return 0
    from nanfsmc import study
    from dask.distributed import Client, LocalCluster

    rows = []
    probe = _specs(a.probe)
    t1 = _median_time(lambda: nf.run_batch(probe, threads=1), a.repeats)
    t2 = _median_time(lambda: nf.run_batch(probe, threads=2), a.repeats)
    rows.append(("local, 1 thread", a.probe / t1, a.probe / t1, 1.0))
    rows.append(("local, 2 threads", a.probe / t2, a.probe / t2 / 2, t1 / t2))

    dask = {}
    tiny = _specs(200, time_scale=0.0005)  # 0.4 s of simulated time: the task costs almost nothing
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cl, \
                Client(cl) as client:
            ex = client.get_executor()
            study.run(probe[:4], executor=ex, batch_size=1, progress=False)  # warm the workers
            td = _median_time(lambda: study.run(probe, executor=ex, batch_size=1, progress=False), a.repeats)
            dask[workers] = td
            rows.append((f"Dask, {workers} worker(s), 1 run per task", a.probe / td, a.probe / td / workers, t1 / td))
            if workers == 1:
                t_tiny_d = _median_time(lambda: study.run(tiny, executor=ex, batch_size=1, progress=False), a.repeats)
    t_tiny_l = _median_time(lambda: nf.run_batch(tiny, threads=1), a.repeats)
    overhead_ms = (t_tiny_d - t_tiny_l) / len(tiny) * 1e3
    scaling = dask[1] / dask[2]

    big = _specs(a.runs)
    t0 = time.perf_counter()
    df = study.run(big, progress=False)
    t_big = time.perf_counter() - t0
    assert (df["error"] == "").all()

    lines = [f"Machine: {os.cpu_count()} cores, {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
             f"nanfsmc {nf.__version__}; medians of {a.repeats}; one run = 800 s of benchmark 2 at 100 Hz (NANFSMC).", "",
             "| path | runs/s | runs/s per core | speed-up over 1 thread |", "|---|---|---|---|"]
    lines += [f"| {name} | {r:.1f} | {rc:.1f} | {s:.2f} |" for name, r, rc, s in rows]
    lines += ["", f"- Dask scaling from 1 to 2 workers: {scaling:.2f}x",
              f"- Dask overhead per task (a near-empty run through the executor, minus the same run locally): {overhead_ms:.2f} ms",
              f"- a study of {a.runs} runs, local, all cores: {t_big:.1f} s ({a.runs / t_big:.0f} runs/s)", ""] + lane_lines
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        with open(a.out, "w", encoding="utf-8") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
