"""Every `slidebeam ...` command and one-line `python -c` of the shell blocks (```sh) of
README.md and docs/*.md runs as written and exits 0 (issue #18, "docs that run"; the Python
blocks are test_doc_snippets.py's). The commands of one page run in order in one scratch
directory that sees the repository's examples/, tests/, tools/, docs/ and benchmarks/ by
their relative paths, so a later command may read what an earlier one wrote. Skipped: a
block preceded by `<!-- doc-test: skip (reason) -->`, and lines naming a placeholder the
reader is to replace (`my-case.toml`, `[more.csv ...]`)."""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PAGES = ["README.md"] + sorted(os.path.relpath(p, REPO) for p in glob.glob(str(REPO / "docs" / "*.md")))
BLOCK = re.compile(r"(<!-- doc-test: skip[^>]*-->\s*)?```(?:sh|bash|shell|console)\n(.*?)```", re.S)
CLI = ("slidebeam", "build/apps/slidebeam", "./build/apps/slidebeam")  # the native CLI is the installed one
PLACEHOLDER = re.compile(r"\bmy-[\w-]+\.\w+|\[[^\]]*\.\.\.\]")


def commands(page):
    """(line number, argv) of every runnable command of the page's shell blocks."""
    text = (REPO / page).read_text()
    out = []
    for m in BLOCK.finditer(text):
        if m.group(1):
            continue
        first = text[:m.start(2)].count("\n") + 1
        lines = m.group(2).split("\n")
        k = 0
        while k < len(lines):
            number, line = first + k, lines[k]
            while line.rstrip().endswith("\\") and k + 1 < len(lines):  # a continued command
                k += 1
                line = line.rstrip()[:-1] + " " + lines[k]
            k += 1
            try:
                argv = shlex.split(line, comments=True)
            except ValueError:
                continue
            if not argv or PLACEHOLDER.search(line):
                continue
            if argv[0] in CLI or (argv[0] in ("python", "python3") and argv[1:2] == ["-c"]):
                out.append((number, argv))
    return out


@pytest.mark.parametrize("page", [p for p in PAGES if commands(p)])
def test_every_shell_command_of_the_page_runs(page, tmp_path):
    exe = shutil.which("slidebeam")
    base = [exe] if exe else [sys.executable, "-m", "slidebeam"]
    for d in ("examples", "tests", "tools", "docs", "benchmarks"):
        (tmp_path / d).symlink_to(REPO / d)
    env = dict(os.environ, MPLBACKEND="Agg")
    for line, argv in commands(page):
        if argv[0] in CLI:
            if "ida" in " ".join(argv):
                probe = subprocess.run(base + ["run", "-e", "bathe-pendulum", "--set", "analysis.integrator=ida",
                                               "--set", "analysis.t_end=0.01", "-q", "-o", os.devnull],
                                       capture_output=True, text=True, cwd=tmp_path)
                if probe.returncode != 0 and "SUNDIALS" in probe.stderr:
                    continue  # a build without SUNDIALS: the documented IDA commands say so
            argv = base + argv[1:]
        else:
            argv = [sys.executable] + argv[1:]
        r = subprocess.run(argv, capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
        assert r.returncode == 0, f"{page}:{line}: `{' '.join(argv)}` exits {r.returncode}: {r.stderr[-2000:]}"
