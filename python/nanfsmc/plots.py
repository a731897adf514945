# SPDX-License-Identifier: BSD-3-Clause
"""The paper's figures (Figs. 10-16) drawn from our own runs, a chart of our metrics next to the
paper's, and the figures of the quadruple-tank (QTS) benchmark (qts_responses, qts_commands,
qts_delta_bar; 2-channel traces of ``nanfsmc.qts_run``). One function per figure; each returns a
:class:`matplotlib.figure.Figure`. Beyond selecting samples, the figures compute only display aids:
min/max thinning of long series and moving means drawn over the noisy delta_bar(t) (1 s) and the
QTS pump voltages (10 s).

A *trace* argument is a :class:`nanfsmc.Trace` or any mapping with the same keys (``t_s``,
``reference``, ``output_true``, ``output_measured``, ``command``, ``S``, ``delta_bar``, ``w``),
e.g. a dict of columns read back from a trace CSV.

Typical use::

    from nanfsmc import plots
    from nanfsmc.study import reproduce_paper
    rep = reproduce_paper(quick=True, seeds=1)
    plots.save_figure(plots.fig11_responses_benchmark1(rep.traces(1)), "fig11")   # fig11.png, fig11.pdf
    plots.paper_figures(rep, "figs")                                           # all of them

    import nanfsmc as nf
    qts = {s: {name: nf.qts_run(s, key, seed=1) for key, name in nf.QTS_CONTROLLERS.items()}
           for s in nf.QTS_SETTINGS}
    plots.save_figure(plots.qts_responses(qts), "qts_responses")
"""
from __future__ import annotations

import math
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

import numpy as np

import matplotlib

from matplotlib import colors as mcolors
from matplotlib import cm
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from . import _core

TraceLike = Any  # nanfsmc.Trace or a Mapping[str, np.ndarray]

#: Colours (Okabe-Ito, colour-blind safe) of the controllers (NANFSMC+x: the QTS variant) and the
#: draw order of the paper's three.
COLORS: Dict[str, str] = {"NANFSMC": "#D55E00", "ANSMC": "#0072B2", "PID": "#009E73", "NANFSMC+x": "#CC79A7",
                          "reference": "black"}
ORDER: Tuple[str, ...] = ("PID", "ANSMC", "NANFSMC")  # NANFSMC drawn last (on top)
_RC = {
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.1,
    "savefig.dpi": 150,
}


# ---- helpers ---------------------------------------------------------------------------------------

def _styled(fn):
    """Runs a figure function under the module's rc style (fonts, grid), whatever the caller's."""
    import functools

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        with matplotlib.rc_context(_RC):
            return fn(*args, **kwargs)

    return wrapper


def _col(trace: TraceLike, key: str) -> np.ndarray:
    try:
        return np.asarray(trace[key])
    except (KeyError, IndexError, TypeError) as e:
        raise ValueError(f"trace has no column '{key}'") from e


def _units(trace: TraceLike) -> Tuple[str, str]:
    """(output unit, input unit) of a trace: Trace.output_unit / input_unit (the plant's), or the keys
    'output_unit' / 'input_unit' of a mapping; the coupled tank's ('cm', 'V') when it names none
    (e.g. a dict of columns read back from a trace CSV)."""
    out = getattr(trace, "output_unit", None)
    inp = getattr(trace, "input_unit", None)
    if out is None and isinstance(trace, Mapping):
        out, inp = trace.get("output_unit"), trace.get("input_unit")
    return (out or "cm", inp or "V")


def _ou(trace: TraceLike) -> str:
    return _units(trace)[0]


def _iu(trace: TraceLike) -> str:
    return _units(trace)[1]


def _level_label(trace: TraceLike, signal: str) -> str:
    if signal == "true":
        return f"true level $y = x_2$ [{_ou(trace)}]"
    if signal == "measured":
        return f"measured level [{_ou(trace)}]"
    raise ValueError(f"argument 'signal' must be 'true' or 'measured', got {signal!r}")


def _level(trace: TraceLike, signal: str) -> np.ndarray:
    if signal == "true":
        return _col(trace, "output_true")
    if signal == "measured":
        return _col(trace, "output_measured")
    raise ValueError(f"argument 'signal' must be 'true' or 'measured', got {signal!r}")


def _thin(t: np.ndarray, y: np.ndarray, max_points: int = 3000) -> Tuple[np.ndarray, np.ndarray]:
    """Min/max decimation for display: keeps each bucket's extremes, so noise bands and peaks
    look as with every sample, at a fraction of the size (PDFs stay small)."""
    n = len(t)
    if n <= max_points:
        return t, y
    buckets = max_points // 2
    edges = np.linspace(0, n, buckets + 1).astype(int)
    idx = []
    for a, b in zip(edges[:-1], edges[1:]):
        seg = y[a:b]
        i, j = a + int(np.argmin(seg)), a + int(np.argmax(seg))
        idx.extend(sorted((i, j)))
    idx = np.asarray(idx)
    return t[idx], y[idx]


def _moving_mean(y: np.ndarray, n: int) -> np.ndarray:
    """Centred moving mean over n samples (display aid for noisy gains)."""
    if n <= 1 or len(y) < n:
        return y
    c = np.cumsum(np.insert(np.asarray(y, dtype=float), 0, 0.0))
    m = (c[n:] - c[:-n]) / n
    pad_l = (n - 1) // 2
    return np.concatenate([np.full(pad_l, m[0]), m, np.full(len(y) - len(m) - pad_l, m[-1])])


def _samples_per(t: np.ndarray, seconds: float) -> int:
    return max(1, int(round(seconds / (t[1] - t[0])))) if len(t) > 1 else 1


def _t_end(t: np.ndarray) -> float:
    """End of the run (last sample + one period), so an 800 s run ends at the 800 s tick."""
    return float(t[-1] + (t[1] - t[0])) if len(t) > 1 else float(t[-1])


def _event_title(t: np.ndarray, ref: np.ndarray, win: Tuple[float, float], scenario=None) -> str:
    """'+7 cm at 300 s' for a disturbance in the window, else '10 → 17 cm' for a reference step."""
    if scenario is not None:
        for t_s, _tank, delta in scenario.disturbances:
            if win[0] <= t_s <= win[1]:
                return f"+{delta:g} cm into tank 2 at {t_s:g} s"
    s = _window(t, *win)
    r = ref[s]
    if len(r) and r[0] != r[-1]:
        i = int(np.argmax(r != r[0]))
        return f"$y_d$ {r[0]:g} → {r[-1]:g} cm at {t[s][i]:g} s"
    return f"{win[0]:g}-{win[1]:g} s"


def _window(t: np.ndarray, lo: float, hi: float) -> slice:
    a, b = np.searchsorted(t, [lo, hi])
    return slice(int(a), int(min(b + 1, len(t))))


def _plot(ax, t, y, *, window: Optional[Tuple[float, float]] = None, max_points: int = 3000, **kw):
    if window is not None:
        s = _window(t, *window)
        t, y = t[s], y[s]
    tt, yy = _thin(t, y, max_points)
    return ax.plot(tt, yy, **kw)


def _new_figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height), layout="constrained")
    fig.set_layout_engine("constrained", h_pad=0.04, w_pad=0.04, hspace=0.03, wspace=0.03)
    return fig


def _style(ax, xlabel: Optional[str] = None, ylabel: Optional[str] = None, title: Optional[str] = None):
    if xlabel:
        ax.set_xlabel(xlabel)
    if ylabel:
        ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, loc="left")
    ax.grid(True, alpha=0.3, linewidth=0.5)
    ax.tick_params(labelsize=8)


def _mark_windows(ax, windows: Sequence[Tuple[float, float]], labels: Sequence[str]):
    """Shades the zoom windows on an overview axis and letters them like the zoom panels."""
    x0, x1 = ax.get_xlim()
    for (lo, hi), lab in zip(windows, labels):
        ax.axvspan(lo, hi, color="0.85", alpha=0.6, zorder=0, linewidth=0)
        narrow = (hi - lo) < 0.05 * (x1 - x0)
        ax.text(lo if narrow else (lo + hi) / 2, 0.98, lab + (" " if narrow else ""), transform=ax.get_xaxis_transform(),
                ha="right" if narrow else "center", va="top", fontsize=8, color="0.25")


def _mark_disturbances(ax, scenario: Optional[_core.Scenario]):
    if scenario is None:
        return
    for t_s, tank, delta in scenario.disturbances:
        ax.annotate(f"+{delta:g} cm\ninto tank {tank + 1}", xy=(t_s, 0.02), xycoords=ax.get_xaxis_transform(),
                    ha="center", va="bottom", fontsize=7, color="0.3")
        ax.axvline(t_s, color="0.4", linestyle=":", linewidth=0.9, zorder=1)


def _controller_handles(names: Iterable[str], with_reference: bool = True) -> List[Line2D]:
    h = []
    if with_reference:
        h.append(Line2D([], [], color=COLORS["reference"], linestyle="--", linewidth=1.0, label="reference $y_d$"))
    for n in names:
        h.append(Line2D([], [], color=COLORS.get(n, "0.3"), linewidth=1.5, label=n))
    return h


def _legend_top(fig: Figure, handles, ncol: Optional[int] = None):
    fig.legend(handles=handles, loc="outside upper center", ncol=ncol or len(handles), frameon=False)


def _letters(n: int) -> List[str]:
    return [f"({chr(ord('a') + i)})" for i in range(n)]


def _ordered(traces: Mapping[str, TraceLike]) -> List[Tuple[str, TraceLike]]:
    known = [(n, traces[n]) for n in ORDER if n in traces]
    other = [(n, t) for n, t in traces.items() if n not in ORDER]
    return other + known


# ---- Fig. 10 ---------------------------------------------------------------------------------------

@_styled
def fig10_pid_cases(
    traces: Sequence[TraceLike],
    *,
    signal: str = "true",
    cases: Optional[Sequence[int]] = None,
    zooms: Sequence[Tuple[float, float]] = ((195.0, 330.0), (395.0, 530.0), (595.0, 730.0)),
) -> Figure:
    """Fig. 10: output responses of the PID cases of Table II on benchmark 1 (one trace per case),
    overview and zooms on the three reference steps."""
    if len(traces) == 0:
        raise ValueError("fig10_pid_cases(): argument 'traces' must hold at least one trace")
    cases = list(cases) if cases is not None else list(range(1, len(traces) + 1))
    if len(cases) != len(traces):
        raise ValueError("fig10_pid_cases(): 'cases' must have one entry per trace")
    fig = _new_figure(7.2, 5.6)
    gs = fig.add_gridspec(2, len(zooms), height_ratios=[1.25, 1.0])
    ax = fig.add_subplot(gs[0, :])
    zax = [fig.add_subplot(gs[1, i]) for i in range(len(zooms))]
    palette = ["black", "#E69F00", "#56B4E9", "#009E73", "#CC79A7", "#0072B2", "#D55E00", "#F0E442"]
    colors = [palette[(c - 1) % len(palette)] for c in cases]
    t0 = _col(traces[0], "t_s")
    ax.set_xlim(t0[0], _t_end(t0))
    for a in [ax] + zax:
        w = None if a is ax else zooms[zax.index(a)]
        _plot(a, t0, _col(traces[0], "reference"), window=w, color="black", linestyle="--", linewidth=1.0, zorder=5)
    for i in reversed(range(len(traces))):  # case 1 (the chosen one) on top
        tr = traces[i]
        t, y = _col(tr, "t_s"), _level(tr, signal)
        lw = 1.7 if cases[i] == 1 else 0.9
        _plot(ax, t, y, color=colors[i], linewidth=lw, zorder=3 + (cases[i] == 1))
        for a, w in zip(zax, zooms):
            _plot(a, t, y, window=w, color=colors[i], linewidth=lw, zorder=3 + (cases[i] == 1))
    _mark_windows(ax, zooms, _letters(len(zooms)))
    _style(ax, "time $t$ [s]", _level_label(traces[0], signal), "Fig. 10 - PID cases of Table II, benchmark 1")
    ref0 = _col(traces[0], "reference")
    for a, w, lab in zip(zax, zooms, _letters(len(zooms))):
        a.set_xlim(*w)
        _style(a, "time $t$ [s]", None, f"{lab} {_event_title(t0, ref0, w)}")
    zax[0].set_ylabel(_level_label(traces[0], signal))
    handles = [Line2D([], [], color="black", linestyle="--", label="reference $y_d$")]
    for i, c in enumerate(cases):
        g = _core.paper.PID_CASES[c - 1] if 1 <= c <= 7 else None
        lab = f"case {c}" + (f": $k_p$={g['kp']:g}, $k_i$={g['ki']:g}, $k_d$={g['kd']:g}" if g else "")
        handles.append(Line2D([], [], color=colors[i], linewidth=1.7 if c == 1 else 1.0, label=lab))
    _legend_top(fig, handles, ncol=3)
    return fig


# ---- Figs. 11-12 -----------------------------------------------------------------------------------

@_styled
def responses(
    traces: Mapping[str, TraceLike],
    *,
    title: str,
    zooms: Sequence[Tuple[float, float]],
    signal: str = "true",
    scenario: Optional[_core.Scenario] = None,
) -> Figure:
    """Responses of several controllers ({'NANFSMC': trace, ...}) with the reference: an overview
    and one zoom panel per window (t0, t1) [s]."""
    if not traces:
        raise ValueError("responses(): argument 'traces' must hold at least one trace")
    items = _ordered(traces)
    ncols = len(zooms)
    fig = _new_figure(7.2, 5.6)
    gs = fig.add_gridspec(2, max(1, ncols), height_ratios=[1.25, 1.0])
    ax = fig.add_subplot(gs[0, :])
    zax = [fig.add_subplot(gs[1, i]) for i in range(ncols)]
    t_ref = _col(items[0][1], "t_s")
    ref = _col(items[0][1], "reference")
    ax.set_xlim(t_ref[0], _t_end(t_ref))
    for name, tr in items:
        t, y = _col(tr, "t_s"), _level(tr, signal)
        _plot(ax, t, y, color=COLORS.get(name, "0.3"), zorder=3)
        for a, w in zip(zax, zooms):
            _plot(a, t, y, window=w, color=COLORS.get(name, "0.3"), zorder=3)
    for a, w in [(ax, None)] + list(zip(zax, zooms)):
        _plot(a, t_ref, ref, window=w, color="black", linestyle="--", linewidth=1.0, zorder=5)
    _mark_windows(ax, zooms, _letters(ncols))
    _mark_disturbances(ax, scenario)
    _style(ax, "time $t$ [s]", _level_label(items[0][1], signal), title)
    for a, w, lab in zip(zax, zooms, _letters(ncols)):
        a.set_xlim(*w)
        ev = _event_title(t_ref, ref, w, scenario)
        if ncols > 3:  # narrow panels: shorter titles
            ev = ev.replace(" into tank 2", "").replace("$y_d$ ", "")
            ev = ev.split(" at ")[0] if "→" in ev else ev
        _style(a, "time $t$ [s]", None, f"{lab} {ev}")
    if zax:
        zax[0].set_ylabel(_level_label(items[0][1], signal))
    _legend_top(fig, _controller_handles([n for n, _ in reversed(items)]))
    return fig


@_styled
def fig11_responses_benchmark1(traces: Mapping[str, TraceLike], *, signal: str = "true") -> Figure:
    """Fig. 11: NANFSMC, ANSMC and PID with the reference on benchmark 1 (10 -> 17 -> 22 -> 13 cm)."""
    return responses(traces, title="Fig. 11 - benchmark 1: varying reference", signal=signal,
                     zooms=((195.0, 320.0), (395.0, 520.0), (595.0, 720.0)), scenario=_core.benchmark(1))


@_styled
def fig12_responses_benchmark2(traces: Mapping[str, TraceLike], *, signal: str = "true") -> Figure:
    """Fig. 12: the three controllers on benchmark 2 (10 -> 17 -> 20 -> 13 cm, +7 cm of water into tank 2
    at 300 s and 500 s, sensor noise)."""
    return responses(traces, title="Fig. 12 - benchmark 2: varying reference, disturbances, sensor noise",
                     signal=signal, zooms=((195.0, 290.0), (295.0, 390.0), (495.0, 590.0), (595.0, 690.0)),
                     scenario=_core.benchmark(2))


# ---- Fig. 13 ---------------------------------------------------------------------------------------

@_styled
def fig13_delta_bar(
    nanfsmc: TraceLike,
    ansmc: Optional[TraceLike] = None,
    *,
    signal: str = "true",
    zooms: Sequence[Tuple[float, float]] = ((620.0, 660.0), (780.0, 800.0)),
) -> Figure:
    """Fig. 13: output response and the fuzzy-tuned gain delta_bar(t) of NANFSMC (benchmark 2), with
    zooms (Sec. IV.B: 620-660 s, a step down; 780-800 s, the steady state, where the tracking error
    of NANFSMC is compared with ANSMC's)."""
    fig = _new_figure(7.2, 6.4)
    nz = len(zooms)
    gs = fig.add_gridspec(4, max(1, nz), height_ratios=[1.0, 0.75, 0.9, 0.75])
    ax_y = fig.add_subplot(gs[0, :])
    ax_d = fig.add_subplot(gs[1, :], sharex=ax_y)
    zy = [fig.add_subplot(gs[2, i]) for i in range(nz)]
    zd = [fig.add_subplot(gs[3, i], sharex=zy[i]) for i in range(nz)]
    t, y, ref, db = _col(nanfsmc, "t_s"), _level(nanfsmc, signal), _col(nanfsmc, "reference"), _col(nanfsmc, "delta_bar")
    c_n, c_a = COLORS["NANFSMC"], COLORS["ANSMC"]
    _plot(ax_y, t, y, color=c_n, zorder=3)
    _plot(ax_y, t, ref, color="black", linestyle="--", linewidth=1.0, zorder=4)
    db_mean = _moving_mean(db, _samples_per(t, 1.0))
    ax_y.set_xlim(t[0], _t_end(t))
    _plot(ax_d, t, db, color=c_n, linewidth=0.5, alpha=0.35)
    _plot(ax_d, t, db_mean, color="#7a2e00", linewidth=1.0)
    if ansmc is not None:
        _plot(ax_d, _col(ansmc, "t_s"), _col(ansmc, "delta_bar"), color=c_a, linewidth=1.2)
    _mark_windows(ax_y, zooms, _letters(nz))
    _mark_windows(ax_d, zooms, [""] * nz)
    _style(ax_y, None, _level_label(nanfsmc, signal), "Fig. 13 - NANFSMC on benchmark 2: response and fuzzy-tuned gain")
    _style(ax_d, "time $t$ [s]", rf"$\bar\delta$ [{_iu(nanfsmc)}]")
    ax_y.tick_params(labelbottom=False)
    for i, (w, lab) in enumerate(zip(zooms, _letters(nz))):
        steady = i == nz - 1 and ansmc is not None
        if steady:  # the steady state: tracking errors of both adaptive controllers
            e_n = _col(nanfsmc, "reference") - y
            ta = _col(ansmc, "t_s")
            e_a = _col(ansmc, "reference") - _level(ansmc, signal)
            _plot(zy[i], ta, e_a, window=w, color=c_a, linewidth=0.9)
            _plot(zy[i], t, e_n, window=w, color=c_n, linewidth=0.9)
            zy[i].axhline(0, color="black", linestyle="--", linewidth=0.8)
            _style(zy[i], None, rf"error $e_2 = y_d - y$ [{_ou(nanfsmc)}]", f"{lab} {w[0]:g}-{w[1]:g} s: steady state")
        else:
            _plot(zy[i], t, y, window=w, color=c_n)
            _plot(zy[i], t, ref, window=w, color="black", linestyle="--", linewidth=1.0)
            _style(zy[i], None, _level_label(nanfsmc, signal) if i == 0 else None, f"{lab} {w[0]:g}-{w[1]:g} s, after the step at 600 s")
        _plot(zd[i], t, db, window=w, color=c_n, linewidth=0.5, alpha=0.35)
        _plot(zd[i], t, db_mean, window=w, color="#7a2e00", linewidth=1.1)
        if ansmc is not None:
            _plot(zd[i], _col(ansmc, "t_s"), _col(ansmc, "delta_bar"), window=w, color=c_a, linewidth=1.2)
        zy[i].set_xlim(*w)
        zy[i].xaxis.set_major_locator(MaxNLocator(5, integer=True))
        zy[i].tick_params(labelbottom=False)
        _style(zd[i], "time $t$ [s]", rf"$\bar\delta$ [{_iu(nanfsmc)}]" if i == 0 else None)
    handles = [Line2D([], [], color="black", linestyle="--", label="reference $y_d$"),
               Line2D([], [], color=c_n, label=r"NANFSMC: $\bar\delta$ per sample (Eq. (30))"),
               Line2D([], [], color="#7a2e00", label="NANFSMC: 1 s moving mean")]
    if ansmc is not None:
        handles.append(Line2D([], [], color=c_a, label=r"ANSMC (fixed $\bar\delta$)"))
    _legend_top(fig, handles)
    return fig


# ---- Figs. 14-15 -----------------------------------------------------------------------------------

def _weights_colors(n: int):
    cmap = matplotlib.colormaps["viridis"]
    return [cmap(i / max(1, n - 1)) for i in range(n)], cmap


def _weights_colorbar(fig: Figure, axes, n: int, cmap):
    norm = mcolors.BoundaryNorm(np.arange(0.5, n + 1.5), cmap.N)
    sm = cm.ScalarMappable(norm=norm, cmap=cmap)
    cb = fig.colorbar(sm, ax=axes, ticks=[1, (n + 1) // 2, n], aspect=30, pad=0.01)
    cb.set_label("neuron $i$ of $w_i$", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    return cb


def _plot_weights(ax, t, w, colors, window=None):
    for i in range(w.shape[1]):
        _plot(ax, t, w[:, i], window=window, color=colors[i], linewidth=0.8, max_points=2000)


@_styled
def fig14_control_and_weights(trace: TraceLike, *, title: str = "Fig. 14 - NANFSMC on benchmark 2") -> Figure:
    """Fig. 14: control input u(t) and the RBF output weights w(t) of NANFSMC (benchmark 2)."""
    t, u, w = _col(trace, "t_s"), _col(trace, "command"), _col(trace, "w")
    if w.ndim != 2 or w.shape[1] == 0:
        raise ValueError("fig14_control_and_weights(): the trace has no RBF weights (a PID trace?)")
    fig = _new_figure(7.2, 4.8)
    ax_u, ax_w = fig.subplots(2, 1, sharex=True)
    _plot(ax_u, t, u, color=COLORS["NANFSMC"], linewidth=0.6)
    colors, cmap = _weights_colors(w.shape[1])
    _plot_weights(ax_w, t, w, colors)
    _style(ax_u, None, f"control input $u$ [{_iu(trace)}]", title + ": control input and RBF weights")
    _style(ax_w, "time $t$ [s]", f"weights $w_i$ [{_iu(trace)}]")
    ax_u.tick_params(labelbottom=False)
    ax_u.set_xlim(t[0], _t_end(t))
    _weights_colorbar(fig, [ax_u, ax_w], w.shape[1], cmap)
    return fig


@_styled
def fig15_control_zoom(
    trace: TraceLike,
    *,
    zooms: Sequence[Tuple[float, float]] = ((190.0, 260.0), (590.0, 660.0), (290.0, 360.0), (490.0, 560.0)),
    scenario: Optional[_core.Scenario] = None,
) -> Figure:
    """Fig. 15: zooms of Fig. 14, (a) u rises at a step up, (b) u drops at the step down at 600 s,
    (c), (d) u drops after the disturbances at 300 s and 500 s."""
    t, u, w, ref = _col(trace, "t_s"), _col(trace, "command"), _col(trace, "w"), _col(trace, "reference")
    if w.ndim != 2 or w.shape[1] == 0:
        raise ValueError("fig15_control_zoom(): the trace has no RBF weights (a PID trace?)")
    if scenario is None:
        scenario = _core.benchmark(2)
    n = len(zooms)
    ncol = 2
    nrow_blocks = math.ceil(n / ncol)
    fig = _new_figure(7.2, 2.7 * nrow_blocks + 0.4)
    gs = fig.add_gridspec(2 * nrow_blocks, ncol, height_ratios=[1.0, 1.0] * nrow_blocks)
    colors, cmap = _weights_colors(w.shape[1])
    all_axes = []
    for k, (win, lab) in enumerate(zip(zooms, _letters(n))):
        r, c = divmod(k, ncol)
        au = fig.add_subplot(gs[2 * r, c])
        aw = fig.add_subplot(gs[2 * r + 1, c], sharex=au)
        _plot(au, t, u, window=win, color=COLORS["NANFSMC"], linewidth=0.8)
        _plot_weights(aw, t, w, colors, window=win)
        event = _event_title(t, ref, win, scenario).replace(" into tank 2", "")
        for t_s, _tank, _delta in scenario.disturbances:
            if win[0] <= t_s <= win[1]:
                event += f", $y_d$ = {scenario.reference_at(t_s):g} {_ou(trace)}"
        _style(au, None, f"$u$ [{_iu(trace)}]" if c == 0 else None, f"{lab} {event}")
        _style(aw, "time $t$ [s]", f"$w_i$ [{_iu(trace)}]" if c == 0 else None)
        au.tick_params(labelbottom=False)
        au.set_xlim(*win)
        all_axes += [au, aw]
    fig.suptitle("Fig. 15 - NANFSMC on benchmark 2: zooms of the control input $u$ and the weights $w$",
                 fontsize=9, x=0.01, ha="left")
    _weights_colorbar(fig, all_axes, w.shape[1], cmap)
    return fig


# ---- Fig. 16 ---------------------------------------------------------------------------------------

@_styled
def fig16_delta_bar_vs_surface(trace: TraceLike, *, title: str = "Fig. 16 - NANFSMC on benchmark 2") -> Figure:
    """Fig. 16: the fuzzy-tuned gain delta_bar against the sliding surface S: S(t) and delta_bar(t) on
    one time axis, and delta_bar over S (colour: time)."""
    t, S, db = _col(trace, "t_s"), _col(trace, "S"), _col(trace, "delta_bar")
    fig = _new_figure(7.2, 4.4)
    gs = fig.add_gridspec(2, 2, width_ratios=[1.7, 1.0])
    ax_s = fig.add_subplot(gs[0, 0])
    ax_d = fig.add_subplot(gs[1, 0], sharex=ax_s)
    ax_x = fig.add_subplot(gs[:, 1])
    _plot(ax_s, t, S, color="0.2", linewidth=0.6)
    ax_s.axhline(0, color="black", linestyle="--", linewidth=0.8)
    _plot(ax_d, t, db, color=COLORS["NANFSMC"], linewidth=0.5, alpha=0.35)
    _plot(ax_d, t, _moving_mean(db, _samples_per(t, 1.0)), color="#7a2e00", linewidth=1.0)
    ax_d.legend(handles=[Line2D([], [], color=COLORS["NANFSMC"], alpha=0.5, label="per sample"),
                         Line2D([], [], color="#7a2e00", label="1 s moving mean")],
                loc="upper right", ncol=2, fontsize=7, framealpha=0.9)
    ax_d.set_ylim(0, 0.8)
    _style(ax_s, None, "sliding surface $S$ [-]", title + r": $\bar\delta$ and the sliding surface $S$")
    _style(ax_d, "time $t$ [s]", rf"$\bar\delta$ [{_iu(trace)}]")
    ax_s.tick_params(labelbottom=False)
    ax_s.set_xlim(t[0], _t_end(t))
    step = max(1, len(t) // 20000)
    sc = ax_x.scatter(S[::step], db[::step], c=t[::step], s=2, cmap="viridis", rasterized=True, linewidths=0)
    _style(ax_x, "sliding surface $S$ [-]", rf"$\bar\delta$ [{_iu(trace)}]", r"$\bar\delta$ against $S$")
    q = np.quantile(np.abs(S), 0.995) if len(S) else 1.0
    ax_x.set_xlim(-1.1 * q, 1.1 * q)
    cb = fig.colorbar(sc, ax=ax_x, location="bottom", aspect=25, pad=0.02)
    cb.set_label("time $t$ [s]", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    return fig


# ---- metrics chart ---------------------------------------------------------------------------------

@_styled
def metrics_vs_paper(rep) -> Figure:
    """Our indices next to the paper's: (a) Table III MAE of the PID cases (the calibration target),
    (b), (c) MAE of Tables IV and V (ours: mean, whiskers min..max over seeds), (d) IAE of the PID
    cases relative to case 1, (e), (f) IAE, MAE, ITAE of NANFSMC and ANSMC relative to PID (ratios do
    not depend on the paper's time scale of IAE and ITAE, see the docs' reproduction guide)."""
    fig = _new_figure(7.2, 6.0)
    axes = fig.subplots(2, 3)
    t3 = _core.paper.TABLE3
    best = rep.best
    x = np.arange(1, 8)
    wdt = 0.38
    gray = "0.45"
    hatch = dict(hatch="////", alpha=0.55)
    edge = dict(edgecolor="black", linewidth=0.5)

    # (a) Table III MAE
    ax = axes[0, 0]
    ax.bar(x - wdt / 2, best.mae, wdt, color=gray, **edge)
    ax.bar(x + wdt / 2, [r["MAE"] for r in t3], wdt, color=gray, **edge, **hatch)
    ax.set_xticks(x)
    _style(ax, "PID case (Table II)", "MAE [cm]", "(a) Table III, benchmark 1")
    # (b), (c) Tables IV / V MAE
    names = ["NANFSMC", "ANSMC", "PID"]
    for bench, ax, lab in ((1, axes[0, 1], "(b) Table IV, benchmark 1"), (2, axes[0, 2], "(c) Table V, benchmark 2")):
        runs = rep.benchmark_runs(bench)
        pub = _core.paper.TABLE4 if bench == 1 else _core.paper.TABLE5
        xs = np.arange(3)
        m = np.array([r.MAE.mean for r in runs])
        err = np.array([[r.MAE.mean - r.MAE.min for r in runs], [r.MAE.max - r.MAE.mean for r in runs]])
        cols = [COLORS[n] for n in names]
        ax.bar(xs - wdt / 2, m, wdt, color=cols, **edge, yerr=err if len(rep.seeds) > 1 else None,
               error_kw={"elinewidth": 0.8, "capsize": 2})
        ax.bar(xs + wdt / 2, [p["MAE"] for p in pub], wdt, color=cols, **edge, **hatch)
        ax.set_xticks(xs, names)
        _style(ax, None, "MAE [cm]", lab)
    # (d) Table III IAE ratio to case 1: points, the differences are a few per cent
    ax = axes[1, 0]
    ax.axhline(1.0, color="black", linewidth=0.8)
    ax.plot(x, np.asarray(best.iae) / best.iae[0], "o-", color="0.2", markersize=4, linewidth=1.0, label="ours")
    ax.plot(x, [r["IAE"] / t3[0]["IAE"] for r in t3], "s--", color="0.55", markersize=4, linewidth=1.0,
            markerfacecolor="white", label="paper")
    ax.set_xticks(x)
    ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    _style(ax, "PID case (Table II)", "IAE / IAE of case 1", "(d) Table III, relative to case 1")
    # (e), (f) ratios to PID, bars from 1 (PID)
    idx = ["IAE", "MAE", "ITAE"]
    for bench, ax, lab in ((1, axes[1, 1], "(e) benchmark 1, ratio to PID"), (2, axes[1, 2], "(f) benchmark 2, ratio to PID")):
        runs = rep.benchmark_runs(bench)
        pub = _core.paper.TABLE4 if bench == 1 else _core.paper.TABLE5
        pid = runs[2]
        xs = np.arange(3)
        width = 0.2
        for j, (c, name) in enumerate(((0, "NANFSMC"), (1, "ANSMC"))):
            ours = np.array([getattr(runs[c], k).mean / getattr(pid, k).mean for k in idx])
            theirs = np.array([pub[c][k] / pub[2][k] for k in idx])
            off = (j - 0.5) * 2 * width
            ax.bar(xs + off - width / 2, ours - 1, width, bottom=1, color=COLORS[name], **edge)
            ax.bar(xs + off + width / 2, theirs - 1, width, bottom=1, color=COLORS[name], **edge, **hatch)
        ax.axhline(1.0, color=COLORS["PID"], linewidth=1.5)
        ax.set_xticks(xs, ["IAE", "MAE", "ITAE"])
        _style(ax, None, "index / PID's index", lab)
    handles = [Patch(facecolor=COLORS[n], **edge, label=n) for n in names]
    handles += [Patch(facecolor="0.6", **edge, label="ours (whiskers: min..max over seeds)"),
                Patch(facecolor="0.6", **edge, **hatch, label="paper"),
                Line2D([], [], color=COLORS["PID"], linewidth=1.5, label="PID = 1")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, frameon=False)
    fig.suptitle(f"Our indices next to the paper's - rig calibrated on Table III: delay {best.delay_s:g} s, "
                 f"noise σ = {best.noise_std:g} cm; {len(rep.seeds)} seed(s)", fontsize=9)
    return fig


# ---- QTS: the quadruple-tank benchmark ----------------------------------------------------------------

#: Draw order of the QTS controllers (NANFSMC last, on top); keys are the display names of
#: ``_core.QTS_CONTROLLERS``.
QTS_ORDER: Tuple[str, ...] = ("PID", "ANSMC", "NANFSMC+x", "NANFSMC")
_SETTING_TITLE = {"P-": "P− (minimum phase)", "P+": "P+ (non-minimum phase)"}
_QTS_DB_MEAN = {"NANFSMC": "#7a2e00", "NANFSMC+x": "#9c4a82"}  # darker shade of the controller's colour


def _is_trace(x) -> bool:
    try:
        return "t_s" in x
    except TypeError:
        return False


def _qts_settings(traces, setting: Optional[str], where: str) -> List[Tuple[str, List[Tuple[str, TraceLike]]]]:
    """{'P-': {'NANFSMC': tr, ...}, 'P+': {...}} or, for one setting, {'NANFSMC': tr, ...} with setting='P-'
    -> [(setting, [(controller, trace), ...] in QTS_ORDER)]."""
    if not traces:
        raise ValueError(f"{where}: argument 'traces' must hold at least one trace")
    if all(_is_trace(v) for v in traces.values()):
        groups = [(setting or "", traces)]
    elif setting is not None:
        if setting not in traces:
            raise ValueError(f"{where}: argument 'setting' {setting!r} is not a key of 'traces' ({', '.join(traces)})")
        groups = [(setting, traces[setting])]
    else:
        groups = list(traces.items())
    out = []
    for s, by_ctrl in groups:
        if not by_ctrl or not all(_is_trace(v) for v in by_ctrl.values()):
            raise ValueError(f"{where}: argument 'traces' must map controller names to traces, or settings to such maps")
        known = [(n, by_ctrl[n]) for n in QTS_ORDER if n in by_ctrl]
        other = [(n, t) for n, t in by_ctrl.items() if n not in QTS_ORDER]
        for _n, tr in known + other:
            if _col(tr, "reference").ndim != 2:
                raise ValueError(f"{where}: the traces must have 2 channels (from qts_run)")
        out.append((s, other + known))
    return out


def _qts_title(setting: str, pairing: str) -> str:
    if setting not in _SETTING_TITLE:
        return setting
    p = _core.qts_pairing(setting, pairing)
    return f"{_SETTING_TITLE[setting]}, pairing y1–v{p[0] + 1}, y2–v{p[1] + 1}"


def _qts_disturbances(ax, t: np.ndarray, scenario) -> bool:
    """Dotted line at each disturbance inside the run (named in the legend: _qts_disturbance_handle)."""
    drawn = False
    for t_s, _tank, _delta in (scenario.disturbances if scenario is not None else []):
        if t[0] <= t_s <= _t_end(t):
            ax.axvline(t_s, color="0.4", linestyle=":", linewidth=0.9, zorder=1)
            drawn = True
    return drawn


def _qts_disturbance_handles(scenario) -> List[Line2D]:
    if scenario is None or not scenario.disturbances:
        return []
    lab = "; ".join(f"+{d:g} cm into tank {k + 1} at {t:g} s" for t, k, d in scenario.disturbances)
    return [Line2D([], [], color="0.4", linestyle=":", linewidth=0.9, label=lab)]


def _qts_grid(n_rows: int, n_cols: int, height: float):
    fig = _new_figure(7.2 if n_cols > 1 else 4.6, height)
    axes = np.asarray(fig.subplots(n_rows, n_cols, sharex="col", squeeze=False))
    return fig, axes


@_styled
def qts_responses(
    traces,
    *,
    setting: Optional[str] = None,
    pairing: str = "rga",
    signal: str = "true",
    scenario: Optional[_core.Scenario] = None,
) -> Figure:
    """QTS benchmark: the lower-tank levels h1 (channel y1) and h2 (y2) of each controller with their
    references, one column per setting. *traces*: ``{'P-': {'NANFSMC': trace, ...}, 'P+': {...}}`` (one
    or both settings) or ``{'NANFSMC': trace, ...}`` for one setting named by *setting*; traces from
    ``qts_run`` with the given *pairing* (it only labels the columns). *scenario* (default
    ``_core.qts_benchmark()``) marks the disturbance."""
    groups = _qts_settings(traces, setting, "qts_responses()")
    if signal not in ("true", "measured"):
        _level({}, signal)  # raises the ValueError naming 'signal'
    if scenario is None:
        scenario = _core.qts_benchmark()
    fig, axes = _qts_grid(2, len(groups), 4.8)
    names: List[str] = []
    drawn = False
    for j, (s, items) in enumerate(groups):
        t_ref = _col(items[0][1], "t_s")
        ref = _col(items[0][1], "reference")
        for c in range(2):
            ax = axes[c, j]
            for name, tr in items:
                t = _col(tr, "t_s")
                y = _col(tr, "output_true" if signal == "true" else "output_measured")
                _plot(ax, t, y[:, c], color=COLORS.get(name, "0.3"), zorder=3)
            _plot(ax, t_ref, ref[:, c], color="black", linestyle="--", linewidth=1.0, zorder=5)
            drawn |= _qts_disturbances(ax, t_ref, scenario)
            ax.set_xlim(t_ref[0], _t_end(t_ref))
            what = "measured level" if signal == "measured" else "level"
            _style(ax, "time $t$ [s]" if c == 1 else None,
                   f"{what} $h_{c + 1}$ (channel $y_{c + 1}$) [{_ou(items[0][1])}]" if j == 0 else None,
                   _qts_title(s, pairing) if c == 0 else None)
            if c == 0:
                ax.tick_params(labelbottom=False)
        names += [n for n, _ in items if n not in names]
    for row in axes:  # same level scale across settings
        lo = min(a.get_ylim()[0] for a in row)
        hi = max(a.get_ylim()[1] for a in row)
        for a in row:
            a.set_ylim(lo, hi)
    handles = _controller_handles([n for n in reversed(QTS_ORDER) if n in names] + [n for n in names if n not in QTS_ORDER])
    _legend_top(fig, handles + (_qts_disturbance_handles(scenario) if drawn else []), ncol=3)
    return fig


@_styled
def qts_commands(
    traces,
    *,
    setting: Optional[str] = None,
    pairing: str = "rga",
    mean_s: float = 10.0,
    scenario: Optional[_core.Scenario] = None,
) -> Figure:
    """QTS benchmark: the pump voltages v1, v2 [V] applied by each controller, one row per controller
    and one column per setting (the commands are noisy and would hide each other in one panel). Each
    panel shows both pumps per sample (faint) and as a *mean_s* moving mean (a display aid). Same
    *traces* as :func:`qts_responses`."""
    groups = _qts_settings(traces, setting, "qts_commands()")
    if scenario is None:
        scenario = _core.qts_benchmark()
    ctrls: List[str] = []
    for _s, items in groups:
        ctrls += [n for n, _ in items if n not in ctrls]
    ctrls = [n for n in reversed(QTS_ORDER) if n in ctrls] + [n for n in ctrls if n not in QTS_ORDER]
    fig, axes = _qts_grid(len(ctrls), len(groups), 1.35 * len(ctrls) + 1.2)
    drawn = False
    pump_colors = ("0.15", "#E69F00")  # v1 near-black, v2 orange; the controller is named in the panel
    for j, (s, items) in enumerate(groups):
        by = dict(items)
        for i, name in enumerate(ctrls):
            ax = axes[i, j]
            if name not in by:
                ax.set_axis_off()
                continue
            tr = by[name]
            t, u = _col(tr, "t_s"), _col(tr, "command")
            for p in range(u.shape[1]):
                _plot(ax, t, u[:, p], color=pump_colors[p], linewidth=0.4, alpha=0.3)
                _plot(ax, t, _moving_mean(u[:, p], _samples_per(t, mean_s)), color=pump_colors[p], linewidth=1.2)
            drawn |= _qts_disturbances(ax, t, scenario)
            ax.set_xlim(t[0], _t_end(t))
            ax.set_ylim(-0.3, _core.qts_rig().u_max + 0.3)
            ax.text(0.99, 0.95, name, transform=ax.transAxes, ha="right", va="top", fontsize=8, fontweight="bold",
                    bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
            _style(ax, "time $t$ [s]" if i == len(ctrls) - 1 else None, f"pump voltage [{_iu(tr)}]" if j == 0 else None,
                   _qts_title(s, pairing) if i == 0 else None)
            if i < len(ctrls) - 1:
                ax.tick_params(labelbottom=False)
    handles = [Line2D([], [], color=pump_colors[0], linewidth=1.2, label="pump 1: $v_1$"),
               Line2D([], [], color=pump_colors[1], linewidth=1.2, label="pump 2: $v_2$"),
               Line2D([], [], color="0.5", linewidth=0.6, alpha=0.5, label="per sample"),
               Line2D([], [], color="0.3", linewidth=1.2, label=f"{mean_s:g} s moving mean")]
    _legend_top(fig, handles + (_qts_disturbance_handles(scenario) if drawn else []), ncol=3)
    return fig


@_styled
def qts_delta_bar(
    traces,
    *,
    setting: Optional[str] = None,
    pairing: str = "rga",
    controllers: Sequence[str] = ("NANFSMC", "ANSMC"),
    scenario: Optional[_core.Scenario] = None,
) -> Figure:
    """QTS benchmark: the fuzzy-tuned gain delta_bar(t) [V] of each channel of NANFSMC, per sample (faint)
    and as a 1 s moving mean as in Fig. 13, with ANSMC's fixed gain; one row per channel, one column per
    setting. Same *traces* as :func:`qts_responses`; of them, those named in *controllers* are drawn
    (add 'NANFSMC+x' to compare the cross-coupled variant, drawn dashed; PID has no delta_bar)."""
    groups = _qts_settings(traces, setting, "qts_delta_bar()")
    if scenario is None:
        scenario = _core.qts_benchmark()
    fuzzy = [n for n in ("NANFSMC", "NANFSMC+x") if n in controllers and any(n in dict(items) for _s, items in groups)]
    with_ansmc = "ANSMC" in controllers and any("ANSMC" in dict(items) for _s, items in groups)
    if not fuzzy:
        raise ValueError("qts_delta_bar(): argument 'traces' holds no NANFSMC or NANFSMC+x trace")
    fig, axes = _qts_grid(2, len(groups), 4.6)
    drawn = False
    for j, (s, items) in enumerate(groups):
        by = dict(items)
        for c in range(2):
            ax = axes[c, j]
            t = None
            for name in reversed(fuzzy):  # NANFSMC on top
                if name not in by:
                    continue
                t, db = _col(by[name], "t_s"), _col(by[name], "delta_bar")[:, c]
                _plot(ax, t, db, color=COLORS[name], linewidth=0.4, alpha=0.3)
                _plot(ax, t, _moving_mean(db, _samples_per(t, 1.0)), color=_QTS_DB_MEAN[name], linewidth=1.0,
                      linestyle="--" if name == "NANFSMC+x" else "-")
            if with_ansmc and "ANSMC" in by:
                ta = _col(by["ANSMC"], "t_s")
                _plot(ax, ta, _col(by["ANSMC"], "delta_bar")[:, c], color=COLORS["ANSMC"], linewidth=1.2)
                t = ta if t is None else t
            if t is None:
                ax.set_axis_off()
                continue
            drawn |= _qts_disturbances(ax, t, scenario)
            ax.set_xlim(t[0], _t_end(t))
            _style(ax, "time $t$ [s]" if c == 1 else None,
                   rf"$\bar\delta$ of channel $y_{c + 1}$ [{_iu(next(iter(by.values())))}]" if j == 0 else None,
                   _qts_title(s, pairing) if c == 0 else None)
            if c == 0:
                ax.tick_params(labelbottom=False)
    for row in axes:
        lo = min(a.get_ylim()[0] for a in row if a.axison)
        hi = max(a.get_ylim()[1] for a in row if a.axison)
        for a in row:
            a.set_ylim(min(lo, 0.0), hi)
    handles = []
    for name in fuzzy:
        handles += [Line2D([], [], color=COLORS[name], alpha=0.5, label=rf"{name}: $\bar\delta$ per sample"),
                    Line2D([], [], color=_QTS_DB_MEAN[name], linestyle="--" if name == "NANFSMC+x" else "-",
                           label=f"{name}: 1 s moving mean")]
    if with_ansmc:
        handles.append(Line2D([], [], color=COLORS["ANSMC"], linewidth=1.2, label=r"ANSMC (fixed $\bar\delta$)"))
    handles += _qts_disturbance_handles(scenario) if drawn else []
    _legend_top(fig, handles, ncol=min(len(handles), 3))
    return fig


# ---- saving ----------------------------------------------------------------------------------------

def save_figure(fig: Figure, path_stem: str, formats: Sequence[str] = ("png", "pdf"), dpi: int = 150) -> List[str]:
    """Writes fig as path_stem.<format> for each format; returns the paths."""
    paths = []
    d = os.path.dirname(path_stem)
    if d:
        os.makedirs(d, exist_ok=True)
    for f in formats:
        if f not in ("png", "pdf", "svg"):
            raise ValueError(f"save_figure(): argument 'formats' may hold 'png', 'pdf', 'svg', got {f!r}")
    for f in formats:
        p = f"{path_stem}.{f}"
        tmp = f"{p}.tmp-{os.getpid()}"
        try:  # complete or not at all: written under a temporary name, then renamed
            fig.savefig(tmp, dpi=dpi, format=f)
            os.replace(tmp, p)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        paths.append(p)
    return paths


#: File stems of the figures paper_figures() writes, in order.
FIGURES: Tuple[str, ...] = (
    "fig10_pid_cases",
    "fig11_benchmark1",
    "fig12_benchmark2",
    "fig13_delta_bar",
    "fig14_control_weights",
    "fig15_control_zoom",
    "fig16_delta_bar_vs_surface",
    "metrics_vs_paper",
)


def paper_figures(rep, out_dir: str, formats: Sequence[str] = ("png", "pdf"), progress=None,
                  workers: Optional[int] = None) -> List[str]:
    """Draws every figure of a :class:`nanfsmc.PaperStudy` (``nanfsmc.paper_study()``) into out_dir; returns the paths.
    progress(name) is called after each figure is written. With ``workers`` > 1 (default: every core,
    where processes can be forked) the figures are drawn by that many forked processes, each
    figure whole in one of them: matplotlib's layout and rendering are single-threaded Python,
    and the figures are independent. The files are the same either way."""
    b1, b2 = rep.traces(1), rep.traces(2)
    makers = {
        "fig10_pid_cases": lambda: fig10_pid_cases(list(rep.pid_cases)),
        "fig11_benchmark1": lambda: fig11_responses_benchmark1(b1),
        "fig12_benchmark2": lambda: fig12_responses_benchmark2(b2),
        "fig13_delta_bar": lambda: fig13_delta_bar(b2["NANFSMC"], b2["ANSMC"]),
        "fig14_control_weights": lambda: fig14_control_and_weights(b2["NANFSMC"]),
        "fig15_control_zoom": lambda: fig15_control_zoom(b2["NANFSMC"]),
        "fig16_delta_bar_vs_surface": lambda: fig16_delta_bar_vs_surface(b2["NANFSMC"]),
        "metrics_vs_paper": lambda: metrics_vs_paper(rep),
    }

    def draw(name: str) -> List[str]:
        with matplotlib.rc_context(_RC):
            return save_figure(makers[name](), os.path.join(out_dir, name), formats)

    if workers is None:
        workers = os.cpu_count() or 1
    workers = min(workers, len(FIGURES))
    paths: List[str] = []
    if workers > 1 and hasattr(os, "fork"):
        import multiprocessing

        global _FORKED_DRAW
        _FORKED_DRAW = draw  # the forked workers inherit it (lambdas over rep do not pickle)
        try:
            with multiprocessing.get_context("fork").Pool(workers) as pool:
                by_name = {}
                for name, p in pool.imap_unordered(_draw_forked, FIGURES):
                    by_name[name] = p
                    if progress is not None:
                        progress(name)
        finally:
            _FORKED_DRAW = None
        for name in FIGURES:
            paths += by_name[name]
        return paths
    for name in FIGURES:
        paths += draw(name)
        if progress is not None:
            progress(name)
    return paths


_FORKED_DRAW = None


def _draw_forked(name: str) -> Tuple[str, List[str]]:
    assert _FORKED_DRAW is not None
    return name, _FORKED_DRAW(name)


#: File stems of the figures qts_figures() writes, in order.
QTS_FIGURES: Tuple[str, ...] = ("qts_responses", "qts_commands", "qts_delta_bar")


def qts_figures(traces, out_dir: str, formats: Sequence[str] = ("png", "pdf"), progress=None) -> List[str]:
    """Draws the QTS figures of *traces* (``{'P-': {'NANFSMC': trace, ...}, 'P+': {...}}``, as for
    :func:`qts_responses`) into out_dir; returns the paths. progress(name) is called after each figure."""
    makers = {"qts_responses": qts_responses, "qts_commands": qts_commands, "qts_delta_bar": qts_delta_bar}
    paths: List[str] = []
    for name in QTS_FIGURES:
        with matplotlib.rc_context(_RC):
            paths += save_figure(makers[name](traces), os.path.join(out_dir, name), formats)
        if progress is not None:
            progress(name)
    return paths


__all__ = [
    "COLORS",
    "FIGURES",
    "fig10_pid_cases",
    "fig11_responses_benchmark1",
    "fig12_responses_benchmark2",
    "fig13_delta_bar",
    "fig14_control_and_weights",
    "fig15_control_zoom",
    "fig16_delta_bar_vs_surface",
    "metrics_vs_paper",
    "paper_figures",
    "qts_commands",
    "qts_delta_bar",
    "qts_figures",
    "qts_responses",
    "QTS_FIGURES",
    "QTS_ORDER",
    "responses",
    "save_figure",
]
