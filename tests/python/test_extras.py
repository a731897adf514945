# SPDX-License-Identifier: BSD-3-Clause
"""Each optional extra, hidden: every command of ``python -m nanfsmc`` says in one line which extra to
install (never a traceback), checks before its expensive part, and still writes what is useful."""
import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
STUDY = ROOT / "examples" / "studies" / "plant_draws.toml"

# a sitecustomize that makes the named top-level packages unimportable, as if not installed
_HIDER = textwrap.dedent('''
    import os, sys
    _HIDDEN = set(filter(None, os.environ.get("NANFSMC_TEST_HIDE", "").split(",")))
    class _Hide:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in _HIDDEN:
                raise ModuleNotFoundError(f"No module named {name!r}", name=name)
            return None
    sys.meta_path.insert(0, _Hide())
''')


def hidden_env(tmp_path, hide):
    """The environment of a Python in which the packages `hide` cannot be imported."""
    site = tmp_path / "hide"
    site.mkdir(exist_ok=True)
    (site / "sitecustomize.py").write_text(_HIDER)
    return dict(os.environ, NANFSMC_TEST_HIDE=",".join(hide), PYTHONPATH=str(site))


def run_cli(tmp_path, hide, *args, timeout=300):
    return subprocess.run([sys.executable, "-m", "nanfsmc", *args], capture_output=True, text=True,
                          env=hidden_env(tmp_path, hide), timeout=timeout, cwd=str(tmp_path))


def assert_one_line_hint(r, extra):
    assert "Traceback" not in r.stderr, r.stderr
    lines = [l for l in r.stderr.splitlines() if f"nanfsmc[{extra}]" in l]
    assert lines, r.stderr


def test_the_hider_hides(tmp_path):
    r = subprocess.run([sys.executable, "-c", "import matplotlib"], capture_output=True, text=True,
                       env=hidden_env(tmp_path, ["matplotlib"]))
    assert r.returncode != 0 and "ModuleNotFoundError" in r.stderr


def test_paper_without_plots_writes_the_tables_and_names_the_extra(tmp_path):
    r = run_cli(tmp_path, ["matplotlib"], "paper", "--quick", "--seeds", "1", "--out", "o", "--no-progress", "--quiet")
    assert r.returncode == 3, r.stderr
    assert_one_line_hint(r, "plots")
    # said before the work: the notice comes before the study's first line
    err = r.stderr
    assert err.index("skipping the figures") < err.index("paper study:"), err
    assert (tmp_path / "o" / "tables.md").is_file() and (tmp_path / "o" / "tables.csv").is_file()
    assert not list((tmp_path / "o").glob("*.png"))


def test_qts_without_plots(tmp_path):
    r = run_cli(tmp_path, ["matplotlib"], "qts", "--seeds", "1", "--out", "o", "--no-progress", "--quiet")
    assert r.returncode == 3, r.stderr
    assert_one_line_hint(r, "plots")
    assert (tmp_path / "o" / "qts_table.md").is_file()


def test_paper_without_tqdm_runs_without_progress_bars(tmp_path):
    r = run_cli(tmp_path, ["tqdm"], "paper", "--quick", "--seeds", "1", "--out", "o", "--no-figures", "--quiet")
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("hide", ["pandas", "pyarrow"])
def test_study_file_without_studies_fails_before_the_work(tmp_path, hide):
    r = run_cli(tmp_path, [hide], "study", str(STUDY), "--out", "d", "--no-progress", "--quiet")
    assert r.returncode == 2, r.stderr
    assert_one_line_hint(r, "studies")
    assert "runs on the" not in r.stderr  # nothing was started
    assert not (tmp_path / "d").exists()


def test_study_file_without_plots_writes_the_rows(tmp_path):
    r = run_cli(tmp_path, ["matplotlib"], "study", str(STUDY), "--out", "d", "--no-progress", "--quiet")
    assert r.returncode == 3, r.stderr
    assert_one_line_hint(r, "plots")
    assert (tmp_path / "d" / "results.parquet").is_file()


def test_dask_executor_without_dask(tmp_path):
    r = run_cli(tmp_path, ["distributed", "dask"], "study", str(STUDY), "--executor", "dask", "--out", "d", "--quiet")
    assert r.returncode == 2, r.stderr
    assert_one_line_hint(r, "studies")


@pytest.mark.parametrize("spec,hide,extra", [("tune", "optuna", "studies"), ("robustness", "pandas", "studies"),
                                             ("verdict", "matplotlib", "plots")])
def test_claims_studies_check_first(tmp_path, spec, hide, extra):
    r = run_cli(tmp_path, [hide], "study", spec, "--out", "d", "--quiet", timeout=60)
    assert r.returncode == 2, r.stderr
    assert_one_line_hint(r, extra)


def test_control_adapter_without_control_names_the_extra(tmp_path):
    r = subprocess.run([sys.executable, "-c", "import nanfsmc.control"], capture_output=True, text=True,
                       env=hidden_env(tmp_path, ["control"]))
    assert r.returncode != 0
    assert "nanfsmc[control]" in r.stderr, r.stderr


def test_identify_without_scipy_names_the_extra(tmp_path):
    (tmp_path / "rec.csv").write_text("t,u,y\n0,1,2\n1,2,3\n")
    r = run_cli(tmp_path, ["scipy"], "identify", "rec.csv", "--out", "d", timeout=60)
    assert r.returncode == 2, r.stderr
    assert_one_line_hint(r, "identify")
    assert not (tmp_path / "d").exists()  # checked before the work
    r = subprocess.run([sys.executable, "-c", "import nanfsmc.identify as i; i.identify({})"], capture_output=True,
                       text=True, env=hidden_env(tmp_path, ["scipy"]))
    assert r.returncode != 0 and "nanfsmc[identify]" in r.stderr, r.stderr


_LIBRARY_CALLS = {
    "study.run": ("pandas", "studies", "import nanfsmc.study as s; s.run([{'plant': 'coupled_tank', 'controller': 'pid', "
                                       "'scenario': 'benchmark1'}], progress=False)"),
    "study.run to Parquet": ("pyarrow", "studies", "import nanfsmc.study as s; s.run([], out='d', progress=False)"),
    "study.load": ("pandas", "studies", "import nanfsmc.study as s; s.load('d')"),
    "Trace.to_pandas": ("pandas", "studies", "import nanfsmc as nf; nf.simulate(nf.CoupledTank(), nf.Pid(), "
                                             "nf.Scenario(reference=[(0.0, 10.0)], duration_s=1.0)).to_pandas()"),
    "tuning.tune_controller": ("optuna", "studies", "import nanfsmc.tuning as t; t.tune_controller('pid', lambda p: 0.0)"),
}


@pytest.mark.parametrize("name", sorted(_LIBRARY_CALLS))
def test_library_calls_without_their_extra_name_it(tmp_path, name):
    """Called from a user's script, a function whose optional package is missing raises MissingExtra (an
    ImportError) naming the extra, before any work."""
    hide, extra, code = _LIBRARY_CALLS[name]
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path),
                       env=hidden_env(tmp_path, [hide]), timeout=120)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("nanfsmc._extras.MissingExtra:") and f"nanfsmc[{extra}]" in last, r.stderr
    assert not (tmp_path / "d").exists()
