# SPDX-License-Identifier: BSD-3-Clause
"""nanfsmc.pil.run: named argument errors, and a short processor-in-the-loop run returned as a Trace
(when the C++ build holds pil_host and the firmware image and QEMU is installed; the ctest label
`pil` tests the link itself)."""
from __future__ import annotations

import os
import shutil
import warnings

import numpy as np
import pytest

import nanfsmc as nf
import nanfsmc.pil as pil

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
HOST = os.environ.get("NANFSMC_PIL_HOST", os.path.join(BUILD, "tests", "pil_host"))
ELF = os.environ.get("NANFSMC_PIL_ELF", os.path.join(BUILD, "pil", "pil_app.elf"))


@pytest.mark.parametrize("kwargs, error, name", [
    ({"host": 3, "elf": __file__}, TypeError, "host"),
    ({"host": "/nonexistent/pil_host", "elf": __file__}, ValueError, "host"),
    ({"host": __file__, "elf": "/nonexistent.elf"}, ValueError, "elf"),
    ({"host": __file__, "elf": __file__, "scenario": "benchmark3"}, ValueError, "scenario"),
    ({"host": __file__, "elf": __file__, "scenario": 2}, TypeError, "scenario"),
    ({"host": __file__, "elf": __file__, "samples": 0}, ValueError, "samples"),
    ({"host": __file__, "elf": __file__, "samples": 1.5}, TypeError, "samples"),
    ({"host": __file__, "elf": __file__, "samples": True}, TypeError, "samples"),
    ({"host": __file__, "elf": __file__, "icount_shift": 11}, ValueError, "icount_shift"),
    ({"host": __file__, "elf": __file__, "qemu": "no-such-qemu-system-arm"}, ValueError, "qemu"),
    ({"host": __file__, "elf": __file__, "timeout_s": float("nan")}, ValueError, "timeout_s"),
])
def test_bad_arguments_are_named(kwargs, error, name):
    with pytest.raises(error, match=f"argument '{name}'"):
        pil.run(**kwargs)


def test_missing_paths_name_the_environment_variable(monkeypatch):
    monkeypatch.delenv("NANFSMC_PIL_HOST", raising=False)
    with pytest.raises(ValueError, match="NANFSMC_PIL_HOST"):
        pil.run(None, __file__)


def test_trace_from_columns_checks_lengths():
    cols = {k: np.zeros(3) for k in ("t_s", "reference", "output_true", "output_measured", "command", "status")}
    cols["command"] = np.zeros(2)
    with pytest.raises(ValueError, match="'command' has 2 rows"):
        nf._core._trace_from_columns(cols)


@pytest.mark.skipif(not (os.path.isfile(HOST) and os.path.isfile(ELF) and shutil.which("qemu-system-arm")),
                    reason="pil_host, the firmware image (cmake --build build --target pil_host pil_firmware) or QEMU missing")
def test_short_pil_run_is_a_trace_equal_to_the_desktop():
    with warnings.catch_warnings():
        warnings.simplefilter("error", pil.PilMismatchWarning)  # the host compared it with the desktop run
        tr = pil.run(HOST, ELF, samples=300)
    assert isinstance(tr, nf.Trace) and len(tr) == 300
    assert tr.output_unit == "cm" and tr.input_unit == "V"
    assert np.all(np.isfinite(tr.command)) and np.all((tr.command >= 0) & (tr.command <= 12))
    np.testing.assert_allclose(tr.t_s, np.arange(300) * 0.01, atol=1e-6)
    assert tr.command[-1] > 0  # the pump is filling the tank towards 10 cm
