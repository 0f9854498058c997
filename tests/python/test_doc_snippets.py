"""Every Python snippet of README.md and docs/*.md runs as written (issue #18, "docs that
run"): the blocks of one page run in order in one namespace (a page's later blocks use the
names its first defines), in a scratch directory that sees the repository's examples/,
tests/, tools/ and docs/ by their relative paths, with matplotlib's Agg backend. A block
preceded by `<!-- doc-test: skip (reason) -->` is not run."""
import glob
import os
import re
import runpy  # noqa: F401  (the blocks may use it)
import sys
import warnings
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PAGES = ["README.md"] + sorted(os.path.relpath(p, REPO) for p in glob.glob(str(REPO / "docs" / "*.md")))
BLOCK = re.compile(r"(<!-- doc-test: skip[^>]*-->\s*)?```python\n(.*?)```", re.S)


def blocks(page):
    text = (REPO / page).read_text()
    return [(text[:m.start()].count("\n") + 1, m.group(2)) for m in BLOCK.finditer(text) if not m.group(1)]


@pytest.mark.parametrize("page", [p for p in PAGES if blocks(p)])
def test_every_python_block_of_the_page_runs(page, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    for d in ("examples", "tests", "tools", "docs", "benchmarks", "build"):
        if (REPO / d).exists():  # build/: the native CLI some pages run (build/apps/slidebeam)
            (tmp_path / d).symlink_to(REPO / d)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))  # a block's sys.path.insert stays in this test
    namespace = {"__name__": "__doc_snippet__"}
    for line, code in blocks(page):
        try:
            with warnings.catch_warnings():  # a documented run may warn (a balance it violates): its output
                warnings.simplefilter("default")
                exec(compile(code, f"{page}:{line}", "exec"), namespace)
        except Exception as e:  # noqa: BLE001 - name the block that failed
            raise AssertionError(f"{page}, the python block at line {line} fails: {type(e).__name__}: {e}") from e
    import matplotlib.pyplot as plt
    plt.close("all")
