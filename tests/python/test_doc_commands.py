"""Every shell block (```sh) of README.md and docs/*.md runs as written (issue #18, "docs
that run"; the Python blocks are test_doc_snippets.py's): the blocks of one page run in
order, each as a bash script with `set -e`, in one scratch directory that sees the
repository's examples/, tests/, tools/, docs/ and benchmarks/ by their relative paths, so a
later block may read what an earlier one wrote. `slidebeam` is the installed CLI, and
`build/apps/slidebeam` runs it too (the same C++ code). Not run: a block preceded by
`<!-- doc-test: skip (reason) -->`; lines that set the machine up or run the long studies
(`bash setup.sh`, `bash run-tests.sh`, cmake, ctest, pip, `python3 tools/...`, `python3
benchmarks/...`, each with its own test or CI step); lines naming a placeholder the reader
is to replace (`my-case.toml`, `[more.csv ...]`)."""
import glob
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PAGES = ["README.md"] + sorted(os.path.relpath(p, REPO) for p in glob.glob(str(REPO / "docs" / "*.md")))
BLOCK = re.compile(r"(<!-- doc-test: skip[^>]*-->\s*)?```(?:sh|bash|shell|console)\n(.*?)```", re.S)
PLACEHOLDER = re.compile(r"\bmy-[\w-]+\.\w+|\[[^\]]*\.\.\.\]")
NOT_RUN = re.compile(r"^\s*(bash (setup|run-tests)\.sh|cmake|ctest|pip3?|python3? (-m pip|tools/|benchmarks/))")


def scripts(page):
    """(line number, script) of every shell block of the page that runs."""
    text = (REPO / page).read_text()
    out = []
    for m in BLOCK.finditer(text):
        if m.group(1):
            continue
        kept = [ln for ln in m.group(2).splitlines() if not PLACEHOLDER.search(ln) and not NOT_RUN.match(ln)]
        if any(ln.strip() and not ln.strip().startswith("#") for ln in kept):
            out.append((text[:m.start(2)].count("\n") + 1, "\n".join(kept) + "\n"))
    return out


@pytest.mark.parametrize("page", [p for p in PAGES if scripts(p)])
def test_every_shell_block_of_the_page_runs(page, tmp_path):
    bash = shutil.which("bash")
    exe = shutil.which("slidebeam")
    if not bash or not exe:
        pytest.skip("needs bash and the installed slidebeam command")
    for d in ("examples", "tests", "tools", "docs", "benchmarks"):
        (tmp_path / d).symlink_to(REPO / d)
    native = tmp_path / "build" / "apps" / "slidebeam"
    native.parent.mkdir(parents=True)
    native.write_text(f'#!/bin/sh\nexec "{exe}" "$@"\n')
    native.chmod(0o755)
    env = dict(os.environ, MPLBACKEND="Agg", PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", ""))
    for line, script in scripts(page):
        r = subprocess.run([bash, "-e", "-c", script], capture_output=True, text=True, cwd=tmp_path, env=env, timeout=900)
        if r.returncode != 0 and "integrator=ida" in script and "SUNDIALS" in r.stderr:
            continue  # a build without SUNDIALS: the documented IDA commands say so
        assert r.returncode == 0, f"{page}, the sh block at line {line} exits {r.returncode}:\n{script}\n{r.stderr[-2000:]}"
