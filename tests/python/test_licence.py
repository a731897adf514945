# SPDX-License-Identifier: BSD-3-Clause
"""The licence travels with the code: the installed package's metadata carries the SPDX expression and
the licence file, and every source file of the tree names its licence."""
import importlib.metadata
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPDX = "SPDX-License-Identifier: BSD-3-Clause"
SOURCE_SUFFIXES = {".hpp", ".cpp", ".h", ".c", ".py", ".sh", ".cmake", ".in", ".ld", ".toml"}
GENERATED = ("python/nanfsmc/_core/",)  # the stubs, written by scripts/gen_stubs.py
# the FMI 2.0 standard headers, vendored with their own (2-clause BSD) licence file
VENDORED = ("fmu/third_party/",)


def test_metadata_carries_the_licence():
    meta = importlib.metadata.metadata("nanfsmc")
    assert meta["License-Expression"] == "BSD-3-Clause"
    files = importlib.metadata.files("nanfsmc") or []
    assert any(pathlib.PurePath(str(f)).name == "LICENSE" for f in files), [str(f) for f in files]


def _tracked():
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files are unknown")
    return [p for p in out.splitlines() if p]


def test_every_source_file_names_its_licence():
    missing = []
    for rel in _tracked():
        path = ROOT / rel
        is_source = path.suffix in SOURCE_SUFFIXES or path.name == "CMakeLists.txt"
        if not is_source or rel.startswith(GENERATED) or rel.startswith(VENDORED) or "/corpus/" in rel or not path.is_file():
            continue
        head = path.read_text(encoding="utf-8", errors="replace").splitlines()[:3]
        if not any(SPDX in line for line in head):
            missing.append(rel)
    assert not missing, f"{len(missing)} source files without '{SPDX}' in their first lines: {missing[:20]}"


def test_licence_file_is_bsd3():
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("BSD 3-Clause License")
