# SPDX-License-Identifier: BSD-3-Clause
"""Plots a processor-in-the-loop run against the desktop run (the CSV of pil_host --csv).

Usage: python scripts/pil_plot.py benchmark2.csv benchmark2.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src: str, dst: str) -> None:
    cols: dict[str, list[float]] = {}
    with open(src, newline="") as f:
        for r in csv.DictReader(f):
            for k, v in r.items():
                cols.setdefault(k, []).append(float(v))
    t = cols["t_s"]
    diff = [abs(a - b) for a, b in zip(cols["command_pil"], cols["command_desktop"])]
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(t, cols["reference"], "k--", lw=0.8, label="reference")
    axes[0].plot(t, cols["truth_desktop"], lw=1.6, label="level, desktop")
    axes[0].plot(t, cols["truth_pil"], lw=0.8, label="level, PIL (Cortex-M4F in QEMU)")
    axes[0].set_ylabel("level y [cm]")
    axes[0].legend(fontsize=8)
    axes[1].plot(t, cols["command_desktop"], lw=1.6, label="desktop")
    axes[1].plot(t, cols["command_pil"], lw=0.6, label="PIL")
    axes[1].set_ylabel("command u [V]")
    axes[1].legend(fontsize=8)
    axes[2].plot(t, diff, lw=0.8)
    axes[2].set_ylabel("|u_PIL - u_desktop| [V]")
    axes[3].plot(t, cols["instructions"], lw=0.6)
    axes[3].set_ylabel("instructions / step")
    axes[3].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"Benchmark 2, calibrated rig: PIL vs desktop (max |diff| {max(diff):.3g} V over {len(t)} samples)")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print(f"pil_plot: wrote {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: pil_plot.py benchmark2.csv benchmark2.png")
    main(sys.argv[1], sys.argv[2])
