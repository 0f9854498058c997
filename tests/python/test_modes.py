"""slidebeam.modes (issue #18, python/slidebeam/modal.py). References: beta_i L of the
Euler-Bernoulli cantilever, 1.875104068711961 and 4.694091132974175 (Blevins 1979,
table 8-1), omega_i = (beta_i L)^2 sqrt(EI / (rho A L^4)); the Euler load of a cantilever
column pi^2 EI / (4 L^2). Tolerances: the h^4 errors of 16 consistent-mass elements
(1.3e-7, 5.1e-6, measured in tests/solvers/modal_analysis.test.cpp), doubled."""
import math
import os

import numpy as np
import pytest

import slidebeam as sb

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COLUMN = os.path.join(REPO, "tests", "io", "cases", "column_modes.toml")
BETA = (1.875104068711961, 4.694091132974175)
SCALE = math.sqrt(175.0 / (7850.0 * 1e-4))  # sqrt(EI / rho A) of column_modes.toml, L = 1 m


def test_cantilever_frequencies_names_and_units():
    m = sb.modes(COLUMN, count=3, unloaded=True)
    assert len(m) == 3 and m.model == "frame" and "undeformed" in m.state
    np.testing.assert_allclose(m.omega[:2], [b * b * SCALE for b in BETA], rtol=1.1e-5)
    assert abs(m.omega[0] / (BETA[0] ** 2 * SCALE) - 1) < 3e-7
    np.testing.assert_allclose(m.frequency, m.omega / (2 * math.pi))
    np.testing.assert_allclose(m.period, 1 / m.frequency)
    assert m.shapes.shape == (3, 17, 3) and m.nodes.shape == (17, 2) and m.dofs == ("u1", "u2", "theta")
    assert m.units["frequency"] == "Hz" and m.units["omega"] == "rad/s"
    assert np.all(m.shapes[:, 0, :] == 0.0)  # the clamped node
    tip = m.shape(1, "u2")
    assert tip.shape == (17,) and abs(tip[-1]) == np.abs(tip).max()  # the first cantilever mode peaks at the tip
    assert m.stability == ["stable"] * 3 and not m.unstable.any()


def test_prestressed_column_and_the_buckled_state():
    free = sb.modes(COLUMN, count=1, unloaded=True)
    loaded = sb.modes(COLUMN, count=1)  # P = P_cr / 2
    assert "static equilibrium" in loaded.state
    assert loaded.omega2[0] / free.omega2[0] == pytest.approx(0.51964, abs=2e-4)
    case = {"material": {"E": 210e9, "rho": 7850.0}, "section": {"A": 1e-4, "I": 8.333333333333333e-10},
            "mesh": {"start": [0.0, 0.0], "end": [1.0, 0.0], "elements": 16},
            "supports": [{"node": "start", "fix": ["u1", "u2", "theta"]}],
            "loads": [{"node": "end", "force": [-1.1 * math.pi ** 2 * 175.0 / 4, 0.0]}],
            "analysis": {"type": "static", "increments": 4}}
    over = sb.modes(case, count=2)
    assert over.stability[0] == "unstable" and over.omega2[0] < 0 and math.isnan(over.omega[0])
    assert over.unstable.tolist() == [True, False]


def test_sliding_case_at_a_frozen_length():
    text = """
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "quadratic"
L0 = 0.5
V0 = 0.1
[sliding]
formulation = "cc"
elements = 16
[analysis]
t_end = 1.0
dt = 0.01
"""
    m = sb.modes(text, count=2, time=1.0)  # L = 0.6 m
    c = math.sqrt(68.96e9 * 1.059e-11 / (3144.3858 * 4.3434e-5)) / 0.36
    np.testing.assert_allclose(m.omega, [b * b * c for b in BETA], rtol=1.1e-5)
    assert m.model == "sliding" and m.nodes[-1, 0] == pytest.approx(0.6)


def test_bad_input_names_the_field():
    with pytest.raises(sb.InputError, match="material.rho.*no mass"):
        sb.modes("tip-load")  # a static example without density
    with pytest.raises(sb.InputError, match="modes.count"):
        sb.modes(COLUMN, count=0)
    with pytest.raises(sb.InputError, match="method"):
        sb.modes(COLUMN, method="lanczos")
    with pytest.raises(sb.InputError, match="modes"):
        sb.modes("galerkin-tc01")


def test_cli_modes_table(cli, tmp_path):
    out = tmp_path / "modes.csv"
    r = cli("modes", COLUMN, "--count", "2", "--unloaded", "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert "omega [rad/s]" in r.stdout and "52.497" in r.stdout
    lines = out.read_text().splitlines()
    assert lines[0] == "mode,omega2,omega,frequency,node,x,y,u1,u2,theta" and len(lines) == 1 + 2 * 17


def test_sliding_case_about_its_preload_from_python_and_the_cli(cli):
    """--loaded / loaded=True: the frozen sliding beam in static equilibrium under its
    [initial] tip preload (2 N, about 20 % of L) has the loaded frame cantilever's frequencies (the same structure
    by BeamSystem2D; tests/io/case_modes.test.cpp checks them to 1e-8 in C++)."""
    sliding = """
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "quadratic"
L0 = 0.5
V0 = 0.0
[sliding]
formulation = "cc"
elements = 16
[initial]
tip_load = [0.0, 2.0, 0.0]
[analysis]
t_end = 1.0
dt = 0.01
"""
    frame = """
[material]
E = 68.96e9
rho = 3144.3858
[section]
A = 4.3434e-5
I = 1.059e-11
[mesh]
start = [0.0, 0.0]
end = [0.5, 0.0]
elements = 16
formulation = "cgsm"
[[supports]]
node = "start"
fix = ["u1", "u2", "theta"]
[[loads]]
node = "end"
force = [0.0, 2.0]
[analysis]
type = "static"
"""
    bent = sb.modes(sliding, count=2, loaded=True)
    straight = sb.modes(sliding, count=2)
    reference = sb.modes(frame, count=2)
    np.testing.assert_allclose(bent.omega, reference.omega, rtol=1e-8)
    assert bent.displacement[-1, 1] == pytest.approx(reference.displacement[-1, 1], rel=1e-9)
    assert "tip preload" in bent.state and "undeformed" in straight.state
    assert abs(bent.omega[0] / straight.omega[0] - 1) > 1e-3
    r = cli("modes", "-e", "reverse-spaghetti", "-k", "2", "--loaded")
    assert r.returncode == 0, r.stderr
    assert "tip preload" in r.stdout
    r = cli("modes", "-e", "tip-load", "--loaded", "--set", "material.rho=1.0")
    assert r.returncode == 2 and "modes.loaded" in r.stderr
