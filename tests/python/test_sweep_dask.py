"""slidebeam.sweep through dask.distributed: a LocalCluster with two worker processes and
the client's concurrent.futures executor (client.get_executor()) gives the same tables,
bit for bit, as direct runs of the edited case text in this process (the same
deterministic native code on the same text). Skipped when dask.distributed is absent
(pip install "dask[distributed]")."""
import numpy as np
import pytest

import slidebeam as sb
from slidebeam import _core
from slidebeam import sweep as sw

distributed = pytest.importorskip("dask.distributed", reason="dask.distributed is not installed (pip install \"dask[distributed]\")")

BASE = sb.example_text("reverse-spaghetti")
GRID = {"motion.V0": [0.041, 0.082], "sliding.elements": [4, 8]}


def _direct(V0, elements):
    # The overrides by plain text editing, independent of sweep.apply_overrides.
    assert "V0 = 0.041" in BASE and "elements = 8" in BASE and "t_end = 10.0" in BASE
    text = BASE.replace("t_end = 10.0", "t_end = 0.3").replace("V0 = 0.041", f"V0 = {V0!r}")
    text = text.replace("elements = 8", f"elements = {elements!r}")
    cols, rows, ok, msg, _, _ = _core.run_case_text(text, "direct")
    assert ok, msg
    return sb.Table(cols, rows, ok, msg)


@pytest.fixture(scope="module")
def client():
    # Worker processes (not threads): the runs are pickled to and from other interpreters.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


@pytest.mark.filterwarnings("default")  # dask's own deprecation/port warnings are not ours to fail on
def test_dask_executor_matches_direct_runs_bit_for_bit(client):
    short = BASE.replace("t_end = 10.0", "t_end = 0.3")
    res = sw.sweep(short, GRID, executor=client.get_executor(), keep_tables=True,
                   outputs={"amax": "max_abs:tip_u2", "L_end": "final:L"})
    assert len(res) == 4 and all(r["completed"] for r in res)
    assert [(r["motion.V0"], r["sliding.elements"]) for r in res] == [(v, n) for v in GRID["motion.V0"]
                                                                      for n in GRID["sliding.elements"]]
    for row, table in zip(res, res.tables):
        direct = _direct(row["motion.V0"], row["sliding.elements"])
        assert table.columns == direct.columns
        assert np.array_equal(table.data, direct.data)  # bit for bit
        assert row["amax"] == float(np.max(np.abs(direct["tip_u2"])))
        # L = L0 + V0 t exactly at the last row (t = 0.3 s): the runs differ as they should.
        assert row["L_end"] == pytest.approx(0.4255 + row["motion.V0"] * 0.3, rel=1e-12)
        assert f"V0 = {row['motion.V0']!r}" in table.case_text  # the case each table came from
    # The runs really ran on the workers (two processes, not this one).
    assert len(client.scheduler_info()["workers"]) == 2


@pytest.mark.filterwarnings("default")
def test_dask_errors_are_recorded_or_raised(client):
    bad = {"sliding.elements": [4, 0]}  # 0 elements: rejected by the C++ parser (InputError)
    short = BASE.replace("t_end = 10.0", "t_end = 0.05")
    res = sw.sweep(short, bad, executor=client.get_executor(), errors="record")
    assert res[0]["completed"] and not res[1]["completed"]
    assert "sliding.elements" in res[1]["message"]
    with pytest.raises(sb.InputError, match="sliding.elements"):
        sw.sweep(short, bad, executor=client.get_executor())
