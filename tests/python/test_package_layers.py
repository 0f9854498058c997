"""The layers of the Python package (issue #19): the modules of python/slidebeam import
each other one way only (no cycle, counting imports inside functions too, which hide a
cycle from the interpreter but not from the reader), no package module reaches into
tools/ (the dissertation figure scripts and the gallery live there and use the package,
never the reverse), and an import inside a function is only ever one of an optional
third-party dependency, marked as such.

Everything here is read from the source with `ast`: nothing is imported, so these tests
need neither the compiled module nor any optional dependency."""
import ast
import sys
from pathlib import Path
from typing import Dict, List, NamedTuple, Set

REPO = Path(__file__).resolve().parents[2]
PACKAGE_DIR = REPO / "python" / "slidebeam"
TOOLS_DIR = REPO / "tools"
PACKAGE = "slidebeam"
INIT = "__init__"

# Imported inside functions so that the package works without them (docs/python.md).
OPTIONAL = {"matplotlib", "pandas", "h5py", "dask", "tqdm"}


class Import(NamedTuple):
    line: int
    names: tuple  # absolute dotted names it imports ("slidebeam.results", "numpy", ...)
    lazy: bool  # inside a function (or lambda) rather than at module level


def package_modules(package_dir: Path = PACKAGE_DIR) -> Dict[str, Path]:
    """{module name: path} of every python/slidebeam/*.py ("__init__" for the package)."""
    mods = {p.stem: p for p in sorted(package_dir.glob("*.py"))}
    assert INIT in mods, f"no package found at {package_dir}"
    return mods


def _absolute(node: ast.ImportFrom) -> List[str]:
    """The dotted names an ImportFrom brings in, relative ones resolved inside the package
    (`from . import a` -> slidebeam.a, `from .x import y` -> slidebeam.x.y)."""
    if node.level == 0:
        base = node.module or ""
    elif node.level == 1:
        base = PACKAGE + ("." + node.module if node.module else "")
    else:  # above the package: nothing of ours
        base = "." * node.level + (node.module or "")
    return [base + "." + a.name if a.name != "*" else base for a in node.names]


def _dynamic_name(node: ast.Call):
    """The module name of importlib.import_module("...") / __import__("...") calls."""
    f = node.func
    is_import = (isinstance(f, ast.Name) and f.id in ("__import__", "import_module")) or (
        isinstance(f, ast.Attribute) and f.attr == "import_module")
    if is_import and node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
        name = node.args[0].value
        return PACKAGE + name if name.startswith(".") else name
    return None


def imports_of(path: Path) -> List[Import]:
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    out: List[Import] = []

    def visit(node, lazy: bool):
        for child in ast.iter_child_nodes(node):
            inner = lazy or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                out.append(Import(child.lineno, tuple(a.name for a in child.names), lazy))
            elif isinstance(child, ast.ImportFrom):
                out.append(Import(child.lineno, tuple(_absolute(child)), lazy))
            elif isinstance(child, ast.Call) and _dynamic_name(child):
                out.append(Import(child.lineno, (_dynamic_name(child),), lazy))
            visit(child, inner)

    visit(tree, False)
    return out


def native_modules(package_dir: Path = PACKAGE_DIR) -> Set[str]:
    """Modules of the package that are not Python source (the compiled _core, known by its
    stub _core.pyi or the built extension): leaves of the graph."""
    return {p.name.split(".")[0] for p in package_dir.iterdir() if p.suffix in (".pyi", ".so", ".pyd")}


def package_target(dotted: str, modules):
    """The package module a dotted name loads: slidebeam.x[.y] -> "x" when x is a module
    of the package; slidebeam or slidebeam.<not a module> (`from . import __version__`)
    -> "__init__"."""
    parts = dotted.split(".")
    if parts[0] != PACKAGE:
        return None
    if len(parts) > 1 and parts[1] in modules:
        return parts[1]
    return INIT


def import_graph(package_dir: Path = PACKAGE_DIR):
    """{module: {imported package module: [(line, lazy), ...]}} over the whole package."""
    modules = package_modules(package_dir)
    known = set(modules) | native_modules(package_dir)
    graph: Dict[str, Dict[str, list]] = {m: {} for m in modules}
    for m, path in modules.items():
        for imp in imports_of(path):
            for dotted in imp.names:
                t = package_target(dotted, known)
                if t is not None and t != m and (imp.line, imp.lazy) not in graph[m].get(t, []):
                    graph[m].setdefault(t, []).append((imp.line, imp.lazy))
    return graph


def find_cycles(graph: Dict[str, Dict[str, list]]) -> List[List[str]]:
    """Elementary cycles reached by a depth-first search (one per back edge): enough to
    show every strongly connected group of modules."""
    cycles, state, stack = [], {}, []

    def dfs(u):
        state[u] = "open"
        stack.append(u)
        for v in sorted(graph.get(u, {})):
            if state.get(v) == "open":
                cycles.append(stack[stack.index(v):] + [v])
            elif v not in state:
                dfs(v)
        stack.pop()
        state[u] = "done"

    for u in sorted(graph):
        if u not in state:
            dfs(u)
    return cycles


def _describe(cycle: List[str], graph) -> str:
    steps = []
    for a, b in zip(cycle[:-1], cycle[1:]):
        where = ", ".join(f"line {line}{' (in a function)' if lazy else ''}" for line, lazy in graph[a][b])
        steps.append(f"  {a}.py imports {b} ({where})")
    return " -> ".join(cycle) + "\n" + "\n".join(steps)


def test_the_package_import_graph_has_no_cycle():
    graph = import_graph()
    assert "results" in graph["cases"] and "_core" in graph["cases"]  # the graph is read (cases runs through _core)
    cycles = find_cycles(graph)
    if cycles:
        report = "\n".join(_describe(c, graph) for c in cycles)
        print(report)
        raise AssertionError(f"import cycles in python/slidebeam ({len(cycles)}):\n{report}")


def test_the_cycle_check_sees_imports_inside_functions(tmp_path):
    # The check itself, on a made-up package: a circle closed by an import inside a
    # function, one through the package's __init__, and a one-way import that is no circle.
    files = {
        "__init__.py": "from . import a, c\n__version__ = '0'\n",
        "a.py": "from .b import f\n",
        "b.py": "import os\n\ndef f():\n    from . import a\n    return a\n",
        "c.py": "def version():\n    from . import __version__\n    return __version__\n",
        "d.py": "import slidebeam.a\n",
    }
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    graph = import_graph(tmp_path)
    assert graph["b"] == {"a": [(4, True)]} and graph["d"] == {"a": [(1, False)]}
    assert sorted(find_cycles(graph)) == [["__init__", "c", "__init__"], ["a", "b", "a"]]
    assert "b.py imports a (line 4 (in a function))" in _describe(["a", "b", "a"], graph)
    (tmp_path / "b.py").write_text("import os\n", encoding="utf-8")
    (tmp_path / "c.py").write_text("from ._version import __version__\n", encoding="utf-8")
    (tmp_path / "_version.py").write_text("__version__ = '0'\n", encoding="utf-8")
    assert find_cycles(import_graph(tmp_path)) == []


def tools_names(tools_dir: Path = TOOLS_DIR) -> Set[str]:
    """Top-level names under which code in tools/ could be imported."""
    names = {"tools"} | {p.stem for p in tools_dir.glob("*.py")} | {p.name for p in tools_dir.iterdir() if p.is_dir()}
    return names - {"__pycache__"}


def uses_of_tools(package_dir: Path = PACKAGE_DIR, tools_dir: Path = TOOLS_DIR) -> List[str]:
    """Imports of tools/ code by package modules, and any sys.path use (the way in for a
    script directory)."""
    tools, bad = tools_names(tools_dir), []
    for m, path in package_modules(package_dir).items():
        for imp in imports_of(path):
            bad += [f"{m}.py:{imp.line}: imports {n}" for n in imp.names if n.split(".")[0] in tools]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Attribute) and node.attr == "path" and isinstance(node.value, ast.Name)
                    and node.value.id == "sys"):
                bad.append(f"{m}.py:{node.lineno}: uses sys.path")
    return bad


def test_no_package_module_imports_from_tools(tmp_path):
    assert "make_gallery" in tools_names()  # the scripts that use the package are where this test expects them
    bad = uses_of_tools()
    assert not bad, "the package must not depend on tools/:\n" + "\n".join(bad)
    # ... and the check finds such a use in a made-up package
    (tmp_path / "tools").mkdir()
    (tmp_path / "tools" / "make_gallery.py").write_text("", encoding="utf-8")
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "__init__.py").write_text("import sys\n\ndef f():\n    sys.path.insert(0, 'tools')\n"
                                                  "    import make_gallery\n", encoding="utf-8")
    assert uses_of_tools(tmp_path / "pkg", tmp_path / "tools") == ["__init__.py:5: imports make_gallery",
                                                                    "__init__.py:4: uses sys.path"]


def test_imports_inside_functions_are_only_optional_dependencies_and_say_so():
    bad = []
    stdlib = getattr(sys, "stdlib_module_names", None)
    for m, path in package_modules().items():
        lines = path.read_text(encoding="utf-8").splitlines()
        for imp in imports_of(path):
            if not imp.lazy:
                continue
            tops = {n.split(".")[0] for n in imp.names}
            where = f"{m}.py:{imp.line}: {lines[imp.line - 1].strip()}"
            if not tops <= OPTIONAL:
                kind = "a package module" if PACKAGE in tops else (
                    "the standard library" if stdlib and tops <= set(stdlib) else "not an optional dependency")
                bad.append(f"{where}  ({kind}: import it at module level)")
            elif "optional" not in lines[imp.line - 1].lower():
                bad.append(f"{where}  (say '# optional dependency' on the line)")
    assert not bad, "imports inside functions:\n" + "\n".join(bad)
