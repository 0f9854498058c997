"""Deformed shapes of sliding beams for drawing (no matplotlib here).

A sliding run records the tip, not the nodes (one row per step: the columns of
sliding_run.hpp `sliding_columns`). The free part's shape at a row is therefore
*reconstructed* from what the row holds: the free length L, the tip displacement (u1, u2)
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

from .results import Table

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
    lb = total_length if total_length is not None else case.get("beam", {}).get("total_length", 0.0)
    if not lb:
        lb = float(np.max(table["L"])) if len(table) else 0.0
    clamped = case.get("sliding", {}).get("far_end", "free") == "clamped"
    return Channel((float(ex[0]), float(ex[1])), math.radians(float(deg)), float(lb), clamped)


def hermite_basis(S: np.ndarray):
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
