"""Finite-element sliding beams from Python (slidebeam.SlidingBeam, docs/sliding-beams.md)."""
import math

import numpy as np
import pytest

import slidebeam as sb

STRIP = dict(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858)  # section 6.1.1


def test_reverse_spaghetti_example_runs_and_follows_the_motion():
    t = sb.run_case("reverse-spaghetti")
    # L(t) = L0 + V0 t exactly (the prescribed motion), tip released from 1 cm
    assert t["t"][-1] == pytest.approx(10.0)
    assert np.allclose(t["L"], 0.4255 + 0.041 * t["t"], rtol=0, atol=1e-12)
    assert t["tip_deflection"][0] == pytest.approx(0.01, rel=1e-9)
    assert np.all(np.abs(t["tip_deflection"]) <= 0.0101)  # damped: never above the release value


def test_user_motion_equals_the_builtin_law():
    # The same quadratic law through Python callables and through the case-file kind: the
    # C++ core sees the same numbers, so the histories agree to round-off.
    beam = sb.SlidingBeam(**STRIP, elements=4)
    L0, V0, A0 = 0.44, 0.008, 0.015
    kw = dict(t_end=0.5, dt=1e-3, initial={"tip_deflection": 0.01}, damping="yuh-young")
    a = beam.run(sb.sliding.quadratic(L0, V0, A0), **kw)
    b = beam.run(sb.UserMotion(L=lambda t: L0 + V0 * t + 0.5 * A0 * t * t, V=lambda t: V0 + A0 * t, dV=lambda t: A0), **kw)
    assert a.columns == b.columns
    assert np.allclose(a["tip_deflection"], b["tip_deflection"], rtol=0, atol=1e-13)
    assert np.allclose(a["drive_force"], b["drive_force"], rtol=1e-10, atol=1e-14)


def test_energy_balance_with_the_drive_power():
    # No damping, no loads: T + Pi changes only by the work of the axial drive,
    # d(T + Pi)/dt = F V (docs/sliding-beams.md). Trapezoidal work integral, dt fine enough
    # to resolve the axial waves of this short mesh (see tests/sliding/sliding_beam_system.test.cpp).
    beam = sb.SlidingBeam(**STRIP, elements=2, total_length=1.0)
    t = beam.run(sb.sliding.quadratic(0.3, 0.2, 0.5), t_end=0.2, dt=2e-5, initial={"tip_deflection": 0.02})
    E = t["kinetic_energy"] + t["strain_energy"] + t["gravity_energy"]
    P = t["drive_power"]
    work = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t["t"]) * (P[1:] + P[:-1]))])
    change = np.max(np.abs(E - E[0]))
    assert change > 1e-4
    assert np.max(np.abs(E - E[0] - work)) < 2e-3 * change


def test_bad_input_names_the_field():
    with pytest.raises(sb.InputError, match="sliding.elements"):
        sb.SlidingBeam(**STRIP, elements=0).run(sb.sliding.quadratic(0.5), t_end=1, dt=1e-3)
    with pytest.raises(sb.InputError, match="sliding.formulation"):
        sb.SlidingBeam(**STRIP, formulation="fem").run(sb.sliding.quadratic(0.5), t_end=1, dt=1e-3)
    # a user motion that pulls the beam into the channel inside the span: rejected before the run, with the time
    with pytest.raises(sb.InputError, match=r"t = 2\.49"):
        sb.SlidingBeam(**STRIP).run(sb.UserMotion(L=lambda t: 0.5 - 0.2 * t, V=lambda t: -0.2, dV=lambda t: 0.0), t_end=3, dt=1e-3)


def test_formulations_agree_in_the_linear_range():
    # Small amplitude (0.1 mm on 0.4255 m): CC, UL (averaged membrane), stretched and the linear
    # inextensible element solve the same linear problem; the differences are the geometric
    # nonlinearity (~amplitude^2) and the initial-shape differences of the static preload.
    res = {}
    for f in ("cc", "ul", "stretched", "linear"):
        beam = sb.SlidingBeam(**STRIP, formulation=f, elements=8)
        res[f] = beam.run(sb.sliding.quadratic(0.4255, 0.041), t_end=0.5, dt=5e-4,
                          initial={"tip_deflection": 1e-4})["tip_deflection"]
    for f in ("ul", "stretched", "linear"):
        assert np.max(np.abs(res[f] - res["cc"])) < 1e-3 * 1e-4, f


def test_initial_velocity_conventions():
    # "material": the material does not deform at t_start (du/dt|_s = -V du/ds), so every
    # material point moves with V J1 and the kinetic energy is the rigid transport
    # 1/2 rhoA L_B V^2, up to the central-difference slopes (O(h^2)); "mesh": the nodes are
    # at rest, the material streams along the bent shape with speed V (|dr/ds| = 1 + O(strain),
    # the energy differs from the rigid one at the order of the interpolation of the shape).
    V, LB = 2.0, 1.0
    rhoA = STRIP["rho"] * STRIP["A"]
    rigid = 0.5 * rhoA * LB * V * V
    err = []
    for n in (8, 16, 32):
        beam = sb.SlidingBeam(**STRIP, elements=n, total_length=LB)
        t = beam.run(sb.sliding.quadratic(0.5, V), t_end=1e-4, dt=1e-4, initial={"tip_deflection": 0.05, "velocity": "material"})
        err.append(abs(t["kinetic_energy"][0] - rigid) / rigid)
    assert err[-1] < 1e-4
    assert err[2] < 0.5 * err[1] < 0.25 * err[0]  # converges with the mesh (measured 1.05e-5, 4.8e-6, 1.5e-6)


def test_tip_body_and_global_gravity_reach_the_case():
    # A 50 g body at the tip of the frozen strip under gravity: the static sag it adds is
    # linear beam theory's m g L^3 / (3 EI) (1e-5 L, so the nonlinearity is ~1e-10), and a
    # channel pointing left (180 degrees) with gravity in global axes sags down too.
    L, g, m = 0.5, -1e-3, 0.05
    EI, rhoA = STRIP["E"] * STRIP["I"], STRIP["rho"] * STRIP["A"]
    kw = dict(t_end=1e-3, dt=1e-3, initial={"tip_load": [0.0, 1e-5, 0.0]}, damping="none")
    bare = sb.SlidingBeam(**STRIP, elements=8, gravity=(0.0, g))
    body = sb.SlidingBeam(**STRIP, elements=8, gravity=(0.0, g), tip_mass=m)
    assert body.case({"kind": "constant", "L0": L}, 1.0, 1e-3)["tip"] == {"mass": m, "rotary_inertia": 0.0}
    w_bare = bare.run({"kind": "constant", "L0": L}, **kw)["tip_deflection"][0]
    w_body = body.run({"kind": "constant", "L0": L}, **kw)["tip_deflection"][0]
    assert w_bare == pytest.approx((1e-5 * L**3 / 3 + rhoA * g * L**4 / 8) / EI, rel=1e-8)
    assert w_body - w_bare == pytest.approx(m * g * L**3 / (3 * EI), rel=1e-7)
    left = sb.SlidingBeam(**STRIP, elements=8, gravity=(0.0, g), channel_angle=180.0)
    t = left.run({"kind": "constant", "L0": L}, **dict(kw, initial={"tip_load": [0.0, -1e-5, 0.0]}))
    assert t["tip_deflection"][0] == pytest.approx(-w_bare, rel=1e-8)  # J2 points down: the sag is -J2
    assert t["tip_y"][0] < 0.0
    with pytest.raises(sb.InputError, match="sliding.gravity_channel"):
        sb.SlidingBeam(**STRIP, gravity=(0.0, g), gravity_channel=(0.0, g)).run({"kind": "constant", "L0": L}, **kw)
    with pytest.raises(sb.InputError, match="tip.mass"):
        sb.SlidingBeam(**STRIP, tip_mass=-1.0).run({"kind": "constant", "L0": L}, **kw)


def test_a_run_can_start_in_a_mode_shape():
    # [initial] mode, amplitude: the first row holds the amplitude at the tip, and the shape's
    # nodes follow the cantilever's first eigenfunction (its tip rotation for a unit tip
    # deflection is 1.3765 / L: phi'(1) / phi(1) of 1 + cos b cosh b = 0, b = 1.8751).
    t = sb.SlidingBeam(**STRIP, elements=16).run({"kind": "constant", "L0": 0.5}, t_end=1e-3, dt=1e-3,
                                                initial={"mode": 1, "amplitude": 1e-4}, damping="none")
    assert t["tip_deflection"][0] == pytest.approx(1e-4, rel=1e-12)
    b = 1.875104068711961
    s = (math.cosh(b) + math.cos(b)) / (math.sinh(b) + math.sin(b))
    ratio = b * (math.sinh(b) + math.sin(b) - s * (math.cosh(b) - math.cos(b))) / (math.cosh(b) - math.cos(b) - s * (math.sinh(b) - math.sin(b)))
    assert t["tip_theta"][0] == pytest.approx(math.atan(1e-4 * ratio / 0.5), rel=1e-9)
    with pytest.raises(sb.InputError, match="initial.mode"):
        sb.SlidingBeam(**STRIP, elements=2).run({"kind": "constant", "L0": 0.5}, t_end=1e-3, dt=1e-3, initial={"mode": 3, "amplitude": 1e-4})


def test_a_user_motion_whose_derivatives_contradict_it_is_refused():
    # L = L0 + V0 t + A0 t^2/2: V = V0 + A0 t and dV = A0 are its derivatives (exact);
    # a V that forgets the A0 t term, or a dV off by 2x, is refused before the run, naming the time
    L0, V0, A0 = 0.4255, 0.041, 0.2
    beam = sb.SlidingBeam(**STRIP)
    good = sb.UserMotion(L=lambda t: L0 + V0 * t + 0.5 * A0 * t * t, V=lambda t: V0 + A0 * t, dV=lambda t: A0)
    good.check(0.0, 1.0)
    with pytest.raises(sb.InputError, match=r"^motion: V\(t\) is not dL/dt at t = 0\.9444444444 s: V = 0\.041, "
                                            r"central difference of L = 0\.2298888889"):
        beam.run(sb.UserMotion(L=good.L, V=lambda t: V0, dV=good.dV), t_end=1.0, dt=1e-3)
    with pytest.raises(sb.InputError, match=r"^motion: dV\(t\) is not dV/dt at t = [0-9.]+ s: dV = 0\.4, central difference of V = 0\.2"):
        beam.run(sb.UserMotion(L=good.L, V=good.V, dV=lambda t: 2 * A0), t_end=1.0, dt=1e-3)
    with pytest.raises(sb.InputError, match=r"^motion: L\(t\) must be finite, got nan at t = "):
        beam.run(sb.UserMotion(L=lambda t: float("nan"), V=good.V, dV=good.dV), t_end=1.0, dt=1e-3)


def test_a_tabulated_motion_runs_as_the_law_it_samples():
    # L = L0 + V0 t + A0 t^2/2 sampled at 9 uneven times: the not-a-knot spline reproduces a
    # quadratic exactly, so the run equals the quadratic law's run (an independent route to L, V, dV)
    L0, V0, A0 = 0.4255, 0.041, 0.2
    ts = np.array([0.0, 0.04, 0.1, 0.15, 0.22, 0.3, 0.37, 0.45, 0.5])
    beam = sb.SlidingBeam(**STRIP)
    kw = dict(t_end=0.5, dt=1e-3, damping="yuh-young", initial={"tip_deflection": 0.01})
    a = beam.run(sb.sliding.quadratic(L0, V0, A0), **kw)
    b = beam.run(sb.sliding.table(ts, L0 + V0 * ts + 0.5 * A0 * ts ** 2), **kw)
    for col in ("L", "V", "tip_u2", "drive_force"):
        assert np.max(np.abs(b[col] - a[col])) <= 1e-9 * np.max(np.abs(a[col])), col
    with pytest.raises(sb.InputError, match=r"^motion.times: must cover the analysis span \[0, 0.6\] s"):
        beam.run(sb.sliding.table(ts, L0 + V0 * ts), t_end=0.6, dt=1e-3)


def test_a_table_motion_agrees_with_scipy_cubic_spline():
    interpolate = pytest.importorskip("scipy.interpolate")
    ts = np.array([0.0, 0.1, 0.25, 0.3, 0.5, 0.6])
    Ls = np.array([0.40, 0.41, 0.45, 0.44, 0.48, 0.52])
    res = sb.SlidingBeam(**STRIP).run(sb.sliding.table(ts, Ls), t_end=0.6, dt=1e-3, damping="yuh-young")
    spline = interpolate.CubicSpline(ts, Ls)  # not-a-knot, scipy's default
    assert np.max(np.abs(res["L"] - spline(res["t"]))) < 1e-14
    assert np.max(np.abs(res["V"] - spline(res["t"], 1))) < 1e-12


def test_a_point_to_point_deployment_starts_and_ends_at_rest():
    # the steel tape of issue #17 deployed 0.1 -> 1.2 m in 3 s under gravity: V = 0 and
    # dV/dt = 0 at both ends, L(1.5 s) = 0.65 m (the midpoint of the step), peak V = 2.1875 dL/T
    tape = sb.SlidingBeam(E=200e9, A=4.0e-6, I=1.3333333333333333e-14, rho=7850.0, elements=8, gravity=(0.0, -9.81))
    res = tape.run(sb.sliding.point_to_point(0.1, 1.2, 3.0), t_end=3.0, dt=2e-3, integrator="generalized-alpha",
                   rho_inf=0.8, damping={"kind": "rayleigh", "alpha": 1.0})
    t, L, V = res["t"], res["L"], res["V"]
    assert L[0] == 0.1 and V[0] == 0.0 and abs(L[-1] - 1.2) < 1e-15 and abs(V[-1]) < 1e-15
    assert abs(np.interp(1.5, t, L) - 0.65) < 1e-12
    assert abs(np.max(V) - 2.1875 * 1.1 / 3.0) < 1e-12
