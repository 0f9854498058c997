"""tools/dissertation_figures.py: a chapter 6 figure is drawn from real runs, with the
expected lines and labels; and the package functions it builds on: case overrides
(slidebeam.case_with) and the load histories are what the case file says
(slidebeam.cases.history_value, slidebeam.plot.plot_load_history), the measures of
docs/sliding-studies.md (slidebeam.sliding.window_maxima, up_crossings)."""
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import slidebeam as sb
from slidebeam import plot, sliding
from slidebeam.cases import history_value

TOOLS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
if TOOLS not in sys.path:
    sys.path.insert(0, TOOLS)

import dissertation_figures as figures  # noqa: E402  (tools/dissertation_figures.py)


def _runner():
    """slidebeam.run_case when the module runs sliding cases, else the CLI (a build tree's
    build/apps/slidebeam or `slidebeam` on PATH), else skip."""
    try:
        sb.validate_case(sb.case_with("forced-repositional-retraction-fast"))
        return None
    except Exception:
        here = os.path.dirname(os.path.abspath(__file__))
        exe = os.path.join(here, "..", "..", "build", "apps", "slidebeam")
        if os.path.exists(exe):
            return figures.cli_runner(exe)
        if shutil.which("slidebeam"):
            return figures.cli_runner("slidebeam")
        pytest.skip("this slidebeam module runs no [sliding] cases and no CLI was found")


def test_case_with_overrides_formulation_and_drops_formulation_only_keys():
    c = sb.case_with("spaghetti", "cc", damping="none", overrides={"motion.V0": -0.229})
    assert c["sliding"]["formulation"] == "cc" and "damping" not in c and c["motion"]["V0"] == -0.229
    c = sb.case_with("forced-spaghetti-pulse", "linear",
                     overrides={"loads.0.history": "ramp-constant", "loads.0.t2": None})
    assert c["loads"][0]["history"] == "ramp-constant" and "t2" not in c["loads"][0]
    assert "membrane" not in sb.case_with("spaghetti", "cc")["sliding"]


def test_history_values_follow_the_definitions():
    # fem/load_history.hpp: triangle 0 -> 1 at t1 -> 0 at t2; pulse 1 on [t1, t2)
    t = np.array([0.0, 0.125, 0.25, 0.375, 0.5, 0.6])
    assert np.allclose(history_value("ramp-ramp", t, 0.25, 0.5), [0, 0.5, 1, 0.5, 0, 0])
    assert np.allclose(history_value("rectangular-pulse", t, 0.0, 0.5), [1, 1, 1, 1, 0, 0])
    assert np.allclose(history_value("finite-duration", t, 0.25), [1, 1, 0, 0, 0, 0])


def test_a_chapter_6_figure_overlays_linear_and_cc(tmp_path):
    # 6.4.5.4 (Figure 6.4.20): the shortest run, 950 steps per formulation
    out = tmp_path / "fig.png"
    fig = figures.figure_6_4_20(runner=_runner(), path=out)
    assert out.stat().st_size > 1000
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["linear", "CC"]
    assert len(ax.lines) == 2
    assert ax.get_xlabel() == "time t [s]" and ax.get_ylabel() == "tip deflection u2 [m] (channel frame)"
    assert ax.get_title().startswith("6.4.20")
    runs = fig.slidebeam_runs
    for f in ("linear", "cc"):
        t = runs[f]
        assert runs[f].completed
        assert t["t"][-1] == pytest.approx(0.095)
        # the prescribed motion (6.1.3), L0 = 0.525, c0 = -0.7, t0 = 0.2
        L = 0.525 - 3.5 * (t["t"] - 0.2 / (2 * np.pi) * np.sin(2 * np.pi * t["t"] / 0.2))
        assert np.allclose(t["L"], L, rtol=0, atol=1e-12)
        assert np.allclose(ax.lines[["linear", "cc"].index(f)].get_ydata(), t["tip_u2"])
    # straight at rest, then pushed in +J2 by the +1 N tip force
    assert runs["cc"]["tip_u2"][0] == 0.0 and runs["cc"]["tip_u2"].max() > 0.0


def test_load_history_plot_draws_the_example_load(tmp_path):
    fig = plot.plot_load_history("forced-spaghetti-pulse", path=tmp_path / "loads.png")
    line = fig.axes[0].lines[0]
    x, y = line.get_xdata(), line.get_ydata()
    # 2 N peak at t1 = 0.25 s (the example); the 2001-point grid (1.5 ms) misses the apex
    # by at most 0.75 ms on a slope of 8 N/s: 6e-3 N
    assert y.max() == pytest.approx(2.0, abs=6e-3) and x[np.argmax(y)] == pytest.approx(0.25, abs=1.5e-3)


def test_window_maxima_and_up_crossings_of_a_sine():
    # y = sin(2 pi t) on [0, 2]: |y| peaks at 1 in each half; up-crossings at t = 1 (and 0, excluded: y[0] = 0)
    t = np.linspace(0.0, 2.0, 2001)
    tab = sb.Table(["t", "tip_u2"], np.column_stack([t, np.sin(2 * np.pi * t)]))
    assert np.allclose(sliding.window_maxima(tab, parts=2), 1.0, atol=1e-5)
    assert np.allclose(sliding.up_crossings(tab), [1.0], atol=1e-9)


def test_the_script_runs_from_the_command_line():
    root = os.path.dirname(os.path.dirname(os.path.abspath(sb.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p))
    proc = subprocess.run([sys.executable, os.path.join(TOOLS, "dissertation_figures.py"), "--help"], capture_output=True,
                          text=True, timeout=120, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "python tools/dissertation_figures.py" in proc.stdout and "outdir" in proc.stdout

