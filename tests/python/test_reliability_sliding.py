"""Reliability of the sliding-beam models (issue #9): the finite-element sliding beam
([sliding] case files) and the Galerkin modal model ([galerkin]).

A run that diverges stops with exit code 3, a message naming the time, and a CSV that
keeps every converged row; from Python it raises AnalysisError with those rows in
`.partial`. A static preload that cannot be reached is a clear error, fast. Ctrl-C ends a
long run with exit code 130 and the rows so far. Two runs give byte-identical CSVs. The
sliding and Galerkin cases (examples, tests/io/cases, fuzz/seeds) and deterministic
mutations of them go through validate_case without anything but InputError.

The CLI tests use the `cli` fixture (conftest.py) and, for Ctrl-C, the console command and
the native executable build/apps/slidebeam (or $SLIDEBEAM_CLI), like test_reliability.py."""
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import pytest

import slidebeam as sb
from slidebeam._toml import dumps

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"


def _model_of(path):
    text = path.read_text(encoding="utf-8", errors="replace")
    if re.search(r"^\s*\[galerkin\]", text, re.M):
        return "galerkin"
    if re.search(r"^\s*\[sliding\]", text, re.M):
        return "sliding"
    return None


SLIDING_EXAMPLES = sorted(p.stem for p in EXAMPLES.glob("*.toml") if _model_of(p) == "sliding")
GALERKIN_EXAMPLES = sorted(p.stem for p in EXAMPLES.glob("*.toml") if _model_of(p) == "galerkin")


def _package_has_sliding():
    try:
        sb.validate_case(str(EXAMPLES / "reverse-spaghetti.toml"))
        return True
    except sb.InputError:
        return False


# The Python-level tests need a package built with [sliding] support; an older install
# rejects the case with "[beam] belongs to a sliding-beam model" (reinstall: pip install .).
needs_package = pytest.mark.skipif(not _package_has_sliding(), reason="installed slidebeam predates [sliding] cases: reinstall")


def case_with(name, **tables):
    """The example `name` as a dict, with keys of its tables replaced (tables[t] = {...})."""
    case = tomllib.loads((EXAMPLES / f"{name}.toml").read_text())
    for table, values in tables.items():
        case.setdefault(table, {}).update(values)
    return case


def write_case(tmp_path, stem, case):
    path = tmp_path / f"{stem}.toml"
    path.write_text(dumps(case))
    return path


def read_rows(path):
    text = path.read_text()
    assert text.endswith("\n"), "the CSV must end with a complete, flushed row"
    lines = text.splitlines()
    return lines[0].split(","), np.array([[float(v) for v in line.split(",")] for line in lines[1:]]).reshape(-1, len(lines[0].split(",")))


def stopped_time(message):
    m = re.search(r"results up to t = ([-+0-9.eE]+)", message)
    assert m, message
    return float(m.group(1))


def console_command():
    exe = shutil.which("slidebeam")
    return [exe] if exe else [sys.executable, "-m", "slidebeam"]


def native_command():
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    return [exe] if os.access(exe, os.X_OK) else None


@pytest.fixture(params=["console", "native"])
def any_cli(request):
    if request.param == "console":
        if not _package_has_sliding():
            pytest.skip("installed slidebeam predates [sliding] cases: reinstall")
        return console_command()
    cmd = native_command()
    if cmd is None:
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    return cmd


# ---------------------------------------------------------------- failures during a run

# parametric-170 (section 6.5, sqrt(omega/(2 omega1)) = 1.7) buckles dynamically under the
# inertial compression; its comment records the mesh failing near t = 0.41 s, so with
# t_end = 1 s the run must stop early. A sudden 10 kN tip force on the 0.43 m aluminium
# strip (its bending load scale EI/L^2 is 4 N) with one cutback diverges within 10 steps,
# off the output stride (every = 10): the last converged state is written all the same.
# The energy balance check (docs/integrators.md) would stop both earlier: off here, so that
# these test the Newton failure path (tests/python/test_energy_conserving.py tests the check).
def diverging_case(key):
    if key == "parametric-170-1s":
        return case_with("parametric-170", analysis={"t_end": 1.0, "balance_check": "off"})
    case = case_with("reverse-spaghetti", analysis={"t_end": 0.5, "max_cutbacks": 1, "balance_check": "off"})  # "huge-tip-load"
    del case["initial"]
    case["loads"] = [{"f2": 1.0e4}]
    return case


DIVERGING = ["huge-tip-load", "parametric-170-1s"]


@pytest.mark.parametrize("key", DIVERGING)
def test_diverging_run_exits_3_and_keeps_every_converged_row(key, tmp_path, cli):
    path = write_case(tmp_path, key, diverging_case(key))
    csv = tmp_path / f"{key}.csv"
    start = time.monotonic()
    proc = cli("run", str(path), "-o", str(csv))
    elapsed = time.monotonic() - start
    assert proc.returncode == 3, (proc.returncode, proc.stderr)
    assert elapsed < 60
    assert "time integration stopped at t = " in proc.stderr
    t_stop = stopped_time(proc.stderr)
    header, rows = read_rows(csv)
    assert header[0] == "t" and len(rows) >= 1  # at least the initial state
    t_end = diverging_case(key)["analysis"]["t_end"]
    assert t_stop < t_end
    # the last CSV row is the last converged state the message names (the message prints
    # 10 significant digits: relative 1e-9)
    assert rows[-1, 0] == pytest.approx(t_stop, rel=1e-9, abs=0)
    assert np.all(np.diff(rows[:, 0]) > 0)
    assert np.all(np.isfinite(rows))
    assert f"{len(rows)} states written to {csv}" in proc.stdout


@needs_package
@pytest.mark.parametrize("key", DIVERGING)
def test_diverging_run_raises_analysis_error_with_partial_rows(key, tmp_path, cli):
    case = diverging_case(key)
    with pytest.raises(sb.AnalysisError) as info:
        sb.run_case(case)
    partial = info.value.partial
    t_stop = stopped_time(str(info.value))
    assert partial.columns[0] == "t"
    assert len(partial.data) >= 1
    assert partial.data[-1, 0] == pytest.approx(t_stop, rel=1e-9, abs=0)
    # the same rows as the CLI writes
    csv = tmp_path / "cli.csv"
    proc = cli("run", str(write_case(tmp_path, key, case)), "-o", str(csv))
    assert proc.returncode == 3
    _, rows = read_rows(csv)
    assert rows.tobytes() == np.asarray(partial.data).tobytes()


def preload_case(d, **initial):
    case = case_with("reverse-spaghetti", analysis={"t_end": 0.01})
    case["initial"] = {"tip_deflection": d, **initial}
    return case


@pytest.mark.parametrize("d,expect,code", [
    # 2 L: no cantilever under a tip load reaches it (the elastica tends to d = L): input error
    (0.851, "initial.tip_deflection: must be smaller in magnitude than the free length L(t_start) = 0.425", 2),
    (-0.851, "initial.tip_deflection: must be smaller in magnitude than the free length L(t_start) = 0.425", 2),
    # 0.94 L: the 8-element static solution the secant iteration finds has looped (tip
    # rotation 7.85 rad > pi); the run stops before the first step
    (0.40, "(the beam loops): no physical tip-load deflection", 3),
])
def test_unreachable_static_preload_is_a_clear_error(d, expect, code, tmp_path, cli):
    path = write_case(tmp_path, "preload", preload_case(d))
    (tmp_path / "preload.csv").write_text("an old result\n")
    start = time.monotonic()
    proc = cli("run", str(path), "-o", str(tmp_path / "preload.csv"))
    elapsed = time.monotonic() - start
    assert proc.returncode == code, (proc.returncode, proc.stderr)
    assert expect in proc.stderr, proc.stderr
    assert "internal error" not in proc.stderr
    assert elapsed < 10.0, f"took {elapsed:.1f} s"
    # no state converged (or bad input): the output is not touched (issue #22)
    assert (tmp_path / "preload.csv").read_text() == "an old result\n"


def test_static_tip_load_that_does_not_converge_exits_3(tmp_path, cli):
    # 10 kN in one increment (the beam's bending load scale EI/L^2 is ~4 N): the preload
    # may not converge, converge to a state the first step cannot leave, or (with the
    # cutbacks of the preload solve) reach a wildly deformed equilibrium and run: every
    # way the run ends with exit 0 or 3 and a message, never exit 1 or a hang.
    case = preload_case(0.01)
    case["initial"] = {"tip_load": [0.0, 1.0e4, 0.0], "increments": 1}
    start = time.monotonic()
    proc = cli("run", str(write_case(tmp_path, "tipload", case)), "-o", str(tmp_path / "tl.csv"))
    assert proc.returncode in (0, 3), (proc.returncode, proc.stderr)
    assert (proc.returncode == 0 or "stopped" in proc.stderr or "did not converge" in proc.stderr
            or "energy balance violated at t = " in proc.stderr)
    assert time.monotonic() - start < 10.0
    assert "internal error" not in proc.stderr


@pytest.mark.parametrize("initial", [{"tip_deflection": 0.01}, {"tip_load": [0.0, 0.1, 0.0]}])
def test_preload_with_clamped_far_end_is_rejected(initial, cli, tmp_path):
    # the clamped far end fixes the tip's u2 and theta: the preload would vanish silently
    case = case_with("reverse-spaghetti", sliding={"far_end": "clamped"})
    case["initial"] = initial
    proc = cli("validate", str(write_case(tmp_path, "clamped", case)))
    assert proc.returncode == 2
    assert 'a static tip preload needs sliding.far_end = "free"' in proc.stderr
    assert ("initial.tip_deflection" if "tip_deflection" in initial else "initial.tip_load") in proc.stderr


# ---------------------------------------------------------------- Ctrl-C (SIGINT)


def default_sigint():
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def long_sliding_case():
    # reverse spaghetti to t = 200 s: ~2e5 steps, ~5 min natively; rows every 10 ms of model time
    return case_with("reverse-spaghetti", analysis={"t_end": 200.0})


def long_galerkin_case(solver):
    # galerkin reverse spaghetti to t = 200 s with a step far below what the accuracy needs
    case = case_with("galerkin-reverse-spaghetti")
    if solver == "rk45":
        case["analysis"].update(t_end=200.0, dt=1.0e-6)  # dt: the largest rk45 step; 2e8 steps
    else:
        case["analysis"] = {"t_end": 200.0, "solver": "newmark", "dt": 1.0e-6, "output_dt": 1.0e-4}
    return case


def interrupt(cmd, case_path, csv):
    start = time.monotonic()
    proc = subprocess.Popen(cmd + ["run", str(case_path), "-o", str(csv)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=default_sigint)
    try:
        while time.monotonic() < start + 30 and proc.poll() is None:
            if csv.exists() and csv.read_text().count("\n") >= 3:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the long run ended by itself: " + proc.stderr.read()
        time.sleep(0.5)
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=10)
        stopped = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc.returncode, out, err, stopped


@pytest.mark.parametrize("model", ["sliding", "galerkin-rk45", "galerkin-newmark"])
def test_sigint_stops_a_sliding_run_with_the_partial_csv(model, tmp_path, any_cli):
    case = long_sliding_case() if model == "sliding" else long_galerkin_case(model.split("-")[1])
    path = write_case(tmp_path, "long", case)
    csv = tmp_path / "long.csv"
    code, out, err, stopped = interrupt(any_cli, path, csv)
    assert code == 130, (code, err)
    assert stopped < 2.0, f"took {stopped:.2f} s to stop after SIGINT"
    assert "interrupted" in err
    header, rows = read_rows(csv)
    assert header[:2] == ["t", "L"]
    assert len(rows) >= 3
    assert np.all(np.isfinite(rows)) and np.all(np.diff(rows[:, 0]) > 0)
    assert rows[-1, 0] < 200.0
    assert f"{len(rows)} states written to {csv}" in out
    m = re.search(r"results up to t = ([-+0-9.eE]+)", err)
    if m:  # every state up to the one named is in the file
        assert rows[-1, 0] == pytest.approx(float(m.group(1)), rel=1e-9, abs=0)


# ---------------------------------------------------------------- determinism


@pytest.mark.parametrize("name", ["reverse-spaghetti", "galerkin-reverse-spaghetti"])
def test_same_sliding_case_gives_bitwise_identical_output(name, tmp_path, cli):
    outputs = []
    for k in range(2):
        out = tmp_path / f"{name}-{k}.csv"
        proc = cli("run", str(EXAMPLES / f"{name}.toml"), "-o", str(out))
        assert proc.returncode == 0, proc.stderr
        outputs.append((out.read_bytes(), proc.stdout.replace(str(out), "OUT")))
    assert outputs[0][0] == outputs[1][0], "CSV differs between two runs of the same case"
    assert outputs[0][1] == outputs[1][1], "printed summary differs between two runs"
    assert outputs[0][0].startswith(b"t,L,")
    assert outputs[0][0].count(b"\n") > 1000  # the whole 10 s history, not a stub


@needs_package
@pytest.mark.parametrize("name", ["reverse-spaghetti", "galerkin-reverse-spaghetti"])
def test_python_run_case_is_deterministic_and_matches_the_cli(name, tmp_path, cli):
    a, b = sb.run_case(name), sb.run_case(name)
    assert a.data.tobytes() == b.data.tobytes()
    out = tmp_path / "cli.csv"
    assert cli("run", str(EXAMPLES / f"{name}.toml"), "-o", str(out)).returncode == 0
    _, rows = read_rows(out)
    assert rows.tobytes() == np.asarray(a.data).tobytes()


# ---------------------------------------------------------------- fuzz seed corpus


def sliding_seed_files():
    files = []
    for pattern in ("examples/*.toml", "tests/io/cases/*.toml", "fuzz/seeds/*.toml"):
        files += [p for p in sorted(REPO.glob(pattern)) if _model_of(p)]
    return files


def test_every_sliding_and_galerkin_example_is_a_fuzz_seed():
    # fuzz/run.sh seeds the corpus from examples/ too; fuzz/seeds/ adds the tables and
    # keys the examples do not use (channel, loads, output, membrane, clamped, ...).
    seeds = {p.name for p in (REPO / "fuzz" / "seeds").glob("*.toml")}
    assert any(s.startswith("sliding-") for s in seeds) and any(s.startswith("galerkin-") for s in seeds)
    assert SLIDING_EXAMPLES and GALERKIN_EXAMPLES
    text = "\n".join((REPO / "fuzz" / "seeds" / s).read_text() for s in seeds)
    for table in ("[channel]", "[[loads]]", "[output]", "[damping]", "[initial]"):
        assert table in text, table


# The mutation loop runs in a child process: a validate_case that hangs (it holds the GIL)
# must fail the test with its input, not stall the suite.
MUTATION_LOOP = r"""
import re, sys, time
import numpy as np
import slidebeam as sb
files, mutant, current = sys.argv[3:], sys.argv[1], sys.argv[2]
rng = np.random.default_rng(2026)
number = re.compile(r"(?<=[=\[,])\s*[-+]?[0-9][0-9_.eE+-]*")
specials = ["nan", "inf", "-inf", "0", "-1", "0.0", "1e308", "-1e-320", "100001", "2147483648"]
budget = time.monotonic() + 60.0
count, slowest = 0, 0.0
for f in files:
    text = open(f, encoding="utf-8").read()
    nums = list(number.finditer(text))
    variants = []
    for m in nums:  # every number field, each special value (deterministic)
        for s in (specials[:4] if len(nums) > 20 else specials):
            variants.append(text[: m.start()] + " " + s + text[m.end():])
    data = text.encode()
    for _ in range(30):  # truncations and random printable byte flips
        b = bytearray(data[: rng.integers(0, len(data) + 1)])
        for i in rng.integers(0, max(len(b), 1), size=3):
            if b:
                b[i] = int(rng.integers(32, 127))
        variants.append(b.decode("utf-8", errors="replace"))
    for v in variants:
        if time.monotonic() > budget:
            break
        with open(mutant, "w", encoding="utf-8") as out:
            out.write(v)
        with open(current, "w", encoding="utf-8") as out:
            out.write(f)
        t0 = time.monotonic()
        try:
            sb.validate_case(mutant)
        except sb.InputError:
            pass
        slowest = max(slowest, time.monotonic() - t0)
        count += 1
print(count, slowest)
"""


@needs_package
def test_sliding_seed_corpus_and_mutations_through_validate_case(tmp_path):
    """Every sliding/Galerkin seed, its truncations and byte flips, and each of its
    number fields replaced by nan/inf/0/-1/huge/tiny (TOML allows inf and nan): only
    InputError, no crash, and no call slower than 10 s (60 s budget in all; the slowest mutants,
    parametric-067 variants, took up to 2.2 s through the CLI on a loaded 2-core machine)."""
    files = sliding_seed_files()
    assert len(files) >= len(SLIDING_EXAMPLES) + len(GALERKIN_EXAMPLES)
    for f in files:
        try:
            sb.validate_case(str(f))
        except sb.InputError:
            pass
    mutant, current = tmp_path / "mutant.toml", tmp_path / "current.txt"
    try:
        proc = subprocess.run([sys.executable, "-c", MUTATION_LOOP, str(mutant), str(current)] + [str(f) for f in files],
                              capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        pytest.fail(f"validate_case hangs on a mutant of {current.read_text()}:\n{mutant.read_text()}")
    assert proc.returncode == 0, f"{proc.stderr[-3000:]}\nlast input (from {current.read_text()}):\n{mutant.read_text()}"
    count, slowest = proc.stdout.split()
    assert int(count) > 500
    assert float(slowest) < 10.0, f"slowest validate_case took {float(slowest):.2f} s"


@pytest.mark.parametrize("name,t_end", [("galerkin-reverse-spaghetti", "1e307"), ("galerkin-reverse-spaghetti", "1.7e308")])
def test_huge_t_end_is_validated_quickly(name, t_end, tmp_path):
    # Found by the mutation loop above: AxialMotion::check_bounds sampled t0 + (t1 - t0) * k / ns,
    # which overflows to inf for spans beyond DBL_MAX / 4096, and then bisected towards inf forever.
    text = re.sub(r"(?m)^t_end = .*$", f"t_end = {t_end}", (EXAMPLES / f"{name}.toml").read_text())
    path = tmp_path / "huge.toml"
    path.write_text(text)
    start = time.monotonic()
    try:
        proc = subprocess.run(console_command() + ["validate", str(path)], capture_output=True, text=True, timeout=20)
    except subprocess.TimeoutExpired:
        pytest.fail(f"validate hangs with t_end = {t_end}")
    assert proc.returncode in (0, 2), proc.stderr
    assert time.monotonic() - start < 10.0


@needs_package
def test_nan_and_inf_anywhere_are_input_errors_naming_the_field(tmp_path):
    """Each number of the sliding and Galerkin examples, replaced by nan or inf, is
    either rejected with its own dotted field named, or (for the few fields where an
    infinite value is meaningful, none today) accepted."""
    for name in ("reverse-spaghetti", "parametric-170", "galerkin-reverse-spaghetti"):
        case = tomllib.loads((EXAMPLES / f"{name}.toml").read_text())
        for table, values in case.items():
            if not isinstance(values, dict):
                continue
            for key, v in values.items():
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    continue
                for bad in (float("nan"), float("inf")):
                    mutated = tomllib.loads((EXAMPLES / f"{name}.toml").read_text())
                    mutated[table][key] = bad
                    with pytest.raises(sb.InputError) as info:
                        sb.validate_case(mutated)
                    assert f"{table}.{key}" in str(info.value), (name, table, key, str(info.value))
