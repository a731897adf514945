# SPDX-License-Identifier: BSD-3-Clause
"""The optional dependencies: which extra brings which module, and a check that a command makes before
its expensive part, so a missing package is one line naming the extra to install, never a traceback."""
from __future__ import annotations

import importlib.util
import sys
from typing import List, Sequence

#: top-level module -> the extra of ``pip install 'nanfsmc[EXTRA]'`` that installs it
EXTRA_OF = {
    "matplotlib": "plots",
    "tqdm": "plots",
    "pandas": "studies",
    "pyarrow": "studies",
    "dask": "studies",
    "distributed": "studies",
    "optuna": "studies",
    "tomli": "studies",
    "control": "control",
    "scipy": "identify",
}


class MissingExtra(ImportError):
    """An optional package is not installed; the message names the extra that installs it."""


def missing(modules: Sequence[str]) -> List[str]:
    """The modules of ``modules`` that cannot be imported (looked up, not imported)."""
    out = []
    for name in modules:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):
            found = False
        if not found:
            out.append(name)
    return out


def hint(modules: Sequence[str]) -> str:
    """``"matplotlib (pip install 'nanfsmc[plots]')"`` for the given missing modules."""
    extras = sorted({EXTRA_OF.get(m.split(".")[0], "") for m in modules} - {""})
    names = ", ".join(modules)
    if not extras:
        return f"{names} (pip install {' '.join(modules)})"
    return f"{names} (pip install 'nanfsmc[{','.join(extras)}]')"


def require(what: str, modules: Sequence[str]) -> None:
    """Raise :class:`MissingExtra` when one of ``modules`` is missing: ``"<what> needs pandas (pip install ...)"``."""
    gone = missing(modules)
    if gone:
        raise MissingExtra(f"{what} needs {hint(gone)}")


def toml_modules() -> List[str]:
    """What reading a TOML file needs on this Python: the standard library's tomllib from 3.11 on."""
    return [] if sys.version_info >= (3, 11) else ["tomli"]
