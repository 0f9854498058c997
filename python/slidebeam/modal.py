"""Eigenfrequencies and mode shapes of a case (issue #18, docs/modes.md): the small
vibrations K phi = omega^2 M phi about a state, with K the tangent there (a static frame
case: its final loaded equilibrium, geometric stiffness included; a sliding case: the
beam frozen at the free length L(t), V = 0).

    import slidebeam as sb
    m = sb.modes("tests/io/cases/column_modes.toml", count=3)
    m.frequency          # (3,) Hz
    m.shapes[0]          # (nodes, 3): u1, u2, theta of mode 1, mass-normalized

The computation is native (include/slidebeam/io/case_modes.hpp); this module only wraps
its arrays.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple, Union

import numpy as np

from . import _core
from .cases import _case_text

#: Units of the arrays of Modes (SI when the case is in SI; otherwise the case's own system).
UNITS: Dict[str, str] = {
    "omega2": "rad^2/s^2",
    "omega": "rad/s",
    "frequency": "Hz",
    "period": "s",
    "error_bound": "rad^2/s^2",
    "shapes": "mass-normalized: phi^T M phi = 1 (length / sqrt(mass) for u1, u2; 1/sqrt(mass) for theta)",
    "nodes": "length",
    "displacement": "length (u1, u2), rad (theta)",
}


@dataclass
class Modes:
    """The lowest modes of a case, ascending in omega^2.

    omega2, omega, frequency, period: (k,) arrays [rad^2/s^2, rad/s, Hz, s]; an unstable
    mode (omega^2 < 0: the state is past a buckling load) has omega, frequency and period
    NaN and stability "unstable"; a mode with |omega^2| <= its error bound is "neutral"
    (a rigid-body mode, a state at a stability limit, or a mesh so fine that round-off
    swamps it). error_bound: (k,) the residual bound on the error of omega2 [rad^2/s^2] (its
    round-off floor: large for very fine or slender meshes).
    shapes: (k, nodes, 3) mode shapes (u1, u2, theta per node; supports 0), mass-normalized.
    nodes: (nodes, 2) reference coordinates (sliding cases: the channel frame, along J1).
    displacement: (nodes, 3) the state the modes are about. state: that state in words;
    method: "dense" or the sparse solver and its shift; model: "frame" or "sliding"."""

    omega2: np.ndarray
    omega: np.ndarray
    frequency: np.ndarray
    period: np.ndarray
    stability: List[str]
    shapes: np.ndarray
    nodes: np.ndarray
    displacement: np.ndarray
    state: str
    method: str
    model: str
    free_dofs: int
    error_bound: np.ndarray
    dofs: Tuple[str, str, str] = ("u1", "u2", "theta")
    units: Dict[str, str] = field(default_factory=lambda: dict(UNITS))

    def __len__(self) -> int:
        return len(self.omega2)

    @property
    def unstable(self) -> np.ndarray:
        """Boolean (k,): the modes with omega^2 < 0 beyond round-off."""
        return np.array([s == "unstable" for s in self.stability], dtype=bool)

    def shape(self, mode: int, dof: str) -> np.ndarray:
        """(nodes,) one DOF of one mode, `mode` counted from 1 as the CLI prints it."""
        if not 1 <= mode <= len(self):
            raise _core.InputError(f"mode: must be in 1..{len(self)}, got {mode}")
        if dof not in self.dofs:
            raise _core.InputError(f"dof: '{dof}' is not one of {', '.join(self.dofs)}")
        return self.shapes[mode - 1, :, self.dofs.index(dof)]


def modes(case: Union[str, os.PathLike, dict], count: int = 6, time: Optional[float] = None, unloaded: bool = False,
          method: str = "auto", loaded: bool = False) -> Modes:
    """The `count` lowest modes of a case (a path, a built-in example name, TOML text or a
    case dict, as run_case): a static frame case about its loaded equilibrium
    (`unloaded=True`: the undeformed state), a dynamic frame case about its initial state,
    a sliding case frozen at L(`time`) (default: analysis.t_start), straight, or with
    `loaded=True` in static equilibrium under its gravity and [initial] tip preload.
    `method`: "auto" (dense up to 2000 free DOFs, sparse shift-invert above), "dense" or
    "sparse".

    Raises InputError for bad input (a free DOF without mass names it) and AnalysisError
    when the static analysis before it fails."""
    text, source = _case_text(case)
    r = _core.modes_case_text(text, source, int(count), None if time is None else float(time), bool(unloaded), method,
                               bool(loaded))
    return Modes(omega2=np.asarray(r["omega2"]), omega=np.asarray(r["omega"]), frequency=np.asarray(r["frequency"]),
                 period=np.asarray(r["period"]), stability=list(r["stability"]), shapes=np.asarray(r["shapes"]),
                 nodes=np.asarray(r["nodes"]), displacement=np.asarray(r["displacement"]), state=r["state"],
                 method=r["method"], model=r["model"], free_dofs=int(r["free_dofs"]),
                 error_bound=np.asarray(r["error_bound"]))
