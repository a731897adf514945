"""The module gives exactly the numbers of the C++ example 02_paper_reproduction.

ctest passes the built example as NANFSMC_CPP_EXAMPLE; the test runs it with --quick --seeds 1 and
compares its tables.csv, calibration.csv, tables.md and traces with the Python results for the same
settings (same library functions, so the files must be identical, digit for digit)."""
import csv
import subprocess

import numpy as np
import pytest

import nanfsmc as nf
from nanfsmc import report
from nanfsmc.study import reproduce_paper


@pytest.fixture(scope="module")
def cpp_out(cpp_example, tmp_path_factory):
    out = tmp_path_factory.mktemp("cpp")
    r = subprocess.run([cpp_example, "--quick", "--seeds", "1", "--out", str(out)], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def py_rep():
    return reproduce_paper(quick=True, seeds=1)


def test_tables_csv_identical(cpp_out, py_rep):
    assert report.tables_csv(py_rep) == (cpp_out / "tables.csv").read_text()


def test_calibration_csv_identical(cpp_out, py_rep):
    assert report.calibration_csv(py_rep) == (cpp_out / "calibration.csv").read_text()


def test_tables_md_identical(cpp_out, py_rep):
    assert report.tables_markdown(py_rep) == (cpp_out / "tables.md").read_text(encoding="utf-8")


def test_numbers_from_the_api_equal_the_cpp_csv(cpp_out):
    """Independent of report.py: the module's own values, printed %.6g, equal the C++ CSV cells."""
    cal = nf.calibrate(nf.CalibrationGrid.quick())
    rows = list(csv.DictReader(open(cpp_out / "calibration.csv")))
    assert len(rows) == len(cal.points)
    for row, p in zip(rows, cal.points):
        assert float(row["delay_s"]) == p.delay_s and float(row["noise_std"]) == p.noise_std
        assert row["objective"] == "%.6g" % p.objective
        assert [row[f"mae_case{k}_cm"] for k in range(1, 8)] == ["%.6g" % m for m in p.mae]
    rig = nf.paper_rig(cal.best.delay_s, cal.best.noise_std, 1)
    runs = nf.reproduce(rig, seeds=[1])
    got = {}
    for b in runs:
        for name in ("iae", "mae", "itae"):
            got[(str(b.benchmark), b.controller, name.upper())] = "%.6g" % getattr(b, name).mean
    for row in csv.DictReader(open(cpp_out / "tables.csv")):
        assert got[(row["benchmark"], row["controller"], row["index"])] == row["ours_mean"]


def test_user_level_simulate_equals_cpp_trace(cpp_out):
    """simulate() with Python-made paper-preset objects reproduces the C++ example's trace CSV."""
    cal = nf.calibrate(nf.CalibrationGrid.quick())
    rig = nf.Rig(delay_s=cal.best.delay_s, noise_std=cal.best.noise_std, seed=1)
    tr = nf.simulate(nf.CoupledTank(), nf.Nanfsmc(), nf.benchmark(2), rig)
    ref = np.genfromtxt(cpp_out / "traces" / "benchmark2_NANFSMC.csv", delimiter=",", names=True)
    assert len(ref) == len(tr)
    for col in ("output_true", "output_measured", "command", "S", "delta_bar", "w_15"):
        ours = tr.w[:, 14] if col == "w_15" else tr[col]
        np.testing.assert_array_equal(np.array(["%.6g" % v for v in ours[::97]]),
                                      np.array(["%.6g" % v for v in ref[col][::97]]), err_msg=col)
