import shutil
import subprocess
import sys

import pytest


@pytest.fixture
def cli():
    """Runs the installed `slidebeam` console command (the same C++ CLI code as the
    native executable) and returns the CompletedProcess."""
    exe = shutil.which("slidebeam")
    base = [exe] if exe else [sys.executable, "-m", "slidebeam"]

    def run(*args, cwd=None):
        return subprocess.run(base + list(args), capture_output=True, text=True, cwd=cwd, timeout=300)

    return run
