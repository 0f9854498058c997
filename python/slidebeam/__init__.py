"""slidebeam: geometrically nonlinear and sliding beams.

A C++17 finite-element engine (co-rotational beams with consistent tangents) driven
from Python. Quick start::

    import slidebeam as sb
    sec = sb.Section(E=1e7, A=1.0, I=1 / 12)          # psi, in^2, in^4
    m = sb.Model()
    nodes = m.add_straight_beam((0, 0), (100, 0), 16, sec, formulation="cgsm")
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fy=833.3333)                 # lb
    res = sb.solve_static(m, increments=10)
    print(res.tip(nodes[-1]))                          # (u1, u2, theta) per load factor
"""
from __future__ import annotations

from ._core import InputError, Model, Section
from ._version import __version__  # noqa: F401  (slidebeam.__version__)
from .results import (AnalysisError, BalanceWarning, DynamicResult, ElementForceHistory, NodalHistory, Result, StaticResult,
                      Table)
from .cases import case_with, example_case, examples, example_text, run_case, solve_dynamic, solve_static, validate_case

__all__ = [
    "AnalysisError",
    "BalanceWarning",
    "DynamicResult",
    "InputError",
    "Model",
    "NodalHistory",
    "ElementForceHistory",
    "Result",
    "Section",
    "StaticResult",
    "Table",
    "case_with",
    "example_case",
    "example_text",
    "examples",
    "run_case",
    "solve_dynamic",
    "solve_static",
    "validate_case",
]

# Parametric-resonance (Floquet) analysis, plots and parameter sweeps (issue #7).
from . import plot, stability, sweep  # noqa: E402  (plot imports matplotlib only when a plot is made)
from .stability import floquet, stability_chart  # noqa: E402

__all__ += ["floquet", "plot", "stability", "stability_chart", "sweep"]

# Finite-element sliding beams (chapters 5 and 6).
from . import sliding  # noqa: E402
from .sliding import SlidingBeam, UserMotion  # noqa: E402

__all__ += ["sliding", "SlidingBeam", "UserMotion"]

# Saving and loading results (.npz, .h5 with h5py), deformed shapes for drawing.
from . import shapes, storage  # noqa: E402
from .storage import load  # noqa: E402

__all__ += ["load", "shapes", "storage"]

# Eigenfrequencies and mode shapes about a state (issue #18, docs/modes.md).
from . import modal  # noqa: E402
from .modal import Modes, modes  # noqa: E402

__all__ += ["modal", "Modes", "modes"]

# The Galerkin model of a case as dy/dt = f(t, y) with its Jacobian, for outside integrators.
from . import galerkin  # noqa: E402

__all__ += ["galerkin"]
