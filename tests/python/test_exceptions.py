"""One exception hierarchy for every front-end function (issue #22 item 2).

Bad input raises slidebeam.InputError (a ValueError) whose message starts with the field;
a run that stops early raises slidebeam.AnalysisError whose `.partial` holds the converged
results in the type the function returns on success, the last of them at the time or load
factor the message names (empty but typed when nothing converged). No native exception
class (`_core.NativeAnalysisError`, a bare RuntimeError of a failed cast) reaches the user,
and the exceptions survive pickling (process pools, dask) with their `.partial`.
Expected positions are read from each run's own message, never copied from earlier output."""
import math
import pickle
import re
import tomllib

import numpy as np
import pytest

import slidebeam as sb
from slidebeam import _core
from slidebeam.stability import FloquetResult, StabilityChart
from slidebeam.sweep import SweepResult, sweep


def example(name):
    return tomllib.loads(sb.example_text(name))


def cantilever(history=None, rho=1.0):
    m = sb.Model()
    nodes = m.add_straight_beam((0, 0), (1, 0), 4, sb.Section(E=1.0, A=1e3, I=1.0, rho=rho))
    m.clamp(nodes[0])
    m.add_load(nodes[-1], fy=1.0, history=history)
    return m


def until(t_last, then=math.nan):
    """A load history f(t) = 1 up to t_last, then `then` (a value, or an exception to raise)."""
    def f(t):
        if t <= t_last + 1e-12:
            return 1.0
        if isinstance(then, type) and issubclass(then, BaseException):
            raise then("raised by the test's load history")
        return then
    return f


SLIDING_BEAM = sb.SlidingBeam(E=68.96e9, A=4.3434e-5, I=1.059e-11, rho=3144.3858)
# reverse spaghetti with a 10 kN tip force ramped over 0.2 s (test_reliability_runs.py): diverges at t ~ 0.013 s
SLIDING_KW = dict(damping="yuh-young", loads=[{"f2": 1.0e4, "history": "ramp-constant", "t1": 0.2}], max_cutbacks=1,
                  output_every=10)


def _frame_dynamic_case():
    case = example("cantilever-ramp")
    case["loads"][0]["force"] = [0.0, 3.125e6]
    case["analysis"].update(max_iterations=4, max_cutbacks=0)
    return case


def _frame3d_case():
    case = example("bend45")
    case["analysis"].update(increments=4, max_iterations=11, max_cutbacks=0)  # fails at load factor 0.25 -> 0.5
    return case


def _galerkin_case():
    case = example("galerkin-reverse-spaghetti")
    case["galerkin"]["gravity"] = 1e200
    return case


def _with(case, dotted, value):
    node = case
    keys = dotted.split(".")
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return case


# ---------------------------------------------------------------- bad input

INPUT_ERRORS = {
    "solve_static": ("newton", lambda: sb.solve_static(cantilever(), newton="fulll")),
    "solve_dynamic": ("analysis.dt", lambda: sb.solve_dynamic(cantilever(), dt=-1.0, t_end=1.0)),
    "solve_dynamic u0": ("u0", lambda: sb.solve_dynamic(cantilever(), dt=0.01, t_end=0.1, u0="abc")),
    "solve_dynamic history callable": ("history", lambda: sb.solve_dynamic(cantilever(until(0.05, None)), dt=0.01, t_end=0.2)),
    "Model.add_load history": ("history.t1", lambda: cantilever(history={"kind": "ramp", "t1": "x"})),
    "Model.fix": ("dof", lambda: cantilever().fix(0, 1.5)),
    "Section": ("section.E", lambda: sb.Section(E=-1.0, A=1.0, I=1.0)),
    "run_case": ("material.E", lambda: sb.run_case(_with(example("tip-load"), "material.E", -1.0))),
    "run_case galerkin": ("galerkin.modes", lambda: sb.run_case(_with(example("galerkin-reverse-spaghetti"), "galerkin.modes", 0))),
    "run_case frame3d": ("analysis.increments", lambda: sb.run_case(_with(example("bend45"), "analysis.increments", 0))),
    "validate_case": ("material.E", lambda: sb.validate_case(_with(example("tip-load"), "material.E", -1.0))),
    "SlidingBeam.run": ("beam.E", lambda: sb.SlidingBeam(E=-1.0, A=1.0, I=1.0, rho=1.0).run(sb.sliding.quadratic(0.4), 0.1, 0.01)),
    "SlidingBeam.run UserMotion": ("motion", lambda: SLIDING_BEAM.run(
        sb.UserMotion(L=lambda t: 0.4 if t < 0.05 else None, V=lambda t: 0.0, dV=lambda t: 0.0), 0.2, 1e-3)),
    "floquet": ("modes", lambda: sb.floquet(1.0, 0.2, modes=0)),
    "stability_chart": ("omega_ratio", lambda: sb.stability_chart([], [0.1])),
    "first_natural_frequency": ("beam.E", lambda: sb.stability.first_natural_frequency({"E": -1.0})),
    "sweep": ("material.E", lambda: sweep("tip-load", {"material.E": [-1.0]}, max_workers=1)),
}


@pytest.mark.parametrize("name", list(INPUT_ERRORS))
def test_bad_input_raises_input_error_naming_the_field(name):
    field, call = INPUT_ERRORS[name]
    with pytest.raises(sb.InputError) as info:
        call()
    assert isinstance(info.value, ValueError)
    assert not isinstance(info.value, sb.AnalysisError)
    assert str(info.value).startswith(field + ":"), str(info.value)
    assert "Unable to cast" not in str(info.value)


# ---------------------------------------------------------------- failed runs


def named_position(message):
    """The load factor or time of the last kept state, as the message names it."""
    m = re.search(r"the last at load factor ([-+0-9.eE]+)", message) or re.search(r"results up to t = ([-+0-9.eE]+)", message)
    assert m, message
    return float(m.group(1))


def _positions(partial):
    """(result type, positions of the kept states) of a partial result."""
    if isinstance(partial, sb.StaticResult):
        return partial.load_factor
    if isinstance(partial, sb.DynamicResult):
        return partial.t
    if isinstance(partial, sb.Table):
        return partial.data[:, 0]
    raise AssertionError(type(partial))


ANALYSIS_ERRORS = {
    # name: (call, result type on success)
    "solve_static NaN history": (lambda: sb.solve_static(cantilever(lambda lam: 1.0 if lam <= 0.5 else math.nan), increments=10),
                                 sb.StaticResult),
    "solve_static diverging Newton": (lambda: sb.solve_static(cantilever(), increments=4, load_factor=100.0, max_iterations=3),
                                      sb.StaticResult),
    "solve_dynamic NaN history": (lambda: sb.solve_dynamic(cantilever(until(0.05)), dt=0.01, t_end=0.2), sb.DynamicResult),
    "solve_dynamic NaN history off the stride": (lambda: sb.solve_dynamic(cantilever(until(0.05)), dt=0.01, t_end=0.2, record_every=4),
                                                 sb.DynamicResult),
    "solve_dynamic raising history": (lambda: sb.solve_dynamic(cantilever(until(0.05, ZeroDivisionError)), dt=0.01, t_end=0.2),
                                      sb.DynamicResult),
    "solve_dynamic energy-conserving NaN history": (lambda: sb.solve_dynamic(
        _lumped(cantilever(until(0.05))), dt=0.01, t_end=0.2, integrator="energy-conserving"), sb.DynamicResult),
    "run_case frame dynamic": (lambda: sb.run_case(_frame_dynamic_case()), sb.Table),
    "run_case frame3d": (lambda: sb.run_case(_frame3d_case()), sb.Table),
    "run_case galerkin": (lambda: sb.run_case(_galerkin_case()), sb.Table),
    "SlidingBeam.run": (lambda: SLIDING_BEAM.run(sb.sliding.quadratic(0.4255, 0.041), 0.5, 1e-3, **SLIDING_KW), sb.Table),
    "SlidingBeam.run UserMotion": (lambda: SLIDING_BEAM.run(
        sb.UserMotion(L=lambda t: 0.4255 + 0.041 * t, V=lambda t: 0.041, dV=lambda t: 0.0), 0.5, 1e-3, **SLIDING_KW), sb.Table),
}


def _lumped(model):
    model.set_mass_model("lumped")
    return model


@pytest.mark.parametrize("name", list(ANALYSIS_ERRORS))
def test_failed_run_raises_analysis_error_with_the_converged_states(name):
    call, kind = ANALYSIS_ERRORS[name]
    try:
        call()
    except sb.AnalysisError as e:  # the package's class catches it
        error = e
    else:
        pytest.fail("the run did not fail")
    message = str(error)
    partial = error.partial
    assert type(partial) is kind
    assert not partial.completed and partial.message == message
    positions = np.asarray(_positions(partial))
    assert len(positions) >= 1 and np.all(np.diff(positions) > 0)
    assert positions[-1] == pytest.approx(named_position(message), rel=1e-9, abs=1e-12), message
    if kind is not sb.Table:
        assert partial.nodes is not None and partial.displacements.shape == (len(positions), len(partial.nodes), 3)
    back = pickle.loads(pickle.dumps(error))  # process pools and dask pickle exceptions
    assert type(back) is sb.AnalysisError and str(back) == message and type(back.partial) is kind


def test_dynamic_run_that_keeps_no_state_has_an_empty_typed_partial():
    # rho = 0: the mass matrix is singular before the first step
    with pytest.raises(sb.AnalysisError, match="the mass matrix is singular.*; no state kept") as info:
        sb.solve_dynamic(cantilever(rho=0.0), dt=0.01, t_end=0.1)
    p = info.value.partial
    assert isinstance(p, sb.DynamicResult) and not p.completed and p.message == str(info.value)
    assert p.t.shape == (0,) and p.displacements.shape == (0, 5, 3) and p.velocities.shape == (0, 5, 3)
    back = pickle.loads(pickle.dumps(info.value))
    assert isinstance(back.partial, sb.DynamicResult)


def test_off_stride_failure_keeps_the_last_converged_state():
    # recorded every 4th step (t = 0, 0.04) plus the last converged one, t = 0.05
    with pytest.raises(sb.AnalysisError) as info:
        sb.solve_dynamic(cantilever(until(0.05)), dt=0.01, t_end=0.2, record_every=4)
    assert info.value.partial.t == pytest.approx([0.0, 0.04, 0.05])
    assert "non-finite value at t = 0.06" in str(info.value)


def test_a_failed_floquet_analysis_is_an_analysis_error_with_an_empty_floquet_result():
    # |a| -> 1: the free length nearly vanishes and the Dormand-Prince step underflows
    with pytest.raises(sb.AnalysisError, match="Floquet analysis: Runge-Kutta") as info:
        sb.floquet(1.0, 0.9999999)
    p = info.value.partial
    assert isinstance(p, FloquetResult) and p.message == str(info.value)
    assert math.isnan(p.spectral_radius) and not p.stable and p.multipliers.size == 0 and p.a == 0.9999999
    assert isinstance(pickle.loads(pickle.dumps(info.value)).partial, FloquetResult)


def test_a_failed_stability_chart_keeps_the_points_computed_before_it():
    with pytest.raises(sb.AnalysisError) as info:
        sb.stability_chart([0.5, 1.0], [0.1, 0.9999999])
    message = str(info.value)
    p = info.value.partial
    assert isinstance(p, StabilityChart) and not p.completed and p.message == message
    m = re.search(r"stopped at omega_ratio = ([0-9.]+), a = ([0-9.]+): .*; (\d+) of 4 points computed", message)
    assert m, message
    assert (float(m.group(1)), float(m.group(2))) == (0.5, 0.9999999)
    finite = np.isfinite(p.spectral_radius)
    assert finite.sum() == int(m.group(3)) == 1 and finite[0, 0]
    assert p.spectral_radius[0, 0] == pytest.approx(sb.floquet(0.5, 0.1).spectral_radius, rel=1e-12)


def test_a_failed_sweep_run_raises_analysis_error_with_the_sweep_result():
    case = example("post-buckling")
    case["analysis"] = {"increments": 8, "max_cutbacks": 10}  # completes; with 4 iterations at most it fails
    with pytest.raises(sb.AnalysisError) as info:
        sweep(case, {"analysis.max_iterations": [30, 4]}, max_workers=1)
    message = str(info.value)
    p = info.value.partial
    assert isinstance(p, SweepResult) and len(p) == 2
    assert [r["completed"] for r in p] == [True, False]
    assert message.startswith("sweep run {'analysis.max_iterations': 4}: ") and message.endswith(p[1]["message"])
    failed = p.tables[1]
    assert isinstance(failed, sb.Table) and failed.data[-1, 0] == pytest.approx(named_position(message), rel=1e-9)
    assert isinstance(pickle.loads(pickle.dumps(info.value)).partial, SweepResult)


def test_ctrl_c_inside_a_load_history_callable_raises_keyboard_interrupt_with_partial():
    # a KeyboardInterrupt raised while Python runs the callable (where Ctrl-C usually lands)
    with pytest.raises(KeyboardInterrupt) as info:
        sb.solve_dynamic(cantilever(until(0.05, KeyboardInterrupt)), dt=0.01, t_end=0.2)
    p = info.value.partial
    assert isinstance(p, sb.DynamicResult) and p.t[-1] == pytest.approx(0.05) and len(p.t) == 6
    with pytest.raises(KeyboardInterrupt) as info:
        sb.solve_static(cantilever(lambda lam: 1.0 if lam <= 0.5 else (_ for _ in ()).throw(KeyboardInterrupt)))
    assert info.value.partial.load_factor[-1] == pytest.approx(0.5)


def test_no_native_exception_class_is_visible():
    assert not hasattr(_core, "NativeAnalysisError")
    assert issubclass(sb.InputError, ValueError) and issubclass(sb.AnalysisError, RuntimeError)
    assert not issubclass(sb.InputError, sb.AnalysisError) and not issubclass(sb.AnalysisError, sb.InputError)
    # the native module itself raises the package's class (.partial None: no front end set it)
    with pytest.raises(sb.AnalysisError) as info:
        b = sb.stability.DISSERTATION_BEAM
        _core.floquet(b["E"], b["I"], b["rho"], b["A"], 0.525, 0.9999999, 40.0)
    assert type(info.value) is sb.AnalysisError and info.value.partial is None
