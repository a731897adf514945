# SPDX-License-Identifier: BSD-3-Clause
"""Figures of a study (the DataFrame of :func:`nanfsmc.study.run`), as a study file's ``[[figures]]`` ask:

- ``{kind = "heatmap", x = "rig.delay_s", y = "rig.noise_std", metric = "iae"}``: the metric's mean
  over everything else (seeds, draws) on the x-y grid, one panel per controller;
- ``{kind = "improvement", x = ..., y = ..., metric = "iae", a = "nanfsmc", b = "pid"}``: the
  improvement of controller a over b, 100 (b - a) / b per cell, with the line where it changes sign;
- ``{kind = "distribution", metric = "iae", by = "controller"}``: the spread of the metric per group.

Each may have ``name`` (the file stem; default kind_metric) and ``title``.
"""
from __future__ import annotations

import os
from typing import Any, Callable, List, Mapping, Optional, Sequence

import numpy as np
from matplotlib.figure import Figure

from .plots import COLORS, save_figure

_NAMES = {"nanfsmc": "NANFSMC", "ansmc": "ANSMC", "pid": "PID", "nanfsmc_cross": "NANFSMC+x"}


def _ok(df):
    return df[df["error"] == ""] if "error" in df else df


def _need(df, cols: Sequence[str], where: str) -> None:
    missing = [c for c in cols if c not in df]
    if missing:
        raise ValueError(f"{where}: the study has no column(s) {missing}; columns: {sorted(df.columns)[:40]}")


def _pivot(df, x: str, y: str, metric: str):
    t = df.groupby([y, x])[metric].mean().unstack(x)
    return t.columns.to_numpy(dtype=float), t.index.to_numpy(dtype=float), t.to_numpy(dtype=float)


def _edges(v: np.ndarray) -> np.ndarray:
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def heatmap(df, x: str, y: str, metric: str = "iae", title: Optional[str] = None) -> Figure:
    """The mean of *metric* on the x-y grid, one panel per controller (shared colour scale)."""
    df = _ok(df)
    _need(df, [x, y, metric, "controller"], "heatmap()")
    ctrls = list(dict.fromkeys(df["controller"]))
    fig = Figure(figsize=(3.2 * len(ctrls) + 0.8, 3.2), layout="constrained")
    axes = fig.subplots(1, len(ctrls), squeeze=False)[0]
    grids = [_pivot(df[df["controller"] == c], x, y, metric) for c in ctrls]
    lo = min(np.nanmin(g[2]) for g in grids)
    hi = max(np.nanmax(g[2]) for g in grids)
    for ax, c, (xs, ys, z) in zip(axes, ctrls, grids):
        m = ax.pcolormesh(_edges(xs), _edges(ys), z, vmin=lo, vmax=hi, cmap="viridis", shading="flat")
        ax.set_title(_NAMES.get(c, c), fontsize=9)
        ax.set_xlabel(x, fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].set_ylabel(y, fontsize=8)
    cb = fig.colorbar(m, ax=list(axes), shrink=0.9)
    cb.set_label(f"{metric} (mean)", fontsize=8)
    fig.suptitle(title or f"{metric} over {x} and {y}", fontsize=9)
    return fig


def improvement(df, x: str, y: str, metric: str = "iae", a: str = "nanfsmc", b: str = "pid",
                title: Optional[str] = None) -> Figure:
    """Improvement of controller a over b in percent, 100 (b - a) / b of the cell means, on the x-y grid;
    the black line marks the crossover (0 %)."""
    df = _ok(df)
    _need(df, [x, y, metric, "controller"], "improvement()")
    xs, ys, za = _pivot(df[df["controller"] == a], x, y, metric)
    xs_b, ys_b, zb = _pivot(df[df["controller"] == b], x, y, metric)
    if za.size == 0 or zb.size == 0 or za.shape != zb.shape or not (np.array_equal(xs, xs_b) and np.array_equal(ys, ys_b)):
        raise ValueError(f"improvement(): controllers {a!r} and {b!r} must both be run on the same {x} x {y} grid")
    imp = 100.0 * (zb - za) / zb
    fig = Figure(figsize=(4.6, 3.6), layout="constrained")
    ax = fig.subplots()
    lim = float(np.nanmax(np.abs(imp))) or 1.0
    m = ax.pcolormesh(_edges(xs), _edges(ys), imp, cmap="RdBu", vmin=-lim, vmax=lim, shading="flat")
    if len(xs) > 1 and len(ys) > 1 and np.nanmin(imp) < 0 < np.nanmax(imp):
        ax.contour(xs, ys, imp, levels=[0.0], colors="black", linewidths=1.2)
    for i, yv in enumerate(ys):
        for j, xv in enumerate(xs):
            if np.isfinite(imp[i, j]) and imp.size <= 64:
                ax.text(xv, yv, f"{imp[i, j]:+.0f}", ha="center", va="center", fontsize=6)
    cb = fig.colorbar(m, ax=ax)
    cb.set_label(f"{metric}: improvement of {_NAMES.get(a, a)} over {_NAMES.get(b, b)} [%]", fontsize=8)
    ax.set_xlabel(x, fontsize=8)
    ax.set_ylabel(y, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title or f"{_NAMES.get(a, a)} vs {_NAMES.get(b, b)}: {metric} (blue: {_NAMES.get(a, a)} better)", fontsize=9)
    return fig


def distribution(df, metric: str = "iae", by: str = "controller", title: Optional[str] = None) -> Figure:
    """Box plots of *metric* per group of *by* (points: every run)."""
    df = _ok(df)
    _need(df, [metric, by], "distribution()")
    groups = list(dict.fromkeys(df[by]))
    data = [df[df[by] == g][metric].to_numpy(dtype=float) for g in groups]
    fig = Figure(figsize=(1.2 * len(groups) + 2.4, 3.2), layout="constrained")
    ax = fig.subplots()
    ax.boxplot(data, showfliers=False)
    rng = np.random.Generator(np.random.PCG64(0))  # jitter only
    for i, (g, d) in enumerate(zip(groups, data), start=1):
        ax.scatter(i + rng.uniform(-0.12, 0.12, len(d)), d, s=6, alpha=0.5,
                   color=COLORS.get(_NAMES.get(g, str(g)), "0.3"), linewidths=0)
    ax.set_xticks(range(1, len(groups) + 1), [_NAMES.get(g, str(g)) for g in groups], fontsize=8)
    ax.set_ylabel(metric, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title or f"{metric} per {by} ({len(df)} runs)", fontsize=9)
    return fig


_KINDS = {"heatmap": heatmap, "improvement": improvement, "distribution": distribution}


def study_figures(df, figures: Sequence[Mapping[str, Any]], out_dir: str, formats: Sequence[str] = ("png", "pdf"),
                  progress: Optional[Callable[[str], None]] = None) -> List[str]:
    """Draws each figure a study file asks for into out_dir; returns the paths."""
    paths: List[str] = []
    for spec in figures:
        spec = dict(spec)
        kind = spec.pop("kind", None)
        if kind not in _KINDS:
            raise ValueError(f"study figure: kind must be one of {sorted(_KINDS)}, got {kind!r}")
        name = spec.pop("name", f"{kind}_{spec.get('metric', 'iae')}")
        fig = _KINDS[kind](df, **spec)
        paths += save_figure(fig, os.path.join(out_dir, name), formats)
        if progress is not None:
            progress(name)
    return paths


__all__ = ["heatmap", "improvement", "distribution", "study_figures"]
