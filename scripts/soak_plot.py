# SPDX-License-Identifier: BSD-3-Clause
"""Plots the per-period soak statistics written by the soak program (scripts/soak.sh).

Usage: python scripts/soak_plot.py soak.csv soak.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src: str, dst: str) -> None:
    rows: dict[str, list[dict[str, float]]] = {}
    with open(src, newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["preset"], []).append({k: float(v) for k, v in r.items() if k != "preset"})
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    panels = [
        ("max_w_norm", "max ||w|| [V]", True),
        ("std_u", "std(u) [V]", False),
        ("share_at_limit", "share at a limit", False),
        ("iae", "IAE per period [cm s]", True),
    ]
    for ax, (key, label, log) in zip(axes, panels):
        for preset, rs in rows.items():
            t = [r["t0_h"] for r in rs]
            t.append(t[-1] + (t[-1] - t[-2] if len(t) > 1 else 1.0))  # close the last period
            v = [r[key] for r in rs]
            ax.step(t, v + v[-1:], where="post", label=preset)
        ax.set_ylabel(label)
        if log:
            ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
    axes[0].legend()
    axes[-1].set_xlabel("time [h] (unreachable reference in hour 12, stuck sensor at 18 h)")
    fig.suptitle("Soak: calibrated rig, 100 Hz, faithful vs robust preset")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
