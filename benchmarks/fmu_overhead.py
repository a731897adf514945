# SPDX-License-Identifier: BSD-3-Clause
"""The NANFSMC FMU's cost per sample against the native step() (bench_fmu, Google Benchmark), as
the ratio of the medians of CPU time of one run with interleaved repetitions; writes (or
replaces) the section "## FMU: one sample through FMI 2.0" of docs/benchmarks.md.
    python benchmarks/fmu_overhead.py [--bench build/benchmarks/bench_fmu] [--repetitions 9] [--no-write]"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
TITLE = "## FMU: one sample through FMI 2.0"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=str(ROOT / "build" / "benchmarks" / "bench_fmu"))
    ap.add_argument("--repetitions", type=int, default=9)
    ap.add_argument("--min-time", default="0.2")
    ap.add_argument("--no-write", action="store_true", help="print the section, leave docs/benchmarks.md alone")
    a = ap.parse_args(argv)
    if not os.path.isfile(a.bench):
        print(f"fmu_overhead: {a.bench} not found (cmake --build build --target bench_fmu)", file=sys.stderr)
        return 2
    cmd = [a.bench, f"--benchmark_repetitions={a.repetitions}", "--benchmark_enable_random_interleaving=true",
           f"--benchmark_min_time={a.min_time}", "--benchmark_format=json"]
    out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    med = {b["run_name"]: b["cpu_time"] for b in out["benchmarks"]
           if b.get("aggregate_name") == "median" and b.get("time_unit") == "ns"}
    native, fmu = med["BM_native_step"], med["BM_fmu_sample"]
    ratio = fmu / native
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    ctx = out["context"]
    lines = [TITLE, "",
             "Produced by `python benchmarks/fmu_overhead.py` (bench_fmu of the CMake Release build, "
             f"{a.repetitions} randomly interleaved repetitions; medians of CPU time in the same run). One sample of the "
             "`nanfsmc_paper` FMU is fmi2SetReal (reference, measurement) + fmi2DoStep + fmi2GetReal (command) through the "
             "shared library loaded with dlopen, as an importer calls it; the native sample is `step()` of the same "
             "controller and preset. Inputs: a recording of benchmark 2 on the calibrated rig, replayed.", "",
             "| sample | median CPU time [ns] | x native |", "|---|---|---|",
             f"| native `NanfsmcController<double>::step()` | {native:.1f} | 1.00 |",
             f"| FMU: fmi2SetReal + fmi2DoStep + fmi2GetReal | {fmu:.1f} | {ratio:.2f} |", "",
             f"Goal: at most 1.5x; measured {ratio:.2f}x. Machine: {platform.machine()}, {ctx.get('num_cpus')} CPUs, "
             f"load average {', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}; {when}.", ""]
    text = "\n".join(lines)
    print(text)
    if a.no_write:
        return 0
    path = ROOT / "docs" / "benchmarks.md"
    old = path.read_text(encoding="utf-8")
    head, found, rest = old.partition(TITLE)
    tail = rest[rest.index("\n## ") + 1:] if found and "\n## " in rest else ""
    path.write_text(head.rstrip("\n") + "\n\n" + text + ("\n" + tail if tail else ""), encoding="utf-8")
    print(f"wrote the FMU section of {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
