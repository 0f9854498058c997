"""Every plot and animation of slidebeam.plot takes every kind of result (issue #18): static
and dynamic Model runs (solve_static, solve_dynamic), sliding tables with and without the
computed nodes, frame case tables, Galerkin and 3D tables, and saved files. A plot that
has nothing to draw for a result (a static run's energy, a 3D run's shape) says so with a
ValueError naming the columns it has, never a TypeError. Headless: the Agg canvas."""
import numpy as np
import pytest

pytest.importorskip("matplotlib")

import slidebeam as sb
from slidebeam import plot
from slidebeam.results import Result


def _model():
    m = sb.Model()
    sec = sb.Section(E=1.0e7, A=1.0, I=1.0 / 12.0, rho=1.0e-4)
    nodes = m.add_straight_beam((0.0, 0.0), (10.0, 0.0), 4, sec, formulation="cgsm")
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fy=200.0, history={"kind": "constant"})
    return m


def _results():
    m = _model()
    short = {"analysis.t_end": 0.2}
    return {
        "static": sb.solve_static(m, increments=4),
        "dynamic": sb.solve_dynamic(m, dt=1e-3, t_end=0.02),
        "sliding": sb.run_case(sb.case_with("reverse-spaghetti", overrides=short)),
        "sliding-nodal": sb.run_case(sb.case_with("reverse-spaghetti", overrides={**short, "output.shape": True})),
        "frame-static-nodal": sb.run_case(sb.case_with("tip-load", overrides={"output.shape": True})),
        "frame-dynamic": sb.run_case(sb.case_with("cantilever-ramp", overrides={"analysis.t_end": 0.02})),
        "frame-dynamic-nodal": sb.run_case(sb.case_with("cantilever-ramp", overrides={"analysis.t_end": 0.02,
                                                                                       "output.shape": True})),
        "galerkin": sb.run_case(sb.case_with("galerkin-tc01", overrides={"analysis.t_end": 0.5})),
        "3d": sb.run_case(sb.case_with("bend45", overrides={"analysis.increments": 4, "analysis.max_cutbacks": 8})),
    }


RESULTS = _results()
HAS_SHAPE = {"static", "dynamic", "sliding", "sliding-nodal", "frame-static-nodal", "frame-dynamic-nodal", "galerkin"}
HAS_ENERGY = {"dynamic", "sliding", "sliding-nodal", "frame-dynamic", "frame-dynamic-nodal", "galerkin"}


def _call(name, result):
    t = result.t
    times = [t[0], t[-1]]
    return {
        "plot_history": lambda: plot.plot_history(result),
        "plot_phase": lambda: plot.plot_phase(result, result.columns[0], result.columns[1]),
        "plot_shapes": lambda: plot.plot_shapes(result, times),
        "plot_frame_strip": lambda: plot.plot_frame_strip(result, times),
        "animate_sliding": lambda: plot.animate_sliding(result, frames=3),
        "plot_energy": lambda: plot.plot_energy(result),
    }[name]()


PLOTS = ["plot_history", "plot_phase", "plot_shapes", "plot_frame_strip", "animate_sliding", "plot_energy"]


@pytest.mark.parametrize("kind", list(RESULTS))
@pytest.mark.parametrize("name", PLOTS)
def test_every_plot_takes_every_result(name, kind):
    result = RESULTS[kind]
    assert isinstance(result, Result)
    needs = HAS_SHAPE if name in ("plot_shapes", "plot_frame_strip", "animate_sliding") else \
        HAS_ENERGY if name == "plot_energy" else set(RESULTS)
    if kind in needs:
        out = _call(name, result)
        fig = out if name != "animate_sliding" else out.slidebeam_draw.beam.figure
        assert fig.axes
    else:
        with pytest.raises(ValueError, match=r"result: .*(no energy history|3D frame run|no nodal shape)"):
            _call(name, result)


@pytest.mark.parametrize("kind", ["static", "dynamic", "sliding-nodal", "frame-dynamic-nodal"])
def test_shapes_draw_the_computed_nodes(kind):
    result = RESULTS[kind]
    nod = result.nodal
    fig = plot.plot_shapes(result, [result.t[-1]])
    line = fig.axes[0].lines[0]
    x, y = line.get_data()
    assert np.array_equal(x, nod.x[-1]) and np.array_equal(y, nod.y[-1])  # the nodes themselves, not a curve through the tip
    anim = plot.animate_sliding(result, frames=2)
    draw = anim.slidebeam_draw
    draw(1)
    bx, by = draw.beam.get_data()
    assert np.array_equal(bx, nod.x[-1]) and np.array_equal(by, nod.y[-1])


def test_the_dynamic_result_is_plotted_by_name():
    # Was: TypeError in plot_history, plot_energy and animate_sliding (issue #18).
    res = RESULTS["dynamic"]
    fig = plot.plot_history(res, "tip_u2")
    x, y = fig.axes[0].lines[0].get_data()
    assert np.array_equal(x, res.t) and np.array_equal(y, res.displacements[:, -1, 1])
    fig = plot.plot_energy(res)
    assert np.array_equal(fig.axes[0].lines[0].get_data()[1], res.kinetic_energy)


@pytest.mark.parametrize("kind", ["static", "dynamic", "sliding-nodal", "galerkin", "3d"])
@pytest.mark.parametrize("ext", [".npz", ".h5"])
def test_save_load_round_trip_of_every_result(kind, ext, tmp_path):
    if ext == ".h5":
        pytest.importorskip("h5py")
    result = RESULTS[kind]
    back = sb.load(result.save(tmp_path / ("r" + ext)))
    assert type(back) is type(result)
    assert back.columns == result.columns
    for c in result.columns:
        assert np.array_equal(back[c], result[c]), c
    assert back.has_nodal == result.has_nodal
    if result.has_nodal:
        assert np.array_equal(back.nodal.x, result.nodal.x)
    fig = plot.plot_history(str(tmp_path / ("r" + ext)))  # a saved result's path is a result too
    assert fig.axes


@pytest.mark.parametrize("kind", ["static", "dynamic", "sliding", "galerkin", "3d"])
def test_to_pandas_and_to_xarray_with_units(kind):
    result = RESULTS[kind]
    pd = pytest.importorskip("pandas")
    df = result.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == result.columns and len(df) == len(result.t)
    xr = pytest.importorskip("xarray")
    ds = result.to_xarray()
    dim = result.columns[0]
    assert list(ds.sizes)[0] == dim
    assert np.array_equal(ds[dim].values, result.t)
    for c in result.columns[1:]:
        assert "units" in ds[c].attrs
    if kind == "sliding":
        assert ds["t"].attrs["units"] == "s" and ds["tip_x"].attrs["units"] == "m" and ds["drive_power"].attrs["units"] == "W"
    if result.has_nodal:
        assert ds["theta"].attrs["units"] == "rad" and ds["x"].dims == (dim, "node")


def test_to_xarray_without_xarray_says_what_to_install(monkeypatch):
    import importlib

    real = importlib.import_module

    def fake(name, *args):
        if name == "xarray":
            raise ImportError("no xarray")
        return real(name, *args)

    monkeypatch.setattr(importlib, "import_module", fake)
    with pytest.raises(ImportError, match=r"DynamicResult.to_xarray needs the optional package 'xarray': pip install xarray"):
        RESULTS["dynamic"].to_xarray()


@pytest.mark.parametrize("example, clamped", [("galerkin-tc01", False), ("galerkin-tc09", True)])
def test_galerkin_shape_from_its_modes_meets_the_recorded_deflection(example, clamped):
    # The drawn shape is the model's own, L0 sum q_i phi_i(S) over x1 = L(t) S, with the
    # eigenfunctions evaluated here independently of modal/beam_modes.hpp: at the output
    # point (tip, or mid-span when clamped-clamped) it equals the tip_deflection column.
    tab = sb.run_case(sb.case_with(example, overrides={"analysis.t_end": 0.5}))
    fig = plot.plot_shapes(tab, [tab.t[-1]], points=41, channel=False)
    x, y = fig.axes[0].lines[0].get_data()
    out = 20 if clamped else 40
    assert y[out] == pytest.approx(tab["tip_deflection"][-1], abs=1e-14)
    assert x[-1] == pytest.approx(tab["L"][-1], abs=1e-15) and (x[0], y[0]) == pytest.approx((0.0, 0.0), abs=1e-15)
