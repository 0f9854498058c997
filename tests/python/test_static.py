"""Python front end of the static analysis: object API, case files and dicts, the CLI,
and bad input. Expected numbers come from tests/REFERENCES.md (elastica tables and
exact arcs), never from our own output."""
import math
import re

import numpy as np
import pytest

import slidebeam as sb

# tests/REFERENCES.md, transverse dead tip load (Mattiasson 1981, recomputed): k, v/L, u/L, theta
TIP_TABLE = [(1, 0.30172077, 0.05643324, 0.46135195), (10, 0.81060902, 0.55499559, 1.43028553)]


def cantilever(n, section, formulation="cgsm"):
    m = sb.Model()
    nodes = m.add_straight_beam((0.0, 0.0), (1.0, 0.0), n, section, formulation=formulation)
    m.clamp(nodes[0])
    return m, nodes


@pytest.mark.parametrize("k,v,u,theta", TIP_TABLE)
def test_tip_load_matches_elastica(k, v, u, theta):
    # EI = 1, L = 1, EA = 1e9: 64 CGSM elements are within 5e-8 of the elastica (the C++
    # convergence study); the table has 8 digits.
    m, nodes = cantilever(64, sb.Section(E=1.0, A=1e9, I=1.0))
    m.add_load(nodes[-1], fy=k)
    r = sb.solve_static(m, increments=10, max_cutbacks=10)
    u1, u2, th = r.tip(nodes[-1])[-1]
    assert abs(u2 - v) < 6e-8
    assert abs(-u1 - u) < 6e-8
    assert abs(th - theta) < 6e-8
    assert r.load_factor[-1] == 1.0
    assert r.displacements.shape == (len(r.load_factor), 65, 3)


def test_end_moment_two_full_turns():
    # a = ML/EI = 4 pi: the beam winds twice round a circle and the tip returns to the root.
    m, nodes = cantilever(16, sb.Section(E=1.0, A=1e6, I=1.0))
    m.add_load(nodes[-1], moment=4 * math.pi)
    r = sb.solve_static(m, increments=40)
    u1, u2, th = r.tip()[-1]
    assert abs(1 + u1) < 1e-12 and abs(u2) < 1e-12
    assert th == pytest.approx(4 * math.pi, rel=1e-13)


def test_run_case_example_dict_and_cli_agree(tmp_path, cli):
    table = sb.run_case("end-moment")
    assert table.columns[:4] == ["load_factor", "tip_u1", "tip_u2", "tip_theta"]
    # Exact: a = 2 pi closes the circle (tip back at the root, rotation 2 pi); L = 100 in.
    assert abs(table["tip_u1"][-1] + 100.0) < 1e-9
    assert abs(table["tip_u2"][-1]) < 1e-9
    assert table["tip_theta"][-1] == pytest.approx(2 * math.pi, rel=1e-13)
    # The same case as a dict gives the same table, bit for bit.
    import tomllib

    as_dict = tomllib.loads(sb.example_text("end-moment"))
    table2 = sb.run_case(as_dict)
    assert np.array_equal(table.data, table2.data)
    # ... and the CLI writes the same numbers.
    out = tmp_path / "em.csv"
    proc = cli("run", "--example", "end-moment", "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "21 states written" in proc.stdout
    csv = np.loadtxt(out, delimiter=",", skiprows=1)
    assert np.array_equal(csv, table.data)
    assert out.read_text().splitlines()[0] == "load_factor,tip_u1,tip_u2,tip_theta,iterations"


def test_cli_lists_examples(cli):
    proc = cli("examples")
    assert proc.returncode == 0
    for name in ("end-moment", "tip-load", "post-buckling"):
        assert name in proc.stdout


@pytest.mark.parametrize(
    "mutate,expect",
    [
        (lambda c: c["material"].update(E=-1.0), "material.E: must be a finite number > 0, got -1"),
        (lambda c: c["section"].update(A=float("nan")), "section.A: must be a finite number > 0, got nan"),
        (lambda c: c["mesh"].update(elements=0), "mesh.elements: must be >= 1, got 0"),
        (lambda c: c["mesh"].update(lenght=3.0), "mesh.lenght: unknown key"),
        (lambda c: c["loads"][0].update(node=99), "loads[0].node: node 99 does not exist"),
    ],
)
def test_bad_case_input(mutate, expect, tmp_path, cli):
    import tomllib

    case = tomllib.loads(sb.example_text("tip-load"))
    mutate(case)
    with pytest.raises(sb.InputError, match=re.escape(expect)):
        sb.run_case(case)
    path = tmp_path / "bad.toml"
    from slidebeam._toml import dumps

    path.write_text(dumps(case))
    proc = cli("run", str(path), "-o", str(tmp_path / "bad.csv"))
    assert proc.returncode == 2
    assert expect in proc.stderr


def test_bad_api_input():
    with pytest.raises(sb.InputError, match="section.E: must be a finite number > 0, got 0"):
        sb.Section(E=0.0, A=1.0, I=1.0)
    with pytest.raises(sb.InputError, match="section.I"):
        sb.Section(E=1.0, A=1.0, I=float("nan"))
    m = sb.Model()
    with pytest.raises(sb.InputError, match="mesh.elements: must be >= 1, got 0"):
        m.add_straight_beam((0, 0), (1, 0), 0, sb.Section(E=1.0, A=1.0, I=1.0))
    m.add_straight_beam((0, 0), (1, 0), 2, sb.Section(E=1.0, A=1.0, I=1.0))
    with pytest.raises(sb.InputError, match="load.node: node 7 does not exist"):
        m.add_load(7, fy=1.0)
    with pytest.raises(sb.InputError, match="load.value: must be a finite number, got nan"):
        m.add_load(2, fy=float("nan"))
    with pytest.raises(sb.InputError, match="unknown DOF 'w'"):
        m.fix(0, "w")


def test_failed_analysis_keeps_converged_states(tmp_path, cli):
    # Post-buckling (P = 5 EI/L^2 = 2 P_cr) in 8 increments allowing only 4 Newton
    # iterations each and no cutbacks (max_cutbacks = 0; the default halves a failing
    # increment): beyond the buckling load an increment needs more, so the run must
    # stop with an error naming that increment and its load factors, and keep every state
    # converged before it.
    m, nodes = cantilever(8, sb.Section(E=1.0, A=1e4, I=1.0))
    m.add_load(nodes[-1], fx=-5.0, fy=-0.005)
    with pytest.raises(sb.AnalysisError) as info:
        sb.solve_static(m, increments=8, max_iterations=4, max_cutbacks=0)
    msg = str(info.value)
    found = re.search(r"stopped at increment (\d+) of 8: Newton failed going from load factor (\S+) to (\S+) \(", msg)
    assert found, msg
    k, start, end = int(found.group(1)), float(found.group(2)), float(found.group(3))
    partial = info.value.partial
    assert len(partial.load_factor) == k  # the unloaded state plus increments 1..k-1
    assert partial.load_factor[-1] == pytest.approx(start)
    assert end == pytest.approx(start + 1 / 8)
    assert f"{k - 1} converged states kept" in msg
    # Same from the CLI: exit code 3, the CSV holds the converged rows.
    import tomllib

    case = tomllib.loads(sb.example_text("post-buckling"))
    case["analysis"] = {"increments": 8, "max_iterations": 4, "max_cutbacks": 0}
    from slidebeam._toml import dumps

    path = tmp_path / "pb.toml"
    path.write_text(dumps(case))
    out = tmp_path / "pb.csv"
    proc = cli("run", str(path), "-o", str(out))
    assert proc.returncode == 3
    assert "stopped at increment" in proc.stderr
    rows = out.read_text().splitlines()
    assert len(rows) >= 2  # header + at least the unloaded state


def _linear_spring(k=1000.0, force=1.0, mass=0.0):
    # One node on a linear spring in u1 (u2 and theta fixed): R(u) = k u - F is linear, so
    # Newton's first step lands on u = F/k exactly (to round-off), whatever the test.
    m = sb.Model()
    n = m.add_node(0.0, 0.0)
    m.fix(n, "u2")
    m.fix(n, "theta")
    m.add_spring(n, "u1", k)
    if mass:
        m.add_point_mass(n, mass)
    m.add_load(n, fx=force)
    return m, n


def test_energy_residual_keyword_decides_when_newton_stops_on_a_linear_spring():
    # Expected counts from the rules themselves (NewtonSettings::energy_residual): "updated"
    # multiplies dx_1 with R(u + dx_1) = 0 (round-off), so the absolute energy test passes at
    # iteration 1; "current" multiplies with R(0) = -F, E_1 = F^2/k = 1e-3 > 1e-12, and stops
    # at iteration 2, where dx is round-off. Both give the exact u = F/k.
    m, n = _linear_spring()
    cur = sb.solve_static(m, increments=2, absolute_energy_tolerance=1e-12)
    upd = sb.solve_static(m, increments=2, absolute_energy_tolerance=1e-12, energy_residual="updated")
    assert list(cur.iterations[1:]) == [2, 2]
    assert list(upd.iterations[1:]) == [1, 1]
    for r in (cur, upd):
        assert r.displacements[-1, n, 0] == pytest.approx(1e-3, rel=1e-14)


@pytest.mark.parametrize("kwargs,field", [({"energy_residual": "after"}, "energy_residual"),
                                          ({"absolute_energy_tolerance": -1.0}, "absolute_energy_tolerance"),
                                          ({"absolute_energy_tolerance": float("nan")}, "absolute_energy_tolerance")])
def test_bad_energy_test_keywords_name_the_field(kwargs, field):
    m, _ = _linear_spring()
    with pytest.raises(sb.InputError, match=field):
        sb.solve_static(m, **kwargs)
    with pytest.raises(sb.InputError, match=field):
        sb.solve_dynamic(m, dt=0.01, t_end=0.1, **kwargs)
