"""The energy-conserving integrator and the balance checks from Python
(docs/integrators.md). References: conservation of T + U is the exact solution's property
for a free undamped structure (no other reference needed); the balance-check stops are the
trapezoidal rule's known energy growth in large-amplitude sliding (issue #17), located by
the run's own energy columns."""
import math
import pathlib

import numpy as np
import pytest

import slidebeam as sb

ROOT = pathlib.Path(__file__).resolve().parents[2]
LARGE = ROOT / "tests" / "io" / "cases" / "large_amplitude_reverse_spaghetti.toml"
BETA1 = 1.875104068711961  # tests/REFERENCES.md, cantilever


def swinging_cantilever(n=8, EA=100.0, mass="lumped"):
    m = sb.Model()
    nodes = m.add_straight_beam((0, 0), (1, 0), n, sb.Section(E=1.0, A=EA, I=1.0, rho=1.0 / EA))
    m.clamp(nodes[0])
    m.set_mass_model(mass)
    v0 = np.zeros((n + 1, 3))
    x = np.linspace(0.0, 1.0, n + 1)
    v0[:, 1], v0[:, 2] = 6.0 * x * x, 12.0 * x  # the tip swings through about +-2 rad
    return m, v0


def test_energy_conserving_keeps_the_energy_of_a_large_rotation_swing():
    # 8 CGSM elements, soft axial stiffness, 100 steps per first period, 12 periods: the
    # trapezoidal rule gains energy on this model (and stops); the discrete-gradient scheme
    # keeps T + U to the Newton tolerance (energy test 1e-14 of (2.1.35): ~1e-13 E0 per
    # step, measured 5e-15; bound 1e-10 over 1200 steps).
    m, v0 = swinging_cantilever()
    T1 = 2 * math.pi / BETA1**2
    r = sb.solve_dynamic(m, dt=T1 / 100, t_end=12 * T1, integrator="energy-conserving", v0=v0)
    E = r.kinetic_energy + r.strain_energy
    assert len(E) == 1201
    assert np.max(np.abs(r.displacements[:, -1, 2])) > 1.5  # large rotation
    assert np.max(np.abs(E / E[0] - 1.0)) < 1e-10
    try:
        t = sb.solve_dynamic(m, dt=T1 / 100, t_end=12 * T1, v0=v0)
        Et = t.kinetic_energy + t.strain_energy
        assert np.max(Et / Et[0]) > 1.01  # the trapezoidal rule gains energy
    except sb.AnalysisError:
        pass  # or diverges


def test_energy_conserving_refuses_the_configuration_dependent_mass():
    m, v0 = swinging_cantilever(mass="corotational")
    with pytest.raises(sb.InputError, match=r'analysis.integrator: "energy-conserving" is not available for this model: .*mass.model = "lumped"'):
        sb.solve_dynamic(m, dt=0.01, t_end=0.1, integrator="energy-conserving", v0=v0)


def test_a_run_that_creates_energy_stops_with_the_time_named():
    # Newmark at dt = 1e-3, 16 elements: Newton fails at 0.515 s after the energy has grown
    # by orders of magnitude; the balance check stops it at 0.44 s, rows kept up to there.
    text = LARGE.read_text().replace("t_end = 10.0", "t_end = 1.0")
    with pytest.raises(sb.AnalysisError, match=r"energy balance violated at t = 0\.4\d* s") as e:
        sb.run_case(text)
    t = e.value.partial["t"]
    assert 0.4 < t[-1] < 0.5 and t[0] == 0.0


def test_balance_check_warn_goes_on_and_reports():
    text = LARGE.read_text().replace("t_end = 10.0", "t_end = 0.5").replace("[analysis]", '[analysis]\nbalance_check = "warn"')
    with pytest.warns(sb.BalanceWarning, match=r"energy balance violated at t = 0\.4"):
        table = sb.run_case(text)
    assert table.completed and table["t"][-1] == pytest.approx(0.5)
    assert len(table.warnings) == 1


def test_balance_check_keys_are_validated():
    text = LARGE.read_text().replace("[analysis]", '[analysis]\nbalance_check = "maybe"')
    with pytest.raises(sb.InputError, match=r"analysis.balance_check: 'maybe' is not allowed"):
        sb.run_case(text)
    text = LARGE.read_text().replace("[analysis]", "[analysis]\nbalance_tolerance = -1")
    with pytest.raises(sb.InputError, match=r"analysis.balance_tolerance: must be a finite number > 0, got -1"):
        sb.run_case(text)


def test_reach_check_stops_a_tip_that_leaves_the_free_length():
    # A transverse-free, axially pulled strip stretches by F L / EA > 0, so its tip is
    # farther from the exit than L (1 + 1e-12): the reach check must fire at the first step.
    text = LARGE.read_text().replace("t_end = 10.0", "t_end = 0.01")
    text = text.replace("tip_load = [0.0, 3.6302504967543547, 0.0]", "tip_load = [50.0, 0.0, 0.0]")
    text = text.replace("[analysis]", "[analysis]\nreach_tolerance = 1e-12")
    with pytest.raises(sb.AnalysisError, match=r"reach violated at t = 0 s: the tip is [0-9.e-]+ m from the channel exit"):
        sb.run_case(text)
    # the same run with the default 5 % (an axial strain of 50 N / EA = 1.7e-5) completes
    sb.run_case(text.replace("reach_tolerance = 1e-12", "reach_tolerance = 0.05"))


STEEL_TAPE = """
title = "Steel tape, 20 x 0.2 mm, deployed 0.1 -> 1.2 m in 3 s under gravity (issue #17)"
[beam]
E = 200e9
A = 4.0e-6
I = 1.3333333333333333e-14
rho = 7850
[motion]
kind = "repositional"
L0 = 0.1
c0 = 1.1
t0 = 3.0
[sliding]
formulation = "cc"
elements = 8
gravity = [0.0, -9.81]
[damping]
kind = "rayleigh"
alpha = 1.0
beta = 0.0
[analysis]
t_end = 3.0
dt = 5.0e-4
integrator = "generalized-alpha"
rho_inf = 0.8
[output]
every = 10
"""


def test_steel_tape_never_completes_with_a_violated_balance():
    # dt = 5e-4 used to end in a Newton failure at 1.245 s after the strain energy had grown
    # to 7.7e3 J (physical: ~0.02 J); the check stops it first, naming the time.
    with pytest.raises(sb.AnalysisError, match=r"energy balance violated at t = 1\.\d+ s"):
        sb.run_case(STEEL_TAPE)
    # dt = 2.5e-4 completes with a sane history: the tip hangs within the free length,
    # below the exit (gravity -y), its balance within the default 5 %.
    t = sb.run_case(STEEL_TAPE.replace("dt = 5.0e-4", "dt = 2.5e-4"))
    L, x, y = t["L"][-1], t["tip_x"][-1], t["tip_y"][-1]
    assert L == pytest.approx(1.2)
    assert math.hypot(x, y) <= L * 1.0001 and y < -0.5 * L


def test_reach_check_measures_the_linear_element_along_the_channel():
    # The linear element (6.1) does not foreshorten: a 17.6 cm release of the 0.4255 m
    # strip puts its tip sqrt(0.4255^2 + 0.176^2) = 0.460 m from the exit (> 1.05 L), which
    # the small-deflection model does not mean as a position; its axial reach is L itself.
    case = sb.case_with("reverse-spaghetti", overrides={"sliding.formulation": "linear", "initial.tip_deflection": 0.176,
                                                        "analysis.t_end": 0.02})
    res = sb.run_case(case)
    assert res.completed and len(res) == 3
    # a co-rotational element at the same deflection stays within its free length
    sb.run_case(sb.case_with("reverse-spaghetti", overrides={"initial.tip_deflection": 0.176, "analysis.t_end": 0.02}))
