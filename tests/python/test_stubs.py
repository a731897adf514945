# SPDX-License-Identifier: BSD-3-Clause
"""The type stubs tell the truth: they are what scripts/gen_stubs.py makes from the module (so a
new binding cannot go unstubbed), and mypy.stubtest finds no difference from the runtime beyond
the justified allowlist next to them."""
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_stubs_are_generated_from_the_module():
    pytest.importorskip("pybind11_stubgen")
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "gen_stubs.py"), "--check"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr


def test_stubtest_passes():
    pytest.importorskip("mypy")
    allow = ROOT / "python" / "nanfsmc" / "_core" / "stubtest-allowlist.txt"
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "nanfsmc._core", "--allowlist", str(allow)],
                       capture_output=True, text=True, timeout=600, cwd=str(ROOT / "tests"))
    assert r.returncode == 0, r.stdout + r.stderr
