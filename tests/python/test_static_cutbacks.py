"""Statics halve a failing increment by default (max_cutbacks = 10, issue #21): the
tip-loaded cantilever with 2000 elements fails its first increment of 10 without cutbacks
(Newton's first iterates diverge on the fine mesh) and completes with the default, at the
elastica's tip v/L = 0.81060902 for PL^2/EI = 10 (Mattiasson 1981, tests/REFERENCES.md) to
the example's axial strain P/EA = 8.3e-5 (tolerance 2e-4)."""


def last_row(path):
    lines = path.read_text().splitlines()
    cols = lines[0].split(",")
    return dict(zip(cols, map(float, lines[-1].split(","))))


def test_default_cutbacks_rescue_a_fine_mesh(tmp_path, cli):
    out = tmp_path / "t.csv"
    off = cli("run", "--example", "tip-load", "--set", "mesh.elements=2000", "--set", "analysis.max_cutbacks=0", "-o", str(out))
    assert off.returncode == 3 and "stopped at increment 1 of 10" in off.stderr
    on = cli("run", "--example", "tip-load", "--set", "mesh.elements=2000", "-o", str(out))
    assert on.returncode == 0, on.stderr
    row = last_row(out)
    assert row["load_factor"] == 1.0
    assert abs(row["tip_u2"] / 100.0 - 0.81060902) < 2e-4
