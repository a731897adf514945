# SPDX-License-Identifier: BSD-3-Clause
"""Figures of the verdict study (matplotlib), drawn from the CSVs the C++ study writes.

The study itself is ``nanfsmc::studies::run_verdict_study`` (``studies/src/verdict.cpp``), run by
``build/examples/05_verdict --out DIR``; it writes ``calibration.csv`` (delay x white noise: the
three readings' objectives and regions, and NANFSMC / ANSMC / PID outcomes), ``effects.csv``,
``plant_map.csv``, ``plausible.csv``, ``claims.csv`` and ``verdict.md``. This module only reads
them and draws:

- ``verdict_calibration.png``: each reading's objective over delay x noise, its region outlined;
- ``verdict_rig_vs_{ansmc,pid}_b{1,2}.png``: NANFSMC's IAE improvement (measured and true level)
  and settling-time advantage over delay x noise, the sign change (crossover) drawn black and each
  reading's calibration region outlined;
- ``verdict_plant_vs_{ansmc,pid}.png``: the IAE improvement over C1 x C2 and Kp x C2 at each
  reading's calibrated rig, crossover drawn;
- ``verdict_overshoot.png``: NANFSMC's overshoot after the disturbances over delay x noise;
- ``verdict_effects.png``: how much each rig effect improves each reading's calibration fit.

Entry point for a command line: :func:`verdict` (runs the C++ study unless its CSVs exist, then
draws). The module imports nothing from ``nanfsmc._core``, so it works beside any build.
"""
from __future__ import annotations

import csv
import math
import os
import shutil
import subprocess
import warnings
from typing import Dict, List, Optional, Sequence

import numpy as np

try:
    from . import _extras
except ImportError:  # run as a script
    import _extras  # type: ignore[no-redef]

READINGS = ("mae_cm", "iae_cm_s", "scale_free")
READING_STYLE = {
    "mae_cm": dict(color="tab:blue", linestyle="-", marker="o", offset=-0.3, label="region: MAE in cm"),
    "iae_cm_s": dict(color="tab:orange", linestyle="--", marker="s", offset=0.0, label="region: IAE in cm s"),
    "scale_free": dict(color="tab:green", linestyle=":", marker="^", offset=0.3, label="region: scale-free"),
}
DPI = 100  # figures go into docs/: small files
CSV_FILES = ("calibration.csv", "effects.csv", "plant_map.csv", "plausible.csv", "claims.csv")


def read_csv(path: str) -> Dict[str, np.ndarray]:
    """A CSV with a header as {column: array}; numeric columns as float (empty or 'nan' -> NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    head, body = rows[0], rows[1:]
    out: Dict[str, np.ndarray] = {}
    for j, name in enumerate(head):
        col = [r[j] if j < len(r) else "" for r in body]
        try:
            out[name] = np.array([float(x) if x not in ("", "nan") else math.nan for x in col])
        except ValueError:
            out[name] = np.array(col, dtype=object)
    return out


def _grid(d: Dict[str, np.ndarray], value: np.ndarray, xkey: str = "noise_std", ykey: str = "delay_s"):
    xs, ys = np.unique(d[xkey]), np.unique(d[ykey])
    z = np.full((len(ys), len(xs)), math.nan)
    for x, y, v in zip(d[xkey], d[ykey], value):
        z[np.searchsorted(ys, y), np.searchsorted(xs, x)] = v
    return xs, ys, z


def improvement(n: np.ndarray, other: np.ndarray) -> np.ndarray:
    """100 (other - NANFSMC) / other: positive where NANFSMC is better."""
    return 100.0 * (other - n) / other


def _pyplot():
    _extras.require("the verdict figures", ["matplotlib"])
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _diverging(ax, xs, ys, z, title, unit, plt):
    lim = np.nanmax(np.abs(z)) if np.isfinite(z).any() else 1.0
    lim = lim if lim > 0 else 1.0
    m = ax.pcolormesh(xs, ys, z, shading="nearest", cmap="RdBu", vmin=-lim, vmax=lim)
    if np.nanmin(z) < 0 < np.nanmax(z) and len(xs) > 1 and len(ys) > 1:
        ax.contour(xs, ys, z, levels=[0.0], colors="k", linewidths=1.6)
    ax.set_title(title, fontsize=9)
    plt.colorbar(m, ax=ax, label=unit)


def _regions(ax, d, xs, ys):
    for r in READINGS:
        key = f"in_region_{r}"
        if key not in d:
            continue
        _, _, z = _grid(d, d[key])
        st = READING_STYLE[r]
        if len(xs) > 1 and len(ys) > 1 and np.nanmax(z) > 0:
            ax.contour(xs, ys, z, levels=[0.5], colors=st["color"], linestyles=st["linestyle"], linewidths=1.4)
        # every region point, exactly (a contour of a few cells is only a sketch)
        inr = d[key] > 0.5
        dx = (xs[1] - xs[0]) / 4 if len(xs) > 1 else 0.0
        ax.scatter(d["noise_std"][inr] + st["offset"] * dx, d["delay_s"][inr], s=9, marker=st["marker"], color=st["color"],
                   edgecolors="k", linewidths=0.3, zorder=3)
        best = np.nanargmin(d[f"obj_{r}"])
        ax.plot(d["noise_std"][best], d["delay_s"][best], marker="*", color=st["color"], ms=10, mec="k", mew=0.5)


def _legend(fig):
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=s["color"], linestyle=s["linestyle"], marker=s["marker"], label=s["label"])
               for s in READING_STYLE.values()]
    handles.append(Line2D([], [], color="k", label="crossover (sign change)"))
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)


def plot_calibration(d, out_dir: str, plt) -> str:
    """verdict_calibration.png: log10 objective per reading of the indices over delay x noise, with its region; returns the path."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), constrained_layout=True)
    for ax, r in zip(axes, READINGS):
        xs, ys, z = _grid(d, np.log10(d[f"obj_{r}"]))
        m = ax.pcolormesh(xs, ys, z, shading="nearest", cmap="viridis_r")
        plt.colorbar(m, ax=ax, label="log10 objective")
        _, _, reg = _grid(d, d[f"in_region_{r}"])
        if len(xs) > 1 and len(ys) > 1 and np.nanmax(reg) > 0:
            ax.contour(xs, ys, reg, levels=[0.5], colors="w", linewidths=1.5)
        best = np.nanargmin(d[f"obj_{r}"])
        ax.plot(d["noise_std"][best], d["delay_s"][best], "r*", ms=10)
        ax.set_title(f"reading {r}", fontsize=9)
        ax.set_xlabel("white-noise sigma [cm]")
    axes[0].set_ylabel("transport delay [s]")
    path = os.path.join(out_dir, "verdict_calibration.png")
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def plot_rig_maps(d, out_dir: str, plt) -> List[str]:
    """verdict_rig_vs_{ansmc,pid}_b{1,2}.png: IAE improvement (measured, true level) and settling advantage over delay x noise; returns the paths."""
    paths = []
    for other in ("ansmc", "pid"):
        for b in (1, 2):
            n, o = f"nanfsmc_b{b}", f"{other}_b{b}"
            panels = [
                (improvement(d[n + "_iae_measured"], d[o + "_iae_measured"]), "IAE improvement, measured level", "%"),
                (improvement(d[n + "_iae_true"], d[o + "_iae_true"]), "IAE improvement, true level", "%"),
                (d[o + "_settling_s"] - d[n + "_settling_s"], "settling: other - NANFSMC", "s"),
            ]
            fig, axes = plt.subplots(1, 3, figsize=(14, 4.3), constrained_layout=True)
            for ax, (v, title, unit) in zip(axes, panels):
                xs, ys, z = _grid(d, v)
                _diverging(ax, xs, ys, z, title, unit, plt)
                _regions(ax, d, xs, ys)
                ax.set_xlabel("white-noise sigma [cm]")
            axes[0].set_ylabel("transport delay [s]")
            fig.suptitle(f"NANFSMC vs {other.upper()}, benchmark {b} (blue: NANFSMC better)", fontsize=10)
            fig.get_layout_engine().set(rect=(0, 0.07, 1, 0.93))
            _legend(fig)
            path = os.path.join(out_dir, f"verdict_rig_vs_{other}_b{b}.png")
            fig.savefig(path, dpi=DPI)
            plt.close(fig)
            paths.append(path)
    return paths


def plot_overshoot(d, out_dir: str, plt) -> str:
    """verdict_overshoot.png: NANFSMC's largest overshoot after the disturbances (benchmark 2) over delay x noise; returns the path."""
    fig, ax = plt.subplots(figsize=(5.5, 4.3), constrained_layout=True)
    xs, ys, z = _grid(d, d["nanfsmc_b2_overshoot_dist"])
    m = ax.pcolormesh(xs, ys, z, shading="nearest", cmap="magma_r")
    plt.colorbar(m, ax=ax, label="max overshoot after a disturbance [cm]")
    if len(xs) > 1 and len(ys) > 1 and np.nanmin(z) < 0.2 < np.nanmax(z):
        ax.contour(xs, ys, z, levels=[0.2], colors="c", linewidths=1.5)
    _regions(ax, d, xs, ys)
    ax.set_xlabel("white-noise sigma [cm]")
    ax.set_ylabel("transport delay [s]")
    ax.set_title("NANFSMC, benchmark 2 (paper: no overshoot)", fontsize=9)
    path = os.path.join(out_dir, "verdict_overshoot.png")
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def plot_plant_maps(p, out_dir: str, plt) -> List[str]:
    """verdict_plant_vs_{ansmc,pid}.png: the improvement over the plant parameters at each reading's calibrated rigs; returns the paths."""
    paths = []
    readings = [r for r in READINGS if (p["reading"] == r).any()]
    for other in ("ansmc", "pid"):
        fig, axes = plt.subplots(len(readings), 4, figsize=(17, 3.6 * len(readings)), constrained_layout=True, squeeze=False)
        for i, r in enumerate(readings):
            sel = p["reading"] == r
            q = {k: v[sel] for k, v in p.items()}
            c12 = q["Kp_scale"] == 1.0
            kpc = q["C1_scale"] == 1.0
            for j, (mask, xkey, ykey, name) in enumerate(
                [(c12, "C2_scale", "C1_scale", "C1 x C2"), (kpc, "C2_scale", "Kp_scale", "Kp x C2")]
            ):
                sub = {k: v[mask] for k, v in q.items()}
                for b in (1, 2):
                    v = improvement(sub[f"nanfsmc_b{b}_iae_measured"], sub[f"{other}_b{b}_iae_measured"])
                    xs, ys, z = _grid(sub, v, xkey, ykey)
                    ax = axes[i][2 * j + b - 1]
                    _diverging(ax, xs, ys, z, f"{r} rig ({q['delay_s'][0]:.2f} s, {q['noise_std'][0]:.2f} cm): {name}, B{b}", "%", plt)
                    ax.plot(1.0, 1.0, "k+", ms=10)
                    ax.set_xlabel(f"{xkey.replace('_scale', '')} / nominal")
                    ax.set_ylabel(f"{ykey.replace('_scale', '')} / nominal")
        fig.suptitle(f"NANFSMC vs {other.upper()}: IAE improvement on the measured level (blue: NANFSMC better; black: crossover)", fontsize=10)
        path = os.path.join(out_dir, f"verdict_plant_vs_{other}.png")
        fig.savefig(path, dpi=DPI)
        plt.close(fig)
        paths.append(path)
    return paths


def plot_effects(e, out_dir: str, plt) -> str:
    """verdict_effects.png: each rig effect's best objective relative to none, per reading; returns the path."""
    names = list(dict.fromkeys(e["effect"]))
    fig, ax = plt.subplots(figsize=(10, 4), constrained_layout=True)
    width = 0.26
    for k, r in enumerate(READINGS):
        ratios = []
        for name in names:
            sel = e["effect"] == name
            obj = e[f"obj_{r}"][sel]
            off = obj[e["value"][sel] == 0.0]
            ratios.append(np.nanmin(obj) / np.nanmin(off))
        ax.bar(np.arange(len(names)) + (k - 1) * width, ratios, width, color=READING_STYLE[r]["color"], label=r)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks(np.arange(len(names)))
    ax.set_xticklabels(names, rotation=20, ha="right", fontsize=8)
    ax.set_ylabel("best objective with / without")
    ax.set_title("Rig effects in the calibration (below 1: the effect improves the fit)", fontsize=10)
    ax.legend(fontsize=8)
    path = os.path.join(out_dir, "verdict_effects.png")
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def draw(study_dir: str, figures_dir: Optional[str] = None) -> List[str]:
    """Draws every verdict figure from the CSVs in study_dir into figures_dir (default: study_dir).
    Returns the paths written."""
    figures_dir = figures_dir or study_dir
    os.makedirs(figures_dir, exist_ok=True)
    plt = _pyplot()
    cal = read_csv(os.path.join(study_dir, "calibration.csv"))
    paths = [plot_calibration(cal, figures_dir, plt)]
    paths += plot_rig_maps(cal, figures_dir, plt)
    paths.append(plot_overshoot(cal, figures_dir, plt))
    paths += plot_plant_maps(read_csv(os.path.join(study_dir, "plant_map.csv")), figures_dir, plt)
    paths.append(plot_effects(read_csv(os.path.join(study_dir, "effects.csv")), figures_dir, plt))
    return paths


def find_program(name: str, search_path: bool = True) -> Optional[str]:
    """A C++ example program: $NANFSMC_<NAME>_BIN, next to $NANFSMC_CPP_REPRODUCTION, under the
    repository's build/examples, or (search_path) on PATH; None when none is found."""
    env = os.environ.get(f"NANFSMC_{name.upper()}_BIN")
    if env:
        return env
    cands = []
    rep = os.environ.get("NANFSMC_CPP_EXAMPLE") or os.environ.get("NANFSMC_CPP_REPRODUCTION")
    if rep:
        cands.append(os.path.join(os.path.dirname(rep), name))
    here = os.path.dirname(os.path.abspath(__file__))
    cands.append(os.path.join(here, "..", "..", "build", "examples", name))
    for c in cands:
        if os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
    return shutil.which(name) if search_path else None


def verdict(out: str, executor=None, *, quick: bool = False, program: Optional[str] = None, rerun: bool = False,
            figures_dir: Optional[str] = None, threads: int = 0) -> List[str]:
    """The verdict study into ``out``: runs the C++ study (``05_verdict --out out``) unless its CSVs
    are there already (or ``rerun``), then draws the figures into ``figures_dir`` (default ``out``).

    ``executor`` is accepted for the command line's uniformity and not used: the study is one C++
    call that runs on every core of this machine (its grids are fixed; see verdict.hpp).
    Returns the paths of the files written.
    """
    if executor is not None:
        warnings.warn("verdict(): the study runs in one C++ process; the executor is not used", stacklevel=2)
    os.makedirs(out, exist_ok=True)
    have = all(os.path.isfile(os.path.join(out, f)) for f in CSV_FILES)
    written: List[str] = []
    if rerun or not have:
        prog = program or find_program("05_verdict")
        if prog is None:
            raise FileNotFoundError("verdict(): the C++ program 05_verdict was not found (build the examples, or set "
                                    "NANFSMC_05_VERDICT_BIN)")
        cmd = [prog, "--out", out, "--threads", str(threads)] + (["--quick"] if quick else [])
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        written += [os.path.join(out, f) for f in CSV_FILES + ("verdict.md",)]
    return written + draw(out, figures_dir)


def _main(argv: Optional[Sequence[str]] = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="Draw the verdict figures from a 05_verdict output directory.")
    ap.add_argument("study_dir")
    ap.add_argument("--figures", default=None, help="where to write the figures (default: study_dir)")
    a = ap.parse_args(argv)
    for p in draw(a.study_dir, a.figures):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
