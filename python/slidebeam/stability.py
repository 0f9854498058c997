"""Parametric resonance of sliding beams: Floquet analysis of the linear Galerkin model
(dissertation chapter 4, (4.1.25)-(4.1.29)) under the periodic axial motion
L(t) = L0 (1 - a cos(omega t)) (6.5.1), section 6.5.

The native code (include/slidebeam/modal/floquet.hpp) integrates the fundamental matrix
of y' = S(tau) y, y = [q; dq/dtau], over one period and returns the monodromy matrix,
its eigenvalues (the Floquet multipliers) and the spectral radius; the motion is stable
iff max |mu| <= 1 + tolerance. The chart abscissa is the dissertation's
omega_ratio = sqrt(omega / (2 omega1_bar)), omega1_bar = beta_1^2 sqrt(EI/(rho A)) / L0^2.

Defaults are the sliding beam of chapters 4 and 6 (E = 68.96 GPa, I = 1.059e-11 m^4,
rho = 3144.3858 kg/m^3, A = 4.3434e-5 m^2) with L0 = 0.525 m (section 6.5).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, Optional, Sequence

import numpy as np

from . import _core
from .results import AnalysisError, front_end

#: The sliding beam of chapters 4 and 6 (SI units) and the initial length of section 6.5.
DISSERTATION_BEAM = {"E": 68.96e9, "I": 1.059e-11, "rho": 3144.3858, "A": 4.3434e-5}
DISSERTATION_L0 = 0.525
#: (omega_ratio, a, verdict of the dissertation's linear analysis) of section 6.5.
DISSERTATION_POINTS = ((0.67, 0.2, "stable"), (1.0, 0.2, "unstable"), (1.7, 0.2, "unstable"))


def _beam(beam: Optional[Dict[str, float]]) -> Dict[str, float]:
    b = dict(DISSERTATION_BEAM)
    if beam:
        unknown = set(beam) - set(b)
        if unknown:
            raise _core.InputError(f"beam: unknown key(s) {sorted(unknown)}; allowed: E, I, rho, A")
        b.update({k: float(v) for k, v in beam.items()})
    return b


def first_natural_frequency(beam: Optional[Dict[str, float]] = None, L0: float = DISSERTATION_L0,
                            support: str = "cantilever") -> float:
    """omega1_bar = beta_1^2 sqrt(EI/(rho A)) / L0^2 [rad/s]."""
    b = _beam(beam)
    return _core.first_natural_frequency(b["E"], b["I"], b["rho"], b["A"], L0, support)


def omega_from_ratio(omega_ratio: float, beam: Optional[Dict[str, float]] = None, L0: float = DISSERTATION_L0,
                     support: str = "cantilever") -> float:
    """omega [rad/s] of (6.5.1) for omega_ratio = sqrt(omega / (2 omega1_bar))."""
    return 2.0 * first_natural_frequency(beam, L0, support) * float(omega_ratio) ** 2


@dataclass
class FloquetResult:
    """monodromy: (2N, 2N) state-transition matrix over one period (state [q; dq/dtau]);
    multipliers: (2N,) complex, sorted by |mu| descending; spectral_radius = max |mu|;
    determinant and liouville_determinant (exp of the integrated trace, closed form) agree
    to the integration tolerance; period in seconds, period_tau in tau (4.1.24)."""

    monodromy: np.ndarray
    multipliers: np.ndarray
    spectral_radius: float
    stable: bool
    determinant: float
    liouville_determinant: float
    period: float
    period_tau: float
    convergence_change: float
    steps: int
    omega: float
    a: float
    extra: dict = field(default_factory=dict)
    message: str = ""  # why the analysis failed (the .partial of an AnalysisError)

    @classmethod
    def empty(cls, message: str = "", omega: float = float("nan"), a: float = float("nan")) -> "FloquetResult":
        """No multipliers (spectral_radius NaN, stable False): a failed analysis's partial result."""
        nan = float("nan")
        return cls(np.zeros((0, 0)), np.zeros(0, dtype=complex), nan, False, nan, nan, nan, nan, nan, 0, omega, a,
                   message=message)


def _failed_floquet(message, omega_ratio=None, a=float("nan"), *, omega=None, **kwargs) -> FloquetResult:
    return FloquetResult.empty(message, float(omega) if omega is not None else float("nan"), float(a))


@front_end(_failed_floquet)
def floquet(omega_ratio: Optional[float], a: float, *, omega: Optional[float] = None,
            beam: Optional[Dict[str, float]] = None, L0: float = DISSERTATION_L0, modes: int = 4,
            support: str = "cantilever", damping: str = "none", zeta: Sequence[float] = (), rtol: float = 1e-10,
            atol: float = 1e-12, tolerance: float = 1e-6, convergence_check: bool = False) -> FloquetResult:
    """Floquet multipliers of the linear Galerkin sliding beam under L = L0 (1 - a cos omega t).

    Give either `omega_ratio` = sqrt(omega / (2 omega1_bar)) or (omega_ratio=None and)
    `omega` [rad/s]. Example: floquet(1.0, 0.2).spectral_radius (about 1.33: unstable).
    damping: "none" (default), "constant" (modal zeta list, the last value repeats) or
    "yuh-young" (6.1.1). convergence_check repeats the integration with 100x looser
    tolerances and reports the change of the spectral radius."""
    if (omega is None) == (omega_ratio is None):
        raise _core.InputError("omega: give exactly one of omega_ratio and omega")
    b = _beam(beam)
    w = float(omega) if omega is not None else omega_from_ratio(omega_ratio, b, L0, support)
    r = _core.floquet(b["E"], b["I"], b["rho"], b["A"], L0, float(a), w, modes, support, damping, list(zeta), rtol, atol,
                      tolerance, convergence_check)
    return FloquetResult(np.asarray(r["monodromy"]), np.asarray(r["multipliers"]).reshape(-1), float(r["spectral_radius"]),
                         bool(r["stable"]), float(r["determinant"]), float(r["liouville_determinant"]), float(r["period"]),
                         float(r["period_tau"]), float(r["convergence_change"]), int(r["steps"]), w, float(a))


@dataclass
class StabilityChart:
    """Spectral radius on a grid: rho[i, j] at (omega_ratio[i], a[j]); stable where
    rho <= 1 + tolerance."""

    omega_ratio: np.ndarray
    a: np.ndarray
    spectral_radius: np.ndarray
    tolerance: float = 1e-6
    modes: int = 4
    completed: bool = True
    message: str = ""

    @property
    def stable(self) -> np.ndarray:
        return self.spectral_radius <= 1.0 + self.tolerance


def _failed_chart(message, omega_ratios=(), amplitudes=(), **kwargs) -> StabilityChart:
    ratios = np.asarray(omega_ratios, dtype=float).reshape(-1)
    amps = np.asarray(amplitudes, dtype=float).reshape(-1)
    return StabilityChart(ratios, amps, np.full((ratios.size, amps.size), np.nan), kwargs.get("tolerance", 1e-6),
                          kwargs.get("modes", 4), False, message)


@front_end(_failed_chart)
def stability_chart(omega_ratios: Sequence[float], amplitudes: Sequence[float], *,
                    beam: Optional[Dict[str, float]] = None, L0: float = DISSERTATION_L0, modes: int = 4,
                    support: str = "cantilever", damping: str = "none", zeta: Sequence[float] = (), rtol: float = 1e-8,
                    atol: float = 1e-10, tolerance: float = 1e-6) -> StabilityChart:
    """Spectral radius over the grid omega_ratios x amplitudes (one Floquet analysis per
    point, native, GIL released). rtol 1e-8 resolves |mu| - 1 to ~1e-8 for N = 4
    (docs/stability.md). A Floquet analysis that fails stops the chart: AnalysisError whose
    `.partial` is the chart with the points computed so far (NaN from the failing point on,
    row by row)."""
    b = _beam(beam)
    ratios = np.asarray(omega_ratios, dtype=float).reshape(-1)
    amps = np.asarray(amplitudes, dtype=float).reshape(-1)
    r = _core.stability_chart(b["E"], b["I"], b["rho"], b["A"], L0, ratios.tolist(), amps.tolist(), modes, support, damping,
                              list(zeta), rtol, atol)
    chart = StabilityChart(ratios, amps, np.asarray(r["spectral_radius"]), tolerance, modes, bool(r["completed"]), r["message"])
    if not chart.completed:
        raise AnalysisError(chart.message, chart)
    return chart
