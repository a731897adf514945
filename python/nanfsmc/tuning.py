# SPDX-License-Identifier: BSD-3-Clause
"""Fair tuning and robustness: the comparison should not depend on who tuned harder.

Every controller gets the same budget of a seeded optimizer (optuna's TPE or CMA-ES) over its free
parameters (run-spec keys, see ``studies/include/nanfsmc/studies/params.hpp``):

- PID: ``controller.kp``, ``controller.ki``, ``controller.kd`` (Eq. (31));
- NANFSMC: ``controller.Q_inv``, ``controller.k1``, ``controller.rho2``, ``controller.delta_bar_scale``
  (Eqs. (26), (16), (8) and a scale of the fuzzy table, Eq. (30));
- ANSMC: ``controller.Q_inv``, ``controller.k1``, ``controller.rho2``, ``controller.delta_bar``.

The objective is the mean IAE on the measured level of benchmark 1 over training seeds and training
plant draws (C1, C2 within +-30 %, Kp within +-20 % of the preset, drawn from a seeded generator);
the result is validated on held-out seeds and held-out draws on benchmarks 1 and 2. Paper-tuned
(the presets, nothing changed) and optimizer-tuned are reported side by side.

Runs go through an ``evaluate(specs) -> rows`` function taken as an argument: ``specs`` is a list of
dicts with "plant", "controller", "scenario" and parameter keys ("rig.delay_s", ...); each row a
dict with "error" and the metric names of ``studies/spec.hpp``. Without one, :func:`tune` and
:func:`robustness` use :func:`default_evaluator` (``nanfsmc.run_batch`` when the module has
it, else the C++ program ``06_run_specs`` in a subprocess), or, given ``executor=``,
:func:`study_evaluator` (``nanfsmc.study.run`` on that executor, e.g. Dask's);
:func:`executor_evaluator` spreads any ``evaluate`` over an executor.

Entry points: :func:`tune` and :func:`robustness`, each writing CSV, Markdown and a figure.
"""
from __future__ import annotations

import csv
import json
import math
import os
import subprocess
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

try:
    from . import _extras
    from .verdict_plots import find_program
except ImportError:  # run as a script: python python/nanfsmc/tuning.py
    import _extras  # type: ignore[no-redef]
    from verdict_plots import find_program

Spec = Dict[str, object]
Row = Dict[str, object]
Evaluate = Callable[[List[Spec]], List[Row]]

#: The rig the tuning runs on: the preset rig (delay and white noise calibrated on Table III's MAE).
DEFAULT_RIG: Dict[str, float] = {"rig.delay_s": 1.75, "rig.noise_std": 0.55}
#: The best delay x white-noise rig of each reading of the paper's indices, as the verdict study
#: (build/examples/05_verdict) finds them: MAE in cm, IAE in cm s, scale-free evidence.
READING_RIGS: Dict[str, Dict[str, float]] = {
    "mae_cm": {"rig.delay_s": 1.75, "rig.noise_std": 0.55},
    "iae_cm_s": {"rig.delay_s": 1.25, "rig.noise_std": 0.35},
    "scale_free": {"rig.delay_s": 1.5, "rig.noise_std": 0.25},
}
#: The preset plant's values the draws scale (plants/coupled_tank.hpp, presets/paper.hpp).
NOMINAL_PLANT: Dict[str, float] = {"plant.C1": 0.55, "plant.C2": 0.55, "plant.Kp_cm3_s_V": 10.42}
#: Relative half-widths of the plant draws.
DRAW_SPREAD: Dict[str, float] = {"plant.C1": 0.30, "plant.C2": 0.30, "plant.Kp_cm3_s_V": 0.20}

#: Search spaces: key -> (low, high, log scale). The presets' values lie inside every range.
SEARCH_SPACES: Dict[str, Dict[str, Tuple[float, float, bool]]] = {
    "pid": {"controller.kp": (0.2, 4.0, True), "controller.ki": (0.005, 0.3, True), "controller.kd": (0.1, 4.0, True)},
    "nanfsmc": {
        "controller.Q_inv": (0.002, 0.08, True),
        "controller.k1": (0.02, 0.6, True),
        "controller.rho2": (0.08, 1.5, True),
        "controller.delta_bar_scale": (0.2, 4.0, True),
    },
    "ansmc": {
        "controller.Q_inv": (0.002, 0.08, True),
        "controller.k1": (0.02, 0.6, True),
        "controller.rho2": (0.08, 1.5, True),
        "controller.delta_bar": (0.02, 0.5, True),
    },
}
#: The presets' values of the same keys (paper Sec. IV; PID Table II case 1), for the report.
PAPER_VALUES: Dict[str, Dict[str, float]] = {
    "pid": {"controller.kp": 1.0, "controller.ki": 0.0458, "controller.kd": 1.2},
    "nanfsmc": {"controller.Q_inv": 0.012, "controller.k1": 0.1, "controller.rho2": 0.35, "controller.delta_bar_scale": 1.0},
    "ansmc": {"controller.Q_inv": 0.012, "controller.k1": 0.1, "controller.rho2": 0.35, "controller.delta_bar": 0.1},
}
CONTROLLERS = ("nanfsmc", "ansmc", "pid")
METRIC = "iae_measured"


# ---- evaluators --------------------------------------------------------------------------------

def _spec_line(spec: Spec) -> str:
    parts = []
    for k, v in spec.items():
        if k == "keep_trace":
            if v:
                raise ValueError("the subprocess evaluator returns metrics only (keep_trace must be false)")
            continue
        s = repr(float(v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else str(int(v)) if isinstance(v, bool) else str(v)
        if not s or any(c.isspace() for c in s) or "=" in s:
            raise ValueError(f"spec value for {k!r} cannot be passed on a line: {v!r}")
        parts.append(f"{k}={s}")
    return " ".join(parts)


def subprocess_evaluator(program: Optional[str] = None, threads: int = 0) -> Evaluate:
    """evaluate(specs) through the C++ program ``06_run_specs`` (specs on stdin, JSON rows back)."""
    if program is None:
        from_env = find_program("06_run_specs", search_path=False)
        if from_env is None:
            raise FileNotFoundError("06_run_specs not found: build the examples or set NANFSMC_06_RUN_SPECS_BIN")
        program = from_env

    def evaluate(specs: List[Spec]) -> List[Row]:
        if not specs:
            return []
        text = "\n".join(_spec_line(s) for s in specs) + "\n"
        out = subprocess.run([program, "--threads", str(threads)], input=text, capture_output=True, text=True, check=True)
        rows = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
        if len(rows) != len(specs):
            raise RuntimeError(f"06_run_specs returned {len(rows)} rows for {len(specs)} specs: {out.stderr[-500:]}")
        for r in rows:
            for k, v in r.items():
                if v is None:
                    r[k] = math.nan
        return rows

    return evaluate


def core_evaluator(threads: int = 0) -> Evaluate:
    """evaluate(specs) through ``nanfsmc.run_batch`` (raises ImportError without the extension)."""
    from nanfsmc import run_batch  # noqa: PLC0415 (import on use: this module works without the extension)

    def evaluate(specs: List[Spec]) -> List[Row]:
        return [dict(r) for r in run_batch(list(specs), threads=threads)]

    return evaluate


def default_evaluator(threads: int = 0) -> Evaluate:
    """``nanfsmc.run_batch`` when available, else the ``06_run_specs`` subprocess."""
    try:
        return core_evaluator(threads)
    except Exception:  # noqa: BLE001 (no extension, or one without run_batch)
        return subprocess_evaluator(threads=threads)


def study_evaluator(executor=None, threads: int = 0) -> Evaluate:
    """evaluate(specs) through ``nanfsmc.study.run``: local C++ threads, or any
    ``concurrent.futures.Executor`` (e.g. ``dask.distributed.Client(...).get_executor()``)."""
    from nanfsmc import study  # noqa: PLC0415

    def evaluate(specs: List[Spec]) -> List[Row]:
        return study.run(list(specs), executor=executor, threads=threads, progress=False).to_dict("records")

    return evaluate


def _resolve(evaluate: Optional[Evaluate], executor) -> Evaluate:
    if evaluate is None:
        return study_evaluator(executor) if executor is not None else default_evaluator()
    return executor_evaluator(evaluate, executor) if executor is not None else evaluate


def executor_evaluator(evaluate: Evaluate, executor, chunks: int = 8) -> Evaluate:
    """Spreads ``evaluate`` over a ``concurrent.futures.Executor`` in ``chunks`` pieces, rows in order."""

    def run(specs: List[Spec]) -> List[Row]:
        n = max(1, min(chunks, len(specs)))
        parts = [specs[i::n] for i in range(n)]
        futs = [executor.submit(evaluate, p) for p in parts]
        res = [f.result() for f in futs]
        rows: List[Row] = [None] * len(specs)  # type: ignore[list-item]
        for i, part in enumerate(res):
            rows[i::n] = part
        return rows

    return run


# ---- specs -------------------------------------------------------------------------------------

def plant_draws(n: int, seed: int) -> List[Dict[str, float]]:
    """n plants drawn uniformly within DRAW_SPREAD of NOMINAL_PLANT (seeded)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        out.append({k: NOMINAL_PLANT[k] * (1.0 + DRAW_SPREAD[k] * float(rng.uniform(-1, 1))) for k in NOMINAL_PLANT})
    return out


def make_specs(controller: str, params: Dict[str, float], benchmark: int, seeds: Sequence[int],
               draws: Sequence[Dict[str, float]], rig: Optional[Dict[str, float]] = None,
               extra: Optional[Dict[str, object]] = None) -> List[Spec]:
    """One spec per (draw, seed): controller with params on the coupled tank's benchmark; ``extra``
    (e.g. {"scenario.time_scale": 0.1} in tests) goes into every spec."""
    rig = DEFAULT_RIG if rig is None else rig
    specs = []
    for d in draws:
        for s in seeds:
            spec: Spec = {"plant": "coupled_tank", "controller": controller, "scenario": f"benchmark{benchmark}"}
            spec.update(rig)
            spec.update(d)
            spec["rig.seed"] = int(s)
            spec.update(params)
            spec.update(extra or {})
            specs.append(spec)
    return specs


def mean_metric(rows: List[Row], metric: str = METRIC) -> float:
    """The mean of `metric` over rows (NaN for none); a row with an error raises ValueError naming it."""
    for r in rows:
        if r.get("error"):
            raise ValueError(f"a run failed: {r['error']}")
    v = [float(r[metric]) for r in rows]
    return float(np.mean(v)) if v else math.nan


# ---- tuning ------------------------------------------------------------------------------------

def tune_controller(controller: str, evaluate: Evaluate, *, trials: int = 40, sampler: str = "tpe", seed: int = 0,
                    train_seeds: Sequence[int] = (11, 12), train_draws: Sequence[Dict[str, float]] = (),
                    rig: Optional[Dict[str, float]] = None, extra: Optional[Dict[str, object]] = None) -> Dict[str, object]:
    """Seeded optuna search of controller's SEARCH_SPACES on benchmark 1 (mean measured IAE over
    train_seeds x train_draws). The paper's values are enqueued as the first trial, so the tuned
    result is never worse than the preset on the training set. Returns best params and value."""
    _extras.require("nanfsmc.tuning.tune_controller()", ["optuna"])
    import optuna  # noqa: PLC0415

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    space = SEARCH_SPACES[controller]
    draws = list(train_draws) or [dict(NOMINAL_PLANT)]
    if sampler == "tpe":
        smp = optuna.samplers.TPESampler(seed=seed)
    elif sampler == "cmaes":
        smp = optuna.samplers.CmaEsSampler(seed=seed)
    else:
        raise ValueError(f"sampler must be 'tpe' or 'cmaes', got {sampler!r}")
    study = optuna.create_study(direction="minimize", sampler=smp)
    study.enqueue_trial(dict(PAPER_VALUES[controller]))

    def objective(trial) -> float:
        p = {k: trial.suggest_float(k, lo, hi, log=log) for k, (lo, hi, log) in space.items()}
        rows = evaluate(make_specs(controller, p, 1, train_seeds, draws, rig, extra))
        for r in rows:
            if r.get("error"):
                raise ValueError(f"{controller}: a run failed: {r['error']}")
        faults = sum(float(r.get("faults", 0)) for r in rows)
        v = mean_metric(rows)
        return v if math.isfinite(v) and faults == 0 else 1e9

    study.optimize(objective, n_trials=trials)
    return {"controller": controller, "params": dict(study.best_params), "train_value": float(study.best_value),
            "paper_train_value": float(study.trials[0].value), "trials": trials, "sampler": sampler}


def validate(controller: str, params: Dict[str, float], evaluate: Evaluate, *, seeds: Sequence[int],
             draws: Sequence[Dict[str, float]], rig: Optional[Dict[str, float]] = None,
             extra: Optional[Dict[str, object]] = None) -> Dict[str, float]:
    """Mean measured and true IAE on benchmarks 1 and 2 over seeds x draws."""
    out: Dict[str, float] = {}
    for b in (1, 2):
        rows = evaluate(make_specs(controller, params, b, seeds, draws, rig, extra))
        out[f"b{b}_iae_measured"] = mean_metric(rows, "iae_measured")
        out[f"b{b}_iae_true"] = mean_metric(rows, "iae")
    return out


def tune(out: str, evaluate: Optional[Evaluate] = None, *, executor=None, trials: int = 40, sampler: str = "tpe",
         seed: int = 0, rig: Optional[Dict[str, float]] = None, train_seeds: Sequence[int] = (11, 12), n_train_draws: int = 3,
         test_seeds: Sequence[int] = (21, 22, 23), n_test_draws: int = 5, controllers: Sequence[str] = CONTROLLERS,
         extra: Optional[Dict[str, object]] = None) -> Dict:
    """Tunes every controller with the same budget, validates paper-tuned and optimizer-tuned on held-out
    seeds and plant draws (plus the nominal plant) on benchmarks 1 and 2, and writes tuning.csv,
    tuning.md and tuning.png to ``out``. Returns the results as a dict."""
    evaluate = _resolve(evaluate, executor)
    os.makedirs(out, exist_ok=True)
    train = plant_draws(n_train_draws, seed=1000 + seed)
    test = [dict(NOMINAL_PLANT)] + plant_draws(n_test_draws, seed=2000 + seed)
    results = []
    for c in controllers:
        t = tune_controller(c, evaluate, trials=trials, sampler=sampler, seed=seed, train_seeds=train_seeds,
                            train_draws=train, rig=rig, extra=extra)
        t["paper"] = validate(c, PAPER_VALUES[c], evaluate, seeds=test_seeds, draws=test, rig=rig, extra=extra)
        t["tuned"] = validate(c, t["params"], evaluate, seeds=test_seeds, draws=test, rig=rig, extra=extra)
        results.append(t)
    res = {"rig": dict(rig or DEFAULT_RIG), "trials": trials, "sampler": sampler, "seed": seed, "results": results}
    _write_tuning(out, res)
    return res


def _write_tuning(out: str, res: Dict) -> None:
    cols = ["b1_iae_measured", "b1_iae_true", "b2_iae_measured", "b2_iae_true"]
    with open(os.path.join(out, "tuning.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["controller", "tuning", "params", "train_b1_iae_measured"] + cols)
        for t in res["results"]:
            w.writerow([t["controller"], "paper", json.dumps(PAPER_VALUES[t["controller"]]), t["paper_train_value"]]
                       + [t["paper"][c] for c in cols])
            w.writerow([t["controller"], "optimizer", json.dumps(t["params"]), t["train_value"]] + [t["tuned"][c] for c in cols])
    by = {t["controller"]: t for t in res["results"]}
    lines = [f"# Fair tuning ({res['sampler']}, {res['trials']} trials each, seed {res['seed']}; rig {res['rig']})", "",
             "Held-out seeds and plant draws (the nominal plant and draws with C1, C2 +-30 %, Kp +-20 %); mean IAE [cm s].", "",
             "| controller | tuning | parameters | train B1 (measured) | B1 measured | B1 true | B2 measured | B2 true |",
             "|---|---|---|---|---|---|---|---|"]
    for t in res["results"]:
        for name, p, tv, v in (("paper", PAPER_VALUES[t["controller"]], t["paper_train_value"], t["paper"]),
                               ("optimizer", t["params"], t["train_value"], t["tuned"])):
            ps = ", ".join(f"{k.split('.', 1)[1]} {p[k]:.4g}" for k in p)
            lines.append(f"| {t['controller']} | {name} | {ps} | {tv:.1f} | " + " | ".join(f"{v[c]:.1f}" for c in cols) + " |")
    if "nanfsmc" in by:
        lines += ["", "Improvement of NANFSMC over the others, same tuning on both sides (100 (other - NANFSMC) / other):", "",
                  "| vs | tuning | B1 measured | B1 true | B2 measured | B2 true |", "|---|---|---|---|---|---|"]
        for o in ("ansmc", "pid"):
            if o not in by:
                continue
            for tun in ("paper", "tuned"):
                n, x = by["nanfsmc"][tun], by[o][tun]
                lines.append(f"| {o} | {'optimizer' if tun == 'tuned' else 'paper'} | "
                             + " | ".join(f"{100 * (x[c] - n[c]) / x[c]:.1f} %" for c in cols) + " |")
    with open(os.path.join(out, "tuning.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    _plot_tuning(out, res)


def _plot_tuning(out: str, res: Dict) -> None:
    _extras.require("the tuning figures", ["matplotlib"])
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = [("b1_iae_measured", "B1 measured"), ("b1_iae_true", "B1 true"), ("b2_iae_measured", "B2 measured"),
            ("b2_iae_true", "B2 true")]
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.6), constrained_layout=True)
    for ax, (c, title) in zip(axes, cols):
        names = [t["controller"] for t in res["results"]]
        x = np.arange(len(names))
        ax.bar(x - 0.2, [t["paper"][c] for t in res["results"]], 0.4, label="paper-tuned")
        ax.bar(x + 0.2, [t["tuned"][c] for t in res["results"]], 0.4, label="optimizer-tuned")
        ax.set_xticks(x)
        ax.set_xticklabels([n.upper() for n in names])
        ax.set_title(f"held-out IAE, {title}", fontsize=9)
    axes[0].set_ylabel("IAE [cm s]")
    axes[0].legend(fontsize=8)
    fig.savefig(os.path.join(out, "tuning.png"), dpi=100)
    plt.close(fig)


# ---- robustness --------------------------------------------------------------------------------

def robustness(out: str, evaluate: Optional[Evaluate] = None, *, executor=None, draws: int = 20, seeds: Sequence[int] = (1, 2),
               rigs: Optional[Sequence[Dict[str, float]]] = None, seed: int = 7,
               params: Optional[Dict[str, Dict[str, float]]] = None, extra: Optional[Dict[str, object]] = None) -> Dict:
    """NANFSMC against ANSMC and PID over random plant draws (C1, C2 +-30 %, Kp +-20 %) on each rig
    of ``rigs`` (default: READING_RIGS, the best rig of each reading of the paper's indices), both
    benchmarks. ``params`` overrides a controller's parameters (e.g. the optimizer-tuned ones);
    default the presets. Writes robustness.csv (per draw) and robustness.png; returns a summary:
    per rig and benchmark the share of draws where NANFSMC's measured IAE is below the other's."""
    evaluate = _resolve(evaluate, executor)
    os.makedirs(out, exist_ok=True)
    rigs = list(rigs) if rigs is not None else [dict(r) for r in READING_RIGS.values()]
    params = params or {}
    pd = plant_draws(draws, seed)
    records = []
    for ri, rig in enumerate(rigs):
        for b in (1, 2):
            specs, keys = [], []
            for c in CONTROLLERS:
                sp = make_specs(c, params.get(c, {}), b, seeds, pd, rig, extra)
                specs += sp
                keys += [(c, i // len(seeds)) for i in range(len(sp))]
            rows = evaluate(specs)
            for r in rows:
                if r.get("error"):
                    raise ValueError(f"a run failed: {r['error']}")
            acc: Dict[Tuple[str, int], List[float]] = {}
            for (c, d), r in zip(keys, rows):
                acc.setdefault((c, d), []).append(float(r["iae_measured"]))
            for d in range(len(pd)):
                rec = {"rig": ri, "delay_s": rig["rig.delay_s"], "noise_std": rig["rig.noise_std"], "benchmark": b, "draw": d}
                rec.update({k.split(".", 1)[1]: v for k, v in pd[d].items()})
                for c in CONTROLLERS:
                    rec[f"{c}_iae_measured"] = float(np.mean(acc[(c, d)]))
                records.append(rec)
    with open(os.path.join(out, "robustness.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(records[0].keys()))
        w.writeheader()
        w.writerows(records)
    summary = []
    for ri, rig in enumerate(rigs):
        for b in (1, 2):
            sel = [r for r in records if r["rig"] == ri and r["benchmark"] == b]
            n = np.array([r["nanfsmc_iae_measured"] for r in sel])
            item = {"rig": rig, "benchmark": b, "draws": len(sel)}
            for o in ("ansmc", "pid"):
                x = np.array([r[f"{o}_iae_measured"] for r in sel])
                imp = 100 * (x - n) / x
                item[f"wins_vs_{o}"] = float(np.mean(imp > 0))
                item[f"improvement_vs_{o}_median"] = float(np.median(imp))
                item[f"improvement_vs_{o}_min"] = float(np.min(imp))
                item[f"improvement_vs_{o}_max"] = float(np.max(imp))
            summary.append(item)
    with open(os.path.join(out, "robustness.md"), "w") as f:
        f.write(f"# Robustness over {draws} plant draws (C1, C2 +-30 %, Kp +-20 %), seeds {list(seeds)}\n\n")
        f.write("| rig | benchmark | NANFSMC below ANSMC (share of draws) | improvement vs ANSMC median [min, max] | "
                "NANFSMC below PID | improvement vs PID median [min, max] |\n|---|---|---|---|---|---|\n")
        for s in summary:
            f.write(f"| {s['rig']['rig.delay_s']:.2f} s, {s['rig']['rig.noise_std']:.2f} cm | {s['benchmark']} | "
                    f"{s['wins_vs_ansmc']:.2f} | {s['improvement_vs_ansmc_median']:.1f} % [{s['improvement_vs_ansmc_min']:.1f}, "
                    f"{s['improvement_vs_ansmc_max']:.1f}] | {s['wins_vs_pid']:.2f} | {s['improvement_vs_pid_median']:.1f} % "
                    f"[{s['improvement_vs_pid_min']:.1f}, {s['improvement_vs_pid_max']:.1f}] |\n")
    _plot_robustness(out, records, rigs)
    return {"summary": summary, "records": records}


def _plot_robustness(out: str, records: List[Dict], rigs) -> None:
    _extras.require("the robustness figures", ["matplotlib"])
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), constrained_layout=True)
    for ax, o in zip(axes, ("ansmc", "pid")):
        data, labels = [], []
        for ri, rig in enumerate(rigs):
            for b in (1, 2):
                sel = [r for r in records if r["rig"] == ri and r["benchmark"] == b]
                n = np.array([r["nanfsmc_iae_measured"] for r in sel])
                x = np.array([r[f"{o}_iae_measured"] for r in sel])
                data.append(100 * (x - n) / x)
                labels.append(f"{rig['rig.delay_s']:.2f} s/{rig['rig.noise_std']:.2f} cm\nB{b}")
        ax.boxplot(data)
        ax.set_xticks(np.arange(1, len(labels) + 1))
        ax.set_xticklabels(labels, fontsize=7)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel("IAE improvement of NANFSMC [%]")
        ax.set_title(f"vs {o.upper()} over plant draws (above 0: NANFSMC better)", fontsize=9)
    fig.savefig(os.path.join(out, "robustness.png"), dpi=100)
    plt.close(fig)


def load_tuned(tuning_dir: str) -> Dict[str, Dict[str, float]]:
    """The optimizer-tuned parameters per controller from a tune() output directory's tuning.csv."""
    out: Dict[str, Dict[str, float]] = {}
    with open(os.path.join(tuning_dir, "tuning.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if r["tuning"] == "optimizer":
                out[r["controller"]] = {k: float(v) for k, v in json.loads(r["params"]).items()}
    return out


def _main(argv: Optional[Sequence[str]] = None) -> int:
    """Command line for the two studies (until ``python -m nanfsmc study tune|robustness`` wires them):
    ``python python/nanfsmc/tuning.py tune --out out/tuning`` or ``... robustness --out out/robustness``."""
    import argparse

    ap = argparse.ArgumentParser(description="Fair tuning and robustness of NANFSMC, ANSMC and PID on the study engine.")
    ap.add_argument("study", choices=("tune", "robustness"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--trials", type=int, default=40, help="optimizer trials per controller (tune)")
    ap.add_argument("--sampler", choices=("tpe", "cmaes"), default="tpe")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--delay", type=float, default=None, help="rig transport delay [s] (default: the preset rig)")
    ap.add_argument("--noise", type=float, default=None, help="rig white-noise sigma [cm] (default: the preset rig)")
    ap.add_argument("--draws", type=int, default=20, help="plant draws per rig (robustness)")
    ap.add_argument("--program", default=None, help="the 06_run_specs program (default: found next to the build)")
    ap.add_argument("--tuned", default=None, help="robustness: use the optimizer-tuned parameters of DIR/tuning.csv")
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args(argv)
    ev = subprocess_evaluator(a.program, a.threads) if a.program else default_evaluator(a.threads)
    rig = None
    if a.delay is not None or a.noise is not None:
        rig = {"rig.delay_s": DEFAULT_RIG["rig.delay_s"] if a.delay is None else a.delay,
               "rig.noise_std": DEFAULT_RIG["rig.noise_std"] if a.noise is None else a.noise}
    if a.study == "tune":
        tune(a.out, ev, trials=a.trials, sampler=a.sampler, seed=a.seed, rig=rig)
        print(open(os.path.join(a.out, "tuning.md")).read())
    else:
        params = load_tuned(a.tuned) if a.tuned else None
        robustness(a.out, ev, draws=a.draws, rigs=[rig] if rig else None, seed=7 + a.seed, params=params)
        print(open(os.path.join(a.out, "robustness.md")).read())
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
