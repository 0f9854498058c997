"""Progress of a run from Python (slidebeam.progress): the callable sees the rows as they
come, returning False stops the run with the rows so far, an exception it raises stops the
run and reaches the caller, progress=True draws a bar without changing the result."""
import numpy as np
import pytest

import slidebeam as sb

STRIP = dict(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858)  # section 6.1.1


def test_a_progress_callable_sees_increasing_times_and_can_stop_the_run():
    seen = []

    def watch(row):
        seen.append(row["t"])
        return row["t"] < 0.3  # False once t >= 0.3 s: stop

    # 10 s of reverse spaghetti take about 1 s: the callable is called at the first row and then
    # every 0.1 s of wall time, so it sees t >= 0.3 s long before the end
    full = sb.run_case("reverse-spaghetti")
    part = sb.run_case("reverse-spaghetti", progress=watch)
    assert not part.completed
    assert part.message.startswith("stopped by the progress callback at t = ")
    assert seen and seen == sorted(seen) and seen[-1] >= 0.3
    # the rows kept are the full run's first rows, unchanged
    n = len(part)
    assert 0 < n < len(full)
    assert np.array_equal(part.data, full.data[:n])


def test_progress_true_draws_a_bar_and_changes_nothing(capsys):
    a = sb.run_case("tip-load")
    b = sb.run_case("tip-load", progress=True)
    assert np.array_equal(a.data, b.data) and b.completed
    err = capsys.readouterr().err
    assert "load_factor" in err  # the line (or tqdm's bar) names what advances


def test_an_exception_in_the_callback_reaches_the_caller():
    def boom(row):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        sb.SlidingBeam(**STRIP).run(sb.sliding.quadratic(0.4255, 0.041), t_end=0.2, dt=1e-3, progress=boom)


def test_a_sliding_run_with_a_user_motion_reports_progress():
    rows = []
    motion = sb.UserMotion(L=lambda t: 0.4255 + 0.041 * t, V=lambda t: 0.041, dV=lambda t: 0.0)
    res = sb.SlidingBeam(**STRIP).run(motion, t_end=0.2, dt=1e-3, damping="yuh-young", progress=rows.append)
    assert res.completed and rows and rows[0]["t"] == 0.0


def test_a_bad_progress_value_is_refused_by_name():
    with pytest.raises(sb.InputError, match=r"^progress: must be None, True/False or a callable"):
        sb.run_case("tip-load", progress="yes")
