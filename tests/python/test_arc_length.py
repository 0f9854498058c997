"""Arc-length statics and the load-control branch check from the CLI and from Python
(docs/statics.md). Expected values: the exact equilibrium curve of the shallow two-bar
truss, P(w) = EA/(2 L^3) w (w + Y0)(w + 2 Y0) (Green strain, EA = L^3, Y0 = 1), and the
side of the perturbed elastica for the post-buckled cantilever (y > 0, the perturbation's
side; its value +0.7953 L is tests/reference/elastica.hpp's, checked in arc_length.test.cpp)."""
import csv
import math

import numpy as np
import pytest

import slidebeam as sb

TRUSS = """
[material]
E = 1.0
[section]
A = 1.0
I = 1.0
[mesh]
nodes = [[0.0, 0.0], [9.9498743710661995, 1.0], [-1.0, 0.0]]
connectivity = [[0, 2]]
[[supports]]
node = 0
fix = ["u1", "u2", "theta"]
[[supports]]
node = 2
fix = ["u1", "u2", "theta"]
[[supports]]
node = 1
fix = ["u1", "theta"]
[[trusses]]
node1 = 0
node2 = 1
E = 1000.0
A = 1.0
[[loads]]
node = 1
force = [0.0, -0.3]
[analysis]
type = "static"
control = "arc-length"
increments = 10
[output]
tip_node = 1
"""


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def far_root():
    w = -2.5
    for _ in range(60):
        w -= (0.5 * w * (w + 1) * (w + 2) + 0.3) / (1 + 3 * w + 1.5 * w * w)
    return w


def test_cli_arc_length_follows_the_snap_through_curve(cli, tmp_path):
    case = tmp_path / "truss.toml"
    case.write_text(TRUSS)
    out = tmp_path / "truss.csv"
    r = cli("run", str(case), "-o", str(out))
    assert r.returncode == 0, r.stderr
    rows = rows_of(out)
    lam = np.array([float(x["load_factor"]) for x in rows])
    w = np.array([float(x["tip_u2"]) for x in rows])
    assert np.allclose(0.5 * w * (w + 1) * (w + 2), -0.3 * lam, atol=1e-12)
    assert lam.min() < 0  # the load reverses between the limit points
    assert lam[w > -2].max() <= 1 / (3 * math.sqrt(3)) / 0.3 * (1 + 1e-12)  # never above the limit load before w = -2
    assert lam[-1] == 1.0 and w[-1] == pytest.approx(far_root(), rel=1e-12)
    # load control snaps past the limit point instead (no state between the limit points)
    r = cli("run", str(case), "--set", "analysis.control=load", "-o", str(out))
    assert r.returncode == 0, r.stderr
    w = np.array([float(x["tip_u2"]) for x in rows_of(out)])
    assert not np.any((w < -1 + 1 / math.sqrt(3)) & (w > -1 - 1 / math.sqrt(3)))


def test_cli_branch_check_warns_when_it_cannot_cut_back(cli, tmp_path):
    out = tmp_path / "pb.csv"
    r = cli("run", "-e", "post-buckling", "--set", "analysis.increments=4", "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert "another equilibrium branch" not in r.stderr
    y = [float(x["tip_u2"]) for x in rows_of(out)]
    assert y[-1] > 79.0  # the perturbation's side
    r = cli("run", "-e", "post-buckling", "--set", "analysis.increments=4", "--set", "analysis.max_cutbacks=0",
            "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert "warning" in r.stderr and "another equilibrium branch" in r.stderr and "load factor 0.5" in r.stderr


@pytest.mark.parametrize("setting, field", [
    ("analysis.control=sideways", "analysis.control"),
    ("analysis.arc_length=0.1", "analysis.arc_length"),  # without control = "arc-length"
    ("analysis.branch_check=3", "analysis.branch_check"),
])
def test_cli_bad_static_control_keys_exit_2_naming_the_field(cli, setting, field):
    r = cli("run", "-e", "tip-load", "--set", setting, "-o", "/dev/null")
    assert r.returncode == 2
    assert field in r.stderr


def post_buckling_model():
    m = sb.Model()
    nodes = m.add_straight_beam([0.0, 0.0], [100.0, 0.0], 16, sb.Section(E=1e7, A=1.0, I=1 / 12))
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fx=-416.66666666666667, fy=0.41666666666666667)
    return m, nodes[-1]


def test_python_branch_check_and_arc_length():
    m, tip = post_buckling_model()
    with pytest.warns(sb.BalanceWarning, match="another equilibrium branch"):
        r = sb.solve_static(m, increments=4, max_cutbacks=0)
    assert r.warnings and r.displacements[-1, tip, 1] < 0  # kept, and said
    r = sb.solve_static(m, increments=4, branch_check=False)
    assert not r.warnings and r.displacements[-1, tip, 1] < 0  # the mirror image, silently: the check off
    followed = sb.solve_static(m, increments=4)
    arc = sb.solve_static(m, increments=40, control="arc-length")
    fine = sb.solve_static(m, increments=40)
    for res in (followed, arc):
        assert res.load_factor[-1] == 1.0
        assert np.allclose(res.displacements[-1, tip, :2], fine.displacements[-1, tip, :2], atol=1e-7)
    with pytest.raises(sb.InputError, match="control"):
        sb.solve_static(m, control="riks")


def test_cli_arc_length_stops_at_max_steps_with_the_path_kept(cli, tmp_path):
    """max_steps reached before load_factor: exit 3, the message names the key, every
    converged state of the path is in the CSV (each on the exact curve)."""
    case = tmp_path / "truss.toml"
    case.write_text(TRUSS)
    out = tmp_path / "short.csv"
    r = cli("run", str(case), "--set", "analysis.max_steps=3", "-o", str(out))
    assert r.returncode == 3
    assert "analysis.max_steps" in r.stderr and "not reached in 3 steps" in r.stderr
    rows = rows_of(out)
    assert len(rows) == 4  # the unloaded state and 3 steps
    lam = np.array([float(x["load_factor"]) for x in rows])
    w = np.array([float(x["tip_u2"]) for x in rows])
    assert np.allclose(0.5 * w * (w + 1) * (w + 2), -0.3 * lam, atol=1e-12) and lam[-1] < 1.0
