"""Sliding beams by finite elements (dissertation chapters 5 and 6) from Python.

A thin layer over the [sliding] case files (docs/sliding-beams.md): every argument maps to
a case-file key, so the validation, the error messages and the results are those of the
CLI. Units are SI (m, s, kg, N, Pa)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Dict, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import InputError
from ._toml import dumps
from .progress import Progress, observer, stopped_message
from .results import AnalysisError, Table, front_end, interrupted, warn_balances


@dataclass
class UserMotion:
    """A user-defined axial motion: the free length L(t) [m], its rate V(t) = dL/dt [m/s]
    and dV/dt [m/s^2], as Python callables of t [s]. They must be consistent: before a run,
    `check` compares V and dV with central differences of L and V at a few times of the
    run and refuses a motion whose derivatives contradict it (InputError naming the time)."""

    L: Callable[[float], float]
    V: Callable[[float], float]
    dV: Callable[[float], float]

    #: relative disagreement a derivative may have with the central difference (which is
    #: accurate to ~1e-8 of the scale for smooth laws at the step used)
    tolerance = 1e-4

    def check(self, t_start: float, t_end: float, samples: int = 9) -> None:
        """Raises InputError when L, V or dV is not finite or V, dV are not the derivatives
        of L, V at `samples` times inside [t_start, t_end]."""
        span = t_end - t_start
        if not span > 0:
            return
        h = 1e-4 * span
        ts = t_start + span * (np.arange(samples) + 0.5) / samples
        def value(name, f, t):
            r = f(t)
            try:
                v = float(r)
            except (TypeError, ValueError):
                raise InputError(f"motion: {name}(t) must return a number, got {r!r} at t = {t:.10g} s") from None
            if not np.isfinite(v):
                raise InputError(f"motion: {name}(t) must be finite, got {v!r} at t = {t:.10g} s")
            return v

        funcs = {"L": self.L, "V": self.V, "dV": self.dV}
        vals = {name: np.array([value(name, f, t) for t in ts]) for name, f in funcs.items()}
        for name, of, deriv in (("V", "L", "dL/dt"), ("dV", "V", "dV/dt")):
            diff = np.array([(value(of, funcs[of], t + h) - value(of, funcs[of], t - h)) / (2 * h) for t in ts])
            given = vals[name]
            scale = max(np.max(np.abs(given)), np.max(np.abs(diff)), np.max(np.abs(vals["L"])) / span * 1e-6, 1e-300)
            err = np.abs(given - diff) / scale
            k = int(np.argmax(err))
            if err[k] > self.tolerance:
                raise InputError(f"motion: {name}(t) is not {deriv} at t = {ts[k]:.10g} s: {name} = {given[k]:.10g}, "
                                 f"central difference of {of} = {diff[k]:.10g} (relative "
                                 f"disagreement {err[k]:.3g} > {self.tolerance:g}); give the derivatives of the same law")


def quadratic(L0: float, V0: float = 0.0, A0: float = 0.0) -> dict:
    """L = L0 + V0 t + A0 t^2 / 2 (6.1.2)."""
    return {"kind": "quadratic", "L0": L0, "V0": V0, "A0": A0}


def repositional(L0: float, c0: float, t0: float) -> dict:
    """L = L0 + c0/t0 (t - t0/(2 pi) sin(2 pi t/t0)) (6.1.3)."""
    return {"kind": "repositional", "L0": L0, "c0": c0, "t0": t0}


def perturbed(L0: float, eps: float, V0: float = 0.0, omega_hat: Optional[float] = None,
              omega_hat_over_omega1: Optional[float] = None, omega: Optional[str] = None) -> dict:
    """L = L0 (1 + eps sin(omega_hat t)) + V0 t (6.1.4). omega = "instantaneous" (with
    omega_hat_over_omega1 = k): omega_hat = k omega_1(L0 + V0 t), its phase integrated;
    "fixed" (the default) keeps k omega_1(L0)."""
    d = {"kind": "perturbed", "L0": L0, "eps": eps, "V0": V0}
    if omega_hat is not None:
        d["omega_hat"] = omega_hat
    if omega_hat_over_omega1 is not None:
        d["omega_hat_over_omega1"] = omega_hat_over_omega1
    if omega is not None:
        d["omega"] = omega
    return d


def point_to_point(L0: float, L1: float, duration: float, t0: float = 0.0) -> dict:
    """From L0 to L1 over [t0, t0 + duration] along the septic smooth step (V, dV/dt and the
    jerk continuous, zero at both ends; docs/galerkin.md "Point-to-point")."""
    return {"kind": "point-to-point", "L0": L0, "L1": L1, "duration": duration, "t0": t0}


def table(times, lengths) -> dict:
    """L(t) through the points (times[i], lengths[i]): the not-a-knot cubic spline, its V and
    dV/dt its derivatives; the table must cover the run's [t_start, t_end]."""
    return {"kind": "table", "times": [float(t) for t in np.asarray(times, dtype=float).ravel()],
            "lengths": [float(L) for L in np.asarray(lengths, dtype=float).ravel()]}


def parabolic(alpha: float) -> dict:
    """L = alpha sqrt(t) (6.1.5); singular at t = 0, so runs need t_start > 0."""
    return {"kind": "parabolic", "alpha": alpha}


def periodic(L0: float, a: float, omega: Optional[float] = None, omega_ratio: Optional[float] = None) -> dict:
    """L = L0 (1 - a cos(omega t)) (6.5.1); omega_ratio = sqrt(omega / (2 omega1)) instead of omega."""
    d = {"kind": "periodic", "L0": L0, "a": a}
    if omega is not None:
        d["omega"] = omega
    if omega_ratio is not None:
        d["omega_ratio"] = omega_ratio
    return d


@dataclass
class SlidingBeam:
    """A beam sliding through a rigid channel: section, formulation and mesh of the free part.

    formulation: "cc" (co-rotational, section 5.2), "ul" (updated Lagrangian, 5.1.1),
    "stretched" (5.1.2) or "linear" (inextensible, 6.1). elements: the fixed number of
    variable-domain elements on the free part. gravity: (gx, gy) in global axes [m/s^2]
    ((0, -9.81) is down whatever channel_angle is); gravity_channel: (g1, g2) along the
    channel axes J1, J2 instead (give one of the two). tip_mass [kg], tip_rotary_inertia
    [kg m^2]: a rigid body at the free end (its inertia, weight and share of the drive
    force). total_length: L_B [m] (default: the longest free length of the run)."""

    E: float
    A: float
    I: float
    rho: float
    formulation: str = "cc"
    elements: int = 8
    strain: Optional[str] = None
    membrane: Optional[str] = None
    far_end: str = "free"
    gravity: Optional[Sequence[float]] = None
    total_length: Optional[float] = None
    channel_exit: Sequence[float] = (0.0, 0.0)
    channel_angle: float = 0.0  # degrees
    gravity_channel: Optional[Sequence[float]] = None
    tip_mass: float = 0.0            # kg, a rigid body at the free end
    tip_rotary_inertia: float = 0.0  # kg m^2, its moment of inertia

    def case(self, motion: Union[dict, UserMotion], t_end: float, dt: float, *, t_start: float = 0.0,
             damping: Union[None, str, dict] = None, loads: Sequence[dict] = (),
             initial: Optional[dict] = None, integrator: str = "newmark", rho_inf: Optional[float] = None,
             output_every: int = 1, shape: bool = False, forces: bool = False, **analysis) -> dict:
        """The case dict (the keys of a TOML case file) for these settings; shape = True
        records every node at each written row ([output] shape, the table's `.nodal`),
        forces = True every element's end section forces ([output] forces, the table's
        `.element_forces`)."""
        beam = {"E": self.E, "A": self.A, "I": self.I, "rho": self.rho}
        if self.total_length is not None:
            beam["total_length"] = self.total_length
        sliding = {"formulation": self.formulation, "elements": self.elements, "far_end": self.far_end}
        if self.strain is not None:
            sliding["strain"] = self.strain
        if self.membrane is not None:
            sliding["membrane"] = self.membrane
        if self.gravity is not None:
            sliding["gravity"] = list(self.gravity)
        if self.gravity_channel is not None:
            sliding["gravity_channel"] = list(self.gravity_channel)
        if isinstance(motion, UserMotion):
            mot = {"kind": "constant", "L0": float(motion.L(t_start))}  # replaced by the callables
        else:
            mot = dict(motion)
        an = {"t_start": t_start, "t_end": t_end, "dt": dt, "integrator": integrator}
        if rho_inf is not None:
            an["rho_inf"] = rho_inf
        an.update(analysis)
        case = {"beam": beam, "channel": {"exit": list(self.channel_exit), "angle": self.channel_angle},
                "motion": mot, "sliding": sliding, "analysis": an, "output": {"every": output_every}}
        if shape:
            case["output"]["shape"] = shape
        if forces:
            case["output"]["forces"] = forces
        if damping is not None:
            case["damping"] = {"kind": damping} if isinstance(damping, str) else dict(damping)
        if loads:
            case["loads"] = [dict(l) for l in loads]
        if initial:
            case["initial"] = dict(initial)
        if self.tip_mass or self.tip_rotary_inertia:
            case["tip"] = {"mass": float(self.tip_mass), "rotary_inertia": float(self.tip_rotary_inertia)}
        return case

    @front_end(lambda message, *args, **kwargs: Table([], np.zeros((0, 0)), False, message))
    def run(self, motion: Union[dict, UserMotion], t_end: float, dt: float, progress: Progress = None, **kwargs) -> Table:
        """Runs the sliding beam and returns the history table (columns as the CLI's CSV:
        t, L, V, tip_u1, tip_u2, tip_theta, tip_deflection, tip_x, tip_y, kinetic_energy,
        strain_energy, gravity_energy, drive_force, drive_power, load_power, damping_power,
        iterations); with shape=True also every node at each row (`table.nodal`: x, y global,
        x1, x2 in the channel frame, theta, u1, u2; (rows, nodes) arrays), with forces=True every
        element's end section forces (`table.element_forces`: N1, V1, M1, N2, V2, M2; (rows,
        elements) arrays, element 0 at the exit). progress: True for a
        progress bar, or a callable of the latest row (dict) that stops the run by returning
        False (as slidebeam.run_case). Raises InputError for bad input and AnalysisError (with `.partial`)
        when the run stops early; Ctrl-C raises KeyboardInterrupt with `.partial`."""
        text = dumps(self.case(motion, t_end, dt, **kwargs))
        if isinstance(motion, UserMotion):
            motion.check(kwargs.get("t_start", 0.0), t_end)
        call, done = observer(progress, text)
        try:
            if isinstance(motion, UserMotion):
                columns, rows, completed, message, stopped, warned, nodal, forces, by_callback = (
                    _core.run_sliding_case_text_observed(text, "sliding", motion.L, motion.V, motion.dV, call))
            else:
                columns, rows, completed, message, stopped, warned, nodal, forces, by_callback = _core.run_case_text_observed(
                    text, "sliding", call)
        finally:
            done()
        table = Table(columns, rows, completed, message, nodal=nodal, element_forces=forces)
        warn_balances(table, warned)
        if by_callback:
            table.completed, table.message = False, stopped_message(table, "t")
            table.case_text, table.source = text, "sliding"
            return table
        table.case_text, table.source = text, "sliding"  # the case that produced the run (Table.save keeps it)
        if isinstance(motion, UserMotion):
            table.source = "sliding (user-defined motion: Python callables replace [motion], which is a placeholder)"
        if stopped:
            raise interrupted(message, table)
        if not completed:
            raise AnalysisError(message, table)
        return table


# --- measures of a run's tip history (docs/sliding-studies.md) --------------------------

def window_maxima(table: Table, parts: int = 5, column: str = "tip_u2") -> np.ndarray:
    """max |column| over each of `parts` equal time windows of the run."""
    t, y = table["t"], np.abs(table[column])
    edges = np.linspace(t[0], t[-1], parts + 1)
    return np.array([y[(t >= a) & (t <= b)].max() for a, b in zip(edges[:-1], edges[1:])])


def up_crossings(table: Table, column: str = "tip_u2") -> np.ndarray:
    """Times where `column` crosses zero upwards (linear interpolation between rows)."""
    t, y = table["t"], table[column]
    i = np.where((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
