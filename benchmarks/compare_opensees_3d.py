#!/usr/bin/env python3
"""Peer solution of the 45-degree bend (dissertation section 2.1.1.7; Bathe & Bolourchi
1979) with OpenSeesPy's 3D corotational transformation (elasticBeamColumn, Euler-Bernoulli,
exact co-rotational kinematics). Geometry as in tests/solvers/ul_static.test.cpp: arc of
radius 100 in in the x-y plane from (0, 0, 0), tangent +x at the clamp, centre (0, 100, 0);
1 x 1 in section, E = 1e7 psi, G = 5e6 psi, J = 0.140577 in^4 (St Venant, square), tip load
600 lb along +z. Prints the tip displacement (ux, uy, uz) for a few meshes.

Usage: python3 benchmarks/compare_opensees_3d.py [elements] [increments]
       python3 benchmarks/compare_opensees_3d.py --time 8,64,512 [increments]
The second form prints one JSON line per mesh with the wall and CPU seconds of the analysis
(model building included), to set against bench_ul3d's "ul3d_bend45" lines in one run."""
import math
import sys


def bend_tip(n=8, increments=60):
    import openseespy.opensees as ops

    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    R = 100.0
    for i in range(n + 1):
        ph = math.pi / 4 * i / n
        ops.node(i + 1, R * math.sin(ph), R * (1 - math.cos(ph)), 0.0)
    ops.fix(1, 1, 1, 1, 1, 1, 1)
    ops.geomTransf("Corotational", 1, 0.0, 0.0, 1.0)  # vecxz = global z
    E, G, A, I, J = 1e7, 5e6, 1.0, 1.0 / 12, 0.140577
    for i in range(n):
        ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, A, E, G, J, I, I, 1)
    ops.timeSeries("Linear", 1)
    ops.pattern("Plain", 1, 1)
    ops.load(n + 1, 0.0, 0.0, 600.0, 0.0, 0.0, 0.0)
    ops.system("BandGeneral")
    ops.numberer("RCM")
    ops.constraints("Plain")
    ops.test("NormDispIncr", 1e-10, 50)
    ops.algorithm("Newton")
    ops.integrator("LoadControl", 1.0 / increments)
    ops.analysis("Static")
    if ops.analyze(increments) != 0:
        raise RuntimeError("OpenSees analysis failed")
    return [ops.nodeDisp(n + 1, d) for d in (1, 2, 3)]


def version():
    try:
        from importlib.metadata import version as v
        return v("openseespy")
    except Exception:
        return "unknown"


def timed(ns, increments):
    import json
    import time

    for n in ns:
        w0, c0 = time.perf_counter(), time.process_time()
        ux, uy, uz = bend_tip(n, increments)
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        print(json.dumps({"benchmark": "opensees_bend45", "openseespy": version(), "n": n, "increments": increments,
                          "wall_s": round(wall, 3), "cpu_s": round(cpu, 3), "tip": [round(ux, 6), round(uy, 6), round(uz, 6)]}))


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--time":
        timed([int(x) for x in sys.argv[2].split(",")], int(sys.argv[3]) if len(sys.argv) > 3 else 60)
        sys.exit(0)
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    inc = int(sys.argv[2]) if len(sys.argv) > 2 else 60
    print("openseespy", version())
    for nn in sorted({n, 4, 8, 32}):
        ux, uy, uz = bend_tip(nn, inc)
        print(f"elements {nn:3d} increments {inc}: tip displacement ({ux:.4f}, {uy:.4f}, {uz:.4f}) in")
