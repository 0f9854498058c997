"""integrator = "energy-conserving" for sliding beams through the case front end
(slidebeam.run_case passes [analysis] integrator to the C++ case reader;
docs/derivations/energy-conserving.md section 8)."""
import tomllib

import numpy as np
import pytest

import slidebeam as sb


def _large_amplitude(**analysis):
    case = tomllib.loads(sb.example_text("reverse-spaghetti"))
    case["damping"] = {"kind": "none"}
    case["initial"] = {"tip_load": [0.0, 3.6302504967543547, 0.0]}  # 27.5 % of L0
    case["sliding"]["elements"] = 4
    case["output"] = {"every": 1}
    case["analysis"].update({"t_end": 0.3, "dt": 1e-3, **analysis})
    return case


def test_energy_conserving_sliding_run_has_the_newmark_columns_and_closes_its_balance():
    ec = sb.run_case(_large_amplitude(integrator="energy-conserving"))
    nm = sb.run_case(_large_amplitude())
    assert ec.completed and nm.completed
    assert ec.columns == nm.columns
    assert len(ec["t"]) == len(nm["t"])
    # the same prescribed motion and release state
    assert np.array_equal(ec["L"], nm["L"])
    assert ec["tip_deflection"][0] == nm["tip_deflection"][0]
    # The trapezoidal account of the written columns (drive, load and damping power: the
    # continuous F V, an account independent of the scheme's audit) closes to O(dt^2):
    # exact identity for the audit, second-order quadrature for the columns.
    E = ec["kinetic_energy"] + ec["strain_energy"] + ec["gravity_energy"]
    P = ec["drive_power"] + ec["load_power"] - ec["damping_power"]
    W = np.concatenate([[0.0], np.cumsum(0.5 * (P[1:] + P[:-1]) * np.diff(ec["t"]))])
    # (the same case through the CLI, 2026-12-22: 0.037 E0; the audit itself closes to 2e-14)
    assert np.max(np.abs(E - E[0] - W)) < 0.1 * E[0]


def test_energy_conserving_sliding_refuses_other_formulations():
    case = _large_amplitude(integrator="energy-conserving")
    case["sliding"]["formulation"] = "ul"
    with pytest.raises(sb.InputError, match=r"sliding.formulation: integrator = \"energy-conserving\" needs the consistent co-rotational"):
        sb.run_case(case)


def test_energy_conserving_sliding_with_rho_inf_below_one_runs_the_energy_decaying_variant():
    # rho_inf < 1: (D32)-(D35) of docs/derivations/energy-conserving.md section 9. The same
    # columns and the same start; the step differs (xi > 0 in the kinematics), so the history
    # does too, and the run's own balance check (on, the default) passes: its account
    # subtracts the audited numerical dissipation, so the residual stays at the Newton tolerance.
    ec = sb.run_case(_large_amplitude(integrator="energy-conserving"))
    ed = sb.run_case(_large_amplitude(integrator="energy-conserving", rho_inf=0.8))
    assert ed.completed
    assert ed.columns == ec.columns
    assert ed["tip_deflection"][0] == ec["tip_deflection"][0]
    assert not np.array_equal(ed["tip_deflection"], ec["tip_deflection"])


def test_sliding_beam_run_passes_the_integrator_through():
    # slidebeam.SlidingBeam.run builds the case dict: integrator reaches the same C++ reader.
    beam = sb.SlidingBeam(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858, elements=4)
    kw = dict(t_end=0.2, dt=1e-3, initial={"tip_deflection": 0.05})
    ec = beam.run(sb.sliding.quadratic(0.4255, 0.041, 0.0), integrator="energy-conserving", **kw)
    nm = beam.run(sb.sliding.quadratic(0.4255, 0.041, 0.0), **kw)
    assert ec.completed and nm.completed
    # an independent scheme on the same equations: close at this dt, not equal (the same
    # case through the CLI: 1.19e-4 m of 0.05 m)
    assert np.max(np.abs(ec["tip_deflection"] - nm["tip_deflection"])) < 5e-3 * 0.05
    assert not np.array_equal(ec["tip_deflection"], nm["tip_deflection"])
