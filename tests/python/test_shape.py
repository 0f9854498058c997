"""The whole shape at the saved rows (`result.nodal`, [output] shape = true, the CLI's
<stem>-shape.csv) and its file round trip.

Expected values: the tip columns the same run writes (the shape's last node is the tip,
to the bit), the clamp at the channel exit, and Euler-Bernoulli theory for a cantilever
under a small tip load P at every node (Timoshenko & Gere, Mechanics of Materials):
w(x) = P x^2 (3L - x) / (6 EI), theta(x) = P x (2L - x) / (2 EI). At k = P L^2/EI = 1e-4
the geometric nonlinearity changes them by O(k^2) = 1e-8 relative and cubic elements are
nodally exact for end loads, so 1e-6 of the tip value is the tolerance (Newton's energy
test leaves ~1e-7 relative). Axially the nodes move by the second-order shortening
-1/2 int_0^x w'^2 dx and the stretch int_0^x P sin(theta)/EA dx of the load's axial part."""
import math
import os

import numpy as np
import pytest

import slidebeam as sb
from slidebeam import plot

EXIT, ANGLE = (0.1, -0.2), 30.0
TIP_COLUMNS = {"u1": "tip_u1", "u2": "tip_u2", "theta": "tip_theta", "x": "tip_x", "y": "tip_y"}


def _sliding_case(**over):
    overrides = {"analysis.t_end": 0.3, "channel.exit": list(EXIT), "channel.angle": ANGLE, "output.shape": True}
    overrides.update(over)
    return sb.case_with("reverse-spaghetti", overrides=overrides)


@pytest.fixture(scope="module")
def sliding():
    return sb.run_case(_sliding_case())


@pytest.fixture(scope="module")
def frame_dynamic():
    return sb.run_case(sb.case_with("cantilever-ramp", overrides={"analysis.t_end": 0.05, "output.shape": True}))


def test_sliding_shape_is_time_by_node_and_ends_at_the_tip_columns(sliding):
    nod = sliding.nodal
    assert sliding.has_nodal
    assert nod.x.shape == (len(sliding), 9) and nod.fields == ["x", "y", "theta", "u1", "u2", "x1", "x2"]
    assert nod.units["x"] == "m" and nod.units["theta"] == "rad" and nod.time_name == "t"
    assert np.array_equal(nod.time, sliding["t"])
    for f, c in TIP_COLUMNS.items():
        assert np.array_equal(getattr(nod, f)[:, -1], sliding[c]), f  # the same operations: equal to the bit
    assert np.array_equal(nod.x1[:, -1], sliding["L"] + sliding["tip_u1"])
    # Node 0 is clamped at the channel exit.
    assert np.all(nod.x[:, 0] == EXIT[0]) and np.all(nod.y[:, 0] == EXIT[1])
    assert np.all(nod.x1[:, 0] == 0.0) and np.all(nod.x2[:, 0] == 0.0) and np.all(nod.theta[:, 0] == 0.0)
    # Global = exit + R(angle) (x1, x2) at every node.
    c, s = math.cos(math.radians(ANGLE)), math.sin(math.radians(ANGLE))
    assert nod.x == pytest.approx(EXIT[0] + c * nod.x1 - s * nod.x2, abs=1e-15)
    assert nod.y == pytest.approx(EXIT[1] + s * nod.x1 + c * nod.x2, abs=1e-15)


def test_sliding_beam_run_takes_shape_true():
    beam = sb.SlidingBeam(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858, elements=4, channel_angle=-90.0)
    tab = beam.run(sb.sliding.quadratic(0.4, 0.05), t_end=0.02, dt=1e-3, shape=True,
                   initial={"tip_deflection": 0.01})
    assert tab.nodal.x.shape == (len(tab), 5)
    assert np.array_equal(tab.nodal.y[:, -1], tab["tip_y"])
    no_shape = beam.run(sb.sliding.quadratic(0.4, 0.05), t_end=0.002, dt=1e-3)
    assert not no_shape.has_nodal
    with pytest.raises(ValueError, match=r"output\] shape = true"):
        no_shape.nodal


def test_frame_case_shape_static_and_dynamic(frame_dynamic):
    nod = frame_dynamic.nodal
    assert nod.fields == ["x", "y", "theta", "u1", "u2"] and not nod.in_channel
    assert nod.units["x"] == "length"
    for f in ("u1", "u2", "theta"):
        assert np.array_equal(getattr(nod, f)[:, -1], frame_dynamic["tip_" + f])
    assert np.array_equal(nod.x[:, -1], 100.0 + nod.u1[:, -1])  # the mesh ends at x = 100 in
    static = sb.run_case(sb.case_with("tip-load", overrides={"output.shape": True}))
    assert static.nodal.time_name == "load_factor" and np.array_equal(static.nodal.time, static["load_factor"])
    assert np.array_equal(static.nodal.u2[:, -1], static["tip_u2"])
    assert np.array_equal(static.t, static["load_factor"])


def test_model_result_shape_is_euler_bernoulli_at_every_node():
    E, I, L, n = 1.0e7, 1.0 / 12.0, 2.0, 8
    EI = E * I
    P = 1e-4 * EI / L**2
    m = sb.Model()
    nodes = m.add_straight_beam((2.0, 3.0), (2.0 + L, 3.0), n, sb.Section(E=E, A=1.0, I=I), formulation="cgsm")
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fy=P)
    res = sb.solve_static(m, increments=2)
    x = np.linspace(0.0, L, n + 1)
    tip = P * L**3 / (3 * EI)
    nod = res.nodal
    assert nod.u2[-1] == pytest.approx(P * x**2 * (3 * L - x) / (6 * EI), abs=1e-6 * tip)
    assert nod.theta[-1] == pytest.approx(P * x * (2 * L - x) / (2 * EI), abs=1e-6 * P * L**2 / (2 * EI))
    # Axially, second order: the shortening -1/2 int_0^x w'^2 = -(P/2EI)^2 (4 L^2 x^3/3 - L x^4
    # + x^5/5)/2 (1.2e-9 here) and the stretch by the load's axial part P sin(theta):
    # int_0^x P theta/EA = P^2 (L x^2 - x^3/3) / (2 EI EA) (1.4e-10).
    shortening = 0.5 * (P / (2 * EI)) ** 2 * (4 * L**2 * x**3 / 3 - L * x**4 + x**5 / 5)
    stretch = P**2 * (L * x**2 - x**3 / 3) / (2 * EI * E * 1.0)
    assert nod.x[-1] == pytest.approx(2.0 + x - shortening + stretch, abs=1e-6 * tip)
    assert np.array_equal(nod.y[-1], 3.0 + nod.u2[-1])
    assert np.array_equal(res["tip_u2"], res.displacements[:, -1, 1])
    assert np.array_equal(res["n4_theta"], res.displacements[:, 4, 2])


def test_bad_output_shape_is_refused_by_name():
    with pytest.raises(sb.InputError, match=r"output\.shape: must be true or false, got"):
        sb.run_case(_sliding_case(**{"output.shape": 1}))
    with pytest.raises(sb.InputError, match=r"output\.shape: must be true or false, got"):
        sb.run_case(sb.case_with("tip-load", overrides={"output.shape": "yes"}))
    with pytest.raises(sb.InputError, match=r"output\.shape: is not available for 3D frames yet"):
        sb.run_case(sb.case_with("bend45", overrides={"output.shape": True}))


@pytest.mark.parametrize("ext", [".npz", ".h5"])
def test_shape_save_load_round_trip(sliding, tmp_path, ext):
    if ext == ".h5":
        pytest.importorskip("h5py")
    back = sb.load(sliding.save(tmp_path / ("run" + ext)))
    assert back.has_nodal and back.nodal.fields == sliding.nodal.fields
    for f in sliding.nodal.fields:
        assert np.array_equal(getattr(back.nodal, f), getattr(sliding.nodal, f))
    assert np.array_equal(back.data, sliding.data) and back.columns == sliding.columns
    if ext == ".h5":
        import h5py

        with h5py.File(tmp_path / ("run" + ext)) as f:
            assert f["nodal/x"].shape == sliding.nodal.x.shape


def test_cli_writes_the_shape_file_in_long_format(cli, tmp_path):
    case = tmp_path / "case.toml"
    case.write_text(sb._toml.dumps(_sliding_case(**{"analysis.t_end": 0.05})))
    out = tmp_path / "run.csv"
    p = cli("run", str(case), "-o", str(out))
    assert p.returncode == 0, p.stderr
    shape = tmp_path / "run-shape.csv"
    assert f"nodal shapes written to {shape}" in p.stdout
    header = shape.read_text().splitlines()[0]
    assert header == "t,node,x,y,theta,u1,u2,x1,x2"
    table = plot.read_csv(out)  # reads run-shape.csv beside it
    ref = sb.run_case(_sliding_case(**{"analysis.t_end": 0.05}))
    for f in ref.nodal.fields:  # shortest round-trip numbers: the same doubles
        assert np.array_equal(getattr(table.nodal, f), getattr(ref.nodal, f)), f
    assert np.array_equal(table.nodal.x[:, -1], table["tip_x"])


def test_cli_without_shape_writes_no_shape_file(cli, tmp_path):
    out = tmp_path / "tip.csv"
    p = cli("run", "-e", "tip-load", "-o", str(out))
    assert p.returncode == 0, p.stderr
    assert not os.path.exists(tmp_path / "tip-shape.csv") and "nodal shapes" not in p.stdout


def test_nodal_to_pandas_and_xarray(sliding):
    pd = pytest.importorskip("pandas")
    df = sliding.nodal.to_pandas()
    assert list(df.columns) == ["t", "node", "x", "y", "theta", "u1", "u2", "x1", "x2"]
    assert len(df) == len(sliding) * 9 and isinstance(df, pd.DataFrame)
    xr = pytest.importorskip("xarray")
    ds = sliding.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["x"].dims == ("t", "node") and ds["x"].attrs["units"] == "m"
    assert ds["tip_u2"].attrs["units"] == "m" and ds["drive_force"].attrs["units"] == "N"
    assert np.array_equal(ds["x"].values, sliding.nodal.x)
