"""Command line: ``python -m nanfsmc paper --out DIR`` and ``python -m nanfsmc qts --out DIR`` (also the
``nanfsmc`` console script).

``paper`` runs the reproduction (rig calibration on Table III, then benchmarks 1 and 2 for
NANFSMC, ANSMC and PID) and writes to DIR:

- ``tables.md``, ``tables.csv``, ``calibration.csv``: the tables, in the format of the C++ example
  ``02_paper_reproduction`` (same settings, same files);
- ``traces/benchmark{1,2}_{NANFSMC,ANSMC,PID}.csv`` and ``traces/pid_case{1..7}.csv``;
- the figures ``fig10_pid_cases`` ... ``fig16_delta_bar_vs_surface`` and ``metrics_vs_paper``
  as PNG and PDF.

``qts`` runs the quadruple-tank (QTS) benchmark of issue 4 and writes to DIR:

- ``qts_table.md``: the text of the C++ example ``03_quadruple_tank`` (linearizations, benchmark,
  the Markdown table; same library function, same numbers), and ``qts_table.csv``: the same rows;
- the figures ``qts_responses``, ``qts_commands``, ``qts_delta_bar`` (noise seed 1, RGA pairing)
  as PNG and PDF.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from typing import List, Optional, Sequence


def _int_at_least(name: str, lowest: int, note: str = ""):
    """argparse type: an integer >= lowest, with an error naming the option."""
    def conv(s: str) -> int:
        try:
            v = int(s)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {s!r}") from None
        if v < lowest:
            raise argparse.ArgumentTypeError(f"{name} must be >= {lowest}{note}, got {v}")
        return v

    return conv


def _formats(s: str) -> List[str]:
    f = [x.strip().lower() for x in s.split(",") if x.strip()]
    bad = [x for x in f if x not in ("png", "pdf", "svg")]
    if bad or not f:
        raise argparse.ArgumentTypeError(f"--formats takes a comma list of png, pdf, svg, got {s!r}")
    return f


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="nanfsmc", description="nanfsmc: the NANFSMC paper reproduction, the QTS benchmark, and their figures.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    pp = sub.add_parser("paper", help="run the paper reproduction; write tables, traces and figures",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    pp.add_argument("--out", default="out", metavar="DIR", help="output directory (default: out)")
    pp.add_argument("--seeds", type=_int_at_least("--seeds", 1), default=5, metavar="N",
                    help="noise seeds 1..N for Tables IV and V (default: 5)")
    pp.add_argument("--quick", action="store_true", help="coarse calibration grid (4 delays x 3 noise levels, 1 seed)")
    pp.add_argument("--threads", type=_int_at_least("--threads", 0, " (0: all cores)"), default=0, metavar="N", help="worker threads (default 0: all cores)")
    pp.add_argument("--formats", type=_formats, default=["png", "pdf"], metavar="LIST",
                    help="figure formats, comma-separated (default: png,pdf)")
    pp.add_argument("--no-figures", action="store_true", help="tables and traces only")
    pp.add_argument("--no-progress", action="store_true", help="no progress bars")
    pp.add_argument("--quiet", action="store_true", help="do not print the tables")

    pq = sub.add_parser("qts", help="run the quadruple-tank (QTS) benchmark; write its table and figures",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    pq.add_argument("--out", default="out", metavar="DIR", help="output directory (default: out)")
    pq.add_argument("--seeds", type=_int_at_least("--seeds", 1), default=5, metavar="N",
                    help="noise seeds 1..N for the table (default: 5); the figures use seed 1")
    pq.add_argument("--threads", type=_int_at_least("--threads", 0, " (0: all cores)"), default=0, metavar="N", help="worker threads (default 0: all cores)")
    pq.add_argument("--formats", type=_formats, default=["png", "pdf"], metavar="LIST",
                    help="figure formats, comma-separated (default: png,pdf)")
    pq.add_argument("--no-figures", action="store_true", help="the table only")
    pq.add_argument("--quiet", action="store_true", help="do not print the table")
    return p


def run_paper(out: str, *, seeds: int = 5, quick: bool = False, threads: int = 0, formats: Sequence[str] = ("png", "pdf"),
              figures: bool = True, progress: bool = True, quiet: bool = False) -> List[str]:
    """The ``paper`` command as a function; returns the paths it wrote."""
    from tqdm.auto import tqdm

    from . import _core, report
    from .study import reproduce_paper

    t_start = time.time()
    os.makedirs(os.path.join(out, "traces"), exist_ok=True)
    grid = _core.CalibrationGrid.quick() if quick else _core.CalibrationGrid.standard()
    print(f"calibrating on Table III: {len(grid.delay_s)} delays x {len(grid.noise_std)} noise levels x 7 PID cases "
          f"x {len(grid.seeds)} seeds", file=sys.stderr)
    bar = tqdm(total=grid.jobs, desc="calibration", unit="run", disable=not progress, file=sys.stderr, leave=True)

    def on_progress(done: int, total: int) -> None:
        bar.update(done - bar.n)

    try:
        rep = reproduce_paper(quick=quick, seeds=seeds, threads=threads, calibration_progress=on_progress, grid=grid)
    finally:
        bar.close()
    print(f"rig: delay {rep.best.delay_s:g} s, noise sigma {rep.best.noise_std:g} cm; benchmarks 1 and 2 over "
          f"{seeds} seed(s) done", file=sys.stderr)

    written: List[str] = []

    def write(name: str, text: str) -> None:
        path = os.path.join(out, name)
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        written.append(path)

    md = report.tables_markdown(rep)
    write("tables.md", md)
    write("tables.csv", report.tables_csv(rep))
    write("calibration.csv", report.calibration_csv(rep))
    for bench in (1, 2):
        for name, tr in rep.traces(bench).items():
            path = os.path.join(out, "traces", f"benchmark{bench}_{name}.csv")
            tr.to_csv(path)
            written.append(path)
    for k, r in enumerate(rep.pid_cases, start=1):
        path = os.path.join(out, "traces", f"pid_case{k}.csv")
        r.trace.to_csv(path)
        written.append(path)
    if not quiet:
        print(md)

    if figures:
        import matplotlib

        matplotlib.use("Agg", force=True)
        from . import plots

        fbar = tqdm(total=len(plots.FIGURES), desc="figures", unit="fig", disable=not progress, file=sys.stderr)

        def on_fig(name: str) -> None:
            fbar.set_postfix_str(name)
            fbar.update(1)

        try:
            written += plots.paper_figures(rep, out, formats=formats, progress=on_fig)
        finally:
            fbar.close()
    print(f"wrote {len(written)} files to {out}/ in {time.time() - t_start:.0f} s", file=sys.stderr)
    return written


def qts_traces(seed: int = 1, pairing: str = "rga") -> dict:
    """One QTS run per setting and controller: ``{'P-': {'NANFSMC': trace, ...}, 'P+': {...}}``."""
    from . import _core

    return {s: {name: _core.qts_run(s, key, seed, pairing) for key, name in _core.QTS_CONTROLLERS.items()}
            for s in _core.QTS_SETTINGS}


def run_qts(out: str, *, seeds: int = 5, threads: int = 0, formats: Sequence[str] = ("png", "pdf"),
            figures: bool = True, quiet: bool = False) -> List[str]:
    """The ``qts`` command as a function; returns the paths it wrote."""
    from . import _core

    t_start = time.time()
    os.makedirs(out, exist_ok=True)
    print(f"QTS benchmark: 3 cases x 4 controllers x {seeds} seed(s)", file=sys.stderr)
    table = _core.qts_table(list(range(1, seeds + 1)), threads=threads)
    written: List[str] = []

    def write(name: str, text: str) -> None:
        path = os.path.join(out, name)
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        written.append(path)

    text = table.report()
    write("qts_table.md", text)
    write("qts_table.csv", table.csv())
    if not quiet:
        print(text)
    if figures:
        import matplotlib

        matplotlib.use("Agg", force=True)
        from . import plots

        written += plots.qts_figures(qts_traces(1), out, formats=formats)
    print(f"wrote {len(written)} files to {out}/ in {time.time() - t_start:.0f} s", file=sys.stderr)
    return written


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "paper":
        run_paper(args.out, seeds=args.seeds, quick=args.quick, threads=args.threads, formats=args.formats,
                  figures=not args.no_figures, progress=not args.no_progress, quiet=args.quiet)
        return 0
    if args.command == "qts":
        run_qts(args.out, seeds=args.seeds, threads=args.threads, formats=args.formats, figures=not args.no_figures,
                quiet=args.quiet)
        return 0
    return 2  # pragma: no cover (argparse rejects unknown commands)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
