"""The type stubs of the compiled module (python/slidebeam/_core.pyi) match what the module
exports: mypy.stubtest (names, classes, properties) where mypy is installed, plus checks
stubtest cannot make for pybind11 (its functions have no inspectable signature): the
parameter names and defaults in pybind11's docstring signatures equal the stub's."""
import ast
import os
import re
import subprocess
import sys

import pytest

import slidebeam
from slidebeam import _core

PKG = os.path.dirname(os.path.abspath(slidebeam.__file__))
STUB = os.path.join(PKG, "_core.pyi")


def _stub_tree():
    with open(STUB, encoding="utf-8") as f:
        return ast.parse(f.read())


def _public_runtime(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_stub_and_marker_are_installed_with_the_package():
    # Installed next to the module, so type checkers find them (PEP 561).
    assert os.path.isfile(STUB)
    assert os.path.isfile(os.path.join(PKG, "py.typed"))


def test_every_public_name_of_core_is_in_the_stub_and_nothing_else():
    tree = _stub_tree()
    stub = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and not n.name.startswith("_")}
    assert stub == _public_runtime(_core)
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef) and n.name in ("Model", "Section")):
        members = {m.name for m in cls.body if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")}
        assert members == _public_runtime(getattr(_core, cls.name)), cls.name


def _doc_signature(func, name):
    """(parameter names, {name: default text}) from pybind11's first docstring line
    'name(a: T, b: T = 1.0) -> R'."""
    line = func.__doc__.strip().splitlines()[0]
    assert line.startswith(name + "("), line
    body = line[len(name) + 1:line.rindex(") ->")]
    params, depth, cur = [], 0, ""
    for ch in body:  # split on top-level commas (types contain brackets)
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            params.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        params.append(cur.strip())
    names, defaults = [], {}
    for p in params:
        m = re.match(r"(\w+)(?::[^=]*)?(?:=\s*(.*))?$", p)
        names.append(m.group(1))
        if m.group(2) is not None:
            defaults[m.group(1)] = m.group(2).strip()
    return names, defaults


def _stub_signature(fn: ast.FunctionDef):
    args = fn.args.args
    names = [a.arg for a in args]
    defaults = {a.arg: ast.unparse(d) for a, d in zip(args[len(args) - len(fn.args.defaults):], fn.args.defaults)}
    return names, defaults


def _same_default(doc: str, stub: str) -> bool:
    if doc == stub:
        return True
    try:
        return ast.literal_eval(doc) == ast.literal_eval(stub)
    except (ValueError, SyntaxError):
        return False


def test_parameter_names_and_defaults_match_the_docstring_signatures():
    tree = _stub_tree()
    checked = 0
    scopes = [(None, n) for n in tree.body if isinstance(n, ast.FunctionDef)]
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef) and n.name in ("Model", "Section")):
        scopes += [(cls.name, m) for m in cls.body if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")
                   and not any(isinstance(d, ast.Name) and d.id == "property" for d in m.decorator_list)]
    for owner, fn in scopes:
        runtime = getattr(getattr(_core, owner), fn.name) if owner else getattr(_core, fn.name)
        names, defaults = _doc_signature(runtime, fn.name)
        s_names, s_defaults = _stub_signature(fn)
        where = f"{owner + '.' if owner else ''}{fn.name}"
        assert s_names == names, where
        assert s_defaults.keys() == defaults.keys(), where
        for k in defaults:
            assert _same_default(defaults[k], s_defaults[k]), f"{where}({k}): {defaults[k]} vs {s_defaults[k]}"
        checked += 1
    assert checked == 15 + 12  # module functions + Model methods (the rest are properties and __init__)


def test_mypy_stubtest_accepts_the_stubs(tmp_path):
    pytest.importorskip("mypy", reason="mypy is not installed; stubtest not run (the name checks above still ran)")
    # pybind11 classes have the metaclass pybind11_type, which a stub cannot name: only that
    # class-level check is allowed (re.fullmatch, so the members are still checked).
    allow = tmp_path / "allowlist.txt"
    allow.write_text("slidebeam\\._core\\.Model\nslidebeam\\._core\\.Section\nslidebeam\\._core\\.GalerkinCaseModel\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(PKG) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    p = subprocess.run([sys.executable, "-m", "mypy.stubtest", "slidebeam._core", "--allowlist", str(allow),
                        "--mypy-config-file", os.devnull, "--ignore-unused-allowlist"],
                       capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "Success" in p.stdout


def test_the_python_package_type_checks_against_the_stub(tmp_path):
    pytest.importorskip("mypy", reason="mypy is not installed")
    # A small client using the stubbed API: mypy must accept it and reject a wrong call.
    good = tmp_path / "good.py"
    good.write_text("import slidebeam._core as c\n"
                    "m = c.Model()\n"
                    "n: list[int] = m.add_straight_beam((0.0, 0.0), (1.0, 0.0), 4, c.Section(E=1.0, A=1.0, I=1.0))\n"
                    "m.clamp(n[0])\n"
                    "r = c.solve_static(m, increments=2)\n"
                    "ok: bool = r['completed']\n"
                    "cols, rows, done, msg, stopped, warned = c.run_case_text('x = 1')\n"
                    "first: str = cols[0]\n")
    bad = tmp_path / "bad.py"
    bad.write_text("import slidebeam._core as c\nc.Model().add_node('a', 1.0)\nc.solve_static(c.Model(), incrementz=2)\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(PKG) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    base = [sys.executable, "-m", "mypy", "--no-incremental", "--config-file", os.devnull, "--follow-imports", "silent"]
    p = subprocess.run(base + [str(good)], capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    p = subprocess.run(base + [str(bad)], capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
    assert p.returncode == 1 and "bad.py:2" in p.stdout and "bad.py:3" in p.stdout, p.stdout
