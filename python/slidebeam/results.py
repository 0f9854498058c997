"""Result containers: named numpy columns, nodal states, and the partial result an
AnalysisError carries when a run stops early; `front_end`, the one place that gives every
failure of a front-end function its type (InputError or AnalysisError with `.partial`).

Every run's result is a `Result` (Table from run_case / SlidingBeam.run / sweeps,
StaticResult from solve_static, DynamicResult from solve_dynamic) with one interface:
`t` (time, or load factor of a static run), columns by name (`result["tip_u2"]`,
`result.columns`), `nodal` (the whole shape at the saved rows, NodalHistory),
`element_forces` (the end section forces of every element, ElementForceHistory), `to_table()`,
`to_pandas()`, `to_xarray()` (units as attributes) and `save()` (slidebeam.load reads it
back). Every plot and animation of slidebeam.plot takes any of them."""
from __future__ import annotations

import functools
import importlib
import os
import re
import warnings
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from . import _resultfile
from ._toml import loads


class Result:
    """The interface every run's result has (Table, StaticResult, DynamicResult): see the
    module docstring. Subclasses give `to_table()`; the rest is defined from it."""

    # `columns` and `t` are attributes or properties of each subclass (a property here
    # would shadow the fields of the dataclasses).

    def to_table(self) -> "Table":  # pragma: no cover - every subclass overrides it
        raise NotImplementedError

    def __getitem__(self, name: str) -> np.ndarray:
        return self.to_table()[name]

    @property
    def has_nodal(self) -> bool:
        """Whether the result holds the nodal shape of its rows (see `nodal`)."""
        return self.to_table()._nodal is not None

    @property
    def nodal(self) -> "NodalHistory":
        """The whole shape at the saved rows: NodalHistory of (rows, nodes) arrays x, y,
        theta, u1, u2 (and x1, x2 for sliding beams). Runs of solve_static/solve_dynamic
        always have it; case runs when the case says [output] shape = true
        (SlidingBeam.run(..., shape=True))."""
        nod = self.to_table()._nodal
        if nod is None:
            raise ValueError("result: this run recorded no nodal shape; set [output] shape = true in its case "
                             "(SlidingBeam.run(..., shape=True)); solve_static/solve_dynamic results always have it")
        return nod

    @property
    def has_element_forces(self) -> bool:
        """Whether the result holds the element forces of its rows (see `element_forces`)."""
        return self.to_table()._forces is not None

    @property
    def element_forces(self) -> "ElementForceHistory":
        """The section forces at both ends of every element at the saved rows:
        ElementForceHistory of (rows, elements) arrays N1, V1, M1, N2, V2, M2 (co-rotated
        element axes; docs/case-files.md "Element forces"). Case runs record them when the
        case says [output] forces = true (SlidingBeam.run(..., forces=True))."""
        forces = self.to_table()._forces
        if forces is None:
            raise ValueError("result: this run recorded no element forces; set [output] forces = true in its case "
                             "(SlidingBeam.run(..., forces=True))")
        return forces

    def to_pandas(self):
        """A pandas DataFrame of the columns (pandas must be installed); the nodal shape is
        `result.nodal.to_pandas()` (long format)."""
        tab = self.to_table()
        pd = optional_module("pandas", f"{type(self).__name__}.to_pandas")
        return pd.DataFrame(tab.data, columns=tab.columns)

    def to_xarray(self):
        """An xarray Dataset (xarray must be installed): every column a variable along the
        row dimension (named as the independent column, t or load_factor), the nodal shape
        (when recorded) as variables over (row, node), units in each variable's attrs."""
        tab = self.to_table()
        xr = optional_module("xarray", f"{type(self).__name__}.to_xarray")
        dim = independent_column(tab.columns)
        si = uses_si_units(tab.columns)
        data_vars = {c: ((dim,), tab[c], {"units": column_unit(c, si)}) for c in tab.columns if c != dim}
        coords = {dim: (dim, tab[dim], {"units": column_unit(dim, si)})}
        if tab._nodal is not None:
            nod = tab._nodal
            coords["node"] = ("node", nod.node)
            for f in nod.fields:
                data_vars[f] = ((dim, "node"), getattr(nod, f), {"units": nod.units[f], "long_name": NODAL_DESCRIPTIONS[f]})
        if tab._forces is not None:
            forces = tab._forces
            coords["element"] = ("element", forces.element)
            for f in FORCE_FIELDS:
                data_vars[f] = ((dim, "element"), getattr(forces, f), {"units": forces.units[f], "long_name": FORCE_DESCRIPTIONS[f]})
        attrs = {"completed": int(tab.completed), "message": tab.message, "source": tab.source, "case_text": tab.case_text}
        return xr.Dataset(data_vars, coords=coords, attrs=attrs)

    def save(self, path) -> str:
        """Writes the result to .npz or .h5 (slidebeam.load reads it back)."""
        return write_result(self, path)


def independent_column(columns: List[str]) -> str:
    """"t" or "load_factor" (the first column of every run), else the first column."""
    for c in ("t", "load_factor"):
        if c in columns:
            return c
    return columns[0] if columns else "t"


def uses_si_units(columns: List[str]) -> bool:
    """Sliding-beam and Galerkin runs (a free-length column L) are in SI units; frames in
    the model's consistent units."""
    return "L" in columns


_SI_UNITS = {
    "t": "s", "L": "m", "V": "m/s", "dt": "s", "tip_deflection": "m", "tip_x": "m", "tip_y": "m", "energy": "J",
    "kinetic_energy": "J", "strain_energy": "J", "gravity_energy": "J", "external_work": "J", "damping_work": "J",
    "drive_force": "N", "drive_power": "W", "load_power": "W", "damping_power": "W", "exit_f1": "N", "exit_f2": "N",
    "exit_moment": "N m",
}


def column_unit(column: str, si: bool) -> str:
    """The unit of a column by its name: SI names for sliding and Galerkin runs; frames
    (consistent model units) say "length", "force", ... of the model's system."""
    if column in ("iterations", "steps", "load_factor") or (column.startswith("q") and column[1:].isdigit()):
        return "1"
    if column.endswith(("_theta", "_r1", "_r2", "_r3")):
        return "rad"
    if column.endswith(("_vtheta",)):
        return "rad/s"
    if column.endswith(("_atheta",)):
        return "rad/s^2"
    if si:
        if column in _SI_UNITS:
            return _SI_UNITS[column]
        if column.startswith("tip_u") or column.startswith("tip_d"):
            return "m"
        return ""
    if column == "t" or column == "dt":
        return "s"
    if column.endswith(("_u1", "_u2", "_u3")):
        return "length"
    if column.endswith(("_v1", "_v2")):
        return "length/s"
    if column.endswith(("_a1", "_a2")):
        return "length/s^2"
    if column.endswith("_moment"):
        return "force length"
    if column.endswith(("_f1", "_f2")):
        return "force"
    if column.endswith(("energy", "_work")):
        return "force length"
    return ""


NODAL_FIELDS = ("x", "y", "theta", "u1", "u2", "x1", "x2")
NODAL_DESCRIPTIONS = {
    "x": "global x of the node",
    "y": "global y of the node",
    "theta": "rotation of the section from its undeformed orientation",
    "u1": "displacement along axis 1 (frames: global x; sliding beams: J1 at the mesh point)",
    "u2": "displacement along axis 2 (frames: global y; sliding beams: J2)",
    "x1": "position along the channel axis J1 from the exit",
    "x2": "position across the channel (J2)",
}


class NodalHistory:
    """The whole shape at the saved rows of a run: (rows, nodes) numpy arrays.

    x, y: global position of each node; theta: rotation of its section from the
    undeformed orientation [rad] (a plane rotation: the same in the channel and the global
    frame); u1, u2: the displacement DOFs (frames: global axes; sliding beams: channel axes
    J1, J2 at the mesh point s_k = k L(t)/n, so the last node's are the tip_u1, tip_u2
    columns); x1, x2 (sliding beams, None otherwise): position in the channel frame, x1
    along J1 from the exit (node 0 sits there). time: the rows' t (or load factor),
    node: 0..nodes-1, units: field -> unit (SI for sliding beams, the model's for frames)."""

    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    u1: np.ndarray
    u2: np.ndarray
    x1: Optional[np.ndarray]
    x2: Optional[np.ndarray]

    def __init__(self, time, arrays: Dict[str, np.ndarray], time_name: str = "t", si: bool = True):
        self.time = np.asarray(time, dtype=float)
        self.time_name = time_name
        for f in NODAL_FIELDS:
            a = arrays.get(f)
            setattr(self, f, None if a is None else np.asarray(a, dtype=float).reshape(len(self.time), -1))
        for f in ("x", "y", "theta", "u1", "u2"):
            if getattr(self, f) is None:
                raise ValueError(f"nodal: field {f!r} is missing")
        length = "m" if si else "length"
        self.units = {f: ("rad" if f == "theta" else length) for f in self.fields}
        self.units[time_name] = "s" if time_name == "t" else "1"

    @property
    def fields(self) -> List[str]:
        return [f for f in NODAL_FIELDS if getattr(self, f) is not None]

    @property
    def in_channel(self) -> bool:
        """A sliding beam's shape (channel-frame x1, x2 present)."""
        return self.x1 is not None

    @property
    def node(self) -> np.ndarray:
        return np.arange(self.x.shape[1])

    @property
    def nodes(self) -> int:
        return int(self.x.shape[1])

    def __len__(self) -> int:
        return int(self.x.shape[0])

    def __repr__(self) -> str:
        return f"NodalHistory({len(self)} rows x {self.nodes} nodes, fields={self.fields})"

    def arrays(self) -> Dict[str, np.ndarray]:
        return {f: getattr(self, f) for f in self.fields}

    def rows(self, index) -> "NodalHistory":
        """The same history at the rows `index` (a slice, an index array or a boolean mask)."""
        idx = np.arange(len(self))[index]
        return NodalHistory(self.time[idx], {f: a[idx] for f, a in self.arrays().items()}, self.time_name,
                            self.units["x"] == "m")

    def to_pandas(self):
        """A long DataFrame: one line per row and node (time, node, x, y, theta, ...), as the
        CLI's <stem>-shape.csv."""
        pd = optional_module("pandas", "NodalHistory.to_pandas")
        n, k = len(self), self.nodes
        out = {self.time_name: np.repeat(self.time, k), "node": np.tile(self.node, n)}
        out.update({f: a.reshape(-1) for f, a in self.arrays().items()})
        return pd.DataFrame(out)

    def to_xarray(self):
        """An xarray Dataset over (time, node) with units in the attrs."""
        xr = optional_module("xarray", "NodalHistory.to_xarray")
        dim = self.time_name
        data_vars = {f: ((dim, "node"), a, {"units": self.units[f], "long_name": NODAL_DESCRIPTIONS[f]})
                     for f, a in self.arrays().items()}
        coords = {dim: (dim, self.time, {"units": self.units[dim]}), "node": ("node", self.node)}
        return xr.Dataset(data_vars, coords=coords)


FORCE_FIELDS = ("N1", "V1", "M1", "N2", "V2", "M2")
FORCE_DESCRIPTIONS = {
    "N1": "axial force at end 1 along the element chord e1 (tension > 0)",
    "V1": "shear force at end 1 along e2 (e1 turned +90 degrees)",
    "M1": "bending moment at end 1 (counter-clockwise > 0)",
    "N2": "axial force at end 2 along the element chord e1 (tension > 0)",
    "V2": "shear force at end 2 along e2 (e1 turned +90 degrees)",
    "M2": "bending moment at end 2 (counter-clockwise > 0)",
}


class ElementForceHistory:
    """The section forces at both ends of every element at the saved rows of a run:
    (rows, elements) numpy arrays N1, V1, M1 (end 1) and N2, V2, M2 (end 2).

    Axes: the element's co-rotated local axes at that row, e1 along the deformed chord
    from end 1 to end 2, e2 = e1 turned +90 degrees (sliding beams: in the channel frame).
    At each end N, V are the components along e1, e2 of the force that the part beyond the
    section (towards end 2 and on) exerts on the part before it, M its moment
    (counter-clockwise > 0): N > 0 is tension, M = EI dtheta/ds for small strains. The
    elastic (stiffness) part only: no inertia or damping forces (docs/case-files.md
    "Element forces"). Elements as the model lists them (frames: beams, then trusses;
    sliding beams: 0 at the exit). time: the rows' t (or load factor), element:
    0..elements-1, units: field -> unit (SI for sliding beams, the model's for frames)."""

    N1: np.ndarray
    V1: np.ndarray
    M1: np.ndarray
    N2: np.ndarray
    V2: np.ndarray
    M2: np.ndarray

    def __init__(self, time, arrays: Dict[str, np.ndarray], time_name: str = "t", si: bool = True):
        self.time = np.asarray(time, dtype=float)
        self.time_name = time_name
        for f in FORCE_FIELDS:
            a = arrays.get(f)
            if a is None:
                raise ValueError(f"element_forces: field {f!r} is missing")
            setattr(self, f, np.asarray(a, dtype=float).reshape(len(self.time), -1))
        force, moment = ("N", "N m") if si else ("force", "force length")
        self.units = {f: (moment if f.startswith("M") else force) for f in FORCE_FIELDS}
        self.units[time_name] = "s" if time_name == "t" else "1"

    @property
    def fields(self) -> List[str]:
        return list(FORCE_FIELDS)

    @property
    def element(self) -> np.ndarray:
        return np.arange(self.N1.shape[1])

    @property
    def elements(self) -> int:
        return int(self.N1.shape[1])

    def __len__(self) -> int:
        return int(self.N1.shape[0])

    def __repr__(self) -> str:
        return f"ElementForceHistory({len(self)} rows x {self.elements} elements, fields={self.fields})"

    def arrays(self) -> Dict[str, np.ndarray]:
        return {f: getattr(self, f) for f in FORCE_FIELDS}

    def rows(self, index) -> "ElementForceHistory":
        """The same history at the rows `index` (a slice, an index array or a boolean mask)."""
        idx = np.arange(len(self))[index]
        return ElementForceHistory(self.time[idx], {f: a[idx] for f, a in self.arrays().items()}, self.time_name,
                                   self.units["N1"] == "N")

    def to_pandas(self):
        """A long DataFrame: one line per row and element (time, element, N1, ..., M2), as
        the CLI's <stem>-forces.csv."""
        pd = optional_module("pandas", "ElementForceHistory.to_pandas")
        n, k = len(self), self.elements
        out = {self.time_name: np.repeat(self.time, k), "element": np.tile(self.element, n)}
        out.update({f: a.reshape(-1) for f, a in self.arrays().items()})
        return pd.DataFrame(out)

    def to_xarray(self):
        """An xarray Dataset over (time, element) with units in the attrs."""
        xr = optional_module("xarray", "ElementForceHistory.to_xarray")
        dim = self.time_name
        data_vars = {f: ((dim, "element"), a, {"units": self.units[f], "long_name": FORCE_DESCRIPTIONS[f]})
                     for f, a in self.arrays().items()}
        coords = {dim: (dim, self.time, {"units": self.units[dim]}), "element": ("element", self.element)}
        return xr.Dataset(data_vars, coords=coords)


class Table(Result):
    """A result table: named columns (numpy arrays) of equal length, as the CLI writes
    to CSV (`load_factor`, `tip_u1`, `tip_u2`, `tip_theta`, `iterations`, ...).

    case_text: the TOML text of the case that produced the run (run_case, SlidingBeam.run
    and sweeps set it; "" otherwise), source: its name. save(path) writes all of it to
    .npz or .h5 (slidebeam.load reads it back)."""

    def __init__(self, columns: List[str], data: np.ndarray, completed: bool = True, message: str = "",
                 case_text: str = "", source: str = "", nodal: Optional[Dict[str, np.ndarray]] = None,
                 element_forces: Optional[Dict[str, np.ndarray]] = None):
        self.columns = list(columns)
        data = np.asarray(data, dtype=float)
        self.data = data.reshape(-1, len(self.columns)) if self.columns else data.reshape(0, 0)
        self.completed = bool(completed)
        self.message = message
        self.case_text = case_text
        self.source = source
        self.metadata: Dict[str, object] = {}  # slidebeam.load: version and format of the file
        self.warnings: List[str] = []  # balances violated in a run told to go on (BalanceWarning)
        self._nodal: Optional[NodalHistory] = None
        if nodal is not None:
            self.set_nodal(nodal)
        self._forces: Optional[ElementForceHistory] = None
        if element_forces is not None:
            self.set_element_forces(element_forces)

    def set_nodal(self, nodal) -> None:
        """Attaches the nodal shape of the rows: a NodalHistory, or the dict of (rows, nodes)
        arrays a case run returns ([output] shape = true)."""
        if nodal is None or isinstance(nodal, NodalHistory):
            self._nodal = nodal
        else:
            tc = independent_column(self.columns)
            self._nodal = NodalHistory(self[tc], nodal, tc, uses_si_units(self.columns))
        if self._nodal is not None and len(self._nodal) != len(self):
            raise ValueError(f"nodal: {len(self._nodal)} rows of shapes for a table of {len(self)} rows")

    def set_element_forces(self, forces) -> None:
        """Attaches the element forces of the rows: an ElementForceHistory, or the dict of
        (rows, elements) arrays a case run returns ([output] forces = true)."""
        if forces is None or isinstance(forces, ElementForceHistory):
            self._forces = forces
        else:
            tc = independent_column(self.columns)
            self._forces = ElementForceHistory(self[tc], forces, tc, uses_si_units(self.columns))
        if self._forces is not None and len(self._forces) != len(self):
            raise ValueError(f"element_forces: {len(self._forces)} rows of forces for a table of {len(self)} rows")

    def to_table(self) -> "Table":
        return self

    @property
    def t(self) -> np.ndarray:
        """The independent variable of the rows: time t [s], or the load factor of a static run."""
        return self[independent_column(self.columns)]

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

    def case(self) -> dict:
        """The case dict parsed from case_text (tomllib; {} when there is none)."""
        if not self.case_text:
            return {}
        return loads(self.case_text, self.source or "case")

    def save(self, path) -> str:
        """Writes columns, data, completed, message, case_text, the nodal shape and the
        element forces (when recorded) and the slidebeam version to `path`: .npz (numpy, no pickles) or
        .h5/.hdf5 (h5py). Returns the path."""
        return write_result(self, path)

    def to_csv(self, path: str) -> None:
        """Writes the table as the CLI does (shortest round-trip numbers). The file
        appears complete or not at all: a failed write (a full disk) raises OSError naming
        the path and leaves an existing file as it was."""
        with _resultfile.replaced_atomically(path) as tmp, open(tmp, "w", encoding="utf-8") as f:
            f.write(",".join(self.columns) + "\n")
            for row in self.data:
                f.write(",".join(repr(float(v)) for v in row) + "\n")


def _model_table(result, time_name: str, time, columns: List[str], values: List[np.ndarray], source: str) -> "Table":
    """The Table view of a solve_static / solve_dynamic result: the CLI's column names for
    the last node (tip_*), the nodal shape of every node from the displacements."""
    n = len(time)
    data = np.column_stack([np.asarray(time, dtype=float)] + [np.asarray(v, dtype=float) for v in values]) if n else \
        np.zeros((0, len(columns)))
    tab = Table(columns, data, result.completed, result.message, source=source)
    if result.nodes is not None:
        tab.set_nodal(model_nodal(result, time_name, time))
    return tab


def model_nodal(result, time_name: str, time) -> NodalHistory:
    """NodalHistory of a StaticResult/DynamicResult: x = X + u (global), theta, u1, u2."""
    X = np.asarray(result.nodes, dtype=float).reshape(-1, 2)
    u = np.asarray(result.displacements, dtype=float).reshape(len(time), X.shape[0], 3)
    arrays = {"x": X[:, 0] + u[:, :, 0], "y": X[:, 1] + u[:, :, 1], "theta": u[:, :, 2], "u1": u[:, :, 0], "u2": u[:, :, 1]}
    return NodalHistory(time, arrays, time_name, si=False)


def _node_column(result, name: str):
    """n<k>_u1, n<k>_u2, n<k>_theta of any node (the CLI's [output] nodes columns), or None."""
    m = re.fullmatch(r"n(\d+)_(u1|u2|theta)", name)
    if not m or int(m.group(1)) >= np.asarray(result.displacements).shape[1]:
        return None
    return np.asarray(result.displacements)[:, int(m.group(1)), ("u1", "u2", "theta").index(m.group(2))]


@dataclass
class StaticResult(Result):
    """Converged states of a static analysis.

    load_factor: (n,) load factors; displacements: (n, nodes, 3) with u1, u2, theta per
    node; iterations: Newton iterations of each state. As every Result: columns by name
    (load_factor, tip_u1, tip_u2, tip_theta, iterations, and n<k>_u1 ... of any node),
    `t` (the load factor), `nodal`, to_table(), to_pandas(), to_xarray(), save().
    """

    load_factor: np.ndarray
    displacements: np.ndarray
    iterations: np.ndarray
    completed: bool = True
    message: str = ""
    extra: dict = field(default_factory=dict)
    nodes: Optional[np.ndarray] = None  # (nodes, 2) reference coordinates (solve_static sets them)
    warnings: List[str] = field(default_factory=list)  # checks the run reported and went on (BalanceWarning)

    def tip(self, node: int = -1) -> np.ndarray:
        """(n, 3) history of node `node` (default: the last node): u1, u2, theta."""
        return self.displacements[:, node, :]

    COLUMNS = ["load_factor", "tip_u1", "tip_u2", "tip_theta", "iterations"]

    @property
    def columns(self) -> List[str]:
        return list(self.COLUMNS)

    @property
    def t(self) -> np.ndarray:
        """The load factors (the independent variable of a static run)."""
        return np.asarray(self.load_factor, dtype=float)

    def __len__(self) -> int:
        return len(self.load_factor)

    def __getitem__(self, name: str) -> np.ndarray:
        col = _node_column(self, name)
        return col if col is not None else self.to_table()[name]

    def to_table(self) -> "Table":
        """The Table of the CLI's columns for the last node, with the nodal shape."""
        u = np.asarray(self.displacements, dtype=float).reshape(len(self.load_factor), -1, 3)
        tip = u[:, -1, :] if u.shape[1] else np.zeros((len(self.load_factor), 3))
        return _model_table(self, "load_factor", self.load_factor, self.COLUMNS, [tip[:, 0], tip[:, 1], tip[:, 2], self.iterations],
                            "solve_static")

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
class DynamicResult(Result):
    """Recorded states of a dynamic analysis.

    t: (n,) times; displacements, velocities, accelerations: (n, nodes, 3) with u1, u2,
    theta per node; kinetic_energy, strain_energy: (n,); iterations: Newton iterations of
    the step that reached each state. As every Result: columns by name (t, tip_u1 ...
    tip_atheta of the last node, kinetic_energy, strain_energy, iterations, and n<k>_u1 ...
    of any node), `nodal`, to_table(), to_pandas(), to_xarray(), save()."""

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

    COLUMNS = ["t", "tip_u1", "tip_u2", "tip_theta", "tip_v1", "tip_v2", "tip_vtheta", "tip_a1", "tip_a2", "tip_atheta",
               "kinetic_energy", "strain_energy", "iterations"]

    @property
    def columns(self) -> List[str]:
        return list(self.COLUMNS)

    def __len__(self) -> int:
        return len(self.t)

    def __getitem__(self, name: str) -> np.ndarray:
        col = _node_column(self, name)
        return col if col is not None else self.to_table()[name]

    def to_table(self) -> "Table":
        """The Table of the CLI's columns for the last node, with the nodal shape."""
        n = len(self.t)

        def last(a):
            a = np.asarray(a, dtype=float).reshape(n, -1, 3)
            return a[:, -1, :] if a.shape[1] else np.zeros((n, 3))

        u, v, a = last(self.displacements), last(self.velocities), last(self.accelerations)
        values = [u[:, 0], u[:, 1], u[:, 2], v[:, 0], v[:, 1], v[:, 2], a[:, 0], a[:, 1], a[:, 2], self.kinetic_energy,
                  self.strain_energy, self.iterations]
        return _model_table(self, "t", self.t, self.COLUMNS, values, "solve_dynamic")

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
    """A run that went on past a check it was told to report only: a violated energy
    balance or reach of a sliding beam (analysis.balance_check = "warn"), or a static
    increment kept on another equilibrium branch (branch_check with no cutback left); the
    result's `.warnings` lists them."""


def warn_balances(table, messages) -> None:
    """Attaches the run's warnings to `table` (a Table or StaticResult) and issues each as a BalanceWarning."""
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
        if result._nodal is not None:  # [output] shape = true: datasets nodal_x, nodal_y, ...
            arrays.update({"nodal_" + f: a for f, a in result._nodal.arrays().items()})
        if result._forces is not None:  # [output] forces = true: datasets forces_N1, ...
            arrays.update({"forces_" + f: a for f, a in result._forces.arrays().items()})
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
