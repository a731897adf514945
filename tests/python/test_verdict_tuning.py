# SPDX-License-Identifier: BSD-3-Clause
"""The verdict figures and the fair tuning: optimizer logic on a synthetic objective (no C++), the
06_run_specs subprocess evaluator and the 05_verdict figures on the C++ programs when built."""
import importlib.util
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

try:
    from nanfsmc import tuning, verdict_plots
except ImportError:  # the extension is not built: the two modules are pure Python
    here = os.path.join(os.path.dirname(__file__), "..", "..", "python", "nanfsmc")

    def _load(name):
        spec = importlib.util.spec_from_file_location(name, os.path.join(here, name + ".py"))
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return mod

    tuning, verdict_plots = _load("tuning"), _load("verdict_plots")


def synthetic_evaluate(specs):
    """IAE as a smooth function of the parameters, minimal away from the paper's values."""
    rows = []
    for s in specs:
        c = s["controller"]
        best = {k: v * 1.7 for k, v in tuning.PAPER_VALUES[c].items()}
        v = 500.0 + sum(100 * math.log(float(s.get(k, tuning.PAPER_VALUES[c][k])) / best[k]) ** 2 for k in best)
        v *= 1.0 + 0.01 * (s["rig.seed"] % 3) + (0.1 if s["scenario"] == "benchmark2" else 0.0)
        rows.append({"error": "", "iae_measured": v, "iae": 0.6 * v, "faults": 0})
    return rows


def test_tune_beats_the_preset_on_a_synthetic_objective_and_writes_its_report(tmp_path):
    res = tuning.tune(str(tmp_path), synthetic_evaluate, trials=25, n_train_draws=1, n_test_draws=1, test_seeds=(1,))
    for t in res["results"]:
        assert t["train_value"] < t["paper_train_value"]  # the preset is trial 0, so never worse
        assert t["tuned"]["b1_iae_measured"] < t["paper"]["b1_iae_measured"]
    assert res["results"][0]["paper_train_value"] == pytest.approx(synthetic_evaluate(
        tuning.make_specs("nanfsmc", tuning.PAPER_VALUES["nanfsmc"], 1, (11, 12), [dict(tuning.NOMINAL_PLANT)]))[0]["iae_measured"],
        rel=0.05)
    for f in ("tuning.csv", "tuning.md", "tuning.png"):
        assert (tmp_path / f).stat().st_size > 0
    # the same seed gives the same result
    again = tuning.tune(str(tmp_path / "again"), synthetic_evaluate, trials=25, n_train_draws=1, n_test_draws=1, test_seeds=(1,))
    assert [t["params"] for t in again["results"]] == [t["params"] for t in res["results"]]


def test_executor_evaluator_keeps_the_order():
    specs = tuning.make_specs("pid", {}, 1, range(7), tuning.plant_draws(3, 5))
    with ThreadPoolExecutor(2) as ex:
        rows = tuning.executor_evaluator(synthetic_evaluate, ex, chunks=4)(specs)
    assert rows == synthetic_evaluate(specs)


def test_plant_draws_stay_within_their_spread_and_are_seeded():
    a, b = tuning.plant_draws(50, 3), tuning.plant_draws(50, 3)
    assert a == b
    for d in a:
        for k, v in d.items():
            assert abs(v / tuning.NOMINAL_PLANT[k] - 1) <= tuning.DRAW_SPREAD[k] + 1e-12


def test_bad_run_is_an_error_naming_it():
    def failing(specs):
        return [{"error": "rig: invalid parameter delay_s = -1"} for _ in specs]

    with pytest.raises(ValueError, match="delay_s"):
        tuning.validate("pid", {}, failing, seeds=(1,), draws=[dict(tuning.NOMINAL_PLANT)])


def _program(name):
    p = verdict_plots.find_program(name)
    if p is None:
        pytest.skip(f"the C++ example {name} is not built")
    return p


def test_subprocess_evaluator_runs_the_engine_and_reports_bad_specs():
    ev = tuning.subprocess_evaluator(_program("06_run_specs"))
    specs = tuning.make_specs("pid", {}, 1, (1, 2), [dict(tuning.NOMINAL_PLANT)], extra={"scenario.time_scale": 0.05})
    specs.append(dict(specs[0], **{"rig.pump_tau_s": -1.0}))
    rows = ev(specs)
    assert rows[0]["error"] == "" and rows[0]["iae_measured"] > 0
    assert rows[0]["iae_measured"] != rows[1]["iae_measured"]  # another noise seed
    again = ev(specs[:1])[0]
    again.pop("wall_s"), rows[0].pop("wall_s")
    assert again == rows[0]  # the same spec, the same row (wall time aside)
    assert "pump_tau_s" in rows[2]["error"]


def test_verdict_quick_writes_the_csvs_and_every_figure(tmp_path):
    prog = _program("05_verdict")
    paths = verdict_plots.verdict(str(tmp_path), quick=True, program=prog)
    names = {os.path.basename(p) for p in paths}
    for f in verdict_plots.CSV_FILES + ("verdict.md", "verdict_calibration.png", "verdict_rig_vs_pid_b1.png",
                                        "verdict_plant_vs_ansmc.png", "verdict_effects.png", "verdict_overshoot.png"):
        assert f in names
        assert (tmp_path / f).stat().st_size > 0
    cal = verdict_plots.read_csv(str(tmp_path / "calibration.csv"))
    for r in verdict_plots.READINGS:
        assert cal[f"in_region_{r}"].max() == 1.0  # every reading's region holds at least its best point
    # a second call draws from the CSVs without rerunning the study
    mtime = (tmp_path / "calibration.csv").stat().st_mtime
    verdict_plots.verdict(str(tmp_path), program=prog)
    assert (tmp_path / "calibration.csv").stat().st_mtime == mtime


def test_study_evaluator_on_an_executor_gives_the_engines_rows():
    pytest.importorskip("pandas")
    try:
        from nanfsmc import _core  # noqa: F401
    except ImportError:
        pytest.skip("the extension is not built")
    specs = tuning.make_specs("nanfsmc", {"controller.Q_inv": 0.02}, 2, (1, 2), [dict(tuning.NOMINAL_PLANT)],
                              extra={"scenario.time_scale": 0.05})
    local = tuning.core_evaluator()(specs)
    with ThreadPoolExecutor(2) as ex:
        rows = tuning.study_evaluator(ex)(specs)
    for a, b in zip(local, rows):
        assert a["error"] == b["error"] == ""
        assert a["iae_measured"] == b["iae_measured"] and a["iae"] == b["iae"] and a["tv"] == b["tv"]
