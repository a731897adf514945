# SPDX-License-Identifier: BSD-3-Clause
"""nanfsmc.run_batch on SIMD lanes (the default) and alone (lanes=False): the same rows."""
from __future__ import annotations

import math

import pytest

import nanfsmc as nf


def _specs():
    specs = [{"plant": "coupled_tank", "controller": c, "scenario": "benchmark2", "rig.seed": s,
              "scenario.time_scale": 0.05, "plant.C1": 0.5 + 0.01 * s}
             for c in ("nanfsmc", "ansmc") for s in range(1, 6)]
    specs.append({"plant": "coupled_tank", "controller": "pid", "scenario": "benchmark1", "scenario.time_scale": 0.05})
    specs.append({"plant": "coupled_tank", "controller": "nanfsmc", "controller.Q_inv": -1.0})
    return specs


def test_lanes_give_the_scalar_rows():
    lanes = nf.run_batch(_specs(), threads=2)
    alone = nf.run_batch(_specs(), threads=2, lanes=False)
    assert len(lanes) == len(alone)
    for a, b in zip(lanes, alone):
        assert a["error"] == b["error"]
        assert a.keys() == b.keys()
        for k in a:
            if k in ("wall_s", "error", "trace"):
                continue
            assert a[k] == b[k] or (math.isnan(a[k]) and math.isnan(b[k])), k
    assert lanes[-1]["error"] and "Q_inv" in lanes[-1]["error"]


def test_lanes_must_be_a_bool():
    with pytest.raises(TypeError, match="lanes"):
        nf.run_batch(_specs()[:1], lanes="yes")
