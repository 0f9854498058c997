"""The case-file key reference cannot drift from the parser: every key the parser accepts
in a table is documented in that table's rows of the reference, and every key the
reference names exists.

The parser's key lists come from the parser itself: a case with an unknown key `zzzz` in
a table is refused with "unknown key; allowed here: <the table's keys>" (io/toml_reader.hpp),
asked of the native CLI (build/apps/slidebeam or $SLIDEBEAM_CLI)."""
import os
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"


def _cli():
    exe = os.environ.get("SLIDEBEAM_CLI") or str(REPO / "build" / "apps" / "slidebeam")
    if not os.access(exe, os.X_OK):
        pytest.skip("native CLI not built (build/apps/slidebeam; set SLIDEBEAM_CLI to point at one)")
    return exe


def _section(path: Path, start: str, end: str = "") -> str:
    text = path.read_text()
    i = text.index(start)
    j = text.index(end, i + len(start)) if end else len(text)
    return text[i:j]


def parser_keys(example: str, field: str, sets=()) -> list:
    """The keys the parser allows at `field` (a dotted path as --set takes it)."""
    probe = f"{field}.zzzz=1" if field else "zzzz=1"
    args = [_cli(), "validate", "--example", example]
    for s in sets:
        args += ["--set", s]
    args += ["--set", probe]
    out = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2, (args, out.stdout, out.stderr)
    # "unknown key; allowed here: ..." or, in a motion, "does not apply to kind = ...; allowed here: ..."
    m = re.search(r"(?:unknown key|does not apply)[^;]*; allowed here: ([^(\n]*)", out.stderr)
    assert m, f"no key list for {field!r} of {example}: {out.stderr}"
    return [k.strip() for k in m.group(1).split(",")]


def documented_keys(doc: str, marker: str) -> set:
    """Words inside backticks on the reference's lines that name `marker` (e.g. "[analysis]")."""
    words = set()
    for line in doc.splitlines():
        if marker in line:
            for span in re.findall(r"`([^`]*)`", line):
                words.update(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", span))
    return words


FRAME_DOC = ("case-files.md", "# Case files", "## Sliding-beam cases")
SLIDING_DOC = ("case-files.md", "## Sliding-beam cases", "## Galerkin sliding-beam cases")
FRAME3D_DOC = ("case-files.md", "## 3D frame cases", "")
GALERKIN_DOC = ("galerkin.md", "# ", "## Conventions")

GRAVITY = "gravity.acceleration=[0.0,-9.81]"
# (reference section, example, table as --set addresses it, marker in the reference, sets that create the table)
TABLES = [
    (FRAME_DOC, "tip-load", "material", "[material]", ()),
    (FRAME_DOC, "tip-load", "section", "[section]", ()),
    (FRAME_DOC, "tip-load", "mesh", "[mesh]", ()),
    (FRAME_DOC, "tip-load", "supports.0", "[[supports]]", ()),
    (FRAME_DOC, "tip-load", "loads.0", "[[loads]]", ()),
    (FRAME_DOC, "tip-load", "analysis", "[analysis]", ()),
    (FRAME_DOC, "tip-load", "output", "[output]", ()),
    (FRAME_DOC, "cantilever-ramp", "mass", "[mass]", ()),
    (FRAME_DOC, "cantilever-ramp", "damping", "[damping]", ()),
    (FRAME_DOC, "cantilever-ramp", "gravity", "[gravity]", (GRAVITY,)),
    (FRAME_DOC, "cantilever-ramp", "point_masses.0", "[[point_masses]]", ("point_masses=[{node=1,mass=1.0}]",)),
    (FRAME_DOC, "cantilever-ramp", "springs.0", "[[springs]]", ("springs=[{node=1,dof=\"u2\",stiffness=1.0}]",)),
    (FRAME_DOC, "cantilever-ramp", "trusses.0", "[[trusses]]", ("trusses=[{node1=0,node2=1,E=1.0,A=1.0}]",)),
    (FRAME_DOC, "cantilever-ramp", "initial.displacement.0", "[[initial.displacement]]",
     ("initial.displacement=[{node=1,u2=0.0}]",)),
    (SLIDING_DOC, "reverse-spaghetti", "", "", ()),
    (SLIDING_DOC, "reverse-spaghetti", "beam", "[beam]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "channel", "[channel]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "sliding", "[sliding]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "damping", "[damping]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "tip", "[tip]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "loads.0", "[[loads]]", ("loads=[{f2=0.0}]",)),
    (SLIDING_DOC, "reverse-spaghetti", "initial", "[initial]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "analysis", "[analysis]", ()),
    (SLIDING_DOC, "reverse-spaghetti", "output", "[output]", ()),
    (FRAME3D_DOC, "bend45", "frame3d", "[frame3d]", ()),
    (FRAME3D_DOC, "bend45", "material", "[material]", ()),
    (FRAME3D_DOC, "bend45", "section", "[section]", ()),
    (FRAME3D_DOC, "bend45", "mesh", "[mesh]", ()),
    (FRAME3D_DOC, "bend45", "supports.0", "[[supports]]", ()),
    (FRAME3D_DOC, "bend45", "loads.0", "[[loads]]", ()),
    (FRAME3D_DOC, "bend45", "analysis", "[analysis]", ()),
    (FRAME3D_DOC, "bend45", "output", "[output]", ()),
    (GALERKIN_DOC, "galerkin-reverse-spaghetti", "beam", "[beam]", ()),
    (GALERKIN_DOC, "galerkin-reverse-spaghetti", "galerkin", "[galerkin]", ()),
    (GALERKIN_DOC, "galerkin-reverse-spaghetti", "initial", "[initial]", ()),
    (GALERKIN_DOC, "galerkin-reverse-spaghetti", "analysis", "[analysis]", ()),
]
# title and description are documented once, at the top of the page
COMMON = {"title", "description"}
# the [frame] table's [initial] is documented by its arrays
IMPLIED = {("cantilever-ramp", "initial"): {"displacement", "velocity"}}


@pytest.mark.parametrize("doc,example,field,marker,sets", TABLES,
                         ids=[f"{t[1]}:{t[2] or 'top'}" for t in TABLES])
def test_every_key_the_parser_accepts_is_in_the_reference(doc, example, field, marker, sets):
    keys = parser_keys(example, field, sets)
    text = _section(DOCS / doc[0], doc[1], doc[2])
    if not field:  # the top-level tables of a sliding case
        missing = [k for k in keys if k not in COMMON and f"[{k}]" not in text and f"[[{k}]]" not in text]
    else:
        words = documented_keys(text, marker)
        missing = [k for k in keys if k not in words]
    assert not missing, f"{doc[0]} ({doc[1].strip('# ')}): {marker or 'top level'} does not document {missing}; the parser allows {keys}"


def test_frame_initial_arrays_are_documented():
    assert parser_keys("cantilever-ramp", "initial") == ["displacement", "velocity"]
    text = _section(DOCS / FRAME_DOC[0], FRAME_DOC[1], FRAME_DOC[2])
    assert "[[initial.displacement]]" in text and "[[initial.velocity]]" in text


MOTION_KINDS = ["quadratic", "repositional", "perturbed", "parabolic", "periodic", "constant", "point-to-point", "table"]


@pytest.mark.parametrize("kind", MOTION_KINDS)
def test_every_motion_key_is_in_the_motion_table(kind):
    sets = [f'motion.kind="{kind}"']
    keys = parser_keys("reverse-spaghetti", "motion", sets)
    text = _section(DOCS / "galerkin.md", "### `[motion]`", "## Conventions")
    words = documented_keys(text, f'"{kind}"')
    missing = [k for k in keys if k != "kind" and k not in words]
    assert not missing, f"galerkin.md [motion] kind = {kind!r} does not document {missing}; the parser allows {keys}"


def test_the_motion_kinds_are_all_in_the_table():
    out = subprocess.run([_cli(), "validate", "--example", "reverse-spaghetti", "--set", 'motion.kind="zzzz"'],
                         capture_output=True, text=True, timeout=60)
    m = re.search(r"choose one of (.*)", out.stderr)
    assert m, out.stderr
    kinds = [k.strip() for k in m.group(1).split("(")[0].split(",")]
    assert sorted(kinds) == sorted(MOTION_KINDS)


def test_keys_the_reference_names_exist_in_the_parser():
    """The other direction for the sliding table: no documented key the parser refuses."""
    text = _section(DOCS / SLIDING_DOC[0], SLIDING_DOC[1], SLIDING_DOC[2])
    for row in re.findall(r"^\| `\[(\w+)\] ([^|]*)\|", text, re.M):
        table, cell = row
        if table == "motion":
            continue
        named = re.findall(r"[A-Za-z_][A-Za-z_0-9]*", " ".join(re.findall(r"`([^`]*)`", "`" + cell)))
        allowed = parser_keys("reverse-spaghetti", table)
        unknown = [k for k in named if k not in allowed and k != table]
        assert not unknown, f"case-files.md documents [{table}] {unknown}, which the parser does not accept ({allowed})"
