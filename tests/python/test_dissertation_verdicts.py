"""The CI subset of tools/dissertation_verdicts.py (issue #20): re-runs the quick rows of
docs/dissertation-verdicts.md and compares every number with
tools/dissertation_verdicts_expected.json (the page's numbers). ~45 s on the shared
machine. Uses build/apps/slidebeam of this tree, else `slidebeam` on PATH, else skips."""
import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCRIPT = os.path.join(ROOT, "tools", "dissertation_verdicts.py")
sys.path.insert(0, os.path.join(ROOT, "tools"))

import dissertation_verdicts as dv  # noqa: E402


def _exe():
    exe = os.path.join(ROOT, "build", "apps", "slidebeam")
    if os.path.exists(exe):
        return exe
    if shutil.which("slidebeam"):
        return shutil.which("slidebeam")
    pytest.skip("no slidebeam CLI (build/apps/slidebeam or on PATH)")


def test_ci_subset_reproduces_the_doc_numbers():
    p = subprocess.run([sys.executable, SCRIPT, "--subset", "ci", "--exe", _exe()], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-2000:]
    assert "<--" not in p.stdout


def test_every_ci_row_has_expected_numbers_and_every_row_is_in_the_doc():
    expected = dv.load_expected()
    with open(os.path.join(ROOT, "docs", "dissertation-verdicts.md"), encoding="utf-8") as f:
        doc = f.read()
    for rid, (_, ci) in dv.ROWS.items():
        assert "`%s`" % rid in doc, rid  # each row is cited by the page's command column
        if ci:
            assert expected.get(rid), rid


def test_the_comparison_flags_a_moved_number():
    # the tolerance is what main() uses: a change of 1 % in a 3-digit amplitude must fail, one
    # of 1e-4 must pass; an iteration count must match to 0.5
    assert abs(27.0788 * 1.01 - 27.0788) > dv.tol_for("p100_cc_5", 27.0788)
    assert abs(27.0788 * 1.0001 - 27.0788) <= dv.tol_for("p100_cc_5", 27.0788)
    assert dv.tol_for("cgsm_inc6_iter_per_inc", 15.5) == 0.5


def test_instantaneous_phase_is_the_integral_of_omega_hat():
    # _instantaneous_motion's closed-form phase against a midpoint quadrature of
    # 11 omega1(L0 + V0 t) (omega1 = beta1^2 sqrt(EI / rho A) / L^2, (4.1.31)): L(t) must equal
    # L0 (1 + eps sin(phi)) + V0 t with the quadrature's phi, and V, dV its derivatives
    # (central differences of L and V).
    import math
    b = dv.BEAM
    L0, eps, V0 = 0.525, 0.0133, -0.1145
    m = dv._instantaneous_motion(L0, eps, 11.0, V0, b)
    c = math.sqrt(b["E"] * b["I"] / (b["rho"] * b["A"]))
    k = 11.0 * 1.8751040687119611 ** 2 * c
    for t in (0.3, 1.1, 2.0):
        n = 20000
        h = t / n
        phi = sum(k / (L0 + V0 * (i + 0.5) * h) ** 2 for i in range(n)) * h
        # midpoint error of phi ~ h^2 phi'' t / 24 < 1e-6 rad here, i.e. < 1e-8 m in L
        assert abs(m.L(t) - (L0 * (1 + eps * math.sin(phi)) + V0 * t)) < 2e-8
        d = 1e-6
        assert abs((m.L(t + d) - m.L(t - d)) / (2 * d) - m.V(t)) < 1e-6 * max(1.0, abs(m.V(t)))
        assert abs((m.V(t + d) - m.V(t - d)) / (2 * d) - m.dV(t)) < 1e-5 * max(1.0, abs(m.dV(t)))
