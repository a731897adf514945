# SPDX-License-Identifier: BSD-3-Clause
"""``python -m nanfsmc paper`` writes its files; bad options fail clearly."""
import csv
import os
import subprocess
import sys

import pytest

from nanfsmc import cli, plots


def test_paper_command_writes_everything(tmp_path):
    out = tmp_path / "figs"
    r = subprocess.run([sys.executable, "-m", "nanfsmc", "paper", "--out", str(out), "--quick", "--seeds", "1",
                        "--formats", "png,pdf"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "Table IV" in r.stdout and "calibration" in r.stderr
    for name in ["tables.md", "tables.csv", "calibration.csv"]:
        assert (out / name).stat().st_size > 0
    for stem in plots.FIGURES:
        for ext in ("png", "pdf"):
            assert (out / f"{stem}.{ext}").stat().st_size > 1000, stem
    for b in (1, 2):
        for c in ("NANFSMC", "ANSMC", "PID"):
            assert (out / "traces" / f"benchmark{b}_{c}.csv").is_file()
    assert len(list((out / "traces").glob("pid_case*.csv"))) == 7
    rows = list(csv.DictReader(open(out / "tables.csv")))
    assert len(rows) == 18 and {r["controller"] for r in rows} == {"NANFSMC", "ANSMC", "PID"}
    assert len(list(csv.DictReader(open(out / "calibration.csv")))) == 12  # quick grid 4 x 3


def test_console_script_is_installed():
    exe = os.path.join(os.path.dirname(sys.executable), "nanfsmc")
    if not os.path.exists(exe):
        pytest.skip("console script not next to the interpreter (not a venv install)")
    r = subprocess.run([exe, "paper", "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "--out" in r.stdout and "--quick" in r.stdout


@pytest.mark.parametrize("argv, message", [
    (["paper", "--seeds", "0"], "--seeds must be >= 1"),
    (["paper", "--seeds", "x"], "--seeds must be an integer"),
    (["paper", "--threads", "-2"], "--threads must be >= 0"),
    (["paper", "--formats", "gif"], "--formats takes a comma list"),
    (["paper", "--bogus"], "unrecognized arguments: --bogus"),
    (["draw"], "invalid choice: 'draw'"),
    ([], "required"),
])
def test_bad_options(argv, message, capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(argv)
    assert e.value.code == 2
    assert message in capsys.readouterr().err
