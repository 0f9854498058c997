"""The Galerkin right-hand side and Jacobian exposed to Python (slidebeam.galerkin, issue #21):
scipy's solve_ivp with our rhs reproduces our own run of the case, and the Jacobian is the
derivative of the rhs (central differences)."""
import numpy as np
import pytest

import slidebeam as sb


N = 6  # above 4 modes the cubic terms are evaluated on Gauss points (GalerkinCubicTerms::Automatic)


def _case(model="nonlinear", modes=N, t_end=1.0, rtol=1e-11, atol=1e-13):
    # Test case #2 of 4.2.3.1 (extrusion 1.5 m at 0.041 m/s, 5 % tip deflection), shortened.
    return sb.case_with("galerkin-tc02", overrides={"galerkin.modes": modes, "galerkin.model": model, "analysis.t_end": t_end,
                                                     "analysis.output_dt": 0.01, "analysis.rtol": rtol, "analysis.atol": atol})


def test_model_reports_the_case():
    m = sb.galerkin.model(_case())
    assert m.modes == N and m.nonlinear
    assert m.t_span == (0.0, 1.0)
    assert m.y0.shape == (2 * N,) and np.all(m.y0[N:] == 0.0)  # starts at rest
    assert m.tip_deflection(m.y0) == pytest.approx(0.075, rel=1e-14)  # initial.tip_deflection of the example
    assert len(m.t_eval) == 101
    assert m.rhs(0.0, m.y0).shape == (2 * N,) and m.jacobian(0.0, m.y0).shape == (2 * N, 2 * N)
    np.testing.assert_array_equal(sb.galerkin.rhs(m, 0.3, m.y0), m.rhs(0.3, m.y0))


def test_not_a_galerkin_case_and_wrong_state_size_are_input_errors():
    with pytest.raises(sb.InputError, match="not a Galerkin case"):
        sb.galerkin.model("cantilever-ramp")
    m = sb.galerkin.model(_case())
    with pytest.raises(sb.InputError, match=f"y: needs {2 * N} entries"):
        m.rhs(0.0, np.zeros(5))


@pytest.mark.parametrize("model", ["linear", "nonlinear"])
def test_jacobian_is_the_central_difference_of_rhs(model):
    m = sb.galerkin.model(_case(model))
    rng = np.random.default_rng(4)
    y = m.y0 + np.concatenate([0.02 * rng.standard_normal(N), 2.0 * rng.standard_normal(N)])
    t = 0.37  # V = 0.041 m/s: the gyroscopic and axial-inertia terms act
    J = m.jacobian(t, y)
    fd = np.empty_like(J)
    for j in range(2 * N):
        h = 1e-6 * max(abs(y[j]), 1e-2 if j < N else 1.0)
        e = np.zeros(2 * N)
        e[j] = h
        fd[:, j] = (m.rhs(t, y + e) - m.rhs(t, y - e)) / (2 * h)
    # central differences: truncation ~ h^2 |f'''| ~ 1e-12 relative, round-off ~ eps |f| / h ~ 1e-10 relative
    scale = np.abs(J).max(axis=1, keepdims=True)
    assert np.abs(fd - J).max() / np.abs(J).max() < 1e-8
    assert np.all(np.abs(fd - J) <= 1e-7 * scale + 1e-300)
    np.testing.assert_array_equal(J[:N, :N], 0.0)
    np.testing.assert_array_equal(J[:N, N:], np.eye(N))


@pytest.mark.parametrize("model", ["linear", "nonlinear"])
def test_solve_ivp_with_our_rhs_reproduces_our_run(model):
    scipy_integrate = pytest.importorskip("scipy.integrate")
    case = _case(model)
    ours = sb.run_case(case)
    assert ours.completed
    m = sb.galerkin.model(case)
    t = np.asarray(ours["t"])
    sol = scipy_integrate.solve_ivp(m.rhs, m.t_span, m.y0, method="DOP853", t_eval=t, rtol=1e-11, atol=1e-13)
    assert sol.success
    tip = m.tip_deflection(sol.y)
    amp = np.abs(ours["tip_deflection"]).max()
    # Both runs integrate the same ODE with local tolerances 1e-11 over ~6 periods of mode 1
    # and ~500 of mode 6: their global errors are a few 1e-10 of the amplitude (measured 4e-11).
    assert np.abs(tip - ours["tip_deflection"]).max() < 1e-8 * amp
    q_ours = np.column_stack([ours[f"q{i + 1}"] for i in range(N)])
    assert np.abs(sol.y[:N].T - q_ours).max() < 1e-8 * np.abs(q_ours).max()
