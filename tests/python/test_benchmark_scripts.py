"""Smoke runs of the Python benchmark scripts (issue #8): they run, check what they claim
to check, and print their summary line. No timing is asserted (benchmarks report ratios,
tests never judge speed)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
CLI = REPO / "build" / "apps" / "slidebeam"


@pytest.mark.skipif(not CLI.exists(), reason="the native CLI is not built (cmake --build build)")
def test_python_vs_cli_runs_and_checks_the_rows_are_the_same():
    proc = subprocess.run([sys.executable, str(REPO / "benchmarks" / "python_vs_cli.py"), "--exe", str(CLI), "--case", "end-moment",
                           "--reps", "1"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["benchmark"] == "python_vs_cli_summary" and summary["same_rows"] is True
    assert summary["rows"] == 21  # end-moment: the initial state and 20 increments
    assert {"cli", "python", "python-cli"} <= summary.keys()


def test_python_vs_cli_bad_input_is_a_clear_error(tmp_path):
    proc = subprocess.run([sys.executable, str(REPO / "benchmarks" / "python_vs_cli.py"), "--exe", str(tmp_path / "none")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0 and "--exe" in proc.stderr and "is not an executable" in proc.stderr


@pytest.mark.skipif(not CLI.exists(), reason="the native CLI is not built (cmake --build build)")
def test_output_cost_runs_and_checks_the_rows():
    proc = subprocess.run([sys.executable, str(REPO / "benchmarks" / "output_cost.py"), "--exe", str(CLI), "--rows", "2001", "--reps", "1"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["benchmark"] == "output_cost_summary" and summary["rows"] == 2001
    assert summary["slidebeam"]["file_over_null"] > 0


def test_output_cost_bad_input_is_a_clear_error(tmp_path):
    proc = subprocess.run([sys.executable, str(REPO / "benchmarks" / "output_cost.py"), "--exe", str(tmp_path / "none")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0 and "--exe" in proc.stderr and "is not an executable" in proc.stderr
