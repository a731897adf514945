# SPDX-License-Identifier: BSD-3-Clause
"""The study engine from Python: specs as data, the same rows on 1 and 2 threads, in one batch or many,
locally and on a Dask LocalCluster with 2 worker processes; resumption after an interruption; error
rows; the ``study`` command; both front-ends of the paper study reach the same C++ entry point."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import nanfsmc as nf
from nanfsmc import study

pd = pytest.importorskip("pandas")
pytest.importorskip("pyarrow")

# short runs: a quarter of the benchmark's time, every event still in it
BASE = {"plant": "coupled_tank", "scenario": "benchmark2", "scenario.time_scale": 0.25}


def _specs():
    return study.grid(BASE, {"controller": ["nanfsmc", "ansmc", "pid"], "rig.delay_s": [1.0, 2.0], "rig.seed": [1, 2]})


def _same(a, b):
    """Equal frames but for the measured run time."""
    cols = [c for c in a.columns if c != "wall_s"]
    assert list(a.columns) == list(b.columns)
    pd.testing.assert_frame_equal(a[cols].reset_index(drop=True), b[cols].reset_index(drop=True), check_exact=True)


def test_grid_random_and_hash():
    g = _specs()
    assert len(g) == 12 and g[0]["controller"] == "nanfsmc" and g[-1]["rig.seed"] == 2
    d1 = study.random_draws(BASE, {"plant.C1": ("relative", 0.55, 0.3), "rig.seed": ("integers", 1, 9),
                                   "controller": ("choice", ["pid", "ansmc"])}, 5, seed=7)
    d2 = study.random_draws(BASE, {"plant.C1": ("relative", 0.55, 0.3), "rig.seed": ("integers", 1, 9),
                                   "controller": ("choice", ["pid", "ansmc"])}, 5, seed=7)
    assert d1 == d2 and all(0.55 * 0.7 <= d["plant.C1"] <= 0.55 * 1.3 for d in d1)
    assert study.spec_hash(g[0]) == study.spec_hash(dict(reversed(list(g[0].items()))))  # key order does not matter
    assert study.spec_hash(g[0]) != study.spec_hash(g[1])
    assert study.spec_hash({"rig.seed": np.int64(3)}) == study.spec_hash({"rig.seed": 3})
    with pytest.raises(ValueError, match="unknown distribution"):
        study.random_draws({}, {"plant.C1": ("beta", 1, 2)}, 2, seed=0)
    with pytest.raises(ValueError, match="no traces"):
        study.run([{"keep_trace": True}])


def test_same_rows_on_one_and_two_threads_and_in_any_batch_split():
    specs = _specs()
    a = study.run(specs, threads=1, progress=False)
    b = study.run(specs, threads=2, progress=False)
    c = study.run(specs, threads=2, batch_size=5, progress=False)
    assert len(a) == 12 and (a["error"] == "").all()
    _same(a, b)
    _same(a, c)
    # the rows are the engine's: the same as run_batch of one spec
    one = nf.run_batch([specs[7]])[0]
    assert one["iae"] == a.loc[7, "iae"] and one["ev3_peak"] == a.loc[7, "ev3_peak"]


def test_same_rows_through_a_dask_local_cluster_with_two_workers():
    distributed = pytest.importorskip("dask.distributed")
    specs = _specs()
    local = study.run(specs, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        remote = study.run(specs, executor=client.get_executor(), batch_size=2, progress=False)
    _same(local, remote)


def test_an_interrupted_study_resumes_with_only_the_missing_rows(tmp_path):
    specs = _specs()
    out = str(tmp_path / "st")

    class Stop(Exception):
        pass

    def stop_after_first(done, total):
        if done >= 4:
            raise Stop()

    with pytest.raises(Stop):
        study.run(specs, out=out, batch_size=4, progress=False, on_batch=stop_after_first)
    assert len(study.load(out)) == 4  # the finished batch is on disk, complete
    assert not os.path.exists(os.path.join(out, "results.parquet"))
    assert not [f for f in os.listdir(os.path.join(out, "rows")) if ".tmp" in f]
    df = study.run(specs, out=out, batch_size=4, progress=False)
    assert df.attrs["computed"] == 8 and len(df) == 12
    again = study.run(specs, out=out, progress=False)
    assert again.attrs["computed"] == 0
    _same(df, study.run(specs, progress=False))
    _same(df, pd.read_parquet(os.path.join(out, "results.parquet")))


def test_a_bad_spec_gives_an_error_row_and_the_others_complete():
    specs = _specs()[:3] + [{**BASE, "controller": "nanfsmc", "controller.rho": 0.0}, {**BASE, "plant.C9": 1.0}]
    df = study.run(specs, progress=False)
    assert (df["error"][:3] == "").all() and df["iae"][:3].notna().all()
    assert "rho" in df["error"][3] and "= 0" in df["error"][3]
    assert "'C9'" in df["error"][4] and "valid: A1_cm2" in df["error"][4]


def test_study_command_locally_and_on_dask_gives_the_same_rows(tmp_path):
    spec = tmp_path / "s.toml"
    spec.write_text(textwrap.dedent("""
        name = "tiny"
        [base]
        plant = "coupled_tank"
        scenario = "benchmark1"
        "scenario.time_scale" = 0.2
        [grid]
        controller = ["nanfsmc", "pid"]
        "rig.delay_s" = [1.0, 2.0]
        "rig.noise_std" = [0.2, 0.5]
        [[figures]]
        kind = "improvement"
        x = "rig.delay_s"
        y = "rig.noise_std"
        a = "nanfsmc"
        b = "pid"
        [[figures]]
        kind = "heatmap"
        x = "rig.delay_s"
        y = "rig.noise_std"
        [[figures]]
        kind = "distribution"
    """))
    outs = {}
    for ex in ("local", "dask"):
        out = tmp_path / ex
        r = subprocess.run([sys.executable, "-m", "nanfsmc", "study", str(spec), "--out", str(out), "--executor", ex,
                            "--formats", "png", "--no-progress"], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        assert "8 rows (8 computed now, 0 with errors)" in r.stderr
        for stem in ("improvement_iae", "heatmap_iae", "distribution_iae"):
            assert (out / f"{stem}.png").stat().st_size > 1000
        outs[ex] = pd.read_parquet(out / "results.parquet")
    _same(outs["local"], outs["dask"])


def test_example_study_files_parse():
    root = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "studies")
    for f in sorted(os.listdir(root)):
        specs, meta = study.from_file(os.path.join(root, f))
        assert specs and meta["name"] and meta.get("figures")
        rows = nf.run_batch([{**specs[0], "scenario.time_scale": 0.05}])  # the keys are the engine's
        assert rows[0]["error"] == "", (f, rows[0]["error"])


def test_ctrl_c_stops_a_long_batch(tmp_path):
    """SIGINT during run_batch: the batch stops at the next run and KeyboardInterrupt is raised."""
    script = tmp_path / "long.py"
    script.write_text(textwrap.dedent("""
        import sys, time, nanfsmc as nf
        specs = [{"controller": "nanfsmc", "rig.seed": s} for s in range(1, 2001)]  # ~ a minute of work
        print("start", flush=True)
        t = time.time()
        try:
            nf.run_batch(specs, threads=1)
        except KeyboardInterrupt:
            print("interrupted after %.2f s" % (time.time() - t), flush=True)
            sys.exit(3)
    """))
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 3, out
    assert float(out.split("after")[1].split("s")[0]) < 30  # far from the minute the batch needs


def test_paper_command_and_cpp_example_call_the_same_study(cpp_example, tmp_path):
    cpp, py = tmp_path / "cpp", tmp_path / "py"
    r = subprocess.run([cpp_example, "--quick", "--seeds", "1", "--out", str(cpp)], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, "-m", "nanfsmc", "paper", "--quick", "--seeds", "1", "--out", str(py),
                        "--no-figures", "--no-progress", "--quiet"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    for name in ("tables.md", "tables.csv", "calibration.csv", "traces/benchmark2_NANFSMC.csv"):
        assert (cpp / name).read_bytes() == (py / name).read_bytes(), name


def test_claims_studies_run_from_the_command_line(tmp_path):
    out = tmp_path / "rob"
    r = subprocess.run([sys.executable, "-m", "nanfsmc", "study", "robustness", "--out", str(out), "--draws", "1",
                        "--quiet"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert (out / "robustness.csv").stat().st_size > 0 and "study robustness" in r.stderr
    r = subprocess.run([sys.executable, "-m", "nanfsmc", "study", "nothing.toml", "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "does not exist" in r.stderr
