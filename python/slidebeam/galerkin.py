"""The Galerkin sliding-beam model of a case as a first-order system, for outside integrators
(issue #21, docs/galerkin.md "Right-hand side from Python"): y = [q, dq/dt] with t in
seconds, the same model `slidebeam run` integrates (linear (4.1.27)-(4.1.29) or with the
cubic terms of the fourth-order Lagrangian).

    import slidebeam as sb
    from scipy.integrate import solve_ivp
    m = sb.galerkin.model("galerkin-tc02")
    sol = solve_ivp(m.rhs, m.t_span, m.y0, method="Radau", jac=m.jacobian, rtol=1e-8, atol=1e-10)

The right-hand side and its Jacobian are native (include/slidebeam/modal/galerkin_first_order.hpp);
this module only wraps them.
"""
from __future__ import annotations

import os
from typing import Tuple, Union

import numpy as np

from . import _core
from .cases import _case_text

CaseLike = Union[str, os.PathLike, dict]


class GalerkinModel:
    """A Galerkin case (a path, a built-in example name, TOML text or a case dict, as
    run_case) as dy/dt = f(t, y), y = [q (N modal coordinates, nondimensional: eta = x2/L0),
    dq/dt (1/s)], t [s]. Raises InputError for a case that is not a Galerkin case.

    rhs(t, y) and jacobian(t, y) have the signatures scipy.integrate.solve_ivp wants (fun,
    jac); y0 is the case's initial state, t_span its (t_start, t_end), t_eval its output
    times, rtol and atol its rk45 tolerances (which act on q and dq/dtau, tau = time_scale t)."""

    def __init__(self, case: CaseLike):
        text, source = _case_text(case)
        self._native = _core.GalerkinCaseModel(text, source)

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """dy/dt = [dq/dt, d2q/dt2] at (t, y), shape (2N,)."""
        return self._native.rhs(float(t), np.asarray(y, dtype=float))

    def jacobian(self, t: float, y: np.ndarray) -> np.ndarray:
        """d(dy/dt)/dy at (t, y), shape (2N, 2N): [[0, I], [d q_tt/dq, d q_tt/dq_t]]."""
        return self._native.jacobian(float(t), np.asarray(y, dtype=float))

    def tip_deflection(self, y: np.ndarray) -> np.ndarray:
        """x2 at the output point [m] (the tip_deflection column of a run) for a state (2N,)
        or for states as columns (2N, k), as solve_ivp returns them."""
        y = np.asarray(y, dtype=float)
        if y.ndim == 1:
            return np.float64(self._native.tip_deflection(y))
        return np.array([self._native.tip_deflection(y[:, k]) for k in range(y.shape[1])])

    @property
    def modes(self) -> int:
        """N."""
        return self._native.modes

    @property
    def nonlinear(self) -> bool:
        """True for galerkin.model = "nonlinear"."""
        return self._native.nonlinear

    @property
    def y0(self) -> np.ndarray:
        """Initial state [q, dq/dt] (2N,) as the case sets it (initial.tip_deflection or q0, qdot0)."""
        return np.array(self._native.y0)

    @property
    def t_span(self) -> Tuple[float, float]:
        """(t_start, t_end) [s]."""
        return (self._native.t_start, self._native.t_end)

    @property
    def t_eval(self) -> np.ndarray:
        """The output times of a run of the case: t_start + k output_dt up to t_end (and t_end)."""
        t0, t1, dt = self._native.t_start, self._native.t_end, self._native.output_dt
        if not dt > 0:
            raise _core.InputError("analysis.output_dt: the case records every step (output_dt = 0); pass your own t_eval")
        n = int(np.floor((t1 - t0) / dt * (1 + 1e-12)))
        t = t0 + dt * np.arange(n + 1)
        return t if t[-1] >= t1 - 1e-12 * max(1.0, abs(t1)) else np.append(t, t1)

    @property
    def rtol(self) -> float:
        """analysis.rtol of the case."""
        return self._native.rtol

    @property
    def atol(self) -> float:
        """analysis.atol of the case (on q and dq/dtau)."""
        return self._native.atol

    @property
    def time_scale(self) -> float:
        """c = d tau / dt = sqrt(EI/(rho A)) / L0^2 [1/s] (4.1.24)."""
        return self._native.time_scale

    @property
    def L0(self) -> float:
        """The length scale L0 = L(t_start) [m]."""
        return self._native.L0


def model(case: CaseLike) -> GalerkinModel:
    """The GalerkinModel of a case (parsed once: pass it to rhs and jacobian in a loop)."""
    return GalerkinModel(case)


def _as_model(model_or_case: Union[GalerkinModel, CaseLike]) -> GalerkinModel:
    return model_or_case if isinstance(model_or_case, GalerkinModel) else GalerkinModel(model_or_case)


def rhs(model_or_case: Union[GalerkinModel, CaseLike], t: float, y: np.ndarray) -> np.ndarray:
    """dy/dt of a GalerkinModel or of a case (parsed on every call) at (t, y), y = [q, dq/dt]."""
    return _as_model(model_or_case).rhs(t, y)


def jacobian(model_or_case: Union[GalerkinModel, CaseLike], t: float, y: np.ndarray) -> np.ndarray:
    """d(dy/dt)/dy of a GalerkinModel or of a case (parsed on every call) at (t, y)."""
    return _as_model(model_or_case).jacobian(t, y)
