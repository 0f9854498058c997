"""UL vs CC: the planar cantilever under a dead tip load k = PL^2/EI = 10 computed with the
updated Lagrangian beam (section 2.1.1, mesh formulation "ul") and the consistent
co-rotational beam (CGSM, mesh formulation "cgsm"), same mesh, same 60 increments, both
against the elastica (Mattiasson 1981, tests/REFERENCES.md: v/L = 0.81060902, u/L = 0.55499559,
theta = 1.43028553).

A frame case has one mesh formulation, so one case file cannot hold both beams; the two
built-in examples `ul-tip-load` and `tip-load` are this pair on the CLI (tip-load uses 10
increments: the co-rotational element is path independent). This script runs both with
identical settings:

    python examples/ul_vs_cc.py [increments]
"""
import sys

import slidebeam as sb

ELASTICA = {"v": 0.81060902, "u": 0.55499559, "theta": 1.43028553}  # k = 10, tests/REFERENCES.md
L = 100.0


def case(formulation: str, increments: int = 60) -> dict:
    """The ul-tip-load / tip-load case (E = 1e7 psi, 1 in square, L = 100 in, 16 elements)."""
    return {
        "title": f"cantilever, tip load k = 10, {formulation}",
        "material": {"E": 1.0e7},
        "section": {"A": 1.0, "I": 1.0 / 12.0},
        "mesh": {"start": [0.0, 0.0], "end": [L, 0.0], "elements": 16, "formulation": formulation},
        "supports": [{"node": "start", "fix": ["u1", "u2", "theta"]}],
        "loads": [{"node": "end", "force": [0.0, 10.0 * 1.0e7 / 12.0 / L**2]}],
        "analysis": {"type": "static", "increments": increments, "newton": "full", "max_cutbacks": 6},
    }


def compare(increments: int = 60) -> dict:
    """{formulation: (v/L, u/L, theta, iterations)} at the full load, for "ul" and "cgsm"."""
    out = {}
    for f in ("ul", "cgsm"):
        t = sb.run_case(case(f, increments))
        out[f] = (t["tip_u2"][-1] / L, -t["tip_u1"][-1] / L, t["tip_theta"][-1], int(sum(t["iterations"])))
    return out


def main(argv) -> int:
    increments = int(argv[1]) if len(argv) > 1 else 60
    res = compare(increments)
    print(f"{'':6s} {'v/L':>12s} {'u/L':>12s} {'theta':>12s} {'rel.err v':>10s} {'iterations':>10s}")
    print(f"{'exact':6s} {ELASTICA['v']:12.8f} {ELASTICA['u']:12.8f} {ELASTICA['theta']:12.8f}")
    for f, (v, u, th, its) in res.items():
        print(f"{f:6s} {v:12.8f} {u:12.8f} {th:12.8f} {abs(v - ELASTICA['v']) / ELASTICA['v']:10.2e} {its:10d}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
