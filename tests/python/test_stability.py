"""Floquet analysis from Python (slidebeam.stability). References: a = 0 multipliers
exp(+-i beta_k^2 T) of the constant-length cantilever (tests/REFERENCES.md beta_k); Liouville's
det = exp(int tr S) in closed form (floquet.hpp); the dissertation's verdicts of section
6.5 (Zajaczkowski & Lipinski 1979 linear analysis) at a = 0.2."""
import math

import numpy as np
import pytest

import slidebeam as sb
from slidebeam import stability

BETA = [1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547]  # tests/REFERENCES.md


def test_first_natural_frequency_is_beta1_squared_sqrt_EI_over_rhoA_L4():
    b = stability.DISSERTATION_BEAM
    expected = BETA[0] ** 2 * math.sqrt(b["E"] * b["I"] / (b["rho"] * b["A"])) / 0.525**2
    assert stability.first_natural_frequency() == pytest.approx(expected, rel=1e-14)
    assert stability.omega_from_ratio(1.0) == pytest.approx(2 * expected, rel=1e-14)


def test_constant_length_multipliers_are_exact_cantilever_phases():
    r = sb.floquet(0.67, 0.0, rtol=1e-12, atol=1e-14)
    assert r.multipliers.shape == (8,) and r.monodromy.shape == (8, 8)
    T = 2 * math.pi / (2 * BETA[0] ** 2 * 0.67**2)  # period in tau
    assert r.period_tau == pytest.approx(T, rel=1e-14)
    for b in BETA:
        for s in (1, -1):
            exact = np.exp(1j * s * b * b * T)
            assert np.min(np.abs(r.multipliers - exact)) < 1e-9
    assert np.max(np.abs(np.abs(r.multipliers) - 1)) < 1e-9
    assert r.stable


def test_liouville_determinant_with_damping():
    r = sb.floquet(1.0, 0.2, damping="constant", zeta=[0.01], rtol=1e-12, atol=1e-14)
    csum = sum(2 * 0.01 * b * b for b in BETA)
    expected = math.exp(-r.period_tau * csum / (1 - 0.2**2) ** 1.5)
    assert r.liouville_determinant == pytest.approx(expected, rel=1e-12)
    assert r.determinant == pytest.approx(expected, rel=1e-7)


@pytest.mark.parametrize("ratio, a, verdict", stability.DISSERTATION_POINTS)
def test_dissertation_points(ratio, a, verdict):
    # Section 6.5 (dissertation's reported linear verdicts): 0.67 stable, 1.0 and 1.7 unstable.
    r = sb.floquet(ratio, a, convergence_check=True)
    assert r.stable == (verdict == "stable")
    assert r.convergence_change < 1e-8


def test_chart_agrees_with_pointwise_analysis():
    ratios, amps = [0.67, 1.0, 1.7], [0.0, 0.2]
    chart = sb.stability_chart(ratios, amps)
    assert chart.spectral_radius.shape == (3, 2)
    for i, r in enumerate(ratios):
        for j, a in enumerate(amps):
            assert chart.spectral_radius[i, j] == pytest.approx(sb.floquet(r, a).spectral_radius, abs=1e-6)
    assert chart.stable.tolist() == [[True, True], [True, False], [True, False]]


def test_input_errors_name_the_field():
    with pytest.raises(sb.InputError, match="omega"):
        sb.floquet(None, 0.1)
    with pytest.raises(sb.InputError, match="axial_motion.a"):
        sb.floquet(1.0, 1.0)
    with pytest.raises(sb.InputError, match="damping"):
        sb.floquet(1.0, 0.1, damping="viscous")
    with pytest.raises(sb.InputError, match="beam"):
        sb.floquet(1.0, 0.1, beam={"EI": 1.0})


def test_undamped_chart_is_independent_of_the_beam_and_L0():
    # Without damping the nondimensional problem (4.1.24) depends only on omega_ratio and a.
    ref = sb.floquet(1.0, 0.2, rtol=1e-12, atol=1e-14).spectral_radius
    other = sb.floquet(1.0, 0.2, beam={"E": 70e9, "I": 2e-11, "rho": 7800.0, "A": 1e-4}, L0=0.4, rtol=1e-12, atol=1e-14)
    assert other.spectral_radius == pytest.approx(ref, rel=1e-9)
