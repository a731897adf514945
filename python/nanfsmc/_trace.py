"""The mapping methods of :class:`nanfsmc.Trace` over its C++ columns (``keys()``, ``trace[key]``)."""
from __future__ import annotations

from ._core import Trace


def _contains(self: Trace, key: object) -> bool:
    return key in self.keys()


def _to_dict(self: Trace) -> dict:
    """The columns as a dict of read-only NumPy arrays."""
    return {k: self[k] for k in self.keys()}


Trace.__contains__ = _contains  # type: ignore[method-assign]
Trace.to_dict = _to_dict  # type: ignore[attr-defined]
