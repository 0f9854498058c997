"""slidebeam.sweep: a 2x2 grid through a process pool (and dask, if installed) gives the
same numbers as direct sequential runs of the edited case text (same deterministic native
code, so bit-identical)."""
import math
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import slidebeam as sb
from slidebeam import _core
from slidebeam import sweep as sw

BASE = sb.example_text("damped-cantilever")
GRID = {"springs.0.damping": [1.0, 3.0], "loads.0.force": [[0.0, 1.0e4], [0.0, 3.0e4]]}
OUTPUTS = {"vmax": "max_abs:tip_u2", "v_end": "final:tip_u2", "t_end": "final:t"}


def _short(text):
    assert "t_end = 3.0" in text
    return text.replace("t_end = 3.0", "t_end = 0.5")


def direct(alpha, force):
    # The overrides by plain text editing, independent of sweep.apply_overrides.
    assert "damping = 3.0" in BASE and "force = [0.0, 156250.0]" in BASE
    text = _short(BASE).replace("damping = 3.0", f"damping = {alpha!r}", 1)  # springs[0] only
    text = text.replace("force = [0.0, 156250.0]", f"force = [{force[0]!r}, {force[1]!r}]")
    cols, rows, ok, msg, _, _ = _core.run_case_text(text, "direct")  # what sb.run_case does with a file
    assert ok, msg
    t = sb.Table(cols, rows, ok, msg)
    return {"vmax": float(np.max(np.abs(t["tip_u2"]))), "v_end": float(t["tip_u2"][-1]), "t_end": float(t["t"][-1])}


@pytest.fixture(scope="module")
def expected():
    return [direct(a, f) for a in GRID["springs.0.damping"] for f in GRID["loads.0.force"]]


def check(res, expected):
    assert len(res) == 4
    assert [(r["springs.0.damping"], r["loads.0.force"]) for r in res] == [
        (a, f) for a in GRID["springs.0.damping"] for f in GRID["loads.0.force"]]
    for row, exp in zip(res, expected):
        assert row["completed"]
        for k, v in exp.items():
            assert row[k] == v, k
    assert expected[0]["t_end"] == pytest.approx(0.5)
    assert expected[1]["vmax"] > 1.2 * expected[0]["vmax"]  # the runs differ (3x the load, geometrically nonlinear)


def test_process_pool_sweep_matches_sequential_runs(expected):
    res = sw.sweep(_short(BASE), GRID, outputs=OUTPUTS)  # default: ProcessPoolExecutor(max_workers=2)
    check(res, expected)
    arr = res.to_numpy()
    assert arr["vmax"].dtype == float and arr["vmax"].tolist() == [e["vmax"] for e in expected]


def test_explicit_executors_and_list_of_dicts(expected):
    sets = [{"springs.0.damping": a, "loads.0.force": f} for a in GRID["springs.0.damping"] for f in GRID["loads.0.force"]]
    with ProcessPoolExecutor(max_workers=2) as ex:
        check(sw.sweep(_short(BASE), sets, executor=ex, outputs=OUTPUTS), expected)
    with ThreadPoolExecutor(max_workers=2) as ex:  # the native run releases the GIL
        check(sw.sweep(_short(BASE), GRID, executor=ex, outputs=OUTPUTS), expected)


@pytest.mark.filterwarnings("default")  # dask's own deprecation/port warnings are not ours to fail on
def test_dask_local_cluster(expected):
    distributed = pytest.importorskip("dask.distributed", reason="dask.distributed is not installed; "
                                      "the same sweep through a LocalCluster executor is not tested")
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            ex = cluster.get_executor() if hasattr(cluster, "get_executor") else client.get_executor()
            check(sw.sweep(_short(BASE), GRID, executor=ex, outputs=OUTPUTS), expected)


def test_default_outputs_are_the_final_row_and_pandas_is_optional():
    res = sw.sweep("tip-load", {"mesh.elements": [8, 64], "section.A": [1e4]}, executor=ThreadPoolExecutor(1))
    # Elastica v/L = 0.81060902 (Mattiasson 1981, inextensible; A = 1e4 in^2 leaves an axial strain P/EA ~ 1e-8);
    # 64 CGSM elements reach it to ~5e-8 (README, docs/verification.md).
    assert res[0]["load_factor"] == 1.0 and res[1]["tip_u2"] == pytest.approx(81.060902, rel=1e-6)
    assert abs(res[0]["tip_u2"] - 81.060902) > abs(res[1]["tip_u2"] - 81.060902)  # the override took effect
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            res.to_pandas()
    else:
        assert list(res.to_pandas()["mesh.elements"]) == [8, 16]


def test_bad_overrides_and_failures():
    with pytest.raises(sb.InputError, match="no table 'sectoin'"):
        sw.sweep("tip-load", {"sectoin.I": [1.0]}, executor=ThreadPoolExecutor(1))
    with pytest.raises(sb.InputError, match="needs a list"):
        sw.sweep("tip-load", {"section.I": 1.0})
    with ProcessPoolExecutor(max_workers=1) as ex:  # the native InputError crosses the process boundary
        with pytest.raises(sb.InputError, match="material.E"):
            sw.sweep("tip-load", {"material.E": [-1.0]}, executor=ex)
    res = sw.sweep("tip-load", {"material.E": [-1.0, 1e7], "mesh.elements": [64], "section.A": [1e4]}, executor=ThreadPoolExecutor(1),
                   errors="record", outputs=["final:tip_u2"])
    assert not res[0]["completed"] and "material.E" in res[0]["message"] and math.isnan(res[0]["final:tip_u2"])
    assert res[1]["completed"] and res[1]["final:tip_u2"] == pytest.approx(81.060902, rel=1e-6)  # elastica
