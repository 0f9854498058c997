"""Deformed shapes for drawing (no matplotlib here).

When a run recorded its nodes (solve_static / solve_dynamic results always; case runs
with [output] shape = true: `result.nodal`), the plots draw those computed nodes
(`ShapeSource`, `nodal_shape`). Otherwise a sliding run's table holds the tip, not the
nodes (one row per step: the columns of sliding_run.hpp `sliding_columns`), and the free
part's shape at a row is *reconstructed* from what the row holds: the free length L, the tip displacement (u1, u2)
and rotation theta in the channel frame, and the clamped root at the exit (node 0 is
clamped there, docs/sliding-beams.md). The curve is the cubic Hermite interpolant of the
two end points and end tangents in the channel frame, S = s/L in [0, 1]:

    p(S) = h00(S) p0 + h10(S) m0 + h01(S) p1 + h11(S) m1,
    p0 = (0, 0), m0 = L (1, 0), p1 = (L + u1, u2), m1 = L (cos theta, sin theta)

(h00 = 2S^3 - 3S^2 + 1, h10 = S^3 - 2S^2 + S, h01 = -2S^3 + 3S^2, h11 = S^3 - S^2). For
small deflections its transverse part is the static shape of a tip-loaded cantilever,
P s^2 (3L - s) / (6 EI), exactly (u2 = P L^3/3EI, theta = P L^2/2EI); other shapes
(free vibration in mode 1, large rotations) are approximated: it is a picture, ending
exactly at the recorded tip with the recorded tip angle. With far_end = "clamped" the
row holds the mid-span deflection w_m (tip_deflection) and the curve is the
clamped-clamped static shape under a uniform load, 16 w_m S^2 (1 - S)^2.

Global coordinates: x = exit + R(angle) p, the placement of tip_x, tip_y
(sliding_run.hpp). The part inside the rigid channel is straight, from the exit back
along -J1 for L_B - L (L_B: beam.total_length, default the longest free length)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from .results import NodalHistory, Table

SLIDING_COLUMNS = ("t", "L", "tip_u1", "tip_u2", "tip_theta", "tip_x", "tip_y")


@dataclass
class Channel:
    """Placement of a sliding run: exit point, angle of J1 from the global x axis [rad],
    L_B and whether the far end is clamped (from the run's case text)."""

    exit: Tuple[float, float] = (0.0, 0.0)
    angle: float = 0.0
    total_length: float = 0.0
    far_end_clamped: bool = False

    @property
    def axis(self) -> np.ndarray:
        return np.array([math.cos(self.angle), math.sin(self.angle)])

    def to_global(self, x1, x2) -> Tuple[np.ndarray, np.ndarray]:
        """Channel-frame coordinates (x1 along J1) -> global x, y."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        x1, x2 = np.asarray(x1, dtype=float), np.asarray(x2, dtype=float)
        return self.exit[0] + c * x1 - s * x2, self.exit[1] + s * x1 + c * x2


def is_sliding(table) -> bool:
    """Whether `table` is a sliding-beam history (it has the columns of a [sliding] run)."""
    return isinstance(table, Table) and all(c in table.columns for c in SLIDING_COLUMNS)


def channel_of(table: Table, exit: Optional[Sequence[float]] = None, angle_deg: Optional[float] = None,
               total_length: Optional[float] = None) -> Channel:
    """The Channel of a sliding run: arguments first, then the case text ([channel] exit,
    angle in degrees; [beam] total_length; [sliding] far_end), then the defaults (exit at
    the origin, angle 0, L_B = max L of the run)."""
    case = table.case() if getattr(table, "case_text", "") else {}
    ch = case.get("channel", {})
    ex = exit if exit is not None else ch.get("exit", (0.0, 0.0))
    deg = angle_deg if angle_deg is not None else ch.get("angle", 0.0)
    beam = case.get("beam", {})
    lb = total_length if total_length is not None else beam.get("total_length", beam.get("length", 0.0))
    if not lb:
        lb = float(np.max(table["L"])) if len(table) else 0.0
    clamped = case.get("sliding", {}).get("far_end", "free") == "clamped" or \
        case.get("galerkin", {}).get("support", "cantilever") == "clamped-clamped"
    return Channel((float(ex[0]), float(ex[1])), math.radians(float(deg)), float(lb), clamped)


def hermite_basis(S: np.ndarray):
    """The four cubic Hermite shape functions at S in [0, 1] (value and slope at each end)."""
    S = np.asarray(S, dtype=float)
    S2, S3 = S * S, S * S * S
    return 2 * S3 - 3 * S2 + 1, S3 - 2 * S2 + S, -2 * S3 + 3 * S2, S3 - S2


def local_shape(L: float, u1: float, u2: float, theta: float, points: int = 41, far_end_clamped: bool = False,
                mid_deflection: float = 0.0) -> Tuple[np.ndarray, np.ndarray]:
    """Channel-frame (x1, x2) of the free part at `points` stations S = 0..1 (see the
    module docstring)."""
    S = np.linspace(0.0, 1.0, points)
    if far_end_clamped:
        return L * S + u1 * S, 16.0 * mid_deflection * S**2 * (1.0 - S) ** 2
    h00, h10, h01, h11 = hermite_basis(S)
    x1 = h10 * L + h01 * (L + u1) + h11 * L * math.cos(theta)
    x2 = h01 * u2 + h11 * L * math.sin(theta)
    return x1, x2


def row_index(table: Table, t: float) -> int:
    """The row whose time is nearest to t."""
    return int(np.argmin(np.abs(table["t"] - float(t))))


def sliding_shape(table: Table, row: int, channel: Optional[Channel] = None, points: int = 41,
                  scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """Global (x, y) of the free part at `row` (reconstructed, module docstring); `scale`
    magnifies the transverse (x2) coordinate in the channel frame (1: true shape, whose
    last point is the row's tip_x, tip_y)."""
    ch = channel or channel_of(table)
    g = lambda c: float(table[c][row])  # noqa: E731
    mid = g("tip_deflection") if "tip_deflection" in table.columns else 0.0
    x1, x2 = local_shape(g("L"), g("tip_u1"), g("tip_u2"), g("tip_theta"), points, ch.far_end_clamped, mid)
    return ch.to_global(x1, scale * x2)


def inner_part(table: Table, row: int, channel: Optional[Channel] = None) -> Tuple[np.ndarray, np.ndarray]:
    """Global (x, y) of the two ends of the straight part inside the channel: the exit and
    L_B - L behind it."""
    ch = channel or channel_of(table)
    inside = max(ch.total_length - float(table["L"][row]), 0.0)
    return ch.to_global([0.0, -inside], [0.0, 0.0])


def channel_outline(channel: Channel, depth: float, half_width: float) -> np.ndarray:
    """(4, 2) corners of the channel drawn as a rectangle: `depth` behind the exit,
    +-half_width across J1."""
    x1 = np.array([0.0, -depth, -depth, 0.0])
    x2 = np.array([half_width, half_width, -half_width, -half_width])
    x, y = channel.to_global(x1, x2)
    return np.column_stack([x, y])


def model_shape(result, index: int, scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """Global (x, y) of the nodes of a StaticResult/DynamicResult (solve_static,
    solve_dynamic: true nodal displacements) at state `index`, displacements times scale."""
    if getattr(result, "nodes", None) is None:
        raise ValueError("result: no reference node coordinates (.nodes); results of solve_static/solve_dynamic have them")
    X = np.asarray(result.nodes, dtype=float)
    u = np.asarray(result.displacements[index], dtype=float)
    return X[:, 0] + scale * u[:, 0], X[:, 1] + scale * u[:, 1]


def beam_mode_values(count: int, S, clamped: bool = False) -> np.ndarray:
    """(count, len(S)) values of the orthonormal eigenfunctions of the uniform Euler-Bernoulli
    beam on S in [0, 1] (int phi_i phi_j dS = delta_ij), as modal/beam_modes.hpp defines them:
    cantilever phi = cos bS - cosh bS - s (sin bS - sinh bS), s = (cos b + cosh b)/(sin b + sinh b);
    clamped-clamped phi = cosh bS - cos bS - s (sinh bS - sin bS), s = (cosh b - cos b)/(sinh b - sin b).
    The hyperbolic parts are evaluated as exponentials scaled by e^-b (no cancellation)."""
    S = np.asarray(S, dtype=float)
    out = np.empty((count, S.size))
    for i in range(count):
        # roots of cos b cosh b = -1 (cantilever) or +1 (clamped-clamped), from their asymptotes
        b = (2 * i + 1) * math.pi / 2 if not clamped else (2 * i + 3) * math.pi / 2
        b = {0: 1.8751, 1: 4.6941}.get(i, b) if not clamped else {0: 4.7300}.get(i, b)
        sign = 1.0 if not clamped else -1.0
        for _ in range(50):
            f = math.cos(b) + sign / math.cosh(b)
            df = -math.sin(b) - sign * math.sinh(b) / math.cosh(b) ** 2
            step = f / df
            b -= step
            if abs(step) < 1e-15 * b:
                break
        z = b * S
        eb = math.exp(-b)
        den = math.sin(b) * eb + 0.5 * (1.0 - eb * eb) if not clamped else 0.5 * (1.0 - eb * eb) - math.sin(b) * eb
        if not clamped:
            sig = (math.cos(b) + math.cosh(b)) / (math.sin(b) + math.sinh(b)) if b < 30 else 1.0
            one_minus = (math.sin(b) - math.cos(b) - eb) / den  # (1 - s) e^b
            hyper = 0.5 * one_minus * np.exp(z - b) + 0.5 * (1.0 + sig) * np.exp(-z)  # cosh z - s sinh z
            out[i] = np.cos(z) - sig * np.sin(z) - hyper
        else:
            sig = (math.cosh(b) - math.cos(b)) / (math.sinh(b) - math.sin(b)) if b < 30 else 1.0
            one_minus = (math.cos(b) - math.sin(b) - eb) / den
            hyper = 0.5 * one_minus * np.exp(z - b) + 0.5 * (1.0 + sig) * np.exp(-z)
            out[i] = hyper - np.cos(z) + sig * np.sin(z)
    return out


def galerkin_shape(table: Table, row: int, channel: Optional[Channel] = None, points: int = 41,
                   scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """Global (x, y) of a Galerkin run's free part at `row`, from its modal coordinates: the
    model's own shape (modal/galerkin_sliding_beam.hpp) x1 = L(t) S, x2 = L0 sum q_i phi_i(S),
    L0 = L(t_start) (the first row); scale magnifies x2."""
    ch = channel or channel_of(table)
    q = np.array([table[f"q{i + 1}"][row] for i in range(galerkin_modes(table))])
    S = np.linspace(0.0, 1.0, points)
    x2 = float(table["L"][0]) * (q @ beam_mode_values(len(q), S, ch.far_end_clamped))
    return ch.to_global(float(table["L"][row]) * S, scale * x2)


def galerkin_modes(table: Table) -> int:
    """The number of modal coordinates q1..qN of a Galerkin table (0: not a Galerkin run)."""
    n = 0
    while f"q{n + 1}" in table.columns:
        n += 1
    return n if "L" in table.columns else 0


def nodal_shape(nodal: NodalHistory, row: int, channel: Optional[Channel] = None,
                scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """Global (x, y) of the computed nodes at `row`. scale magnifies the deformation as
    the reconstruction does: a sliding beam's transverse channel coordinate x2 (placed by
    `channel`), a frame's displacements (X + scale u)."""
    if nodal.in_channel and channel is not None:
        return channel.to_global(nodal.x1[row], scale * nodal.x2[row])
    if scale == 1.0:
        return nodal.x[row].copy(), nodal.y[row].copy()
    return nodal.x[row] - (1.0 - scale) * nodal.u1[row], nodal.y[row] - (1.0 - scale) * nodal.u2[row]


class ShapeSource:
    """The shape of any result at its rows, for the plots: the computed nodes when the
    result has them (`computed` True), else a sliding table's reconstruction from its tip
    columns; `channel` is the Channel of a sliding run (None for frames). ValueError names
    what is missing for a result that holds neither (a 3D frame, a Galerkin run, a frame
    case run without [output] shape = true)."""

    def __init__(self, table: Table, points: int = 41):
        self.table, self.points = table, points
        self.nodal = table._nodal
        self.computed = self.nodal is not None
        self.galerkin = not self.computed and galerkin_modes(table) > 0
        self.sliding = is_sliding(table) or self.galerkin or (self.computed and self.nodal.in_channel)
        if not self.computed and not self.sliding:
            if any(c.startswith("tip_u3") for c in table.columns):
                why = "a 3D frame run records the tip and the output.nodes columns, not a shape to draw"
            else:
                why = "not a sliding-beam run, and it recorded no nodal shape: set [output] shape = true in its case"
            raise ValueError(f"result: {why} (plot_history(result, column) plots any of its columns {', '.join(table.columns)})")
        if not len(table):
            raise ValueError("result: the run has no rows")
        self.channel = channel_of(table) if self.sliding and "L" in table.columns else None
        if self.galerkin:  # the mode functions on the drawn stations, once
            n = galerkin_modes(table)
            self._q = np.column_stack([table[f"q{i + 1}"] for i in range(n)])
            self._S = np.linspace(0.0, 1.0, points)
            self._phi = beam_mode_values(n, self._S, self.channel.far_end_clamped)

    @property
    def times(self) -> np.ndarray:
        return self.table.t

    def row_index(self, t: float) -> int:
        return int(np.argmin(np.abs(self.times - float(t))))

    def xy(self, row: int, scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
        """Global (x, y) of the shape at `row` (the computed nodes, or the reconstruction)."""
        if self.computed:
            return nodal_shape(self.nodal, row, self.channel, scale)
        if self.galerkin:
            x2 = float(self.table["L"][0]) * (self._q[row] @ self._phi)
            return self.channel.to_global(float(self.table["L"][row]) * self._S, scale * x2)
        return sliding_shape(self.table, row, self.channel, self.points, scale)

    def tip_path(self, scale: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
        """Global (x, y) of the tip over every row (the last node)."""
        if self.computed:
            if self.nodal.in_channel and self.channel is not None:
                return self.channel.to_global(self.nodal.x1[:, -1], scale * self.nodal.x2[:, -1])
            n = self.nodal
            return n.x[:, -1] - (1.0 - scale) * n.u1[:, -1], n.y[:, -1] - (1.0 - scale) * n.u2[:, -1]
        tab = self.table
        if self.galerkin:
            return self.channel.to_global(tab["L"], scale * float(tab["L"][0]) * (self._q @ self._phi[:, -1]))
        return self.channel.to_global(tab["L"] + tab["tip_u1"], scale * tab["tip_u2"])

    def inner(self, row: int) -> Tuple[np.ndarray, np.ndarray]:
        """The straight part inside the channel at `row` (sliding runs)."""
        return inner_part(self.table, row, self.channel)
