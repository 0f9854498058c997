"""[frame3d] cases from Python (the same parser and runner as the CLI): the bend45 example
against the published tip displacement (Bathe & Bolourchi 1979, tests/REFERENCES.md; the same
reference values as tests/solvers/ul_static.test.cpp), validation errors, and the UL vs CC
comparison script examples/ul_vs_cc.py against the elastica (Mattiasson 1981, tests/REFERENCES.md)."""
import importlib.util
import os

import pytest

import slidebeam as sb

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_bend45_tip_at_the_peer_and_near_the_published():
    t = sb.run_case("bend45")
    assert t.columns == ["load_factor", "tip_u1", "tip_u2", "tip_u3", "tip_r1", "tip_r2", "tip_r3", "iterations"]
    assert t["load_factor"][-1] == 1.0
    # Published in the example's axes (bend in x-y, clamp tangent +x, load +z): (-23.5, -13.4, 53.4) in;
    # measured (-23.802, -13.654, 53.642): 1.3 %, 1.9 %, 0.45 % (docs/updated-lagrangian.md).
    # Peer (OpenSeesPy 3.7.1.2 corotational, 8 el., 60 inc.): (-23.8198, -13.7172, 53.6779).
    ux, uy, uz = t["tip_u1"][-1], t["tip_u2"][-1], t["tip_u3"][-1]
    assert abs(ux + 23.5) / 23.5 < 0.015
    assert abs(uy + 13.4) / 13.4 < 0.025
    assert abs(uz - 53.4) / 53.4 < 0.006
    assert ((ux + 23.8198) ** 2 + (uy + 13.7172) ** 2 + (uz - 53.6779) ** 2) ** 0.5 / 60.31 < 2e-3
    # The same case from its file (same parser and runner): identical numbers.
    f = sb.run_case(os.path.join(ROOT, "examples", "bend45.toml"))
    assert f["tip_u3"][-1] == uz


def test_frame3d_validation_names_the_field():
    case = {
        "frame3d": {},
        "material": {"E": 1.0, "G": 0.5},
        "section": {"A": 1e4, "Iy": 1.0, "Iz": 1.0, "J": 1.0},
        "mesh": {"start": [0, 0, 0], "end": [1, 0, 0], "elements": 4, "orientation": [0, 1, 0]},
        "supports": [{"node": "start", "fix": "clamp"}],
        "loads": [{"node": "tip", "force": [0, 0.01, 0]}],
        "analysis": {"increments": 2},
    }
    assert sb.validate_case(case) == 24
    t = sb.run_case(case)
    # Linear theory P L^3 / (3 EI) = 0.01 / 3; geometric softening ~ (P L^2/EI)^2 ~ 1e-4 relative.
    assert t["tip_u2"][-1] == pytest.approx(0.01 / 3, rel=3e-4)
    bad = dict(case, section={"A": 1e4, "Iy": 1.0, "Iz": 1.0, "Jt": 1.0})
    with pytest.raises(sb.InputError, match=r"section\.Jt.*did you mean 'J'"):
        sb.validate_case(bad)
    bad = dict(case, supports=[{"node": "start", "fix": ["u1", "r4"]}])
    with pytest.raises(sb.InputError, match=r"supports\[0\]\.fix.*'r4'"):
        sb.validate_case(bad)


def test_ul_vs_cc_script_against_the_elastica():
    spec = importlib.util.spec_from_file_location("ul_vs_cc", os.path.join(ROOT, "examples", "ul_vs_cc.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    ex = mod.ELASTICA
    res = mod.compare(60)
    # Measured relative errors of v (16 elements, 60 increments): UL 4.2e-4, CGSM 7.9e-5 (the
    # CGSM error is the extension P/EA ~ 1e-4 of this EA = 1.2e5 EI/L^2 beam; path independent).
    v_ul, u_ul, th_ul, _ = res["ul"]
    v_cc, u_cc, th_cc, _ = res["cgsm"]
    assert abs(v_ul - ex["v"]) / ex["v"] < 6e-4
    assert abs(th_ul - ex["theta"]) / ex["theta"] < 1e-3
    assert abs(v_cc - ex["v"]) / ex["v"] < 1.2e-4
    assert abs(th_cc - ex["theta"]) / ex["theta"] < 2e-5
    # UL is first order in the load increment, CC is not incremental: with 10 increments
    # the UL tip is 12 % off (measured), CC unchanged.
    res10 = mod.compare(10)
    assert abs(res10["ul"][0] - ex["v"]) / ex["v"] > 0.05
    assert res10["cgsm"][0] == pytest.approx(v_cc, rel=1e-9)
