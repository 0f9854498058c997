"""Failed and interrupted runs on every model kind (issue #9), through the Python entry
point `run_case` and the CLI: frames (static and dynamic), [frame3d], the finite-element
sliding beam ([sliding]) and the Galerkin modal model ([galerkin]).

A run that stops early raises AnalysisError whose `.partial` holds every converged row,
the last one at the load factor or time the message names, and the CLI writes the very
same rows (exit code 3). Ctrl-C during `run_case` raises KeyboardInterrupt promptly with
`.partial`, and stops the native CLI within 0.5 s inside one long IDA output interval. The same [frame3d] and frame-dynamic case gives byte-identical CSVs twice.
Expected values are the runs' own messages checked against their own rows
(never numbers copied from earlier output)."""
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
import tomllib

import numpy as np
import pytest

import slidebeam as sb
from slidebeam._toml import dumps


def example(name):
    return tomllib.loads(sb.example_text(name))


def _frame_static():
    # post-buckling (P = 2 P_cr) in 8 increments of at most 4 Newton iterations: an
    # increment past the buckling load needs more (tests/python/test_static.py)
    case = example("post-buckling")
    case["analysis"] = {"increments": 8, "max_iterations": 4}
    return case


def _frame_dynamic():
    # cantilever-ramp with a 10x tip load (20 EI/L^2) and at most 4 Newton iterations per
    # step, no cutbacks: a step within the 30 ms ramp fails
    case = example("cantilever-ramp")
    case["loads"][0]["force"] = [0.0, 3.125e6]
    case["analysis"].update(max_iterations=4, max_cutbacks=0)
    return case


def _frame3d():
    # the 45-degree bend in 4 increments of at most 11 iterations, no cutbacks: the first
    # converges in 11, the second needs 12 (measured; the example's 60 take 5 or 6 each)
    case = example("bend45")
    case["analysis"].update(increments=4, max_iterations=11, max_cutbacks=0)
    return case


def _sliding():
    # reverse spaghetti without the preload, a tip force ramped to 10 kN (about 2500 times
    # its bending load scale EI/L^2 = 4 N) over 0.2 s, one cutback allowed
    case = example("reverse-spaghetti")
    del case["initial"]
    case["loads"] = [{"f2": 1.0e4, "history": "ramp-constant", "t1": 0.2}]
    case["analysis"].update(t_end=0.5, max_cutbacks=1)
    return case


def _galerkin():
    # gravity 1e200 m/s^2 along the beam: the Dormand-Prince step underflows at once
    case = example("galerkin-reverse-spaghetti")
    case["galerkin"]["gravity"] = 1e200
    return case


FAILING = {"frame-static": _frame_static, "frame-dynamic": _frame_dynamic, "frame3d": _frame3d, "sliding": _sliding,
           "galerkin": _galerkin}


def named_position(message):
    """The load factor or time of the last kept state, as the message names it."""
    m = re.search(r"the last at load factor ([-+0-9.eE]+)", message) or re.search(r"results up to t = ([-+0-9.eE]+)", message)
    assert m, message
    return float(m.group(1))


def csv_rows(path):
    text = path.read_text()
    assert text.endswith("\n"), "the CSV must end with a complete, flushed row"
    lines = text.splitlines()
    return lines[0].split(","), np.array([[float(v) for v in line.split(",")] for line in lines[1:]])


@pytest.mark.parametrize("kind", list(FAILING))
def test_failed_run_keeps_partial_rows_in_python_and_the_cli(kind, tmp_path, cli):
    case = FAILING[kind]()
    start = time.monotonic()
    with pytest.raises(sb.AnalysisError) as info:
        sb.run_case(case)
    assert time.monotonic() - start < 60
    message = str(info.value)
    partial = info.value.partial
    assert not partial.completed and partial.message == message
    rows = np.asarray(partial.data)
    assert rows.ndim == 2 and len(rows) >= (1 if kind == "galerkin" else 2), (kind, message)
    assert np.all(np.isfinite(rows))
    assert np.all(np.diff(rows[:, 0]) > 0)
    # the last kept row is the state the message names (printed with 10 digits)
    assert rows[-1, 0] == pytest.approx(named_position(message), rel=1e-9, abs=1e-12), message
    # the CLI: exit 3, the message, and the same rows bit for bit
    path = tmp_path / f"{kind}.toml"
    path.write_text(dumps(case))
    out = tmp_path / f"{kind}.csv"
    proc = cli("run", str(path), "-o", str(out))
    assert proc.returncode == 3, (proc.returncode, proc.stderr)
    assert message in proc.stderr
    header, cli_rows = csv_rows(out)
    assert header == list(partial.columns)
    assert cli_rows.tobytes() == rows.tobytes()


def test_a_massless_free_dof_is_an_input_error_and_leaves_the_output_untouched(tmp_path, cli):
    # truss-2dof without its point mass: the free DOFs of node 1 have no mass. That used to
    # reach the integrator's "the mass matrix is singular" (exit 3 after session 4, exit 1
    # before) and cut an existing CSV down to its header; it is bad input, found before
    # the run, naming the node, the DOF and the key (issue #22 item 8)
    case = example("truss-2dof")
    del case["point_masses"]
    with pytest.raises(sb.InputError) as info:
        sb.run_case(case)
    assert "material.rho: is 0 and the free DOF node 1 u1 has no mass" in str(info.value)
    path = tmp_path / "massless.toml"
    path.write_text(dumps(case))
    out = tmp_path / "massless.csv"
    out.write_text("an old result\n")
    for extra in ((), ("--set", "analysis.integrator=ida"), ("--set", 'analysis.integrator="energy-conserving"')):
        proc = cli("run", str(path), "-o", str(out), *extra)
        if extra and "this build has no SUNDIALS IDA" in proc.stderr:
            continue
        assert proc.returncode == 2, (extra, proc.returncode, proc.stderr)
        assert "invalid input: material.rho: is 0 and the free DOF node 1 u1 has no mass" in proc.stderr
        assert out.read_text() == "an old result\n"


# ---------------------------------------------------------------- Ctrl-C from Python

INTERRUPT_SCRIPT = textwrap.dedent("""
    import sys, time, tomllib
    import slidebeam as sb
    kind = sys.argv[1]
    if kind == "sliding":  # ~2e5 steps: minutes natively
        case = tomllib.loads(sb.example_text("reverse-spaghetti"))
        case["analysis"]["t_end"] = 200.0
    elif kind == "galerkin-rk45":  # a largest step of 1e-6 s: 2e8 steps
        case = tomllib.loads(sb.example_text("galerkin-reverse-spaghetti"))
        case["analysis"].update(t_end=200.0, dt=1.0e-6)
    else:  # 10^7 load increments of a 200-element cantilever
        case = tomllib.loads(sb.example_text("tip-load"))
        case["mesh"]["elements"] = 200
        case["analysis"] = {"increments": 10000000}
    print("started", flush=True)
    try:
        sb.run_case(case)
        print("finished", flush=True)
    except KeyboardInterrupt as e:
        p = getattr(e, "partial", None)
        print("interrupted", -1 if p is None else len(p.data), flush=True)
""")


@pytest.mark.parametrize("kind", ["frame-static", "sliding", "galerkin-rk45"])
def test_ctrl_c_in_run_case_raises_keyboard_interrupt_promptly_with_partial(kind, tmp_path):
    script = tmp_path / "interrupt.py"
    script.write_text(INTERRUPT_SCRIPT)
    proc = subprocess.Popen([sys.executable, str(script), kind], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "started"
        time.sleep(2.0)  # well into the run (parsing takes milliseconds)
        proc.send_signal(signal.SIGINT)
        sent = time.monotonic()
        out, err = proc.communicate(timeout=10)
        stopped = time.monotonic() - sent
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail("run_case did not stop within 10 s of SIGINT")
    words = out.split()
    assert words and words[0] == "interrupted", (out, err)
    assert stopped < 2.0, f"took {stopped:.2f} s to stop after SIGINT"
    assert int(words[1]) >= 2, "KeyboardInterrupt must carry the rows computed so far in .partial"


REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def native_cli():
    """The CLI built from this tree (SLIDEBEAM_CLI, else build/apps/slidebeam), or None."""
    exe = os.environ.get("SLIDEBEAM_CLI") or os.path.join(REPO, "build", "apps", "slidebeam")
    return exe if os.access(exe, os.X_OK) else None


# The damped cantilever (8 CGSM elements, EA = 7.5e8 lb) under its suddenly applied tip load,
# IDA at the default tolerances with one output interval of 5 s: IDA resolves the axial
# modes with steps of ~1e-6 s, ~5e4 steps per wall-clock second; the interval does not end
# (analysis.max_steps is reached at t = 1.17 after 20-35 s).
IDA_LONG_INTERVAL = [os.path.join(REPO, "examples", "damped-cantilever.toml"), "--set", "analysis.integrator=ida", "--set", "analysis.dt=5",
                     "--set", "analysis.t_end=5", "--set", "output.every=1"]


def test_sigint_inside_one_long_ida_output_interval_stops_the_cli_within_half_a_second(tmp_path):
    # Issue #22: IDA polled the cancellation between output times only; SIGINT 2 s into this
    # interval was ignored (exit 3 at the step limit 34 s later). Now the residual callback
    # polls it: measured 0.003-0.006 s from the signal to the exit, with exit code 130.
    exe = native_cli()
    if exe is None:
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    probe = subprocess.run([exe, "validate"] + IDA_LONG_INTERVAL, capture_output=True, text=True, timeout=60)
    if probe.returncode != 0:
        pytest.skip("this CLI has no SUNDIALS IDA: " + probe.stderr.strip())
    csv = tmp_path / "ida.csv"
    proc = subprocess.Popen([exe, "run"] + IDA_LONG_INTERVAL + ["-o", str(csv)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        start = time.monotonic()
        while time.monotonic() < start + 30 and proc.poll() is None:
            if csv.exists() and csv.read_text().count("\n") >= 2:  # the header and the t = 0 row
                break
            time.sleep(0.05)
        time.sleep(2.0)  # well inside the first (and only) output interval
        assert proc.poll() is None, "the run ended by itself: " + proc.stderr.read()
        proc.send_signal(signal.SIGINT)
        sent = time.monotonic()
        out, err = proc.communicate(timeout=120)
        stopped = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, (proc.returncode, err)
    assert stopped <= 0.5, f"took {stopped:.3f} s to stop after SIGINT"
    m = re.search(r"IDA integration interrupted at t = ([0-9.eE+-]+) \(inside the output interval after t = 0\)", err)
    assert m, err
    t_stop = float(m.group(1))
    assert 0.0 < t_stop < 5.0
    assert f"results up to t = {m.group(1)} kept" in err
    header, rows = csv_rows(csv)
    assert header[0] == "t"
    # the initial state, then IDA's last internal step at the time the message names
    assert rows.shape[0] == 2 and rows[0, 0] == 0.0
    assert rows[-1, 0] == pytest.approx(t_stop, rel=1e-9)
    assert np.all(np.isfinite(rows))
    assert "2 states written" in out


# ---------------------------------------------------------------- determinism


@pytest.mark.parametrize("name,overrides", [("bend45", ()), ("cantilever-ramp", ("analysis.t_end=0.2",))])
def test_frame3d_and_frame_dynamic_cases_give_bitwise_identical_output(name, overrides, tmp_path, cli):
    outputs = []
    for k in range(2):
        out = tmp_path / f"{name}-{k}.csv"
        args = ["run", "--example", name, "-o", str(out)]
        for o in overrides:
            args += ["--set", o]
        proc = cli(*args)
        assert proc.returncode == 0, proc.stderr
        outputs.append(out.read_bytes())
    assert outputs[0] == outputs[1], "CSV differs between two runs of the same case"
    assert outputs[0].count(b"\n") > 20
