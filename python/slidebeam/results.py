"""Result containers: named numpy columns, nodal states, and the partial result an
AnalysisError carries when a run stops early; `front_end`, the one place that gives every
failure of a front-end function its type (InputError or AnalysisError with `.partial`)."""
from __future__ import annotations

import functools
import importlib
import os
import warnings
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from . import _resultfile
from ._toml import loads


class Table:
    """A result table: named columns (numpy arrays) of equal length, as the CLI writes
    to CSV (`load_factor`, `tip_u1`, `tip_u2`, `tip_theta`, `iterations`, ...).

    case_text: the TOML text of the case that produced the run (run_case, SlidingBeam.run
    and sweeps set it; "" otherwise), source: its name. save(path) writes all of it to
    .npz or .h5 (slidebeam.load reads it back)."""

    def __init__(self, columns: List[str], data: np.ndarray, completed: bool = True, message: str = "",
                 case_text: str = "", source: str = ""):
        self.columns = list(columns)
        data = np.asarray(data, dtype=float)
        self.data = data.reshape(-1, len(self.columns)) if self.columns else data.reshape(0, 0)
        self.completed = bool(completed)
        self.message = message
        self.case_text = case_text
        self.source = source
        self.metadata: Dict[str, object] = {}  # slidebeam.load: version and format of the file
        self.warnings: List[str] = []  # balances violated in a run told to go on (BalanceWarning)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"no column {name!r}; columns are {', '.join(self.columns)}") from None

    def __len__(self) -> int:
        return self.data.shape[0]

    def __repr__(self) -> str:
        return f"Table({len(self)} rows, columns={self.columns})"

    def to_dict(self) -> Dict[str, np.ndarray]:
        return {c: self[c] for c in self.columns}

    def to_pandas(self):
        """A pandas DataFrame of the table (pandas must be installed)."""
        pd = optional_module("pandas", "Table.to_pandas")
        return pd.DataFrame(self.data, columns=self.columns)

    def case(self) -> dict:
        """The case dict parsed from case_text (tomllib; {} when there is none)."""
        if not self.case_text:
            return {}
        return loads(self.case_text, self.source or "case")

    def save(self, path) -> str:
        """Writes columns, data, completed, message, case_text and the slidebeam version
        to `path`: .npz (numpy, no pickles) or .h5/.hdf5 (h5py). Returns the path."""
        return write_result(self, path)

    def to_csv(self, path: str) -> None:
        """Writes the table as the CLI does (shortest round-trip numbers). The file
        appears complete or not at all: a failed write (a full disk) raises OSError naming
        the path and leaves an existing file as it was."""
        with _resultfile.replaced_atomically(path) as tmp, open(tmp, "w", encoding="utf-8") as f:
            f.write(",".join(self.columns) + "\n")
            for row in self.data:
                f.write(",".join(repr(float(v)) for v in row) + "\n")


@dataclass
class StaticResult:
    """Converged states of a static analysis.

    load_factor: (n,) load factors; displacements: (n, nodes, 3) with u1, u2, theta per
    node; iterations: Newton iterations of each state.
    """

    load_factor: np.ndarray
    displacements: np.ndarray
    iterations: np.ndarray
    completed: bool = True
    message: str = ""
    extra: dict = field(default_factory=dict)
    nodes: Optional[np.ndarray] = None  # (nodes, 2) reference coordinates (solve_static sets them)

    def tip(self, node: int = -1) -> np.ndarray:
        """(n, 3) history of node `node` (default: the last node): u1, u2, theta."""
        return self.displacements[:, node, :]

    @classmethod
    def empty(cls, model, message: str = "") -> "StaticResult":
        """No state, the shapes of `model` (the partial result of a run that kept none)."""
        n = model.num_nodes
        return cls(np.zeros(0), np.zeros((0, n, 3)), np.zeros(0, dtype=np.int32), False, message, nodes=np.asarray(model.nodes))

    def save(self, path) -> str:
        """Writes every field to .npz or .h5 (slidebeam.load reads it back)."""
        return write_result(self, path)


class AnalysisError(RuntimeError):
    """The analysis stopped before the end (Newton divergence, singular tangent, a load
    history that turns NaN, a Python callable that raised, ...). `partial` holds every
    state converged before the failure, in the result type the function returns on success
    (a Table, StaticResult, DynamicResult, FloquetResult, StabilityChart or SweepResult;
    empty when nothing converged); the message names the last kept time or load factor.
    The native module raises this class too (`.partial` then set by the front-end function)."""

    def __init__(self, message: str, partial=None):
        super().__init__(message)
        self.partial = partial


def front_end(empty):
    """Decorator of the package's front-end functions (solve_static, solve_dynamic,
    run_case, SlidingBeam.run, floquet, stability_chart, sweep). Bad input arrives as
    InputError (a ValueError) and a failed run as AnalysisError: the native module raises
    slidebeam.AnalysisError for an analysis error that no runner turned into a stopped run,
    and this gives it `.partial = empty(message, *args, **kwargs)`, the function's result
    type holding no state. KeyboardInterrupt (with `.partial`) passes through."""

    def wrap(fn):
        @functools.wraps(fn)
        def run(*args, **kwargs):
            try:
                return fn(*args, **kwargs)
            except AnalysisError as e:
                if e.partial is None:
                    e.partial = empty(str(e), *args, **kwargs)
                raise

        return run

    return wrap


@dataclass
class DynamicResult:
    """Recorded states of a dynamic analysis.

    t: (n,) times; displacements, velocities, accelerations: (n, nodes, 3) with u1, u2,
    theta per node; kinetic_energy, strain_energy: (n,); iterations: Newton iterations of
    the step that reached each state."""

    t: np.ndarray
    displacements: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    kinetic_energy: np.ndarray
    strain_energy: np.ndarray
    iterations: np.ndarray
    completed: bool = True
    message: str = ""
    nodes: Optional[np.ndarray] = None  # (nodes, 2) reference coordinates (solve_dynamic sets them)

    def tip(self, node: int = -1) -> np.ndarray:
        """(n, 3) displacement history of node `node` (default: the last node)."""
        return self.displacements[:, node, :]

    @classmethod
    def empty(cls, model, message: str = "") -> "DynamicResult":
        """No state, the shapes of `model` (the partial result of a run that kept none)."""
        n = model.num_nodes
        z = np.zeros((0, n, 3))
        return cls(np.zeros(0), z, z.copy(), z.copy(), np.zeros(0), np.zeros(0), np.zeros(0, dtype=np.int32), False, message,
                   nodes=np.asarray(model.nodes))

    def save(self, path) -> str:
        """Writes every field to .npz or .h5 (slidebeam.load reads it back)."""
        return write_result(self, path)


def optional_module(name: str, feature: str):
    """Imports the optional dependency `name`, or says which package `feature` needs."""
    try:
        return importlib.import_module(name)
    except ImportError:
        raise ImportError(f"{feature} needs the optional package '{name}': pip install {name}") from None


class BalanceWarning(RuntimeWarning):
    """A run told to go on past a violated balance (analysis.balance_check = "warn"): the
    energy balance or the reach of a sliding beam; the table's `.warnings` lists them."""


def warn_balances(table: "Table", messages) -> None:
    """Attaches the run's balance warnings to `table` and issues each as a BalanceWarning."""
    table.warnings = [str(m) for m in messages]
    for m in table.warnings:
        warnings.warn(m, BalanceWarning, stacklevel=3)


def interrupted(message: str, partial) -> KeyboardInterrupt:
    """The KeyboardInterrupt raised when Ctrl-C stops a run; `.partial` holds the states."""
    exc = KeyboardInterrupt(message or "interrupted")
    exc.partial = partial
    return exc


def _file_contents(result):
    """(kind, arrays, strings, columns) of a result, as _resultfile.write stores them."""
    if isinstance(result, Table):
        arrays = {"data": result.data}
        strings = {"case_text": result.case_text, "source": result.source}
        return "Table", arrays, strings, list(result.columns)
    for kind in ("StaticResult", "DynamicResult"):
        if type(result).__name__ == kind:
            names = _resultfile.ARRAYS[kind]
            arrays = {n: np.asarray(getattr(result, n)) for n in names if getattr(result, n) is not None}
            return kind, arrays, {"case_text": "", "source": ""}, None
    raise TypeError(f"result: cannot save a {type(result).__name__}; expected Table, StaticResult or DynamicResult")


def write_result(result, path) -> str:
    """Writes a Table, StaticResult or DynamicResult to `path` (.npz or .h5/.hdf5); returns
    the path (slidebeam.storage.save; slidebeam.load reads it back)."""
    path = os.fspath(path)
    _resultfile.format_of(path)  # the extension is checked first
    kind, arrays, strings, columns = _file_contents(result)
    return _resultfile.write(path, kind, arrays, strings, columns, result.completed, result.message)
