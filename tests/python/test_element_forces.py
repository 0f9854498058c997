"""The element forces of a run ([output] forces = true): the CLI's <stem>-forces.csv and
Python's `table.element_forces` ((rows, elements) arrays N1, V1, M1, N2, V2, M2 in the
co-rotated element axes; docs/case-files.md "Element forces").

Expected values are not this code's output: a cantilever under a dead tip load P is in
equilibrium beyond every section, so every element end carries the force (0, P) and the
moment P (x_tip - x) about the section point (x from the deformed nodes of the same run);
a sliding beam's exit section is minus the exit reaction columns (the assembled exit
equations), once the motion has settled under a constant tip load."""
import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import slidebeam as sb
from slidebeam.sliding import SlidingBeam

REPO = Path(__file__).resolve().parents[2]
P_TIP, L_TIP = 833.33333333333333, 100.0  # examples/tip-load.toml: P = 10 EI/L^2 upward at x = L


def _cli():
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    if not os.access(exe, os.X_OK):
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    return exe


def _global(N, V, xa, ya, xb, yb):
    """The (x, y) force of sections (N, V) of elements whose chords run from a to b."""
    d = np.stack([xb - xa, yb - ya])
    e1 = d / np.hypot(*d)
    e2 = np.stack([-e1[1], e1[0]])
    return N * e1 + V * e2


def _check_cantilever_statics(forces, x, y):
    """Every element end of the tip-loaded cantilever against the free part's statics;
    x, y: (nodes,) deformed positions, forces: dict of (elements,) arrays. Newton's
    energy test leaves ~1e-11 of the load here (tests/io/element_forces.test.cpp)."""
    x_tip = x[-1]
    xa, ya, xb, yb = x[:-1], y[:-1], x[1:], y[1:]
    np.testing.assert_allclose(forces["M1"], P_TIP * (x_tip - xa), rtol=0, atol=1e-8 * P_TIP * L_TIP)
    np.testing.assert_allclose(forces["M2"], P_TIP * (x_tip - xb), rtol=0, atol=1e-8 * P_TIP * L_TIP)
    for end in ("1", "2"):
        f = _global(forces["N" + end], forces["V" + end], xa, ya, xb, yb)
        np.testing.assert_allclose(f[0], 0.0, atol=1e-8 * P_TIP)
        np.testing.assert_allclose(f[1], P_TIP, rtol=1e-8)


def test_cli_writes_the_forces_file_beside_the_csv(tmp_path):
    out = subprocess.run([_cli(), "run", "-e", "tip-load", "--set", "output.forces=true", "--set", "output.shape=true",
                          "-o", str(tmp_path / "tip.csv")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "element force sets written to" in out.stdout
    with open(tmp_path / "tip-forces.csv") as f:
        rows = list(csv.DictReader(f))
    with open(tmp_path / "tip-shape.csv") as f:
        shape = list(csv.DictReader(f))
    assert list(rows[0].keys()) == ["load_factor", "element", "N1", "V1", "M1", "N2", "V2", "M2"]
    assert len(rows) == 11 * 16  # the unloaded start and 10 load steps x 16 elements, in order
    assert [int(r["element"]) for r in rows[:16]] == list(range(16))
    last = [r for r in rows if float(r["load_factor"]) == 1.0]
    nodes = [r for r in shape if float(r["load_factor"]) == 1.0]
    forces = {k: np.array([float(r[k]) for r in last]) for k in ("N1", "V1", "M1", "N2", "V2", "M2")}
    _check_cantilever_statics(forces, np.array([float(r["x"]) for r in nodes]), np.array([float(r["y"]) for r in nodes]))


def test_run_case_gives_the_element_forces_with_units_and_they_are_saved(tmp_path):
    case = sb.case_with("tip-load", overrides={"output.forces": True, "output.shape": True})
    tab = sb.run_case(case)
    assert tab.has_element_forces
    ef = tab.element_forces
    assert isinstance(ef, sb.ElementForceHistory)
    assert ef.N1.shape == (len(tab), 16) and ef.elements == 16
    assert ef.fields == ["N1", "V1", "M1", "N2", "V2", "M2"]
    assert ef.units["M1"] == "force length" and ef.units["N1"] == "force"  # a frame: the model's units
    np.testing.assert_array_equal(ef.time, tab["load_factor"])
    _check_cantilever_statics({f: a[-1] for f, a in ef.arrays().items()}, tab.nodal.x[-1], tab.nodal.y[-1])
    # The same numbers as the CLI's file (the same C++ run), and kept by save/load.
    path = tab.save(tmp_path / "tip.npz")
    back = sb.load(path).element_forces
    for f in ef.fields:
        np.testing.assert_array_equal(getattr(back, f), getattr(ef, f))
    assert ef.rows(slice(-1, None)).M1.shape == (1, 16)


def test_element_forces_are_opt_in_and_named_when_missing():
    tab = sb.run_case(sb.case_with("tip-load", overrides={"analysis.increments": 1}))
    assert not tab.has_element_forces
    with pytest.raises(ValueError, match=r"\[output\] forces = true"):
        tab.element_forces
    with pytest.raises(sb.InputError, match="output.forces"):
        sb.run_case(sb.case_with("tip-load", overrides={"output.forces": 1}))


def test_element_forces_to_pandas_and_xarray():
    pd = pytest.importorskip("pandas")
    xr = pytest.importorskip("xarray")
    tab = sb.run_case(sb.case_with("tip-load", overrides={"output.forces": True, "analysis.increments": 2}))
    df = tab.element_forces.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns)[:2] == ["load_factor", "element"]
    assert len(df) == 3 * 16  # the unloaded start and 2 load steps, 16 elements each
    ds = tab.element_forces.to_xarray()
    assert ds["M1"].dims == ("load_factor", "element") and ds["M1"].attrs["units"] == "force length"
    assert isinstance(tab.to_xarray()["N2"], xr.DataArray)


def test_sliding_beam_exit_section_is_the_exit_reaction():
    # The aluminium strip of section 6.3 held at L = 0.4255 m under a constant tip force
    # P = 2 EI/L^2, mass-proportional damping alpha = 90/s and generalized-alpha with
    # rho_inf = 0: by t = 0.6 s the motion has decayed to exp(-27) (the C++ test's case).
    EI, L = 68.96e9 * 1.059e-11, 0.4255
    P = 2.0 * EI / L**2
    beam = SlidingBeam(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858, elements=8)
    tab = beam.run({"kind": "constant", "L0": L}, t_end=0.6, dt=2e-3, integrator="generalized-alpha", rho_inf=0.0,
                   damping={"kind": "rayleigh", "alpha": 90.0, "beta": 0.0}, loads=[{"f2": P}], forces=True, shape=True,
                   output_every=100)
    reacted = sb.run_case(dict(tab.case(), output={"every": 100, "reactions": True}))  # the same run, exit_* columns
    ef, nod = tab.element_forces, tab.nodal
    assert ef.N1.shape == (len(tab), 8) and ef.units["M1"] == "N m"
    root = _global(ef.N1[-1, 0], ef.V1[-1, 0], nod.x1[-1, 0], nod.x2[-1, 0], nod.x1[-1, 1], nod.x2[-1, 1])
    np.testing.assert_allclose(-root, [reacted["exit_f1"][-1], reacted["exit_f2"][-1]], rtol=0, atol=1e-8 * P)
    np.testing.assert_allclose(-ef.M1[-1, 0], reacted["exit_moment"][-1], rtol=0, atol=1e-8 * P * L)
    np.testing.assert_allclose(ef.M1[-1, 0], P * (L + tab["tip_u1"][-1]), rtol=1e-8)


def test_dynamic_frame_tip_section_is_newtons_second_law_of_the_tip_mass():
    # cantilever-ramp with lumped masses: the part beyond the last element's end 2 is the
    # tip node, a point mass m = rho A lo / 2 and rotary inertia J = rho A lo^3 / 78
    # (elements/corotational_beam2d.hpp's lumped masses) under the tip load F(t). Its
    # equation of motion gives the section without the element: (F - m a, -J alpha), a the
    # tip_a* columns. The element forces are elastic only; the inertia m a reaches 29 % of
    # P here, the agreement measured is 1.4e-12 P (Newton's tolerance), checked to 1e-9.
    tab = sb.run_case(sb.case_with("cantilever-ramp", overrides={"mass.model": "lumped", "output.forces": True,
                                                                 "output.shape": True, "analysis.t_end": 0.1}))
    ef, nod = tab.element_forces, tab.nodal
    assert ef.N2.shape == (len(tab), 4)
    np.testing.assert_array_equal(ef.time, tab["t"])
    rhoA, lo, P = 7.3e-4 * 25.0, 25.0, 312500.0
    m, J = 0.5 * rhoA * lo, rhoA * lo**3 / 78.0
    F = P * np.minimum(tab["t"] / 0.03, 1.0)  # history "ramp-constant", t1 = 0.03
    f = _global(ef.N2[:, -1], ef.V2[:, -1], nod.x[:, -2], nod.y[:, -2], nod.x[:, -1], nod.y[:, -1])
    np.testing.assert_allclose(f[0], -m * tab["tip_a1"], rtol=0, atol=1e-9 * P)
    np.testing.assert_allclose(f[1], F - m * tab["tip_a2"], rtol=0, atol=1e-9 * P)
    np.testing.assert_allclose(ef.M2[:, -1], -J * tab["tip_atheta"], rtol=0, atol=1e-9 * P * 100.0)
