#!/usr/bin/env python3
"""The content of the dissertation's chapter 6 figures (sections 6.3-6.5) from our runs:
a script of the repository (not part of the package; it uses the installed slidebeam)::

    python tools/dissertation_figures.py out/figures    # every figure as PNG (save_all)

or, with tools/ on sys.path::

    import dissertation_figures as figures
    fig = figures.figure_6_3_1()                        # spaghetti: linear vs CC
    fig = figures.compare_formulations("forced-spaghetti", ("linear", "cc", "ul"))
    figures.save_all("out/figures")                     # every figure as PNG

Each figure overlays the tip histories of one built-in example run with several
formulations ("linear", "cc", "ul": docs/sliding-beams.md), the way the dissertation
compares its linear and nonlinear solvers. The cases are the examples' case dicts with a
formulation override and, for the variants of a section (doubled velocity, a second
load history, the 33.5 % initial deflection of 6.3.2), a few more overrides
(slidebeam.case_with): see FIGURES. The load-history figures of 6.4 are lost; our
histories are described in each example (slidebeam.plot.plot_load_history draws them).
docs/sliding-studies.md gives the numbers and what we do and do not reproduce.

Runs go through slidebeam.run_case by default; pass runner=cli_runner() to use the
command-line program and its CSV files instead. A run that stops early (AnalysisError)
is drawn up to where it stopped, labelled "(stopped at t = ...)"."""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from typing import Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

from slidebeam import plot
from slidebeam._toml import dumps
from slidebeam.cases import case_with, run_case
from slidebeam.plot import plot_load_history
from slidebeam.results import AnalysisError, Table

Runner = Callable[[dict], Table]

FORMULATION_LABELS = {"linear": "linear", "cc": "CC", "ul": "UL", "stretched": "stretched"}

# Generalized-alpha with a little dissipation for the large-amplitude runs (see
# examples/free-vibration-large.toml: average-acceleration Newmark diverges there).
_GA = {"analysis.integrator": "generalized-alpha", "analysis.rho_inf": 0.9}
_LARGE = {"initial.tip_deflection": 0.1759}  # 33.5 % of L0 = 0.525 m (section 6.3.2)


def _default_runner(case: dict) -> Table:
    return run_case(case)


def cli_runner(executable: str = "slidebeam", workdir: Optional[str] = None) -> Runner:
    """A runner through the command-line program: writes the case to a TOML file, runs
    `executable run case.toml -o case.csv` and reads the CSV (plot.read_csv). A run that
    stops early raises AnalysisError with the rows written so far."""
    def run(case: dict) -> Table:
        with tempfile.TemporaryDirectory(dir=workdir) as tmp:
            toml_path, csv_path = os.path.join(tmp, "case.toml"), os.path.join(tmp, "case.csv")
            with open(toml_path, "w", encoding="utf-8") as f:
                f.write(dumps(case))
            p = subprocess.run([executable, "run", "-q", toml_path, "-o", csv_path], capture_output=True, text=True)
            if not os.path.exists(csv_path):
                raise RuntimeError(f"{executable}: {p.stderr.strip()}")
            table = plot.read_csv(csv_path)
            if p.returncode != 0 or p.stderr.strip():
                table.completed, table.message = False, p.stderr.strip()
                raise AnalysisError(table.message, table)
            return table

    return run


def run_formulations(example: str, formulations: Sequence[str] = ("linear", "cc"), damping: Optional[str] = None,
                     overrides: Optional[Mapping[str, object]] = None, runner: Optional[Runner] = None) -> Dict[str, Table]:
    """{formulation: Table} of the example run with each formulation. A run that stops
    early gives its partial table (completed = False, message set)."""
    runner = runner or _default_runner
    out = {}
    for f in formulations:
        try:
            out[f] = runner(case_with(example, f, damping, overrides))
        except AnalysisError as e:
            t = e.partial
            t.completed, t.message = False, str(e)
            out[f] = t
    return out


_COLUMN_LABELS = {"tip_u2": "tip deflection u2 [m] (channel frame)", "tip_u1": "tip axial displacement u1 [m]",
                  "tip_theta": "tip rotation [rad]"}


def _label(formulation: str, table: Table) -> str:
    lab = FORMULATION_LABELS.get(formulation, formulation)
    if not table.completed and len(table):
        lab += f" (stopped at t = {table['t'][-1]:.3g} s)"
    return lab


def compare_formulations(example: str, formulations: Sequence[str] = ("linear", "cc"), column: str = "tip_u2",
                         damping: Optional[str] = None, overrides: Optional[Mapping[str, object]] = None,
                         runner: Optional[Runner] = None, path=None, ax=None, title: Optional[str] = None):
    """Overlays `column` (default tip_u2, the transverse tip displacement in the channel
    frame) of the example run with each formulation; returns the matplotlib Figure (and
    writes it to `path`). The runs are kept on the figure as `fig.slidebeam_runs`."""
    runs = run_formulations(example, formulations, damping, overrides, runner)
    tables = [runs[f] for f in formulations]
    labels = [_label(f, runs[f]) for f in formulations]
    if title is None:
        title = example + (" (undamped)" if damping == "none" else "")
    fig = plot.plot_history(tables, column=column, labels=labels, path=None, ax=ax, title=title)
    if column in _COLUMN_LABELS:
        (ax if ax is not None else fig.axes[0]).set_ylabel(_COLUMN_LABELS[column])
    fig.slidebeam_runs = runs
    return plot._finish(fig, path)


# --- the chapter 6 figures ----------------------------------------------------------------

# figure id -> (example, formulations, overrides, title). Our choices where the text is
# incomplete are stated in the examples' descriptions and in docs/sliding-studies.md.
FIGURES: Dict[str, Tuple[str, Tuple[str, ...], Dict[str, object], str]] = {
    "6_3_1": ("spaghetti", ("linear", "cc"), {}, "6.3.1 Spaghetti: constant-velocity retraction"),
    "6_3_2": ("spaghetti-accelerated", ("linear", "cc"), {}, "6.3.2 Spaghetti: accelerated retraction"),
    "6_3_3": ("reverse-spaghetti-accelerated", ("linear", "cc"), {}, "6.3.3 Reverse spaghetti: accelerated extrusion"),
    "6_3_4": ("repositional-extrusion", ("linear", "cc"), {}, "6.3.4 Reverse spaghetti: low-frequency extrusion"),
    "6_3_5": ("repositional-retraction", ("linear", "cc"), {}, "6.3.5 Spaghetti: low-frequency retraction"),
    "6_3_6": ("repositional-extrusion-fast", ("linear", "cc"), {}, "6.3.6 Reverse spaghetti: high-frequency extrusion"),
    "6_3_7": ("free-vibration-large", ("linear", "cc"), {}, "6.3.7 Spaghetti: constant-velocity retraction, 33.5 % of L0"),
    "6_3_8": ("free-vibration-large", ("linear", "cc"), {"motion.V0": -0.229, "analysis.t_end": 1.5},
              "6.3.8 Spaghetti: doubled retraction speed, 33.5 % of L0"),
    "6_3_9": ("reverse-spaghetti-accelerated", ("linear", "cc"),
              dict(_LARGE, **_GA, **{"motion.L0": 0.525, "sliding.elements": 8, "analysis.dt": 5e-4}),
              "6.3.9 Reverse spaghetti: accelerated extrusion, 33.5 % of L0"),
    "6_3_10": ("reverse-spaghetti-accelerated", ("linear", "cc"),
               dict(_LARGE, **_GA, **{"motion.L0": 0.525, "motion.V0": 0.016, "motion.A0": 0.03, "sliding.elements": 8,
                                      "analysis.dt": 5e-4}),
               "6.3.10 Reverse spaghetti: doubled V0 and A0, 33.5 % of L0"),
    "6_3_11": ("repositional-extrusion", ("linear", "cc"), dict(_LARGE, **_GA, **{"motion.L0": 0.525}),
               "6.3.11 Reverse spaghetti: low-frequency extrusion, 33.5 % of L0"),
    "6_3_12": ("repositional-extrusion-fast", ("linear", "cc"),
               dict(_LARGE, **_GA, **{"motion.L0": 0.525, "motion.t0": 0.4, "analysis.t_end": 1.2, "sliding.elements": 8}),
               "6.3.12 Reverse spaghetti: high-frequency extrusion t0 = 0.4 s, 33.5 % of L0"),
    "6_4_2": ("forced-spaghetti", ("linear", "cc", "ul"), {}, "6.4.2 Spaghetti: infinite-duration tip load"),
    "6_4_3": ("forced-reverse-spaghetti-accelerated", ("linear", "cc", "ul"), {},
              "6.4.3 Reverse spaghetti: accelerated extrusion, infinite-duration tip load"),
    "6_4_5": ("forced-spaghetti-pulse", ("linear", "cc"), {}, "6.4.5 Spaghetti: ramp-ramp tip load"),
    "6_4_7": ("forced-spaghetti-pulse", ("linear", "cc"),
              {"loads.0.history": "ramp-constant", "loads.0.f2": 1.0, "loads.0.t1": 0.25, "loads.0.t2": None},
              "6.4.7 Spaghetti: ramp-constant tip load"),
    "6_4_9": ("forced-spaghetti-moment", ("linear", "cc"), {}, "6.4.9 Spaghetti: tip moment"),
    "6_4_11": ("forced-reverse-spaghetti-ramp-ramp", ("linear", "cc"), {}, "6.4.11 Reverse spaghetti: accelerated, ramp-ramp load"),
    "6_4_13": ("forced-repositional-extrusion", ("linear", "cc"), {}, "6.4.13 Low-frequency extrusion, finite-duration load"),
    "6_4_14": ("forced-repositional-extrusion", ("linear", "cc"), {"motion.c0": 1.4},
               "6.4.14 Low-frequency extrusion, doubled speed"),
    "6_4_16": ("forced-repositional-retraction", ("linear", "cc"), {}, "6.4.16 Low-frequency retraction, ramp-ramp load"),
    "6_4_18": ("forced-repositional-extrusion-fast", ("linear", "cc"), {}, "6.4.18 High-frequency extrusion t0 = 0.4 s"),
    "6_4_20": ("forced-repositional-retraction-fast", ("linear", "cc"), {},
               "6.4.20 High-frequency retraction, finite-duration load"),
    "6_4_22": ("forced-repositional-retraction-fast", ("linear", "cc"), {"loads.0.history": "ramp-constant", "loads.0.t1": 0.02},
               "6.4.22 High-frequency retraction, ramp-constant load"),
    "6_5_1": ("parametric-067", ("linear", "cc"), {}, "6.5.1 Periodic length, sqrt(omega/2omega1) = 0.67"),
    "6_5_3": ("parametric-100", ("linear", "cc"), {}, "6.5.2/6.5.3 Periodic length, sqrt(omega/2omega1) = 1.0"),
    "6_5_5": ("parametric-170", ("linear", "cc"), {}, "6.5.4/6.5.5 Periodic length, sqrt(omega/2omega1) = 1.7"),
}


def figure(fid: str, damping: Optional[str] = None, runner: Optional[Runner] = None, path=None, ax=None):
    """Figure `fid` ("6_3_1", "6.3.1", ...: see FIGURES) as compare_formulations draws it.
    damping="none" runs it without the example's damping (docs/sliding-studies.md
    compares both)."""
    key = fid.replace(".", "_")
    if key not in FIGURES:
        raise KeyError(f"no figure {fid!r}; available: {', '.join(FIGURES)}")
    example, forms, overrides, title = FIGURES[key]
    if damping == "none":
        title += " (undamped)"
    return compare_formulations(example, forms, damping=damping, overrides=overrides, runner=runner, path=path, ax=ax,
                                title=title)


def _make(fid: str):
    def f(damping: Optional[str] = None, runner: Optional[Runner] = None, path=None, ax=None):
        return figure(fid, damping=damping, runner=runner, path=path, ax=ax)

    example, forms, overrides, title = FIGURES[fid]
    f.__name__ = f.__qualname__ = f"figure_{fid}"
    f.__doc__ = (f"{title}: example {example!r}, formulations {', '.join(forms)}"
                 + (f", overrides {overrides}" if overrides else "") + ". See figure().")
    return f


for _fid in FIGURES:
    globals()[f"figure_{_fid}"] = _make(_fid)
del _fid


def save_all(outdir, figures: Optional[Iterable[str]] = None, damping: Optional[str] = None,
             runner: Optional[Runner] = None, fmt: str = "png") -> List[str]:
    """Writes every figure of FIGURES (or those in `figures`) to outdir/figure_<id>.<fmt>
    and the load histories of the forced examples to outdir/loads_<example>.<fmt>;
    returns the paths written."""
    outdir = os.fspath(outdir)
    os.makedirs(outdir, exist_ok=True)
    paths = []
    ids = [f.replace(".", "_") for f in figures] if figures is not None else list(FIGURES)
    suffix = "_undamped" if damping == "none" else ""
    for fid in ids:
        p = os.path.join(outdir, f"figure_{fid}{suffix}.{fmt}")
        figure(fid, damping=damping, runner=runner, path=p)
        paths.append(p)
    for example in sorted({FIGURES[f][0] for f in ids if FIGURES[f][0].startswith("forced-")}):
        p = os.path.join(outdir, f"loads_{example}.{fmt}")
        plot_load_history(example, path=p)
        paths.append(p)
    return paths


__all__ = ["FIGURES", "cli_runner", "compare_formulations", "figure", "run_formulations", "save_all"] + [
    f"figure_{f}" for f in FIGURES]


def main(argv=None) -> int:
    """python tools/dissertation_figures.py OUTDIR: every chapter 6 figure (save_all). The
    docs gallery is tools/make_gallery.py."""
    p = argparse.ArgumentParser(prog="python tools/dissertation_figures.py",
                                description="Write the chapter 6 figures (the docs gallery: tools/make_gallery.py).")
    p.add_argument("outdir", help="directory for the chapter 6 figures (save_all)")
    a = p.parse_args(argv)
    for path in save_all(a.outdir):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
