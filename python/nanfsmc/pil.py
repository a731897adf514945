# SPDX-License-Identifier: BSD-3-Clause
"""Processor-in-the-loop from Python: the Cortex-M4F firmware (``firmware/app/``) under
``qemu-system-arm`` controls the virtual rig of the C++ host program ``pil_host``
(``firmware/pil/host.cpp``), and :func:`run` returns the run as a :class:`nanfsmc.Trace`, so the
figures and metrics of the package apply to it. See docs/howto/pil.md.

The host and the image are built by the C++ build (``cmake --build build --target pil_host
pil_firmware``: ``build/tests/pil_host`` and ``build/pil/pil_app.elf``); :func:`run` takes their
paths, or finds them through the environment variables ``NANFSMC_PIL_HOST`` and ``NANFSMC_PIL_ELF``.
"""
from __future__ import annotations

import csv
import os
import shutil
import subprocess
import tempfile
import warnings
from typing import Any, Optional

from . import _core

__all__ = ["run", "PilMismatchWarning"]

_SCENARIOS = ("short", "benchmark2")


class PilMismatchWarning(UserWarning):
    """The firmware's commands differ from the desktop run of the same controller (see run())."""


def _path(value: Any, name: str, env: str) -> str:
    if value is None:
        value = os.environ.get(env)
        if not value:
            raise ValueError(f"run(): argument '{name}' is None and {env} is not set: give the path of the built file")
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"run(): argument '{name}' must be a path (str or os.PathLike), got {type(value).__name__}")
    path = os.fspath(value)
    if not isinstance(path, str) or not os.path.isfile(path):
        raise ValueError(f"run(): argument '{name}' must name an existing file, got {path!r}")
    return path


def run(host: Any = None, elf: Any = None, *, scenario: str = "short", samples: Optional[int] = None,
        icount_shift: int = 4, qemu: str = "qemu-system-arm", timeout_s: float = 900.0) -> Any:
    """Runs the firmware in the loop and returns its trace: host is the path of the ``pil_host``
    program (None: ``$NANFSMC_PIL_HOST``), elf that of the image ``pil_app.elf`` (None:
    ``$NANFSMC_PIL_ELF``); scenario ``"short"`` (benchmark 2's events in 50 s, 5000 samples) or
    ``"benchmark2"`` (Sec. IV.B, 800 s, 80 000 samples), on the calibrated rig (delay 1.75 s, noise
    0.55 cm, seed 1); samples: only the first ``samples`` samples (None: all); icount_shift: QEMU's
    ``-icount shift`` (2**shift ns of virtual time per instruction, 0..10); qemu: the
    ``qemu-system-arm`` executable (a name on PATH or a path); timeout_s: wall-time limit [s].

    Returns a Trace of the PIL run (cm, V): t_s, reference, output_true, output_measured, command
    (the firmware's), status (its Status bits); u_hat, u_sd, S and delta_bar are zeros (the firmware
    does not send them). The host compares the run with the desktop run of the same controller; a
    difference is a PilMismatchWarning. A bad argument raises TypeError or ValueError naming it; a
    failure of QEMU or of the link, RuntimeError.
    """
    host_p = _path(host, "host", "NANFSMC_PIL_HOST")
    elf_p = _path(elf, "elf", "NANFSMC_PIL_ELF")
    if not isinstance(scenario, str):
        raise TypeError(f"run(): argument 'scenario' must be a str, got {type(scenario).__name__}")
    if scenario not in _SCENARIOS:
        raise ValueError(f"run(): argument 'scenario' must be one of {_SCENARIOS}, got {scenario!r}")
    if samples is not None:
        if isinstance(samples, bool) or not isinstance(samples, int):
            raise TypeError(f"run(): argument 'samples' must be an int or None, got {type(samples).__name__}")
        if samples < 1:
            raise ValueError(f"run(): argument 'samples' must be >= 1, got {samples}")
    if isinstance(icount_shift, bool) or not isinstance(icount_shift, int):
        raise TypeError(f"run(): argument 'icount_shift' must be an int, got {type(icount_shift).__name__}")
    if not 0 <= icount_shift <= 10:
        raise ValueError(f"run(): argument 'icount_shift' must be in 0..10, got {icount_shift}")
    if not isinstance(qemu, str):
        raise TypeError(f"run(): argument 'qemu' must be a str, got {type(qemu).__name__}")
    qemu_p = shutil.which(qemu)
    if qemu_p is None:
        raise ValueError(f"run(): argument 'qemu': {qemu!r} not found (Debian: qemu-system-arm)")
    if isinstance(timeout_s, bool) or not isinstance(timeout_s, (int, float)):
        raise TypeError(f"run(): argument 'timeout_s' must be a real number, got {type(timeout_s).__name__}")
    if not timeout_s > 0:
        raise ValueError(f"run(): argument 'timeout_s' must be > 0, got {timeout_s}")

    with tempfile.TemporaryDirectory(prefix="nanfsmc_pil_") as tmp:
        out = os.path.join(tmp, "pil.csv")
        cmd = [host_p, "--qemu", qemu_p, "--elf", elf_p, "--scenario", scenario,
               "--icount-shift", str(icount_shift), "--csv", out]
        if samples is not None:
            cmd += ["--samples", str(samples)]
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=float(timeout_s))
        except subprocess.TimeoutExpired as e:
            raise RuntimeError(f"run(): the PIL run took longer than timeout_s = {timeout_s} s") from e
        if p.returncode not in (0, 1) or not os.path.isfile(out):
            raise RuntimeError(f"run(): pil_host failed (exit {p.returncode}): {(p.stderr or p.stdout).strip()}")
        if p.returncode == 1:
            warnings.warn(f"run(): the firmware's commands differ from the desktop run: {p.stdout.strip()}",
                          PilMismatchWarning, stacklevel=2)
        cols: dict = {k: [] for k in ("t_s", "reference", "output_true", "output_measured", "command", "status")}
        with open(out, newline="") as f:
            for r in csv.DictReader(f):
                cols["t_s"].append(float(r["t_s"]))
                cols["reference"].append(float(r["reference"]))
                cols["output_true"].append(float(r["truth_pil"]))
                cols["output_measured"].append(float(r["measured_pil"]))
                cols["command"].append(float(r["command_pil"]))
                cols["status"].append(float(r["status_pil"]))
    import numpy as np

    return _core._trace_from_columns({k: np.asarray(v, dtype=float) for k, v in cols.items()})
