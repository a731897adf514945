# SPDX-License-Identifier: BSD-3-Clause
"""The conveniences of :class:`nanfsmc.Trace` and :class:`nanfsmc.Scenario` over what the C++
classes bind: ``key in trace`` and ``to_dict`` over ``keys()`` and ``trace[key]``; a scenario's
``reference`` and ``channels`` over its ``references``; and the reprs of both."""
from __future__ import annotations

from typing import List, Tuple

from ._core import Scenario, Trace


def _contains(self: Trace, key: object) -> bool:
    return key in self.keys()


def _to_dict(self: Trace) -> dict:
    """The columns as a dict of read-only NumPy arrays."""
    return {k: self[k] for k in self.keys()}


def _trace_repr(self: Trace) -> str:
    return f"<nanfsmc.Trace {len(self)} samples, {self.channels} channel(s), {self.n_weights} weights>"


def _reference(self: Scenario) -> List[Tuple[float, float]]:
    """[(t_s, value), ...] of channel 0 (see references)"""
    refs = self.references
    return refs[0] if refs else []


def _channels(self: Scenario) -> int:
    """number of output channels"""
    return len(self.references)


def _scenario_repr(self: Scenario) -> str:
    return (f"<nanfsmc.Scenario '{self.name}' {self.duration_s:.9g} s, {len(self.reference)} reference steps, "
            f"{len(self.disturbances)} disturbances>")


Trace.__contains__ = _contains  # type: ignore[method-assign]
Trace.to_dict = _to_dict  # type: ignore[attr-defined]
Trace.__repr__ = _trace_repr  # type: ignore[method-assign]
Scenario.reference = property(_reference, doc=_reference.__doc__)  # type: ignore[attr-defined]
Scenario.channels = property(_channels, doc=_channels.__doc__)  # type: ignore[attr-defined]
Scenario.__repr__ = _scenario_repr  # type: ignore[method-assign]
