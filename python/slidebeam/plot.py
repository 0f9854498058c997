"""Plots of results and stability charts (matplotlib, imported only when a plot is made).
Figures are built with matplotlib.figure.Figure, never pyplot, so they need no display and
work under any backend (Agg included). Every function returns the Figure (animations the
FuncAnimation) and writes it to `path` when one is given.

Every plot and animation takes any run's result: a Table (run_case, SlidingBeam.run,
sweeps, Galerkin and 3D runs), a StaticResult or DynamicResult (solve_static,
solve_dynamic), a saved result's path (.npz, .h5) or a CSV the CLI wrote (with its
<stem>-shape.csv beside it when the case said [output] shape = true). Shapes and
animations draw the computed nodes when the result has them (`result.nodal`), else a
sliding run's reconstruction from its tip columns (slidebeam.shapes)."""
from __future__ import annotations

import os
from typing import Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import shapes, storage
from ._core import InputError
from .cases import case_with, history_value
from .results import Result, Table
from .stability import DISSERTATION_POINTS

TableLike = Union[Result, str, os.PathLike]

_LABELS = {
    "t": "time t [s]",
    "load_factor": "load factor",
    "tip_deflection": "tip deflection [m]",
    "L": "free length L [m]",
    "energy": "energy [J]",
    "kinetic_energy": "kinetic energy",
    "strain_energy": "strain energy",
    "V": "axial velocity V [m/s]",
    "tip_u1": "tip axial displacement u1 [m]",
    "tip_u2": "tip transverse displacement u2 [m]",
    "tip_theta": "tip rotation [rad]",
    "drive_force": "drive force [N]",
    "drive_power": "drive power [W]",
}


def _label(column: str) -> str:
    return _LABELS.get(column, column)


def _read_columns(path: str):
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip()
    if not header:
        raise InputError(f"{path}: empty CSV file")
    columns = [c.strip() for c in header.split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(columns)))
    return columns, data


def read_shape_csv(path: Union[str, os.PathLike]) -> dict:
    """The (rows, nodes) arrays of a <stem>-shape.csv the CLI wrote ([output] shape = true;
    long format, one line per row and node): {"x": ..., "y": ..., "theta": ..., ...}."""
    path = os.fspath(path)
    columns, data = _read_columns(path)
    if len(columns) < 2 or columns[1] != "node":
        raise InputError(f"{path}: not a shape file (its second column is not 'node')")
    nodes = int(data[:, 1].max()) + 1 if len(data) else 0
    rows = len(data) // nodes if nodes else 0
    if rows * nodes != len(data) or (nodes and np.any(data[:, 1].reshape(rows, nodes) != np.arange(nodes))):
        raise InputError(f"{path}: the lines are not rows of nodes 0..{nodes - 1} in order")
    return {c: data[:, j].reshape(rows, nodes) for j, c in enumerate(columns) if j >= 2}


def read_csv(path: Union[str, os.PathLike]) -> Table:
    """A Table from a CSV the CLI (or Table.to_csv, or the Galerkin runner) wrote; with the
    nodal shape of its rows when the CLI wrote <stem>-shape.csv beside it."""
    path = os.fspath(path)
    columns, data = _read_columns(path)
    table = Table(columns, data)
    shape_path = os.path.splitext(path)[0] + "-shape.csv"
    if os.path.exists(shape_path):
        table.set_nodal(read_shape_csv(shape_path))
    return table


def as_table(result: TableLike) -> Table:
    """The Table view of any result: a Result (Table, StaticResult, DynamicResult), a saved
    result's path (.npz, .h5, .hdf5) or a CSV path."""
    if isinstance(result, Result):
        return result.to_table()
    if isinstance(result, (str, os.PathLike)):
        if os.fspath(result).lower().endswith((".npz", ".h5", ".hdf5")):
            return storage.load(result).to_table()
        return read_csv(result)
    raise TypeError(f"result: expected a slidebeam result (Table, StaticResult, DynamicResult) or a path to one, "
                    f"got {type(result).__name__}")


_table = as_table  # the name the plots used before every result was accepted


def _figure(ax=None):
    if ax is not None:
        return ax.figure, ax
    from matplotlib.figure import Figure  # lazy: matplotlib is an optional dependency

    fig = Figure(figsize=(7.0, 4.5), layout="constrained")
    return fig, fig.add_subplot()


def _finish(fig, path):
    if path is not None:
        fig.savefig(os.fspath(path), dpi=150)
    return fig


def _x_column(table: Table) -> str:
    for c in ("t", "load_factor"):
        if c in table.columns:
            return c
    return table.columns[0]


def default_column(table: Table) -> str:
    """tip_deflection (Galerkin runs), else tip_u2 (FE runs), else the second column."""
    for c in ("tip_deflection", "tip_u2"):
        if c in table.columns:
            return c
    return table.columns[min(1, len(table.columns) - 1)]


def plot_history(runs: Union[TableLike, Sequence[TableLike]], column: Optional[str] = None,
                 labels: Optional[Sequence[str]] = None, x: Optional[str] = None, path=None, ax=None, title: str = ""):
    """Overlays `column` against time (or load factor) of several runs (any results or
    their paths). labels default to the file names (or run 1, 2, ...)."""
    if isinstance(runs, (Result, str, os.PathLike)):
        runs = [runs]
    runs = list(runs)
    tables = [_table(r) for r in runs]
    if labels is None:
        labels = [os.path.basename(os.fspath(r)) if not isinstance(r, Result) else f"run {i + 1}" for i, r in enumerate(runs)]
    if len(labels) != len(tables):
        raise ValueError(f"labels: {len(labels)} labels for {len(tables)} runs")
    fig, ax = _figure(ax)
    col = column
    for tab, lab in zip(tables, labels):
        c = col or default_column(tab)
        xc = x or _x_column(tab)
        ax.plot(tab[xc], tab[c], label=lab, lw=1.2)
    c0 = col or default_column(tables[0])
    ax.set_xlabel(_label(x or _x_column(tables[0])))
    ax.set_ylabel(_label(c0))
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if len(tables) > 1 or labels:
        ax.legend()
    return _finish(fig, path)


def plot_phase(table: TableLike, x: str, y: str, path=None, ax=None, title: str = ""):
    """Phase-plane (or any column-against-column) plot of one run."""
    tab = _table(table)
    fig, ax = _figure(ax)
    ax.plot(tab[x], tab[y], lw=1.0)
    ax.plot(tab[x][:1], tab[y][:1], "o", ms=5, label="start")
    ax.set_xlabel(_label(x))
    ax.set_ylabel(_label(y))
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _finish(fig, path)


def plot_stability_chart(chart, points: Optional[Iterable] = None, path=None, ax=None, title: str = "",
                         rho_max: float = 2.0):
    """The spectral radius max |mu| over (omega_ratio, a) of a stability.StabilityChart:
    unstable cells shaded by log |mu|, the boundary |mu| = 1 + tolerance drawn, and the
    dissertation's three points of section 6.5 (default) marked with its verdicts."""
    from matplotlib.colors import LogNorm  # lazy: matplotlib is an optional dependency

    if points is None:
        points = DISSERTATION_POINTS
    fig, ax = _figure(ax)
    r, a = np.asarray(chart.omega_ratio), np.asarray(chart.a)
    rho = np.asarray(chart.spectral_radius).T  # rows a, columns omega_ratio
    shade = np.clip(rho - 1.0, 1e-6, rho_max - 1.0)
    shade = np.where(rho <= 1.0 + chart.tolerance, np.nan, shade)
    mesh = ax.pcolormesh(r, a, shade, shading="nearest", cmap="Reds", norm=LogNorm(1e-4, rho_max - 1.0))
    fig.colorbar(mesh, ax=ax, label=r"$\max|\mu| - 1$ (unstable)")
    level = 1.0 + max(chart.tolerance, 1e-6)
    if len(r) > 1 and len(a) > 1 and np.nanmin(rho) < level < np.nanmax(rho):
        ax.contour(r, a, rho, levels=[level], colors="k", linewidths=0.6)
    for k, p in enumerate(points):
        pr, pa = float(p[0]), float(p[1])
        verdict = p[2] if len(p) > 2 else ""
        ax.plot(pr, pa, marker="o" if verdict == "stable" else "X", ms=9, mfc="white" if verdict == "stable" else "k",
                mec="k", ls="none")
        ax.annotate(f"{pr:g}: {verdict}" if verdict else f"{pr:g}", (pr, pa), textcoords="offset points",
                    xytext=(6, 7 if k % 2 == 0 else -15), fontsize=8,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.85})
    ax.set_xlabel(r"$\sqrt{\omega / (2\bar\omega_1)}$")
    ax.set_ylabel("a  (L = L0 (1 - a cos wt))")
    ax.set_title(title or f"Floquet stability of the linear Galerkin model, N = {getattr(chart, 'modes', '?')}")
    return _finish(fig, path)


def plot_load_history(example: str, overrides: Optional[Mapping[str, object]] = None, n: int = 2001, path=None, ax=None,
                      title: Optional[str] = None):
    """The tip loads of a built-in example (with dotted `overrides`, as case_with takes
    them) against time: each nonzero f1, f2, moment of its [[loads]] times its history
    (cases.history_value). The dissertation's "Concentrated Tip Load History" figures of
    6.4 are lost: the forced examples' histories are our choices."""
    case = case_with(example, overrides=overrides)
    a = case.get("analysis", {})
    t = np.linspace(a.get("t_start", 0.0), a["t_end"], n)
    fig, ax = _figure(ax)
    for i, load in enumerate(case.get("loads", [])):
        f = history_value(load.get("history", "constant"), t, load.get("t1", 0.0), load.get("t2", 0.0),
                          load.get("times"), load.get("values"))
        for key, unit in (("f1", "N"), ("f2", "N"), ("moment", "N m")):
            if load.get(key, 0.0):
                ax.plot(t, load[key] * f, label=f"load {i + 1}: {key} [{unit}]", lw=1.2)
    ax.set_xlabel(_label("t"))
    ax.set_ylabel("tip load")
    ax.set_title(title or f"{example}: tip load history")
    ax.grid(True, alpha=0.3)
    if ax.lines:
        ax.legend()
    return _finish(fig, path)


# --- deformed shapes, the channel, animation: the computed nodes when the result has them
# (result.nodal), else a sliding run's reconstruction from its tip columns (shapes.py) ----

def _shape_source(result, points: int = 41) -> shapes.ShapeSource:
    return shapes.ShapeSource(as_table(result), points)


def _sliding_table(result) -> Table:
    """The Table of a sliding run (kept for callers of the former helper)."""
    src = _shape_source(result)
    if not src.sliding:
        raise ValueError("result: not a sliding-beam run")
    return src.table


def _channel_style(tab: Table, ch, scale: float):
    """Depth and half-width of the drawn channel: deep enough to hold the beam at its
    shortest free length, a few percent of the longest free length wide."""
    Lmax, Lmin = float(np.max(tab["L"])), float(np.min(tab["L"]))
    depth = max(ch.total_length - Lmin, 0.0) + 0.08 * Lmax
    return depth, 0.025 * Lmax


def _draw_channel(ax, tab, ch, scale):
    from matplotlib.patches import Polygon  # lazy: matplotlib is an optional dependency

    depth, hw = _channel_style(tab, ch, scale)
    patch = Polygon(shapes.channel_outline(ch, depth, hw), closed=True, fc="0.85", ec="0.35", lw=0.8, zorder=1,
                    label="channel")
    ax.add_patch(patch)
    return patch


def _limits(ax, xs, ys, pad=0.06):
    """Axes limits holding every point; returns the data aspect dy/dx."""
    xs, ys = np.concatenate(xs), np.concatenate(ys)
    dx, dy = np.ptp(xs) or 1.0, np.ptp(ys) or 1.0
    ax.set_xlim(xs.min() - pad * dx, xs.max() + pad * dx)
    ax.set_ylim(ys.min() - pad * dy, ys.max() + pad * dy)
    return dy / dx


def _fit_height(fig, aspect: float, panels: int = 1, extra: float = 1.3, lo: float = 1.8, hi: float = 6.0):
    """Figure height for equal-aspect panels side by side (less empty space)."""
    w = fig.get_figwidth() / panels
    fig.set_figheight(float(np.clip(w * aspect + extra, lo, hi)))


def plot_shapes(result, times: Sequence[float], scale: float = 1.0, channel: bool = True, points: int = 41, path=None,
                ax=None, title: str = "", aspect: Optional[str] = "equal"):
    """Deformed shapes at the recorded states nearest to `times` (times, or load factors
    of a static run).

    result: any result (or its path): the computed nodes when it has them (solve_static,
    solve_dynamic; case runs with [output] shape = true), drawn with markers; else a
    sliding run's free part reconstructed from the tip row (slidebeam.shapes). Sliding
    runs also show the channel and the part inside it. scale magnifies the deformation
    (sliding: the channel-frame transverse coordinate; frames: all displacements). Each
    line is labelled with the time it shows (`line.slidebeam_time`)."""
    src = _shape_source(result, points)
    tab, ch = src.table, src.channel
    own = ax is None
    fig, ax = _figure(ax)
    xs, ys = [], []
    cmap = _colormap()
    times = list(times)
    static = "t" not in tab.columns
    if ch is not None and channel:
        patch = _draw_channel(ax, tab, ch, scale)
        xs.append(patch.get_xy()[:, 0])
        ys.append(patch.get_xy()[:, 1])
    for k, t in enumerate(times):
        i = src.row_index(t)
        x, y = src.xy(i, scale)
        color = cmap(k / max(len(times) - 1, 1))
        ti = float(src.times[i])
        lab = f"load factor {ti:.4g}" if static else f"t = {ti:.4g} s"
        (line,) = ax.plot(x, y, "-o" if src.computed else "-", ms=2.5, color=color, lw=1.6 if ch is not None else 1.4,
                          label=lab, zorder=3)
        line.slidebeam_time = ti
        if ch is not None and channel:
            xi, yi = src.inner(i)
            ax.plot(xi, yi, color=color, lw=1.2, alpha=0.6, zorder=2)
        xs.append(x)
        ys.append(y)
    if ch is not None:
        ax.plot(*ch.exit, "k|", ms=12, mew=1.5, zorder=4)
    ratio = _limits(ax, xs, ys)
    if aspect:
        ax.set_aspect(aspect, adjustable="box")
        if own and aspect == "equal":
            _fit_height(fig, ratio)
    ax.set_xlabel("x [m]" if ch is not None else "x")
    ax.set_ylabel("y [m]" if ch is not None else "y")
    sfx = f" (deflection x {scale:g})" if scale != 1.0 else ""
    ax.set_title((title or "deformed shapes") + sfx)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    return _finish(fig, path)


def _colormap():
    from matplotlib import colormaps  # lazy: matplotlib is an optional dependency

    return colormaps["viridis"]


class _SlidingFrames:
    """Frame drawer of animate_sliding (its artists are public for tests and callers):
    draws a ShapeSource's row (the computed nodes, or the reconstruction)."""

    def __init__(self, ax, src, rows, scale, channel, trace, label=True):
        self.src, self.tab, self.rows, self.ch, self.scale = src, src.table, rows, src.channel, scale
        has_channel = channel and self.ch is not None
        self.channel = _draw_channel(ax, self.tab, self.ch, scale) if has_channel else None
        style = dict(marker="o", ms=2.5) if src.computed else {}
        (self.beam,) = ax.plot([], [], color="C0", lw=2.0, zorder=3, label="computed nodes" if src.computed else "free part",
                               **style)
        (self.inner,) = ax.plot([], [], color="C0", lw=1.2, alpha=0.6, zorder=2, label="inside the channel") if has_channel \
            else (None,)
        (self.trace,) = ax.plot([], [], color="C1", lw=0.8, alpha=0.8, zorder=2, label="tip path") if trace else (None,)
        (self.tip,) = ax.plot([], [], "o", color="C3", ms=5, zorder=4, label="tip")
        self.text = ax.text(0.02, 0.95, "", transform=ax.transAxes, va="top", fontsize=9) if label else None
        tipx, tipy = src.tip_path(scale)
        self._tip_path = (np.asarray(tipx), np.asarray(tipy))
        self.frame = -1

    def artists(self):
        return [a for a in (self.beam, self.inner, self.trace, self.tip, self.text) if a is not None]

    def __call__(self, k: int):
        """Draws frame k (row self.rows[k]); returns the changed artists."""
        i = int(self.rows[k])
        x, y = self.src.xy(i, self.scale)
        self.beam.set_data(x, y)
        self.tip.set_data([x[-1]], [y[-1]])
        if self.inner is not None:
            self.inner.set_data(*self.src.inner(i))
        if self.trace is not None:
            self.trace.set_data(self._tip_path[0][: i + 1], self._tip_path[1][: i + 1])
        if self.text is not None:
            t = float(self.src.times[i])
            if "L" in self.tab.columns:
                self.text.set_text(f"t = {t:.3f} s   L = {float(self.tab['L'][i]):.4f} m")
            else:
                self.text.set_text(f"load factor {t:.4g}" if "t" not in self.tab.columns else f"t = {t:.4g} s")
        self.frame = k
        return self.artists()


def animate_sliding(result, frames: Optional[int] = 100, every: Optional[int] = None, scale: float = 1.0,
                    channel: bool = True, trace: bool = True, points: int = 41, interval: float = 50.0, path=None,
                    fps: Optional[float] = None, dpi: float = 80, ax=None, title: str = "", blit: bool = False):
    """A matplotlib FuncAnimation of any result's shape over its rows: a deploying /
    retracting sliding beam with the channel, or a frame (static or dynamic).

    result: any result or its path (Table, StaticResult, DynamicResult, .npz/.h5, CSV).
    Frames are recorded rows: every `every`-th row, or `frames` rows evenly spread over the
    run (the first and last included). The computed nodes are drawn when the result has
    them (result.nodal); else a sliding run's free part is reconstructed from the tip
    columns (slidebeam.shapes; with scale = 1 it ends exactly at the row's tip_x, tip_y).
    The part inside the channel is drawn dotted, the tip path so far in orange. scale
    magnifies the deflection. path: also writes the animation (.gif: pillow writer; .mp4:
    ffmpeg, which must be installed) at `fps` (default 1000/interval) and `dpi`.
    The returned animation has `.slidebeam_rows` (row of each frame), `.slidebeam_times`
    and `.slidebeam_draw` (draws frame k and returns its artists). `animate` is the same
    function."""
    from matplotlib.animation import FuncAnimation  # lazy: matplotlib is an optional dependency

    src = _shape_source(result, points)
    tab = src.table
    n = len(tab)
    if every is not None:
        if int(every) < 1:
            raise ValueError(f"every: must be >= 1, got {every}")
        rows = np.arange(0, n, int(every))
    else:
        k = max(1, min(int(frames or n), n))
        rows = np.unique(np.round(np.linspace(0, n - 1, k)).astype(int))
    own = ax is None
    if own:
        from matplotlib.backends.backend_agg import FigureCanvasAgg  # lazy (optional dependency); no pyplot: headless
        from matplotlib.figure import Figure  # lazy: matplotlib is an optional dependency

        fig = Figure(figsize=(7.0, 4.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
    fig = ax.figure
    drawer = _SlidingFrames(ax, src, rows, scale, channel, trace)
    # Fixed limits: every frame's shape, the channel and the tip path.
    xs, ys = [drawer._tip_path[0]], [drawer._tip_path[1]]
    for i in rows:
        x, y = src.xy(int(i), scale)
        xs.append(x)
        ys.append(y)
    if drawer.channel is not None:
        xs.append(drawer.channel.get_xy()[:, 0])
        ys.append(drawer.channel.get_xy()[:, 1])
    ratio = _limits(ax, xs, ys)
    ax.set_aspect("equal", adjustable="box")
    if own:
        _fit_height(fig, ratio)
    ax.set_xlabel("x [m]" if src.channel is not None else "x")
    ax.set_ylabel("y [m]" if src.channel is not None else "y")
    sfx = f" (deflection x {scale:g})" if scale != 1.0 else ""
    ax.set_title((title or ("sliding beam" if src.channel is not None else "deformed shape")) + sfx)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    drawer(0)
    anim = FuncAnimation(fig, drawer, frames=len(rows), init_func=lambda: drawer(0), interval=interval, blit=blit,
                         repeat=True)
    anim.slidebeam_rows = rows  # type: ignore[attr-defined]
    anim.slidebeam_times = src.times[rows]  # type: ignore[attr-defined]
    anim.slidebeam_draw = drawer  # type: ignore[attr-defined]
    if own:
        fig.canvas.draw()  # renders frame 0 (the animation counts as started: no "deleted without rendering" warning)
    if path is not None:
        save_animation(anim, path, fps=fps if fps is not None else 1000.0 / interval, dpi=dpi)
    return anim


animate = animate_sliding  # the animation of any result's shape (sliding beams and frames)


def save_animation(anim, path, fps: float = 20.0, dpi: float = 80) -> str:
    """Writes an animation: .gif with the pillow writer, .mp4 with ffmpeg (if installed)."""
    from matplotlib import animation  # lazy: matplotlib is an optional dependency

    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    writer: animation.AbstractMovieWriter
    if ext == ".gif":
        writer = animation.PillowWriter(fps=fps)  # type: ignore[arg-type]
    elif ext == ".mp4":
        if not animation.FFMpegWriter.isAvailable():
            raise RuntimeError("path: writing .mp4 needs ffmpeg on PATH (apt-get install ffmpeg); use .gif (pillow)")
        writer = animation.FFMpegWriter(fps=fps)  # type: ignore[arg-type]
    else:
        raise ValueError(f"path: '{path}' needs the extension .gif or .mp4")
    anim.save(path, writer=writer, dpi=dpi)
    return path


def plot_frame_strip(result, times: Sequence[float], scale: float = 1.0, channel: bool = True, points: int = 41,
                     path=None, title: str = "", share: bool = True):
    """Frames of the animation side by side (one panel per time, the nearest recorded
    row), on common axes limits: a still of animate_sliding for documents (any result
    with a shape, as animate_sliding takes)."""
    from matplotlib.figure import Figure  # lazy: matplotlib is an optional dependency

    src = _shape_source(result, points)
    tab, ch = src.table, src.channel
    times = list(times)
    fig = Figure(figsize=(2.2 * len(times) + 0.6, 2.6), layout="constrained")
    axes = fig.subplots(1, len(times), sharex=share, sharey=share, squeeze=False)[0]
    static = "t" not in tab.columns
    for ax, t in zip(axes, times):
        i = src.row_index(t)
        drawer = _SlidingFrames(ax, src, [i], scale, channel, True, label=False)
        drawer(0)
        ti = float(src.times[i])
        ax.set_title(f"load factor {ti:.3g}" if static else f"t = {ti:.3g} s", fontsize=9)
        ax.tick_params(labelsize=7)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(True, alpha=0.3)
    xs = [src.xy(src.row_index(t), scale)[0] for t in times]
    ys = [src.xy(src.row_index(t), scale)[1] for t in times]
    if channel and ch is not None:
        depth, hw = _channel_style(tab, ch, scale)
        corners = shapes.channel_outline(ch, depth, hw)
        xs.append(corners[:, 0])
        ys.append(corners[:, 1])
    _fit_height(fig, _limits(axes[0], xs, ys), panels=len(times), extra=0.9)
    sfx = f" (deflection x {scale:g})" if scale != 1.0 else ""
    if title or sfx:
        fig.suptitle((title or ("sliding beam" if ch is not None else "deformed shape")) + sfx, fontsize=10)
    return _finish(fig, path)


def plot_energy(result, path=None, title: str = ""):
    """Energy history of any dynamic result (two panels).

    Sliding runs: kinetic, strain and gravity energy and their sum E; the drive, load and
    damping powers below, and on top E(0) + the integral of (drive + load - damping
    power) dt (trapezoidal rule), which equals E(t) when the energy balance holds
    (drive_power = drive_force V). Frame runs (case tables, solve_dynamic): T, U, E, and
    with the case table's work columns E(0) + external_work - damping_work on top and the
    works below. Galerkin runs: their energy column. A static run has no energy history:
    ValueError."""
    from matplotlib.figure import Figure  # lazy: matplotlib is an optional dependency

    tab = as_table(result)
    parts = [c for c in ("kinetic_energy", "strain_energy", "gravity_energy", "energy") if c in tab.columns]
    if "t" not in tab.columns or not parts:
        raise ValueError(f"result: no energy history to plot (a static run, or no energy columns); its columns are "
                         f"{', '.join(tab.columns)}")
    si = "L" in tab.columns
    t = tab["t"]
    fig = Figure(figsize=(7.0, 5.5), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    E = np.zeros_like(t)
    for part in parts:
        top.plot(t, tab[part], lw=1.0, label=part.replace("_", " "))
        E = E + tab[part]
    if len(parts) > 1:
        top.plot(t, E, "k", lw=1.4, label="E (sum)")
    powers = [c for c in ("drive_power", "load_power", "damping_power") if c in tab.columns]
    works = [c for c in ("external_work", "damping_work") if c in tab.columns]
    if powers:
        net = np.zeros_like(t)
        for c in powers:
            net = net + (-tab[c] if c == "damping_power" else tab[c])
        work = np.concatenate([[0.0], np.cumsum(0.5 * (net[1:] + net[:-1]) * np.diff(t))])
        top.plot(t, E[0] + work, "--", color="C3", lw=1.0, label="E(0) + work in - dissipated")
    elif works:
        net = tab["external_work"] - (tab["damping_work"] if "damping_work" in tab.columns else 0.0)
        top.plot(t, E[0] + net, "--", color="C3", lw=1.0, label="E(0) + external work - damping work")
    top.set_ylabel("energy [J]" if si else "energy")
    top.grid(True, alpha=0.3)
    top.legend(fontsize=8)
    for c in powers or works:
        bottom.plot(t, tab[c], lw=1.0, label=c.replace("_", " "))
    bottom.set_ylabel("power [W]" if powers else ("work" if works else ""))
    bottom.set_xlabel(_label("t"))
    bottom.grid(True, alpha=0.3)
    if powers or works:
        bottom.legend(fontsize=8)
    top.set_title(title or ("energy and drive power" if powers else "energy"))
    return _finish(fig, path)
