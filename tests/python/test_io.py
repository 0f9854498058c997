"""Results saved with Table.save / save() and read with slidebeam.load round-trip exactly
(.npz always; .h5 where h5py is installed), with the case text that produced the run and
the slidebeam version. The reloaded case text reruns to the same numbers (same
deterministic native code on the same text, so bit for bit)."""
import numpy as np
import pytest

import slidebeam as sb
from slidebeam import storage

FORMATS = ["npz", "h5"]


def _need(fmt):
    if fmt == "h5":
        pytest.importorskip("h5py", reason="h5py is not installed: the .h5 round trip is not tested")


def _short_rs():
    # The reverse spaghetti example, 0.2 s of it (kept short; same text otherwise).
    text = sb.example_text("reverse-spaghetti")
    assert "t_end = 10.0" in text
    return text.replace("t_end = 10.0", "t_end = 0.2")


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    path = tmp_path_factory.mktemp("case") / "rs.toml"
    path.write_text(_short_rs())
    return sb.run_case(str(path))


@pytest.mark.parametrize("fmt", FORMATS)
def test_table_round_trip_with_case_text_and_version(table, tmp_path, fmt):
    _need(fmt)
    assert table.case_text == _short_rs() and table.source.endswith("rs.toml")
    p = table.save(tmp_path / f"run.{fmt}")
    back = sb.load(p)
    assert isinstance(back, sb.Table)
    assert back.columns == table.columns
    assert back.data.dtype == np.float64 and np.array_equal(back.data, table.data)
    assert back.completed and back.message == table.message
    assert back.case_text == table.case_text and back.source == table.source
    assert back.metadata["slidebeam_version"] == sb.__version__ and back.metadata["format"] == storage.FORMAT
    # The saved case reproduces the run.
    rerun = sb.run_case(back.case())
    assert np.array_equal(rerun.data, table.data)


@pytest.mark.parametrize("fmt", FORMATS)
def test_sliding_beam_run_keeps_its_case(tmp_path, fmt):
    _need(fmt)
    beam = sb.SlidingBeam(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858, elements=4)
    t = beam.run(sb.sliding.quadratic(0.4255, 0.041), t_end=0.05, dt=1e-3, initial={"tip_deflection": 0.01},
                 damping="yuh-young")
    back = sb.load(t.save(tmp_path / f"slide.{fmt}"))
    assert back.case()["motion"] == {"kind": "quadratic", "L0": 0.4255, "V0": 0.041, "A0": 0.0}
    assert back.case()["sliding"]["elements"] == 4
    assert np.array_equal(back.data, t.data)
    assert np.array_equal(sb.run_case(back.case()).data, t.data)


def _model():
    m = sb.Model()
    nodes = m.add_straight_beam((0, 0), (1, 0), 4, sb.Section(E=1.0, A=1e4, I=1.0, rho=1.0))
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fy=1.0)
    return m


@pytest.mark.parametrize("fmt", FORMATS)
def test_static_and_dynamic_results_round_trip(tmp_path, fmt):
    _need(fmt)
    st = sb.solve_static(_model(), increments=3)
    dy = sb.solve_dynamic(_model(), dt=0.05, t_end=0.3)
    assert st.nodes.shape == (5, 2) and dy.nodes.shape == (5, 2)
    for res, cls, fields in ((st, sb.StaticResult, ("load_factor", "displacements", "iterations", "nodes")),
                             (dy, sb.DynamicResult, ("t", "displacements", "velocities", "accelerations", "kinetic_energy",
                                                     "strain_energy", "iterations", "nodes"))):
        back = sb.load(res.save(tmp_path / f"{cls.__name__}.{fmt}"))
        assert type(back) is cls and back.completed and back.message == res.message
        for f in fields:
            a, b = getattr(res, f), getattr(back, f)
            assert np.asarray(b).dtype == np.asarray(a).dtype and np.array_equal(a, b), f
        assert back.metadata["slidebeam_version"] == sb.__version__


def test_partial_results_keep_completed_false(tmp_path):
    t = sb.Table(["t", "x"], np.array([[0.0, 1.0], [0.1, 2.0]]), completed=False, message="stopped at t = 0.1")
    back = sb.load(t.save(tmp_path / "p.npz"))
    assert not back.completed and back.message == "stopped at t = 0.1" and back.case_text == ""


def test_npz_needs_no_pickle_and_is_plain_numpy(table, tmp_path):
    p = table.save(tmp_path / "plain.npz")
    with np.load(p, allow_pickle=False) as z:
        assert str(z["kind"]) == "Table" and list(z["columns"]) == table.columns
        assert str(z["case_text"]) == table.case_text


def test_bad_paths_name_the_field(tmp_path, table):
    with pytest.raises(sb.InputError, match=r"^path: .*\.csv"):
        table.save(tmp_path / "x.csv")
    (tmp_path / "other.npz").write_bytes(b"")
    np.savez(tmp_path / "other.npz", a=np.zeros(2))
    with pytest.raises(sb.InputError, match="not a slidebeam result file"):
        sb.load(tmp_path / "other.npz")
    with pytest.raises(TypeError, match="cannot save"):
        storage.save(object(), tmp_path / "x.npz")


def test_h5_layout_is_browsable(table, tmp_path):
    h5py = pytest.importorskip("h5py", reason="h5py is not installed")
    p = table.save(tmp_path / "b.h5")
    with h5py.File(p, "r") as f:
        assert f.attrs["kind"] == "Table" and f.attrs["slidebeam_version"] == sb.__version__
        assert np.array_equal(f["columns/tip_u2"][()], table["tip_u2"])
        assert f["case_text"][()].decode() == table.case_text


def test_sweep_tables_keep_the_case_of_each_run():
    from concurrent.futures import ThreadPoolExecutor

    from slidebeam import sweep as sw

    with ThreadPoolExecutor(1) as ex:
        res = sw.sweep("tip-load", {"mesh.elements": [4, 8]}, executor=ex, keep_tables=True)
    for n, t in zip((4, 8), res.tables):
        assert t.case()["mesh"]["elements"] == n
        assert np.array_equal(sb.run_case(t.case()).data, t.data)
