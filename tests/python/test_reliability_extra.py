"""CLI error messages for misspelt keys and values of sliding-beam case files (issue #9).

A typo in a [sliding] or [galerkin] case, in the file or in a --set override, makes
`slidebeam validate` and `slidebeam run` exit 2 with `invalid input: <dotted field>: ...
(did you mean '<the right word>'?)`, and `run` writes no CSV. The expected suggestion is
the word the typo was made from (one or two edits away, io/suggest.hpp). The library-level
check of every key of every table is tests/io/reliability_cases.test.cpp.

Runs the installed console command and the native executable build/apps/slidebeam (or
$SLIDEBEAM_CLI), like test_reliability_sliding.py."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"


def console_command():
    exe = shutil.which("slidebeam")
    return [exe] if exe else [sys.executable, "-m", "slidebeam"]


def native_command():
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    return [exe] if os.access(exe, os.X_OK) else None


@pytest.fixture(params=["console", "native"])
def cmd(request):
    if request.param == "console":
        probe = subprocess.run(console_command() + ["validate", str(EXAMPLES / "reverse-spaghetti.toml")],
                               capture_output=True, text=True, timeout=60)
        if probe.returncode != 0:
            pytest.skip("installed slidebeam predates [sliding] cases: reinstall")
        return console_command()
    exe = native_command()
    if exe is None:
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    return exe


def edited(name, old, new):
    text = (EXAMPLES / f"{name}.toml").read_text()
    assert text.count(old) == 1, (name, old)
    return text.replace(old, new)


# (id, example, text replaced, replacement, field named, suggestion)
TYPOS = [
    # [sliding]: a key of the model table (spaghetti uses formulation = "ul", where membrane applies)
    ("sliding-key", "spaghetti", "[sliding]\n", "[sliding]\nmembrnae = \"pointwise\"\n", "sliding.membrnae", "unknown key (did you mean 'membrane'?)"),
    ("channel-key", "reverse-spaghetti", "[sliding]\n", "[channel]\nangel = 30.0\n\n[sliding]\n", "channel.angel", "unknown key (did you mean 'angle'?)"),
    ("initial-key", "reverse-spaghetti", "[initial]\n", "[initial]\nvelocty = \"mesh\"\n", "initial.velocty", "unknown key (did you mean 'velocity'?)"),
    ("sliding-value", "reverse-spaghetti", "[sliding]\n", "[sliding]\nfar_end = \"clampd\"\n", "sliding.far_end",
     "'clampd' is not allowed (did you mean 'clamped'?)"),
    ("sliding-table", "reverse-spaghetti", "[sliding]\n", "[slidng]\n", "slidng", "unknown key (did you mean 'sliding'?)"),
    # [galerkin]
    ("galerkin-key", "galerkin-reverse-spaghetti", "modes = 4", "mods = 4", "galerkin.mods", "unknown key (did you mean 'modes'?)"),
    ("galerkin-analysis-key", "galerkin-reverse-spaghetti", "t_end = 10.0", "t_end = 10.0\ntstart = 0.0", "analysis.tstart",
     "unknown key (did you mean 't_start'?)"),
    ("galerkin-value", "galerkin-reverse-spaghetti", "support = \"cantilever\"", "support = \"cantilver\"", "galerkin.support",
     "'cantilver' is not allowed (did you mean 'cantilever'?)"),
]


@pytest.mark.parametrize("typo", TYPOS, ids=[t[0] for t in TYPOS])
def test_typo_in_a_sliding_case_file_gets_did_you_mean(typo, cmd, tmp_path):
    _, name, old, new, field, message = typo
    path = tmp_path / f"{name}.toml"
    path.write_text(edited(name, old, new))
    for sub in (["validate", str(path)], ["run", str(path), "-o", str(tmp_path / "out.csv")]):
        proc = subprocess.run(cmd + sub, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2, (sub, proc.returncode, proc.stderr)
        assert f"invalid input: {field}: {message}" in proc.stderr, proc.stderr
    assert not (tmp_path / "out.csv").exists()  # bad input: no CSV


@pytest.mark.parametrize("override, field, message", [
    ("galerkin.mods=3", "galerkin.mods", "unknown key (did you mean 'modes'?)"),
    ("damping.kind=yuh_young", "damping.kind", "'yuh_young' is not allowed (did you mean 'yuh-young'?)"),
])
def test_typo_in_a_set_override_gets_did_you_mean(override, field, message, cmd, tmp_path):
    name = "galerkin-reverse-spaghetti" if override.startswith("galerkin") else "reverse-spaghetti"
    proc = subprocess.run(cmd + ["validate", str(EXAMPLES / f"{name}.toml"), "--set", override], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert f"{field}: {message}" in proc.stderr and f"--set {override}" in proc.stderr, proc.stderr
