"""slidebeam.plot: files are written, axes labelled, no display needed (Figure, no pyplot)."""
import os

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import slidebeam as sb
from slidebeam import plot


def _table(scale):
    t = np.linspace(0, 1, 50)
    return sb.Table(["t", "tip_deflection", "L"], np.column_stack([t, scale * np.sin(6 * t), 0.5 + 0.1 * t]))


def test_history_overlays_runs_and_saves(tmp_path):
    csv = tmp_path / "run2.csv"
    _table(2.0).to_csv(str(csv))
    out = tmp_path / "hist.png"
    fig = plot.plot_history([_table(1.0), str(csv)], column="tip_deflection", labels=["a", "b"], path=out)
    assert out.stat().st_size > 1000
    ax = fig.axes[0]
    assert ax.get_xlabel() == "time t [s]" and ax.get_ylabel() == "tip deflection [m]"
    assert len(ax.lines) == 2
    assert np.allclose(ax.lines[1].get_ydata(), 2.0 * np.sin(6 * np.linspace(0, 1, 50)))
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["a", "b"]


def test_phase_plot(tmp_path):
    out = tmp_path / "phase.svg"
    fig = plot.plot_phase(_table(1.0), "L", "tip_deflection", path=out)
    assert out.exists() and fig.axes[0].get_xlabel() == "free length L [m]"


def test_stability_chart_marks_the_three_points(tmp_path):
    chart = sb.stability_chart([0.6, 1.0, 1.4, 1.8], [0.0, 0.1, 0.2], rtol=1e-7, atol=1e-9)
    out = tmp_path / "chart.png"
    fig = plot.plot_stability_chart(chart, path=out)
    assert out.stat().st_size > 1000
    ax = fig.axes[0]
    assert "omega" in ax.get_xlabel() and ax.get_ylabel().startswith("a")
    markers = [(l.get_xdata()[0], l.get_ydata()[0]) for l in ax.lines]
    assert markers == [(0.67, 0.2), (1.0, 0.2), (1.7, 0.2)]
    assert [t.get_text() for t in ax.texts] == ["0.67: stable", "1: unstable", "1.7: unstable"]


def test_cli_plot(tmp_path, cli):
    csv = tmp_path / "out.csv"
    _table(1.0).to_csv(str(csv))
    r = cli("plot", str(csv), "--column", "tip_deflection", "-o", str(tmp_path / "fig.png"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "fig.png").stat().st_size > 1000
    r = cli("plot", str(csv), "--column", "nope")
    assert r.returncode == 2 and "nope" in r.stderr
