#!/usr/bin/env python3
"""Which integrator survives large-amplitude undamped sliding-beam dynamics: the reverse
spaghetti problem (examples/reverse-spaghetti.toml) without damping, released from the
static deflection under a 3.63 N tip load (27.5 % of L0), run to 10 s with each integrator,
mesh and step. Prints a Markdown table (docs/integrators.md).

    python3 tools/integrator_study.py --exe build/apps/slidebeam [--elements 8 16 32 64] [--dt 1e-3 5e-4]
    python3 tools/integrator_study.py --schemes energy-conserving          # the new scheme only
    python3 tools/integrator_study.py --schemes "energy-conserving 0.9" "energy-conserving 0.8" --elements 16
    python3 tools/integrator_study.py --case steel-tape --schemes newmark energy-conserving \
        --elements 8 16 --dt 1e-3 5e-4 2.5e-4

Each cell: how far the run got and why it stopped (the energy balance check, Newton), the
largest |E - E0 - W| / E0 of the history (W the trapezoidal integral of the drive, load and
damping power columns, i.e. of the code's continuous drive force F V: an account independent
of the scheme's own), for "energy-conserving" the largest per-step defect of the scheme's own
step audit |E1 - E0 - W_step| / E (the CLI's note), and the maximum |tip_deflection| in each
1 s window from 8 s to 10 s (the windowed amplitude that should converge with the mesh; for
the steel tape the windows 1-2 s and 2-3 s), for rho_inf < 1 the audited numerical dissipation
over the run (the CLI's note) relative to E0, and the mean Newton iterations per step.

--case steel-tape: a steel tape measure blade (E = 200 GPa, rho = 7850 kg/m^3, 20 mm x 0.2 mm)
deployed from 0.1 m to 1.2 m in 3 s by the repositional law (4.1.33), under gravity across the
channel (0, -9.81) m/s^2, Rayleigh alpha = 1 1/s, from rest and straight.
"""
from __future__ import annotations

import argparse
import csv
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCHEMES = {
    "newmark": [],
    "generalized-alpha 0.9": ["--set", "analysis.integrator=generalized-alpha", "--set", "analysis.rho_inf=0.9"],
    "generalized-alpha 0.5": ["--set", "analysis.integrator=generalized-alpha", "--set", "analysis.rho_inf=0.5"],
    "ida": ["--set", "analysis.integrator=ida", "--set", "analysis.rtol=1e-6", "--set", "analysis.atol=1e-9"],
    "energy-conserving": ["--set", "analysis.integrator=energy-conserving"],
    # the energy-decaying variant ((D32)-(D35) of docs/derivations/energy-conserving.md section 9)
    "energy-conserving 0.9": ["--set", "analysis.integrator=energy-conserving", "--set", "analysis.rho_inf=0.9"],
    "energy-conserving 0.8": ["--set", "analysis.integrator=energy-conserving", "--set", "analysis.rho_inf=0.8"],
}

STEEL_TAPE = """title = "Steel tape measure blade deployed under gravity (issue #17)"
[beam]
E = 200e9
A = 4.0e-6          # 20 mm x 0.2 mm
I = 1.3333333333333333e-14
rho = 7850.0
total_length = 1.3
[motion]
kind = "repositional"
L0 = 0.1
c0 = 1.1
t0 = 3.0
[sliding]
formulation = "cc"
elements = 8
gravity = [0.0, -9.81]
[damping]
kind = "rayleigh"
alpha = 1.0
[analysis]
t_end = 3.0
dt = 1.0e-3
[output]
every = 1
"""


def case_text() -> str:
    text = (ROOT / "examples" / "reverse-spaghetti.toml").read_text()
    text = re.sub(r"^tip_deflection = .*$", "tip_load = [0.0, 3.6302504967543547, 0.0]", text, flags=re.M)
    text = re.sub(r'^kind = "yuh-young".*$', 'kind = "none"', text, flags=re.M)
    return text


def run(exe: str, case: pathlib.Path, n: int, dt: float, extra: list[str], out: pathlib.Path, windows=(8, 9)) -> dict:
    p = subprocess.run([exe, "run", str(case), "--quiet", "-o", str(out), "--set", f"sliding.elements={n}",
                        "--set", f"analysis.dt={dt}", "--set", "output.every=1", "--set", "analysis.balance_check=off", *extra],
                       capture_output=True, text=True)
    rows = list(csv.DictReader(open(out))) if out.exists() else []
    lines = [l for l in p.stderr.strip().splitlines() if "note:" not in l]
    res = {"exit": p.returncode, "message": lines[-1] if lines else ""}
    m = re.search(r"largest per-step defect \|E1 - E0 - W_step\| / E = ([0-9.eE+-]+)", p.stderr)
    if m:
        res["step_defect"] = float(m.group(1))
    m = re.search(r"W includes the numerical dissipation -([0-9.eE+-]+) J", p.stderr)
    if m:
        res["numerical"] = float(m.group(1))
    if not rows:
        return res
    t = [float(r["t"]) for r in rows]
    E = [float(r["kinetic_energy"]) + float(r["strain_energy"]) + float(r["gravity_energy"]) for r in rows]
    P = [float(r["drive_power"]) + float(r["load_power"]) - float(r["damping_power"]) for r in rows]
    W, worst = 0.0, 0.0
    scale = abs(E[0]) if E[0] != 0.0 else max(abs(e) for e in E)  # a start from rest, straight: E0 = 0, use max |E|
    for i in range(1, len(t)):
        W += 0.5 * (P[i] + P[i - 1]) * (t[i] - t[i - 1])
        worst = max(worst, abs(E[i] - E[0] - W) / scale)
    res["t_last"] = t[-1]
    res["iterations"] = sum(float(r["iterations"]) for r in rows[1:]) / max(len(rows) - 1, 1)
    if "numerical" in res:
        res["numerical"] /= scale
    res["balance"] = worst
    res["windows"] = [max((abs(float(r["tip_deflection"])) for r in rows if k <= float(r["t"]) < k + 1), default=float("nan"))
                      for k in windows]
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=str(ROOT / "build" / "apps" / "slidebeam"))
    ap.add_argument("--elements", type=int, nargs="*", default=[8, 16, 32, 64])
    ap.add_argument("--dt", type=float, nargs="*", default=[1e-3, 5e-4])
    ap.add_argument("--schemes", nargs="*", default=list(SCHEMES))
    ap.add_argument("--case", choices=["large-amplitude", "steel-tape"], default="large-amplitude")
    args = ap.parse_args()
    tape = args.case == "steel-tape"
    windows = (1, 2) if tape else (8, 9)
    with tempfile.TemporaryDirectory() as d:
        case = pathlib.Path(d) / "large.toml"
        case.write_text(STEEL_TAPE if tape else case_text())
        wins = "1–2 s, 2–3 s" if tape else "8–9 s, 9–10 s"
        print("| integrator | n | dt [s] | reached t [s] | max \\|E − E0 − W\\| / E0 | per-step defect / E | max \\|tip\\| %s [cm] | W_num / E0 | iterations / step | stop |" % wins)
        print("|---|---|---|---|---|---|---|---|---|---|")
        for s in args.schemes:
            for n in args.elements:
                for dt in args.dt:
                    r = run(args.exe, case, n, dt, SCHEMES[s], pathlib.Path(d) / "out.csv", windows)
                    win = ", ".join("%.3f" % (100 * w) for w in r.get("windows", []))
                    stop = "" if r["exit"] == 0 else r["message"][:90].replace("|", "/")
                    print("| %s | %d | %g | %s | %s | %s | %s | %s | %s | %s |" % (
                        s, n, dt, "%.3f" % r["t_last"] if "t_last" in r else "—", "%.2e" % r["balance"] if "balance" in r else "—",
                        "%.1e" % r["step_defect"] if "step_defect" in r else "—", win,
                        "%.3f" % r["numerical"] if "numerical" in r else "—", "%.2f" % r["iterations"] if "iterations" in r else "—", stop),
                          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
