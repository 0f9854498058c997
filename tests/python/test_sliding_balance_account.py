"""The energy account of sliding runs (docs/integrators.md "The work of the drive at an
unresolved axial mode"): the work of a step is its mid-step power, not the trapezoid of the
end states' drive power. The expected values come from the energy-conserving scheme's own
step audit, exact to round-off on its trajectory (E - E0 = W_audit): on that trajectory an
account's E - E0 - W is the account's own error.

The case is the undamped large-amplitude low-frequency extrusion of section 6.3.2
(tools/dissertation_verdicts.py LARGE_CASES["low-frequency"], CC): at dt = 5e-4 the
trapezoid account read 5.4 % "energy created" at 0.45 s for generalized-alpha (5.6 % for the
energy-conserving scheme), the balance check stopped the run at 0.415 s, yet the two
schemes' energies agree with the dt -> 0 run within 0.8 %.

Runs the native CLI (build/apps/slidebeam or $SLIDEBEAM_CLI, like test_reliability.py): the
account is in the C++ runner, the installed package may predate it."""
import os
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
LARGE = ["initial.tip_deflection=0.1759", "motion.L0=0.525", "damping.kind=none", "sliding.formulation=cc"]
GA = ["analysis.integrator=generalized-alpha", "analysis.rho_inf=0.9"]
EC = ["analysis.integrator=energy-conserving", "analysis.rho_inf=1"]
NOTE = re.compile(r"at the end E - E0 - W = (\S+) J \(E0 = (\S+) J\); with W by the step-midpoint rule "
                  r"\(the account of the other schemes\) (\S+) J, by the trapezoid of the states (\S+) J")


@pytest.fixture
def native(tmp_path):
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    if not os.access(exe, os.X_OK):
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")

    def run(example, sets):
        args = [exe, "run", "-q", "-e", example, "-o", str(tmp_path / "out.csv")]
        for s in sets:
            args += ["--set", s]
        return subprocess.run(args, capture_output=True, text=True, timeout=300)

    return run


def audit(native, dt):
    """(exact, midpoint, trapezoid) E - E0 - W at 0.45 s on the energy-conserving trajectory, and E0."""
    p = native("repositional-extrusion", LARGE + EC + ["analysis.dt=%g" % dt, "analysis.t_end=0.45"])
    assert p.returncode == 0, p.stderr
    m = NOTE.search(p.stderr)
    assert m, p.stderr
    exact, E0, mid, trap = (float(x) for x in m.groups())
    return exact, mid, trap, E0


def test_midpoint_account_agrees_with_the_exact_audit_where_the_trapezoid_does_not(native):
    exact, mid, trap, E0 = audit(native, 5e-4)
    assert abs(exact) < 1e-10 * E0  # the scheme's own balance: round-off
    assert trap > 0.04 * E0  # the old account: 0.0137 J = 5.5 % of E0 "created", none was
    assert abs(mid) < 0.002 * E0  # the runner's account now: 1.3e-4 J
    # Both are quadratures of the same work, second order: a quarter at half the step.
    exact2, mid2, trap2, _ = audit(native, 2.5e-4)
    assert abs(exact2) < 1e-10 * E0
    assert 0.2 < trap2 / trap < 0.3 and 0.2 < mid2 / mid < 0.3


def test_generalized_alpha_extrusion_is_not_stopped_as_creating_energy(native):
    # Stopped at 0.415 s by the trapezoid account ("5.01 % of the energy scale"); passes now
    # a check ten times stricter than the default, to 0.6 s.
    p = native("repositional-extrusion", LARGE + GA + ["analysis.dt=5e-4", "analysis.t_end=0.6", "analysis.balance_tolerance=0.005"])
    assert p.returncode == 0, p.stderr
    assert "energy balance violated" not in p.stderr


def test_real_energy_creation_is_still_stopped(native):
    # Newmark's energy growth in the large-amplitude reverse spaghetti (16 CC elements,
    # dt = 1e-3; docs/integrators.md): stopped at 0.44 s before, 0.45 s now.
    case = REPO / "tests" / "io" / "cases" / "large_amplitude_reverse_spaghetti.toml"
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    p = subprocess.run([exe, "run", "-q", str(case), "--set", "analysis.t_end=0.6", "-o", os.devnull],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 3
    assert re.search(r"energy balance violated at t = 0\.4\d* s", p.stderr), p.stderr
