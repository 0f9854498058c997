"""Issue #22: nothing lost on a full disk or a batch kill, memory independent of the run
length, the output never the case file, setup failures leave an old CSV untouched.

Every test runs the CLI as a child process: the installed console command and, where it
is built, the native executable (both share apps/cli.hpp). Exit codes are documented in
docs/reliability.md: 4 the CSV could not be written, 128 + signal for SIGINT/SIGTERM/SIGHUP.
"""
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

from test_reliability import LONG_CASE  # 10^7 load increments of a 200-element cantilever: rows all the time


def commands():
    exe = shutil.which("slidebeam")
    found = [("console", [exe] if exe else [sys.executable, "-m", "slidebeam"])]
    native = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    if os.access(native, os.X_OK):
        found.append(("native", [native]))
    return found


@pytest.fixture(params=[name for name, _ in commands()])
def cmd(request):
    return dict(commands())[request.param]


def run(cmd, *args, cwd=None):
    return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=300, cwd=cwd)


def default_signals():
    # a child of a shell without job control may inherit SIGINT ignored; the test wants it
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, signal.SIG_DFL)


def complete_rows(path):
    lines = path.read_text().splitlines()
    return lines[0], [[float(v) for v in line.split(",")] for line in lines[1:]]


# ---------------------------------------------------------------- writes checked


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full")
def test_a_full_disk_stops_the_run_with_exit_4_and_the_os_reason(cmd):
    # before: "11 states written to /dev/full", exit 0
    proc = run(cmd, "run", "-e", "tip-load", "-o", "/dev/full")
    assert proc.returncode == 4, (proc.returncode, proc.stdout, proc.stderr)
    assert "cannot write CSV file '/dev/full': No space left on device" in proc.stderr
    assert "states written" not in proc.stdout


def test_the_output_is_never_the_case_file(cmd, tmp_path):
    case = tmp_path / "x.csv"  # a case file named like its default output
    case.write_text((REPO / "examples" / "tip-load.toml").read_text())
    before = case.read_text()
    for extra in ((), ("-o", str(case))):
        proc = run(cmd, "run", str(case), *extra, cwd=str(tmp_path))
        assert proc.returncode == 2, proc.stderr
        assert f"output: '{case if extra else 'x.csv'}' is the case file itself" in proc.stderr
        assert case.read_text() == before


@pytest.mark.parametrize("override,message", [
    ("loads.0.t2=inf", "loads[0].history.t2: must be a finite number, got inf"),
    ("mesh.elements=10000000", "mesh.elements: must be <= 1000000 (the frame limit), got 10000000"),
])
def test_setup_input_errors_exit_2_and_leave_an_old_csv_untouched(cmd, tmp_path, override, message):
    out = tmp_path / "old.csv"
    out.write_text("an old result\n")
    name = "damped-cantilever-ramp-ramp" if override.startswith("loads") else "tip-load"
    start = time.monotonic()
    proc = run(cmd, "run", "-e", name, "--set", override, "-o", str(out))
    assert proc.returncode == 2, proc.stderr
    assert message in proc.stderr
    assert time.monotonic() - start < 10  # refused up front, nothing allocated
    assert out.read_text() == "an old result\n"


def test_a_directory_is_named_as_such(cmd, tmp_path):
    proc = run(cmd, "run", str(tmp_path), "-o", str(tmp_path / "x.csv"))
    assert proc.returncode == 2 and f"case: '{tmp_path}' is a directory, not a case file" in proc.stderr
    proc = run(cmd, "run", "-e", "tip-load", "-o", str(tmp_path))
    assert proc.returncode == 2 and f"output: '{tmp_path}' is a directory, not a CSV file" in proc.stderr


def test_validate_takes_an_example_and_integers_name_their_range(cmd):
    proc = run(cmd, "validate", "-e", "reverse-spaghetti")
    assert proc.returncode == 0 and "reverse-spaghetti: ok (sliding beam, formulation cc" in proc.stdout
    proc = run(cmd, "validate", "-e", "tip-load", "--set", "mesh.elements=99999999999")
    assert proc.returncode == 2
    assert "mesh.elements: integer out of range: must be in -1e9..1e9, got 99999999999" in proc.stderr


# ---------------------------------------------------------------- signals


@pytest.mark.parametrize("sig,code", [(signal.SIGTERM, 143), (signal.SIGHUP, 129), (signal.SIGINT, 130)])
def test_batch_signals_stop_cleanly_with_the_rows_so_far(cmd, tmp_path, sig, code):
    case = tmp_path / "long.toml"
    case.write_text(LONG_CASE)
    csv = tmp_path / "long.csv"
    proc = subprocess.Popen(cmd + ["run", str(case), "-o", str(csv)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_signals)
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not (csv.exists() and csv.read_text().count("\n") >= 3):
            time.sleep(0.05)  # the header at once, rows within the 0.5 s flush interval
        assert proc.poll() is None, proc.stderr.read()
        sent = time.monotonic()
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=10)
        stopped = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == code, (proc.returncode, err)
    assert stopped < 0.5, f"{stopped:.2f} s from {sig.name} to exit"
    assert f"static analysis interrupted at load factor" in err and f"(stopped by {sig.name}" in err
    text = csv.read_text()
    assert text.endswith("\n")  # flushed on the stop path: only complete rows
    header, rows = complete_rows(csv)
    assert header.startswith("load_factor,")
    assert f"{len(rows)} states written to {csv}" in out
    assert f"{len(rows) - 1} converged states kept" in err


def test_a_killed_run_loses_at_most_the_flush_interval(cmd, tmp_path):
    # SIGKILL cannot be handled: what reached the OS is what the 0.5 s flushes handed it
    case = tmp_path / "long.toml"
    case.write_text(LONG_CASE)
    csv = tmp_path / "long.csv"
    proc = subprocess.Popen(cmd + ["run", str(case), "-o", str(csv), "-q"], preexec_fn=default_signals)
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not (csv.exists() and csv.read_text().count("\n") >= 2):
            time.sleep(0.05)
        time.sleep(1.6)
        rows_before = csv.read_text().count("\n") - 1
        proc.kill()
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    lines = csv.read_text().split("\n")
    assert rows_before >= 1
    assert len(lines) - 2 >= rows_before  # nothing the file had is lost


# ---------------------------------------------------------------- memory


def peak_rss_kib(argv, log):
    # VmHWM of the running child, polled: wait4's ru_maxrss would start from this (large)
    # Python process, whose pages the child shares until it execs
    peak = 0
    with open(log, "w") as err:
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=err)
        while proc.poll() is None:
            try:
                status = Path(f"/proc/{proc.pid}/status").read_text()
                peak = max(peak, int(status.split("VmHWM:")[1].split()[0]))
            except (OSError, IndexError, ValueError):
                pass
            time.sleep(0.01)
    assert proc.returncode == 0, Path(log).read_text()
    return peak


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="ru_maxrss in KiB: Linux")
def test_memory_does_not_grow_with_the_number_of_rows(tmp_path):
    native = dict(commands()).get("native")
    if native is None:
        pytest.skip("the native CLI is not built")
    # the Bathe pendulum at 10^4 and 10^5 recorded steps: before, about 150 B per row
    # were kept to print the summary (+13 MiB at 10^5 rows); now the peak is the same
    rss = {}
    for t_end in (100, 1000):
        rss[t_end] = peak_rss_kib(native + ["run", "-e", "bathe-pendulum", "--set", f"analysis.t_end={t_end}", "-q",
                                            "-o", str(tmp_path / f"p{t_end}.csv")], tmp_path / "err.txt")
    assert (tmp_path / "p1000.csv").read_text().count("\n") == 100002
    assert rss[1000] - rss[100] < 1024, rss  # KiB: 9e4 more rows, less than 1 MiB more


# ---------------------------------------------------------------- Python writes

FILE_LIMIT_SCRIPT = """
import os, resource, signal, sys
import slidebeam as sb
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # a write past the limit fails with EFBIG
table = sb.run_case(sb.example_text("galerkin-reverse-spaghetti"))  # 2001 x 8: > 100 KB as CSV
resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
for path in sys.argv[1:]:
    try:
        table.to_csv(path) if path.endswith(".csv") else table.save(path)
        print(path, "written")
    except OSError as e:
        print(path, "OSError", e.errno, e)
"""


@pytest.mark.skipif(not hasattr(signal, "SIGXFSZ"), reason="RLIMIT_FSIZE: POSIX")
def test_python_saves_are_all_or_nothing_and_name_the_path(tmp_path):
    # Table.to_csv and save (.npz, .h5) write beside the file and rename: a failed write
    # raises OSError naming the path and leaves an existing file as it was, no half file
    # (.h5 goes through the same rename, but HDF5 1.12 crashes in h5py's deallocation
    # after an EFBIG write: not testable this way)
    paths = [tmp_path / n for n in ("t.csv", "t.npz")]
    for p in paths:
        p.write_text("an old result\n")
    proc = subprocess.run([sys.executable, "-c", FILE_LIMIT_SCRIPT, *map(str, paths)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    for p in paths:
        assert f"{p} OSError 27 [Errno 27] cannot write '{p}'" in proc.stdout, proc.stdout
        assert p.read_text() == "an old result\n"
    assert sorted(x.name for x in tmp_path.iterdir()) == sorted(p.name for p in paths)  # no .part left


# ---------------------------------------------------------------- small CLI fixes (issue #18)


def test_version_and_a_closed_pipe(cmd):
    import shlex

    import slidebeam as sb
    proc = run(cmd, "--version")
    assert proc.returncode == 0 and proc.stdout.strip() == f"slidebeam {sb.__version__}"
    # `slidebeam examples | head -1`: the console command aborted with 134 ("terminate
    # called without an active exception"); now both end by SIGPIPE (141), quietly
    proc = subprocess.run(["bash", "-c", shlex.join(cmd + ["examples"]) + ' | head -1; echo "status ${PIPESTATUS[0]}"'],
                          capture_output=True, text=True, timeout=60)
    assert proc.stdout.splitlines()[0].startswith("bathe-pendulum")
    assert proc.stdout.splitlines()[-1] in ("status 141", "status 0"), proc.stdout  # 0: all written before head closed
    assert "terminate" not in proc.stderr and proc.stderr == "", proc.stderr
