# SPDX-License-Identifier: BSD-3-Clause
"""Each figure function renders headless (Agg) with the expected axes and lines."""
import matplotlib

matplotlib.use("Agg", force=True)

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from nanfsmc import plots  # noqa: E402


def _labels(ax):
    return ax.get_xlabel(), ax.get_ylabel()


def _render(fig, tmp_path, name):
    paths = plots.save_figure(fig, str(tmp_path / name), ("png", "pdf"))
    for p in paths:
        with open(p, "rb") as f:
            head = f.read(8)
        assert head.startswith(b"\x89PNG") or head.startswith(b"%PDF")
    return paths


def test_fig10(quick_reproduction, tmp_path):
    fig = plots.fig10_pid_cases(list(quick_reproduction.pid_cases))
    axes = fig.axes
    assert len(axes) == 4  # overview + 3 zooms
    assert _labels(axes[0]) == ("time $t$ [s]", "true level $y = x_2$ [cm]")
    assert len(axes[0].lines) == 8  # reference + 7 cases
    assert all(len(a.lines) == 8 for a in axes[1:])
    assert len(fig.legends[0].get_texts()) == 8
    _render(fig, tmp_path, "fig10")


@pytest.mark.parametrize("bench, fn, nzoom", [(1, plots.fig11_responses_benchmark1, 3), (2, plots.fig12_responses_benchmark2, 4)])
def test_fig11_fig12(quick_reproduction, tmp_path, bench, fn, nzoom):
    tr = quick_reproduction.traces(bench)
    fig = fn(tr)
    assert len(fig.axes) == 1 + nzoom
    ax = fig.axes[0]
    assert ax.get_ylabel().endswith("[cm]") and ax.get_xlabel() == "time $t$ [s]"
    assert len(ax.lines) >= 4  # 3 controllers + reference (+ disturbance markers)
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert texts == ["reference $y_d$", "NANFSMC", "ANSMC", "PID"]
    assert ax.get_xlim() == pytest.approx((0.0, 800.0))
    _render(fig, tmp_path, f"fig1{bench}")
    # measured level works too
    assert len(fn(tr, signal="measured").axes[0].lines) >= 4


def test_fig13(quick_reproduction, tmp_path):
    tr = quick_reproduction.traces(2)
    fig = plots.fig13_delta_bar(tr["NANFSMC"], tr["ANSMC"])
    assert len(fig.axes) == 6  # level, delta_bar, 2 zooms x (level or error, delta_bar)
    assert fig.axes[1].get_ylabel() == r"$\bar\delta$ [V]"
    assert len(fig.axes[1].lines) == 3  # per sample, moving mean, ANSMC
    assert fig.axes[4].get_xlim() == pytest.approx((620, 660))
    _render(fig, tmp_path, "fig13")
    assert len(plots.fig13_delta_bar(tr["NANFSMC"]).axes[1].lines) == 2


def test_fig14_fig15(quick_reproduction, tmp_path):
    tr = quick_reproduction.traces(2)["NANFSMC"]
    fig = plots.fig14_control_and_weights(tr)
    ax_u, ax_w = fig.axes[0], fig.axes[1]
    assert ax_u.get_ylabel() == "control input $u$ [V]" and ax_w.get_ylabel() == "weights $w_i$ [V]"
    assert len(ax_u.lines) == 1 and len(ax_w.lines) == 15
    _render(fig, tmp_path, "fig14")
    fig = plots.fig15_control_zoom(tr)
    main_axes = [a for a in fig.axes if a.get_label() != "<colorbar>"]
    assert len(main_axes) == 8
    assert sum(len(a.lines) == 15 for a in main_axes) == 4
    assert main_axes[0].get_xlim() == pytest.approx((190, 260))
    _render(fig, tmp_path, "fig15")
    with pytest.raises(ValueError, match="no RBF weights"):
        plots.fig14_control_and_weights(quick_reproduction.traces(2)["PID"])


def test_fig16(quick_reproduction, tmp_path):
    fig = plots.fig16_delta_bar_vs_surface(quick_reproduction.traces(2)["NANFSMC"])
    assert fig.axes[0].get_ylabel() == "sliding surface $S$ [-]"
    assert fig.axes[2].get_xlabel() == "sliding surface $S$ [-]" and fig.axes[2].get_ylabel() == r"$\bar\delta$ [V]"
    assert len(fig.axes[2].collections) == 1
    _render(fig, tmp_path, "fig16")


def test_metrics_chart(quick_reproduction, tmp_path):
    fig = plots.metrics_vs_paper(quick_reproduction)
    axes = fig.axes
    assert len(axes) == 6
    assert axes[0].get_ylabel() == "MAE [cm]" and len(axes[0].patches) == 14  # 7 ours + 7 paper
    assert len(axes[1].patches) == 6 and len(axes[4].patches) == 12
    _render(fig, tmp_path, "metrics")


def test_figures_accept_plain_dicts(quick_reproduction):
    tr = {k: np.asarray(v) for k, v in quick_reproduction.traces(1)["NANFSMC"].to_dict().items()}
    assert len(plots.responses({"NANFSMC": tr}, title="x", zooms=((0, 50),)).axes) == 2
    with pytest.raises(ValueError, match="trace has no column"):
        plots.responses({"NANFSMC": {"t_s": tr["t_s"]}}, title="x", zooms=())
    with pytest.raises(ValueError, match="'signal'"):
        plots.fig11_responses_benchmark1(quick_reproduction.traces(1), signal="noisy")
    with pytest.raises(ValueError, match="'formats'"):
        plots.save_figure(plots.fig14_control_and_weights(tr), "/tmp/x", ("gif",))
