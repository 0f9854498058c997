"""slidebeam.plot.animate_sliding / plot_shapes / plot_frame_strip / plot_energy and the
shape reconstruction of slidebeam.shapes: headless (Agg canvas, no pyplot), checked
through the artists' data."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import slidebeam as sb
from slidebeam import plot, shapes

TOOLS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

EXIT, ANGLE = (0.1, -0.2), 30.0  # a placed, tilted channel: tip_x, tip_y are global


@pytest.fixture(scope="module")
def deploying():
    # Reverse spaghetti (extrusion at 0.041 m/s), 2 s, channel moved and rotated.
    return sb.run_case(sb.case_with("reverse-spaghetti", overrides={
        "analysis.t_end": 2.0, "channel.exit": list(EXIT), "channel.angle": ANGLE}))


@pytest.fixture(scope="module")
def retracting():
    # Free vibration at 33.5 % of L0 while retracting (the large-amplitude spaghetti case of 6.3.7).
    return sb.run_case(sb.case_with("free-vibration-large", overrides={"analysis.t_end": 1.0}))


def test_tip_drawn_at_each_frame_is_the_recorded_tip(deploying):
    anim = plot.animate_sliding(deploying, frames=12)
    rows = anim.slidebeam_rows
    assert rows[0] == 0 and rows[-1] == len(deploying) - 1 and len(rows) == 12
    assert np.array_equal(anim.slidebeam_times, deploying["t"][rows])
    draw = anim.slidebeam_draw
    for k, i in enumerate(rows):
        draw(k)
        x, y = draw.tip.get_data()
        # The reconstructed curve ends at the recorded global tip (sliding_run.hpp places it).
        assert x[0] == pytest.approx(deploying["tip_x"][i], abs=1e-14)
        assert y[0] == pytest.approx(deploying["tip_y"][i], abs=1e-14)
        bx, by = draw.beam.get_data()
        assert (bx[0], by[0]) == pytest.approx(EXIT, abs=1e-15)  # clamped at the exit
        assert bx[-1] == x[0] and by[-1] == y[0]
        # Tangent at the tip: the recorded rotation plus the channel angle.
        tangent = math.atan2(by[-1] - by[-2], bx[-1] - bx[-2])
        assert tangent == pytest.approx(math.radians(ANGLE) + deploying["tip_theta"][i], abs=2e-3)
        # The part inside the channel: L_B - L behind the exit along -J1 (L_B = the longest L).
        ix, iy = draw.inner.get_data()
        inside = math.hypot(ix[1] - ix[0], iy[1] - iy[0])
        assert inside == pytest.approx(deploying["L"].max() - deploying["L"][i], abs=1e-12)
        tx, ty = draw.trace.get_data()
        assert len(tx) == i + 1 and tx[-1] == pytest.approx(x[0], abs=1e-14)
        assert f"t = {deploying['t'][i]:.3f} s" in draw.text.get_text()


def test_channel_is_drawn_along_the_channel_axis(deploying):
    anim = plot.animate_sliding(deploying, every=50)
    assert np.array_equal(anim.slidebeam_rows, np.arange(0, len(deploying), 50))
    xy = anim.slidebeam_draw.channel.get_xy()
    mouth = 0.5 * (xy[0] + xy[3])  # the two corners at the exit
    back = 0.5 * (xy[1] + xy[2])
    assert mouth == pytest.approx(EXIT, abs=1e-15)
    axis = (mouth - back) / np.linalg.norm(mouth - back)
    assert axis == pytest.approx([math.cos(math.radians(ANGLE)), math.sin(math.radians(ANGLE))], abs=1e-14)


def test_gif_is_written_with_pillow(retracting, tmp_path):
    pytest.importorskip("PIL", reason="pillow is not installed")
    from PIL import Image

    out = tmp_path / "slide.gif"
    anim = plot.animate_sliding(retracting, frames=6, path=out, dpi=40)
    assert anim.slidebeam_draw.frame == 5  # saving drew every frame
    with Image.open(out) as im:
        assert im.n_frames == 6


def test_mp4_needs_ffmpeg(retracting, tmp_path):
    from matplotlib.animation import FFMpegWriter

    anim = plot.animate_sliding(retracting, frames=3)
    if FFMpegWriter.isAvailable():
        p = plot.save_animation(anim, tmp_path / "a.mp4", fps=5, dpi=40)
        assert (tmp_path / "a.mp4").stat().st_size > 0 and p.endswith(".mp4")
    else:
        with pytest.raises(RuntimeError, match="ffmpeg"):
            plot.save_animation(anim, tmp_path / "a.mp4")
    with pytest.raises(ValueError, match="needs the extension"):
        plot.save_animation(anim, tmp_path / "a.avi")


def test_saved_result_animates_with_its_channel(deploying, tmp_path):
    p = deploying.save(tmp_path / "rs.npz")
    anim = plot.animate_sliding(p, frames=2)
    anim.slidebeam_draw(1)
    assert anim.slidebeam_draw.tip.get_data()[0][0] == pytest.approx(deploying["tip_x"][-1], abs=1e-14)


def test_shapes_at_chosen_times(retracting, tmp_path):
    fig = plot.plot_shapes(retracting, [0.0, 0.31, 0.62], path=tmp_path / "s.png")
    lines = [l for l in fig.axes[0].lines if hasattr(l, "slidebeam_time")]
    assert [l.slidebeam_time for l in lines] == pytest.approx([0.0, 0.31, 0.62], abs=1e-12)  # rows every 5 ms
    for l in lines:
        i = shapes.row_index(retracting, l.slidebeam_time)
        x, y = l.get_data()
        assert (x[-1], y[-1]) == pytest.approx((retracting["tip_x"][i], retracting["tip_y"][i]), abs=1e-14)
    # Magnified: the transverse tip coordinate scales, the axial one does not (channel along x).
    big = plot.plot_shapes(retracting, [0.31], scale=3.0)
    (l,) = [l for l in big.axes[0].lines if hasattr(l, "slidebeam_time")]
    i = shapes.row_index(retracting, 0.31)
    assert l.get_ydata()[-1] == pytest.approx(3.0 * retracting["tip_u2"][i], abs=1e-14)
    assert l.get_xdata()[-1] == pytest.approx(retracting["tip_x"][i], abs=1e-14)
    assert (tmp_path / "s.png").stat().st_size > 1000


def test_shapes_of_a_model_run_are_its_nodes():
    m = sb.Model()
    n = m.add_straight_beam((0, 0), (1, 0), 8, sb.Section(E=1.0, A=1e6, I=1.0, rho=1.0))
    m.clamp(n[0])
    m.add_load(n[-1], fy=1.0)
    dyn = sb.solve_dynamic(m, dt=0.05, t_end=0.5)
    fig = plot.plot_shapes(dyn, [0.25, 0.5], aspect=None)
    (a, b) = [l for l in fig.axes[0].lines if hasattr(l, "slidebeam_time")]
    assert b.slidebeam_time == pytest.approx(0.5)
    assert np.array_equal(b.get_xdata(), dyn.nodes[:, 0] + dyn.displacements[-1, :, 0])
    assert np.array_equal(b.get_ydata(), dyn.nodes[:, 1] + dyn.displacements[-1, :, 1])


def test_reconstruction_is_the_linear_cantilever_shape():
    # Exact solution: a cantilever under a tip load P deflects P s^2 (3L - s) / (6 EI), with
    # tip deflection P L^3 / (3 EI) and rotation P L^2 / (2 EI) (Euler-Bernoulli).
    L, P, EI = 0.5, 1e-6, 1.0
    x1, x2 = shapes.local_shape(L, 0.0, P * L**3 / (3 * EI), P * L**2 / (2 * EI), points=11)
    s = np.linspace(0, L, 11)
    assert np.max(np.abs(x2 - P * s**2 * (3 * L - s) / (6 * EI))) < 1e-12 * P * L**3
    assert np.max(np.abs(x1 - s)) < 1e-12 * L
    # Clamped-clamped: 16 w_m S^2 (1 - S)^2, the uniform-load static shape q x^2 (L - x)^2 / (24 EI).
    x1, x2 = shapes.local_shape(L, 0.0, 0.0, 0.0, points=5, far_end_clamped=True, mid_deflection=0.01)
    assert x2 == pytest.approx([0.0, 0.01 * 16 * (1 / 16) * (9 / 16), 0.01, 0.01 * 16 * (9 / 16) * (1 / 16), 0.0], abs=1e-16)


def test_reconstruction_against_fe_nodal_shapes():
    # Peer: the FE nodal positions of a 32-element CGSM cantilever (true nodes). Linear theory
    # makes the reconstruction exact; what is left is the geometric nonlinearity, measured
    # 1.2e-5 (PL^2/EI = 1e-3) and 1.2e-3 (0.1) of the tip deflection: proportional to the load.
    errs = []
    for P in (1e-3, 0.1):
        m = sb.Model()
        n = m.add_straight_beam((0, 0), (1, 0), 32, sb.Section(E=1.0, A=1e9, I=1.0))
        m.clamp(n[0])
        m.add_load(n[-1], fy=P)
        r = sb.solve_static(m, increments=2)
        u = r.displacements[-1]
        x1, x2 = shapes.local_shape(1.0, u[-1, 0], u[-1, 1], u[-1, 2], points=33)
        err = np.hypot(x1 - (r.nodes[:, 0] + u[:, 0]), x2 - (r.nodes[:, 1] + u[:, 1])).max() / abs(u[-1, 1])
        errs.append(err)
    assert errs[0] < 2e-5 and errs[1] < 2e-3
    assert errs[1] / errs[0] == pytest.approx(100, rel=0.05)


def test_frame_strip_and_energy(retracting, tmp_path):
    fig = plot.plot_frame_strip(retracting, [0.0, 0.5, 1.0], path=tmp_path / "strip.png")
    assert len(fig.axes) == 3
    for ax, t in zip(fig.axes, [0.0, 0.5, 1.0]):
        i = shapes.row_index(retracting, t)
        tips = [l for l in ax.lines if l.get_marker() == "o"]
        assert tips[0].get_xdata()[0] == pytest.approx(retracting["tip_x"][i], abs=1e-14)
    fig = plot.plot_energy(retracting, path=tmp_path / "e.png")
    top, bottom = fig.axes
    E = retracting["kinetic_energy"] + retracting["strain_energy"] + retracting["gravity_energy"]
    (sum_line,) = [l for l in top.lines if l.get_label() == "E (sum)"]
    assert np.array_equal(sum_line.get_ydata(), E)
    assert [l.get_label() for l in bottom.lines] == ["drive power", "load power", "damping power"]


def test_not_a_sliding_run_is_refused():
    t = sb.Table(["t", "tip_u2"], np.zeros((2, 2)))
    with pytest.raises(ValueError, match="not a sliding-beam run"):
        plot.animate_sliding(t)
    with pytest.raises(ValueError, match="every"):
        plot.animate_sliding(sb.run_case(sb.case_with("spaghetti", overrides={"analysis.t_end": 0.05})), every=0)


def test_gallery_figures_are_small_pngs(tmp_path):
    if TOOLS not in sys.path:
        sys.path.insert(0, TOOLS)
    import make_gallery as gallery  # tools/make_gallery.py

    paths = gallery.make_gallery(tmp_path, ["frame-strip", "spaghetti"])
    for p in paths:
        with open(p, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n"
        assert 5_000 < (tmp_path / p).stat().st_size < 150_000  # docs/gallery.md: < 150 KB each
    with pytest.raises(KeyError, match="no gallery figure"):
        gallery.make_gallery(tmp_path, ["nope"])


def _env_with_this_slidebeam():
    # The scripts import slidebeam: the one these tests import (a checkout's python/ or site-packages).
    root = os.path.dirname(os.path.dirname(os.path.abspath(sb.__file__)))
    return dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p))


def test_make_gallery_runs_as_docs_gallery_md_shows(tmp_path):
    out = tmp_path / "gallery"
    proc = subprocess.run([sys.executable, os.path.join(TOOLS, "make_gallery.py"), str(out), "--only", "spaghetti",
                           "--dpi", "90"], capture_output=True, text=True, timeout=300, env=_env_with_this_slidebeam())
    assert proc.returncode == 0, proc.stderr
    assert [p.name for p in out.iterdir()] == ["spaghetti.png"] and f"wrote {out / 'spaghetti.png'}" in proc.stdout

