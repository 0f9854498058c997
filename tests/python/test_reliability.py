"""Reliability of the front ends (issue #9): Ctrl-C ends a CLI run cleanly with exit code
130 and the converged rows in the CSV; the same case gives byte-identical output on
repeated runs; the CLI's exit codes for bad usage and bad input; and the fuzzing seed
corpus (examples, test cases, fuzz/seeds) goes through validate_case without anything
but InputError. The exit codes already covered in test_static.py (2 for a bad case in
`run`, 3 for a failed analysis, 0 for a run) are not repeated here."""
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import slidebeam as sb

REPO = Path(__file__).resolve().parents[2]
COLUMNS = "load_factor,tip_u1,tip_u2,tip_theta,iterations"

# A run far too long to finish during the test (2267 increments/s natively: ~75 min),
# whose rows arrive steadily: 200 CGSM elements, 10^7 load increments.
LONG_CASE = """title = "long run to be interrupted"
[material]
E = 1.0
[section]
A = 1000.0
I = 1.0
[mesh]
start = [0.0, 0.0]
end = [1.0, 0.0]
elements = 200
[[supports]]
node = "start"
fix = ["u1", "u2", "theta"]
[[loads]]
node = "end"
force = [0.0, 1.0]
[analysis]
increments = 10000000
"""


def console_command():
    exe = shutil.which("slidebeam")
    return [exe] if exe else [sys.executable, "-m", "slidebeam"]


def native_command():
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    return [exe] if os.access(exe, os.X_OK) else None


@pytest.fixture(params=["console", "native"])
def any_cli(request):
    """The installed console command, and the native executable from build/ (or
    $SLIDEBEAM_CLI) where it has been built: both share apps/cli.hpp."""
    if request.param == "console":
        return console_command()
    cmd = native_command()
    if cmd is None:
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    return cmd


def default_sigint():
    # A child started from a shell without job control inherits SIGINT as ignored, and
    # the CLI (like any well-behaved program) keeps it ignored; the test wants Ctrl-C.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def read_rows(path):
    text = path.read_text()
    assert text.endswith("\n"), "the CSV must end with a complete, flushed row"
    lines = text.splitlines()
    return lines[0], [[float(v) for v in line.split(",")] for line in lines[1:]]


# ---------------------------------------------------------------- Ctrl-C (SIGINT)


def test_sigint_ends_a_run_cleanly_with_the_partial_csv(tmp_path, any_cli):
    case = tmp_path / "long.toml"
    case.write_text(LONG_CASE)
    csv = tmp_path / "long.csv"
    start = time.monotonic()
    proc = subprocess.Popen(any_cli + ["run", str(case), "-o", str(csv)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=default_sigint)
    try:
        # Wait for the header and a few converged rows, then about 1 s into the run.
        deadline = start + 30
        while time.monotonic() < deadline and proc.poll() is None:
            if csv.exists() and csv.read_text().count("\n") >= 3:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the long run ended by itself: " + proc.stderr.read()
        time.sleep(max(0.0, 1.0 - (time.monotonic() - start)))
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=10)
        stopped = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, (proc.returncode, err)
    assert stopped < 5.0, f"took {stopped:.1f} s to stop after SIGINT"
    assert "interrupted" in err
    assert "static analysis interrupted at load factor" in err
    header, rows = read_rows(csv)
    assert header == COLUMNS
    assert len(rows) >= 2  # the unloaded state and at least one converged increment
    assert all(len(r) == 5 for r in rows)
    lam = np.array([r[0] for r in rows])
    assert lam[0] == 0.0 and np.all(np.diff(lam) > 0)
    assert np.allclose(lam, np.arange(len(rows)) * 1e-7, rtol=1e-9, atol=0)  # every increment, none lost
    # The summary agrees with the file: every converged state is in the CSV.
    assert f"{len(rows)} states written to {csv}" in out
    assert f"{len(rows) - 1} converged states kept" in err


# ---------------------------------------------------------------- determinism


@pytest.mark.parametrize("name", ["end-moment", "tip-load", "post-buckling"])
def test_same_case_gives_bitwise_identical_output(name, tmp_path, cli):
    outputs = []
    for k in range(2):
        out = tmp_path / f"{name}-{k}.csv"
        proc = cli("run", str(REPO / "examples" / f"{name}.toml"), "-o", str(out))
        assert proc.returncode == 0, proc.stderr
        outputs.append((out.read_bytes(), proc.stdout.replace(str(out), "OUT")))
    assert outputs[0][0] == outputs[1][0], "CSV differs between two runs of the same case"
    assert outputs[0][1] == outputs[1][1], "printed summary differs between two runs"
    assert outputs[0][0].startswith(COLUMNS.encode() + b"\n")
    # The Python entry point is deterministic too, and agrees with the CLI bit for bit.
    a, b = sb.run_case(name), sb.run_case(name)
    assert a.data.tobytes() == b.data.tobytes()
    csv = np.loadtxt(tmp_path / f"{name}-0.csv", delimiter=",", skiprows=1, ndmin=2)
    assert csv.tobytes() == a.data.tobytes()


# ---------------------------------------------------------------- exit codes


@pytest.mark.parametrize(
    "args,expect",
    [
        ((), "A subcommand is required"),
        (("frobnicate",), "A subcommand is required"),
        (("run",), "give either a case file or --example NAME"),
        (("run", "examples/tip-load.toml", "--example", "tip-load"), "give either a case file or --example NAME"),
        (("run", "--example", "tip-lod"), "unknown example 'tip-lod'"),
        (("run", "--no-such-option"), "no-such-option"),
        (("run", "does/not/exist.toml"), "cannot open case file 'does/not/exist.toml'"),
        (("validate",), "give either a case file or --example NAME"),
        (("validate", "tests/io/cases/negative_E.toml"), "material.E: must be a finite number > 0, got -10000000"),
    ],
)
def test_bad_usage_and_bad_input_exit_2(args, expect, cli):
    proc = cli(*args, cwd=str(REPO))
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert expect in proc.stderr + proc.stdout


def test_toml_syntax_error_and_unwritable_output_exit_2(tmp_path, cli):
    bad = tmp_path / "syntax.toml"
    bad.write_text("[material\nE = 1\n")
    proc = cli("validate", str(bad))
    assert proc.returncode == 2
    assert "TOML syntax error at line 1" in proc.stderr
    proc = cli("run", "--example", "tip-load", "-o", str(tmp_path / "no" / "such" / "dir" / "x.csv"))
    assert proc.returncode == 2
    assert "output: cannot write CSV file" in proc.stderr


def test_input_error_found_at_setup_leaves_no_csv_and_an_old_one_intact(tmp_path, cli):
    # "every DOF is fixed" is found when the run builds its system, after parsing: the CLI
    # used to have truncated the output by then and left a header-only CSV behind.
    case = (REPO / "examples" / "end-moment.toml").read_text().replace("elements = 16", "elements = 1")
    case += '\n[[supports]]\nnode = "end"\nfix = ["u1", "u2", "theta"]\n'
    path = tmp_path / "all_fixed.toml"
    path.write_text(case)
    out = tmp_path / "new.csv"
    proc = cli("run", str(path), "-o", str(out))
    assert proc.returncode == 2
    assert "supports: every DOF is fixed" in proc.stderr
    assert not out.exists()
    old = tmp_path / "old.csv"
    old.write_text("t,x\n0,1\n")
    assert cli("run", str(path), "-o", str(old)).returncode == 2
    assert old.read_text() == "t,x\n0,1\n"
    # a valid run still writes the header and every row
    assert cli("run", "--example", "end-moment", "-q", "-o", str(old)).returncode == 0
    lines = old.read_text().splitlines()
    assert lines[0].startswith("load_factor,") and len(lines) == 1 + 21


def test_validate_and_help_exit_0(cli):
    for path in sorted((REPO / "examples").glob("*.toml")):
        proc = cli("validate", str(path))
        assert proc.returncode == 0, proc.stderr
        out = proc.stdout.strip()
        # frame models report their DOFs; the sliding-beam models their formulation and motion
        assert out.endswith("free DOFs)") or ": ok (Galerkin modal model" in out or ": ok (sliding beam, formulation" in out, out
    assert cli("--help").returncode == 0
    assert cli("run", "--help").returncode == 0


def test_cutback_recovery_exits_0(tmp_path, cli):
    # Post-buckling in 4 increments of at most 8 Newton iterations: the increments past
    # the buckling load need cutbacks; with 10 allowed the run completes (exit 0) at load
    # factor 1 and the CSV holds the cut-back sub-steps too.
    import tomllib

    from slidebeam._toml import dumps

    case = tomllib.loads(sb.example_text("post-buckling"))
    case["analysis"].update(increments=4, max_iterations=8, max_cutbacks=10)
    path = tmp_path / "pb4.toml"
    path.write_text(dumps(case))
    out = tmp_path / "pb4.csv"
    proc = cli("run", str(path), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    _, rows = read_rows(out)
    assert rows[-1][0] == 1.0
    assert len(rows) > 4 + 1  # more states than increments: some were cut back
    assert all(b[0] > a[0] for a, b in zip(rows, rows[1:]))


# ---------------------------------------------------------------- fuzz seed corpus


def seed_files():
    files = []
    for pattern in ("examples/*.toml", "tests/io/cases/*.toml", "fuzz/seeds/*.toml"):
        files += sorted(REPO.glob(pattern))
    return files


def test_fuzz_seed_corpus_through_validate_case(tmp_path):
    files = seed_files()
    assert any(f.parent.name == "seeds" for f in files), "fuzz/seeds/ is missing"
    outcomes = {}
    for f in files:
        try:
            outcomes[f.relative_to(REPO).as_posix()] = sb.validate_case(str(f))
        except sb.InputError as e:  # the only acceptable failure
            outcomes[f.relative_to(REPO).as_posix()] = str(e)
    for name in ("end-moment", "tip-load", "post-buckling"):
        assert outcomes[f"examples/{name}.toml"] == 48
    assert "material.E: must be a finite number > 0" in outcomes["tests/io/cases/negative_E.toml"]
    # Regression seeds for the toml++ 3.3 defects the fuzzer hit (see fuzz/build.sh).
    assert outcomes["fuzz/seeds/unicode-description.toml"] == 9
    assert "TOML syntax error at line 3, column 2" in outcomes["fuzz/seeds/bad-table-header.toml"]
    # Truncations and byte flips of every seed (a cheap, deterministic mini-fuzz), kept
    # valid UTF-8 (raw bytes: see the xfail test below).
    rng = np.random.default_rng(9)
    mutant = tmp_path / "mutant.toml"
    for f in files:
        data = f.read_bytes()
        for _ in range(20):
            b = bytearray(data[: rng.integers(0, len(data) + 1)])
            for i in rng.integers(0, max(len(b), 1), size=3):
                if b:
                    b[i] = int(rng.integers(0, 256))
            mutant.write_text(b.decode("utf-8", errors="replace"), encoding="utf-8")
            try:
                sb.validate_case(str(mutant))
            except sb.InputError:
                pass


def test_invalid_utf8_case_file_is_an_input_error(tmp_path):
    path = tmp_path / "bad-utf8.toml"
    path.write_bytes(b"[material]\nE = 1 # \xff\xfe\n")
    with pytest.raises(sb.InputError, match="(?i)utf-8"):
        sb.validate_case(str(path))


def test_fuzz_target_runs_the_seed_corpus():
    fuzzer = REPO / "build-fuzz" / "case_parser_fuzzer"
    if not os.access(fuzzer, os.X_OK):
        pytest.skip("libFuzzer target not built (fuzz/build.sh needs clang and libclang-rt-dev)")
    proc = subprocess.run([str(fuzzer), "-runs=0"] + [str(f) for f in seed_files()], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr[-3000:]
