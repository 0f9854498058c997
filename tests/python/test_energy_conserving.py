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
