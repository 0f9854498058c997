"""docs/api/python.md is what tools/api_reference.py makes of the current docstrings and
signatures (the page cannot drift from the code), and every public function and class of
the package it documents has a docstring."""
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_the_api_reference_is_current():
    out = subprocess.run([sys.executable, str(REPO / "tools" / "api_reference.py"), "--check"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_every_documented_name_has_a_docstring():
    text = (REPO / "docs" / "api" / "python.md").read_text()
    assert "(no docstring)" not in text
