"""Plots of result tables and stability charts (matplotlib, imported only when a plot is
made). Figures are built with matplotlib.figure.Figure, never pyplot, so they need no
display and work under any backend (Agg included). Every function returns the Figure and
writes it to `path` when one is given."""
from __future__ import annotations

import os
from typing import Iterable, Optional, Sequence, Union

import numpy as np

from .results import Table

TableLike = Union[Table, str, os.PathLike]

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


def read_csv(path: Union[str, os.PathLike]) -> Table:
    """A Table from a CSV the CLI (or Table.to_csv, or the Galerkin runner) wrote."""
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip()
    if not header:
        from ._core import InputError

        raise InputError(f"{path}: empty CSV file")
    columns = [c.strip() for c in header.split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(columns)))
    return Table(columns, data)


def _table(t: TableLike) -> Table:
    return t if isinstance(t, Table) else read_csv(t)


def _figure(ax=None):
    if ax is not None:
        return ax.figure, ax
    from matplotlib.figure import Figure  # lazy: plotting is optional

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
    """Overlays `column` against time (or load factor) of several runs (Tables or CSV
    paths). labels default to the file names (or run 1, 2, ...)."""
    if isinstance(runs, (Table, str, os.PathLike)):
        runs = [runs]
    runs = list(runs)
    tables = [_table(r) for r in runs]
    if labels is None:
        labels = [os.path.basename(os.fspath(r)) if not isinstance(r, Table) else f"run {i + 1}" for i, r in enumerate(runs)]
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
    from matplotlib.colors import LogNorm  # lazy

    from .stability import DISSERTATION_POINTS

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
