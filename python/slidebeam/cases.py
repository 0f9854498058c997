"""Running cases (files, dicts, built-in examples) and static analyses from Python; the
case dicts of the examples and their variants (case_with), and the load histories a case
names (history_value)."""
from __future__ import annotations

import copy
import os
from typing import List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _core
from .progress import Progress, observer, span_of, stopped_message
from ._toml import dumps, loads
from .results import AnalysisError, DynamicResult, StaticResult, Table, front_end, interrupted, warn_balances


def _case_text(case: Union[str, os.PathLike, dict]) -> Tuple[str, str]:
    if isinstance(case, dict):
        return dumps(case), "case"
    if isinstance(case, str) and "\n" in case:  # TOML text (a path or example name has no newline)
        return case, "case"
    path = os.fspath(case)
    if not os.path.exists(path):
        for name, text in _core.examples():
            if name == path:
                return text, name
        raise _core.InputError(f"case: no such case file or built-in example '{path}'")
    with open(path, "rb") as f:
        data = f.read()
    try:
        return data.decode("utf-8"), path
    except UnicodeDecodeError as e:
        raise _core.InputError(f"{path}: the case file is not valid UTF-8 (byte {e.start}: {data[e.start:e.start + 1]!r})") from None


def _no_rows(message: str, *args, **kwargs) -> Table:
    return Table([], np.zeros((0, 0)), False, message)


@front_end(_no_rows)
def run_case(case: Union[str, os.PathLike, dict], progress: Progress = None) -> Table:
    """Runs a case file path, a built-in example name, TOML text (a string with a newline)
    or a case dict (the same keys as a TOML case file) and returns the table the CLI
    writes to CSV. With [output] shape = true (planar frames and sliding beams) the table
    also holds every node's shape at each row: `table.nodal.x`, `.y`, `.theta`, ...
    ((rows, nodes) arrays, slidebeam.results.NodalHistory), and with [output] forces = true
    every element's end section forces: `table.element_forces.N1`, ..., `.M2` ((rows,
    elements) arrays, slidebeam.results.ElementForceHistory).

    progress=True shows a progress bar (tqdm if installed); a callable is called with the
    latest row as a dict {column: value} at most every 0.1 s, and returning False stops the
    run: the table then has the rows so far, `completed` False and a message saying where
    (slidebeam.progress).

    Raises InputError for invalid input and AnalysisError (with `.partial`, the rows
    computed so far) when the analysis stops early; Ctrl-C raises KeyboardInterrupt with
    `.partial`."""
    text, source = _case_text(case)
    call, done = observer(progress, text)
    try:
        if call is None:
            columns, rows, completed, message, stopped, warned, shape, forces = _core.run_case_text_with_shape(text, source)
            by_callback = False
        else:
            columns, rows, completed, message, stopped, warned, shape, forces, by_callback = _core.run_case_text_observed(
                text, source, call)
    finally:
        done()
    table = Table(columns, rows, completed, message, case_text=text, source=source, nodal=shape, element_forces=forces)
    warn_balances(table, warned)
    if by_callback:
        table.completed, table.message = False, stopped_message(table, span_of(text)[0])
        return table
    if stopped:
        raise interrupted(message, table)
    if not completed:
        raise AnalysisError(message, table)
    return table


def validate_case(case: Union[str, os.PathLike, dict]) -> int:
    """Checks a case without running it; returns the number of free DOFs."""
    text, source = _case_text(case)
    return _core.validate_case_text(text, source)


def examples() -> List[Tuple[str, str]]:
    """(name, title) of each built-in example."""
    out = []
    for name, text in _core.examples():
        title = ""
        for line in text.splitlines():
            if line.startswith("title"):
                title = line.split("=", 1)[1].strip().strip('"')
                break
        out.append((name, title))
    return out


def example_text(name: str) -> str:
    """The TOML text of a built-in example."""
    for n, text in _core.examples():
        if n == name:
            return text
    raise _core.InputError(f"example: unknown example '{name}'; available: {', '.join(n for n, _ in _core.examples())}")


# --- the examples as case dicts, and their variants ---------------------------------------

def _examples_dir() -> Optional[str]:
    env = os.environ.get("SLIDEBEAM_EXAMPLES")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    cand = os.path.normpath(os.path.join(here, "..", "..", "examples"))  # a source checkout
    return cand if os.path.isdir(cand) else None


def example_case(name: str) -> dict:
    """The case dict of a built-in example (slidebeam.example_text). Falls back to
    $SLIDEBEAM_EXAMPLES/<name>.toml or the source tree's examples/ when the installed
    module predates the example."""
    try:
        return loads(example_text(name), name)
    except Exception as err:  # InputError: not built into this module
        d = _examples_dir()
        path = os.path.join(d, name + ".toml") if d else None
        if path and os.path.exists(path):
            with open(path, "rb") as f:
                return loads(f.read().decode("utf-8"), path)
        raise err


# Options that belong to one formulation only: dropped when the formulation is overridden
# (the case parser rejects them elsewhere, io/sliding_case.hpp).
_ONLY_FOR = {"strain": ("cc",), "membrane": ("ul", "stretched")}


def case_with(example: str, formulation: Optional[str] = None, damping: Optional[str] = None,
              overrides: Optional[Mapping[str, object]] = None) -> dict:
    """The example's case dict with `formulation` ("linear", "cc", "ul", "stretched"),
    `damping` ("none" removes the [damping] table; None keeps the example's) and dotted
    `overrides` ({"motion.V0": -0.229, "loads.0.history": "ramp-constant"}; a value of
    None deletes the key)."""
    case = copy.deepcopy(example_case(example))
    if formulation is not None:
        s = case.setdefault("sliding", {})
        s["formulation"] = formulation
        for key, forms in _ONLY_FOR.items():
            if formulation not in forms:
                s.pop(key, None)
    if damping == "none":
        case.pop("damping", None)
    elif damping is not None:
        raise ValueError(f"damping: 'none' or None (the example's), got {damping!r}")
    for dotted, value in (overrides or {}).items():
        keys = dotted.split(".")
        node = case
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
        last = keys[-1]
        if isinstance(node, list):
            node[int(last)] = value
        elif value is None:
            node.pop(last, None)
        else:
            node[last] = value
    return case


# --- load histories (fem/load_history.hpp) ---------------------------------------------

def history_value(history: str, t: np.ndarray, t1: float = 0.0, t2: float = 0.0, times=None, values=None) -> np.ndarray:
    """f(t) of a load history by name, as fem/load_history.hpp evaluates it."""
    t = np.asarray(t, dtype=float)
    if history == "constant":
        return (t >= 0.0).astype(float)
    if history == "step":
        return (t >= t1).astype(float)
    if history == "ramp":
        return t / t1
    if history == "ramp-constant":
        return np.clip(t / t1, 0.0, 1.0)
    if history == "ramp-ramp":
        up, down = t / t1, (t2 - t) / (t2 - t1)
        return np.where((t <= 0.0) | (t >= t2), 0.0, np.where(t <= t1, up, down))
    if history == "rectangular-pulse":
        return ((t >= t1) & (t < t2)).astype(float)
    if history == "finite-duration":
        return ((t >= 0.0) & (t < t1)).astype(float)
    if history == "table":
        return np.interp(t, times, values)
    raise ValueError(f"history: unknown load history {history!r}")


@front_end(lambda message, model, *args, **kwargs: StaticResult.empty(model, message))
def solve_static(model: "_core.Model", increments: int = 10, load_factor: float = 1.0, newton: str = "full",
                 energy_tolerance: float = 1e-14, residual_tolerance: float = 1e-6, max_iterations: int = 0,
                 max_cutbacks: int = 10, absolute_energy_tolerance: float = 0.0,
                 energy_residual: str = "current", control: str = "load", arc_length: float = 0.0,
                 max_steps: int = 0, branch_check: bool = True) -> StaticResult:
    """Static analysis with full or modified Newton-Raphson, by load or arc-length control.

    The loads of `model` are multiplied by the load factor, raised in `increments` equal
    steps to `load_factor` (control="load"), or along the equilibrium path by Crisfield's
    arc-length method (control="arc-length": through limit points and snap-backs, the load
    factor may fall and rise again; `arc_length` the first step's displacement norm, 0: the
    tangent's for the first increment; at most `max_steps` steps, 0: 100 x increments;
    docs/statics.md). `branch_check`: a load increment whose converged displacement points
    against the tangent's prediction (a jump to another equilibrium branch) is cut back;
    with no cutback left it is kept and a BalanceWarning says where (`.warnings`).
    Convergence: relative residual energy `energy_tolerance`
    plus a residual-norm guard `residual_tolerance` (relative to the load), or an absolute
    residual energy below `absolute_energy_tolerance` (0: off). `energy_residual`: the
    energy test multiplies the increment with the residual it was solved from ("current")
    or with the residual after the update ("updated", as OpenSees' EnergyIncr). A failing
    increment is halved up to `max_cutbacks` times (default 10; 0 stops at the first
    failure); then AnalysisError is raised with the converged states in `.partial`."""
    r = _core.solve_static(model, increments, load_factor, newton, energy_tolerance, residual_tolerance, max_iterations,
                           max_cutbacks, absolute_energy_tolerance, energy_residual, control, arc_length, max_steps,
                           branch_check)
    result = StaticResult(r["load_factor"], r["displacements"], r["iterations"], r["completed"], r["message"],
                          nodes=np.asarray(model.nodes))
    warn_balances(result, r["warnings"])
    if r["interrupted"]:
        raise interrupted(result.message, result)
    if not result.completed:
        raise AnalysisError(result.message, result)
    return result


@front_end(lambda message, model, *args, **kwargs: DynamicResult.empty(model, message))
def solve_dynamic(model: "_core.Model", dt: float, t_end: float, integrator: str = "newmark", rho_inf: float = 1.0,
                  beta: float = 0.25, gamma: float = 0.5, newton: str = "full", energy_tolerance: float = 1e-14,
                  residual_tolerance: float = 1e-6, max_iterations: int = 0, max_cutbacks: int = 4, record_every: int = 1,
                  u0=None, v0=None, absolute_energy_tolerance: float = 0.0,
                  energy_residual: str = "current") -> DynamicResult:
    """Implicit time integration of the model from rest (or from `u0`, `v0`, arrays of
    shape (nodes, 3)) to `t_end` [s] with step `dt` [s].

    integrator: "newmark" (beta, gamma; default average acceleration, the trapezoidal rule),
    "generalized-alpha" (Chung & Hulbert, spectral radius `rho_inf` in [0, 1]) or
    "energy-conserving" (discrete gradients: T + U kept to the Newton tolerance at any dt
    when undamped and unloaded; `rho_inf` < 1 only removes energy; co-rotational beams with
    the lumped mass, trusses, point masses, springs). Newton:
    "full" or "modified" (tangent kept from the start of the step), residual-energy
    convergence (the tolerances and `energy_residual` as in solve_static). A failing step is halved up to `max_cutbacks` times; then AnalysisError
    (with `.partial`: every recorded state and the last converged one; also when a load
    history callable returns NaN or raises, or the mass matrix is singular). Ctrl-C raises KeyboardInterrupt with `.partial`. Loads follow the
    `history` given to Model.add_load (None: proportional to t, the load factor of
    statics, i.e. a ramp F t; give {"kind": "constant"} for a suddenly applied load)."""
    r = _core.solve_dynamic(model, dt, t_end, integrator, rho_inf, beta, gamma, newton, energy_tolerance, residual_tolerance,
                            max_iterations, max_cutbacks, record_every, u0, v0, absolute_energy_tolerance,
                            energy_residual)
    result = DynamicResult(r["t"], r["displacements"], r["velocities"], r["accelerations"], r["kinetic_energy"],
                           r["strain_energy"], r["iterations"], r["completed"], r["message"],
                          nodes=np.asarray(model.nodes))
    if r["interrupted"]:
        raise interrupted(result.message, result)
    if not result.completed:
        raise AnalysisError(result.message, result)
    return result
