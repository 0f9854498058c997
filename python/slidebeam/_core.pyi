"""slidebeam native core (use the 'slidebeam' package).

Type stubs of the pybind11 module built from bindings/module.cpp and
bindings/modal_bindings.cpp (generated with pybind11-stubgen 3.0.0, then curated:
plain float/int arguments, the dicts the solvers return as TypedDicts, one-line
docstrings). tests/python/test_stubs.py runs mypy.stubtest on this file."""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, List, Optional, TypedDict, Union

import numpy
import numpy.typing

_Array = numpy.typing.NDArray[numpy.float64]
_IntArray = numpy.typing.NDArray[numpy.int32]
_Point = numpy.typing.ArrayLike  # two numbers (x, y)
_History = Union[None, dict[str, Any], Callable[[float], float]]
_Dof = Union[str, int]  # "u1", "u2", "theta" or 0, 1, 2

class _StaticOutput(TypedDict):
    load_factor: _Array  # (n,)
    displacements: _Array  # (n, nodes, 3): u1, u2, theta
    iterations: _IntArray  # (n,)
    completed: bool
    interrupted: bool
    message: str
    warnings: List[str]

class _DynamicOutput(TypedDict):
    t: _Array  # (n,)
    displacements: _Array  # (n, nodes, 3)
    velocities: _Array  # (n, nodes, 3)
    accelerations: _Array  # (n, nodes, 3)
    kinetic_energy: _Array  # (n,)
    strain_energy: _Array  # (n,)
    iterations: _IntArray  # (n,)
    completed: bool
    interrupted: bool
    message: str

class _FloquetOutput(TypedDict):
    monodromy: _Array  # (2N, 2N)
    multipliers: numpy.typing.NDArray[numpy.complex128]  # (2N,), sorted by |mu| descending
    spectral_radius: float
    stable: bool
    determinant: float
    liouville_determinant: float
    period: float
    period_tau: float
    convergence_change: float
    steps: int

class _ChartOutput(TypedDict):
    spectral_radius: _Array  # (len(omega_ratios), len(amplitudes)); NaN where not computed
    completed: bool
    message: str

# A native AnalysisError raised by these functions arrives as slidebeam.AnalysisError
# (the package's class, .partial None: the front-end functions set it).

# (columns, rows (n, columns), completed, message): the table the CLI writes to CSV.
_RunOutput = tuple[list[str], _Array, bool, str, bool, list[str]]
_RunOutputWithShape = tuple[list[str], _Array, bool, str, bool, list[str], Optional[dict[str, _Array]], Optional[dict[str, _Array]]]
_RunOutputObserved = tuple[list[str], _Array, bool, str, bool, list[str], Optional[dict[str, _Array]], Optional[dict[str, _Array]],
                           bool]

class InputError(ValueError):
    """Invalid input; the message starts with the field, e.g. 'material.E: must be ... got -1'."""

class Section:
    """Section and material of a planar beam (consistent units)."""

    def __init__(self, E: float, A: float, I: float, rho: float = 0.0) -> None:
        """Young's modulus E, area A, second moment I, density rho (validated: InputError)."""
    @property
    def E(self) -> float:
        """Young's modulus."""
    @property
    def A(self) -> float:
        """Cross-section area."""
    @property
    def I(self) -> float:
        """Second moment of area."""
    @property
    def rho(self) -> float:
        """Mass density (0: massless, statics only)."""

class Model:
    """A planar beam model: nodes, co-rotational beam elements, supports, loads."""

    def __init__(self) -> None:
        """An empty model."""
    def add_node(self, x: float, y: float) -> int:
        """Adds a node at (x, y); returns its index."""
    def add_beam(self, node1: int, node2: int, section: Section, formulation: str = 'cgsm') -> int:
        """Adds a beam element ('cgsm', 'cesm' co-rotational or 'ul' updated Lagrangian); returns its index."""
    def add_straight_beam(self, start: _Point, end: _Point, elements: int, section: Section,
                          formulation: str = 'cgsm') -> list[int]:
        """Meshes a straight beam from start to end with `elements` elements; returns its node indices."""
    def fix(self, node: int, dof: _Dof) -> None:
        """Fixes one DOF ('u1', 'u2', 'theta' or 0, 1, 2) of a node."""
    def clamp(self, node: int) -> None:
        """Fixes all three DOFs of a node."""
    def add_load(self, node: int, fx: float = 0.0, fy: float = 0.0, moment: float = 0.0, history: _History = None) -> None:
        """Adds a nodal load; history: None (proportional to t: the load factor in statics, a ramp F t in dynamics), a dict {'kind': ...} or a callable f(t)."""
    def add_point_mass(self, node: int, mass: float, rotary_inertia: float = 0.0) -> None:
        """Adds a point mass (and rotary inertia) at a node."""
    def add_spring(self, node: int, dof: _Dof, stiffness: float, damping: float = 0.0) -> None:
        """Adds a grounded spring (and dashpot) on one DOF of a node."""
    def add_truss(self, node1: int, node2: int, E: float, A: float, rho: float = 0.0, lumped_mass: bool = False) -> int:
        """Adds a co-rotational truss element; returns its index."""
    def set_mass_model(self, model: str, rotary_inertia: bool = False) -> None:
        """Beam mass model: 'corotational', 'conventional' or 'lumped'."""
    def set_rayleigh_damping(self, alpha: float, beta: float) -> None:
        """Rayleigh damping C = alpha M + beta K."""
    def set_gravity(self, acceleration: _Point, history: _History = None) -> None:
        """Gravity acceleration (g1, g2) with an optional time history."""
    @property
    def num_nodes(self) -> int:
        """Number of nodes."""
    @property
    def num_elements(self) -> int:
        """Number of beam elements."""
    @property
    def nodes(self) -> _Array:
        """(nodes, 2) reference coordinates."""

def solve_static(model: Model, increments: int = 10, load_factor: float = 1.0, newton: str = 'full',
                 energy_tolerance: float = 1e-14, residual_tolerance: float = 1e-06, max_iterations: int = 0,
                 max_cutbacks: int = 10, absolute_energy_tolerance: float = 0.0,
                 energy_residual: str = 'current', control: str = 'load', arc_length: float = 0.0, max_steps: int = 0,
                 branch_check: bool = True) -> _StaticOutput:
    """Load-control or arc-length Newton-Raphson; the converged states as arrays (use slidebeam.solve_static)."""

def solve_dynamic(model: Model, dt: float, t_end: float, integrator: str = 'newmark', rho_inf: float = 1.0,
                  beta: float = 0.25, gamma: float = 0.5, newton: str = 'full', energy_tolerance: float = 1e-14,
                  residual_tolerance: float = 1e-06, max_iterations: int = 0, max_cutbacks: int = 4, record_every: int = 1,
                  u0: _Point | None = None, v0: _Point | None = None, absolute_energy_tolerance: float = 0.0,
                  energy_residual: str = 'current') -> _DynamicOutput:
    """Newmark or generalized-alpha time integration; the recorded states (use slidebeam.solve_dynamic)."""

def run_case_text(text: str, source: str = 'case') -> _RunOutput:
    """Parses and runs a TOML case (GIL released, Ctrl-C polled); returns (columns, rows, completed, message, interrupted, warnings)."""

def run_case_text_with_shape(text: str, source: str = 'case') -> _RunOutputWithShape:
    """As run_case_text, plus the nodal shape: None, or with [output] shape = true {"x", "y", "theta", "u1", "u2"[, "x1", "x2"]: (rows, nodes) arrays}, and the element forces: None, or with [output] forces = true {"N1", "V1", "M1", "N2", "V2", "M2": (rows, elements) arrays}."""

def run_case_text_observed(text: str, source: str, progress: Callable[[dict[str, float]], Any]) -> _RunOutputObserved:
    """As run_case_text_with_shape, calling progress(row dict) at most every 0.1 s (False stops the run); the last entry: stopped by it."""

def run_sliding_case_text_observed(text: str, source: str, L: Callable[[float], float], V: Callable[[float], float],
                                   dV: Callable[[float], float], progress: Callable[[dict[str, float]], Any]) -> _RunOutputObserved:
    """As run_sliding_case_text_with_shape, with the progress callable of run_case_text_observed."""

def run_sliding_case_text(text: str, source: str, L: Callable[[float], float], V: Callable[[float], float],
                          dV: Callable[[float], float]) -> _RunOutput:
    """Runs a [sliding] case with the axial motion L(t), V(t), dV/dt(t) given by Python callables."""

def run_sliding_case_text_with_shape(text: str, source: str, L: Callable[[float], float], V: Callable[[float], float],
                                     dV: Callable[[float], float]) -> _RunOutputWithShape:
    """As run_sliding_case_text, plus the nodal shape and the element forces (see run_case_text_with_shape)."""

def validate_case_text(text: str, source: str = 'case') -> int:
    """Validates a TOML case without running it; returns the number of free DOFs (modes for Galerkin)."""

def modes_case_text(text: str, source: str = 'case', count: int = 6, time: Optional[float] = None, unloaded: bool = False,
                    method: str = 'auto', loaded: bool = False) -> dict[str, Any]:
    """The lowest modes of a TOML case (io/case_modes.hpp): omega2, omega, frequency, period (k,), stability (k str),
    shapes (k, nodes, 3), nodes (nodes, 2), displacement (nodes, 3), state, method, model, free_dofs, error_bound (k,)."""

def examples() -> list[tuple[str, str]]:
    """(name, TOML text) of every built-in example."""

def cli_main(argv: Sequence[str]) -> int:
    """Runs the command-line program with argv (argv[0] is the program name); returns the exit code."""

class GalerkinCaseModel:
    """A Galerkin case as the first-order system y = [q, dq/dt] in t [s] (modal/galerkin_first_order.hpp)."""
    def __init__(self, text: str, source: str = 'case') -> None: ...
    def rhs(self, t: float, y: _Array) -> _Array: ...
    def jacobian(self, t: float, y: _Array) -> _Array: ...
    def tip_deflection(self, y: _Array) -> float: ...
    @property
    def y0(self) -> _Array: ...
    @property
    def modes(self) -> int: ...
    @property
    def nonlinear(self) -> bool: ...
    @property
    def t_start(self) -> float: ...
    @property
    def t_end(self) -> float: ...
    @property
    def output_dt(self) -> float: ...
    @property
    def rtol(self) -> float: ...
    @property
    def atol(self) -> float: ...
    @property
    def time_scale(self) -> float: ...
    @property
    def L0(self) -> float: ...

def first_natural_frequency(E: float, I: float, rho: float, A: float, L0: float, support: str = 'cantilever') -> float:
    """omega1_bar = beta_1^2 sqrt(EI / (rho A)) / L0^2 [rad/s] ('cantilever' or 'clamped-clamped')."""

def floquet(E: float, I: float, rho: float, A: float, L0: float, a: float, omega: float, modes: int = 4,
            support: str = 'cantilever', damping: str = 'none', zeta: Sequence[float] = [], rtol: float = 1e-10,
            atol: float = 1e-12, tolerance: float = 1e-06, convergence_check: bool = False) -> _FloquetOutput:
    """Floquet multipliers of the linear Galerkin sliding beam under L = L0 (1 - a cos omega t) (6.5.1)."""

def stability_chart(E: float, I: float, rho: float, A: float, L0: float, omega_ratios: Sequence[float],
                    amplitudes: Sequence[float], modes: int = 4, support: str = 'cantilever', damping: str = 'none',
                    zeta: Sequence[float] = [], rtol: float = 1e-08, atol: float = 1e-10) -> _ChartOutput:
    """Spectral radius on the grid omega_ratios x amplitudes: (len(omega_ratios), len(amplitudes)), NaN from a failed point on."""
