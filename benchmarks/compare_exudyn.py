#!/usr/bin/env python3
"""Peer comparison for sliding beams: the reverse spaghetti of section 6.1.1 (L0 = 0.4255 m
extruding at V = 0.041 m/s, static tip deflection 0.01 m released at t = 0, no damping) in
Exudyn and in slidebeam (bench_sliding --tip), tip-history agreement and time ratio.
JSON lines on stdout.

Exudyn model (a different method, not a variable-domain element): the whole strip of length
L_B (the free length at t_end plus a rear part inside the channel) meshed with ANCF Cable2D
elements of fixed material length; a sliding joint (ObjectJointSliding2D with
constrainRotation = True on a ground rigid-body marker at the exit: a sliding clamp); the rear
node (inside the channel) driven with x = x_rear0 + V t, its transverse position and slope
held (so the rear part between rear node and exit is clamped-clamped, i.e. nearly straight
like the rigid channel). Initial state: static solution under the transverse tip load
slidebeam finds for the 0.01 m deflection (its first JSON line), released at t = 0.
Exudyn's Newton absolute tolerance default stalls silently here: 1e-5 is used (see --exu-abs-tol);
its sparse solver (EigenSparse). Skips cleanly ({"skipped": true, "reason": ...}) when exudyn
cannot be imported or the executable is missing.
  python3 benchmarks/compare_exudyn.py --exe build/benchmarks/bench_sliding [--n 8] [--t-end 10]
      [--dt 1e-3] [--h 0.02 (ANCF element length)] [--rho-inf 0.9] [--exu-abs-tol 1e-5]
Known limits (measured): the static tip under the same load is 1.0 % (h = 0.02) / 0.5 % (h = 0.01)
below slidebeam's and a clamped ANCF cantilever's 0.0100000 m: the cubic element that spans the
sliding clamp cannot follow the curvature jump there (error ~ h). h = 0.01 with the 10 s mesh
(96 elements) stalls in step 1 (Newton, any tolerance tried); rho_inf = 1 diverges.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

E, A, I, RHO = 68.96e9, 4.3434e-5, 1.059e-11, 3144.3858
L0, V = 0.4255, 0.041


def skip(reason):
    print(json.dumps({"benchmark": "compare_exudyn", "skipped": True, "reason": reason}), flush=True)
    return 0


def run_slidebeam(exe, n, t_end, dt):
    with tempfile.TemporaryDirectory() as d:
        prefix = os.path.join(d, "tip")
        cmd = [exe, "--mode", "run", "--n", str(n), "--t-end", str(t_end), "--dt", str(dt), "--reps", "1", "--tip", prefix]
        w0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.perf_counter() - w0
        if r.returncode != 0:
            raise RuntimeError("bench_sliding failed: " + r.stderr.strip())
        line = next(json.loads(x) for x in r.stdout.splitlines() if '"sliding_run"' in x)
        rows = []
        with open(prefix + "_%d.csv" % n) as f:
            next(f)
            for s in f:
                t, y, _ = s.split(",")
                rows.append((float(t), float(y)))
    return line, rows, wall


def run_exudyn(exu, f2, t_end, dt, h, abs_tol, rho_inf):
    import numpy as np
    from exudyn.itemInterface import (MarkerBodyCable2DCoordinates, MarkerBodyRigid, MarkerNodeCoordinate,
                                      MarkerNodePosition, NodeGenericData, NodePoint2DSlope1, ObjectANCFCable2D,
                                      ObjectConnectorCoordinate, ObjectGround, ObjectJointSliding2D, Force,
                                      NodePointGround, SensorNode)

    L_end = L0 + V * t_end
    rear = 0.1 + 0.05 * L0  # part inside the channel at t_end (m)
    LB = L_end + rear
    x_rear0 = L0 - LB  # rear node at t = 0 (inside the channel, x < 0)
    ne = max(4, int(round(LB / h)))
    le = LB / ne
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    ground = mbs.AddObject(ObjectGround(referencePosition=[0, 0, 0]))
    nodes = []
    for i in range(ne + 1):
        nodes.append(mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x_rear0 + i * le, 0.0, 1.0, 0.0])))
    cables = []
    for i in range(ne):
        cables.append(mbs.AddObject(ObjectANCFCable2D(length=le, massPerLength=RHO * A, bendingStiffness=E * I,
                                                      axialStiffness=E * A, nodeNumbers=[nodes[i], nodes[i + 1]])))
    # Rear node: x driven, y and slope_y held.
    gnode = mbs.AddNode(NodePointGround(referenceCoordinates=[0, 0, 0]))
    mg = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=gnode, coordinate=0))
    state = {"dynamic": False}

    def offset(mbs_, t, itemNumber, lOffset):
        return V * t if state["dynamic"] else 0.0

    for c in (0, 1, 3):
        mc = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=nodes[0], coordinate=c))
        if c == 0:
            mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[mg, mc], offsetUserFunction=offset))
        else:
            mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[mg, mc]))
    # Sliding clamp at the exit x = 0.
    mexit = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localPosition=[0, 0, 0]))
    cmarkers = [mbs.AddMarker(MarkerBodyCable2DCoordinates(bodyNumber=c)) for c in cables]
    offsets = [i * le for i in range(ne)]
    s_exit = -x_rear0
    k0 = min(ne - 1, int(s_exit / le))
    ndata = mbs.AddNode(NodeGenericData(initialCoordinates=[k0, s_exit - k0 * le], numberOfDataCoordinates=2))
    mbs.AddObject(ObjectJointSliding2D(markerNumbers=[mexit, cmarkers[k0]], slidingMarkerNumbers=cmarkers,
                                       slidingMarkerOffsets=offsets, nodeNumber=ndata, constrainRotation=True))
    mtip = mbs.AddMarker(MarkerNodePosition(nodeNumber=nodes[-1]))
    load = mbs.AddLoad(Force(markerNumber=mtip, loadVector=[0, f2, 0]))
    sens = mbs.AddSensor(SensorNode(nodeNumber=nodes[-1], storeInternal=True,
                                    outputVariableType=exu.OutputVariableType.Position))
    mbs.Assemble()

    ss = exu.SimulationSettings()
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.solution.file.write = False
    ss.staticSolver.numberOfLoadSteps = 10
    ss.staticSolver.newton.absoluteTolerance = abs_tol * 1e-3
    ss.show.statistics = False
    ss.timeIntegration.verboseMode = 0
    w0, c0 = time.perf_counter(), time.process_time()
    exu.SolveStatic(mbs, ss)
    u = mbs.systemData.GetODE2Coordinates()
    mbs.systemData.SetODE2Coordinates(coordinates=u, configuration=exu.ConfigurationType.Initial)
    # The whole strip moves with V at t = 0 (consistent with the driven rear node); the
    # deflected shape stands still (slidebeam's "mesh" initial velocity at the exit).
    v = np.zeros(len(u))
    for nd in nodes:
        v[mbs.GetNodeODE2Index(nd)] = V
    mbs.systemData.SetODE2Coordinates_t(coordinates=v, configuration=exu.ConfigurationType.Initial)
    y_static = mbs.GetNodeOutput(nodes[-1], exu.OutputVariableType.Position)[1]
    mbs.SetLoadParameter(load, "loadVector", [0, 0, 0])
    state["dynamic"] = True
    ss.timeIntegration.numberOfSteps = int(round(t_end / dt))
    ss.timeIntegration.endTime = t_end
    ss.timeIntegration.newton.absoluteTolerance = abs_tol
    # rho_inf = 1 (trapezoidal, as slidebeam's Newmark 1/4, 1/2) diverges in step 1 with the
    # index-3 sliding joint; 0.9 runs (slight numerical damping of the high modes).
    ss.timeIntegration.generalizedAlpha.spectralRadius = rho_inf
    ss.solution.sensors.writePeriod = dt
    exu.SolveDynamic(mbs, ss, showHints=False)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    data = mbs.GetSensorStoredData(sens)
    rows = [(float(r[0]), float(r[2])) for r in data]
    return rows, wall, cpu, y_static, ne


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.environ.get("SLIDEBEAM_SLIDING_EXE",
                                                    os.path.join(here, "..", "build", "benchmarks", "bench_sliding")))
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--h", type=float, default=0.02)
    ap.add_argument("--rho-inf", type=float, default=0.9)
    ap.add_argument("--exu-abs-tol", type=float, default=1e-5)
    args = ap.parse_args()
    try:
        import exudyn as exu
    except Exception as e:  # noqa: BLE001
        return skip("exudyn not importable (pip install exudyn): %s" % e)
    if not os.path.exists(args.exe):
        return skip("slidebeam executable not found: %s (build target bench_sliding)" % args.exe)
    sb_line, sb_rows, sb_wall = run_slidebeam(args.exe, args.n, args.t_end, args.dt)
    f2 = sb_line["preload_f2"]
    try:
        ex_rows, ex_wall, ex_cpu, y_static, ne = run_exudyn(exu, f2, args.t_end, args.dt, args.h, args.exu_abs_tol,
                                                          args.rho_inf)
    except Exception as e:  # noqa: BLE001
        return skip("exudyn run failed: %s" % e)
    # Tip deflection histories on slidebeam's time grid (linear interpolation of Exudyn's).
    import bisect
    et = [r[0] for r in ex_rows]
    amp = max(abs(y) for _, y in sb_rows)
    dev = dev1 = 0.0
    for t, y in sb_rows:
        k = bisect.bisect_left(et, t)
        if k >= len(et):
            break
        if k == 0 or et[k] == t:
            ye = ex_rows[k][1]
        else:
            t0, y0 = ex_rows[k - 1]
            t1, y1 = ex_rows[k]
            ye = y0 + (y1 - y0) * (t - t0) / (t1 - t0)
        dev = max(dev, abs(ye - y))
        if t <= 1.0 + 1e-9:
            dev1 = max(dev1, abs(ye - y))
    def crossings(rows):  # upward zero crossings of the tip deflection (phase / frequency check)
        return sum(1 for (t0, y0), (t1, y1) in zip(rows, rows[1:]) if y0 < 0.0 <= y1)

    last2 = lambda rows: max(abs(y) for t, y in rows if t >= args.t_end - 2.0 - 1e-9)
    print(json.dumps({
        "benchmark": "compare_exudyn", "skipped": False, "exudyn_version": exu.__version__, "n_slidebeam": args.n,
        "exudyn_elements": ne, "exudyn_h": args.h, "exudyn_rho_inf": args.rho_inf, "t_end": args.t_end, "dt": args.dt, "preload_f2": f2,
        "static_tip_slidebeam": sb_line["preload_tip"], "static_tip_exudyn": y_static,
        "max_abs_dev_tip": dev, "max_abs_dev_tip_rel_amplitude": dev / amp,
        "max_abs_dev_tip_first_1s_rel_amplitude": dev1 / amp,
        "zero_crossings_slidebeam": crossings(sb_rows), "zero_crossings_exudyn": crossings(ex_rows),
        "max_abs_tip_last_2s_slidebeam": last2(sb_rows), "max_abs_tip_last_2s_exudyn": last2(ex_rows),
        "tip_end_slidebeam": sb_rows[-1][1], "tip_end_exudyn": ex_rows[-1][1],
        "slidebeam_cpu_s": sb_line["cpu_s"], "slidebeam_wall_s": sb_line["wall_s"],
        "exudyn_cpu_s": ex_cpu, "exudyn_wall_s": ex_wall,
        "ratio_cpu": ex_cpu / sb_line["cpu_s"], "ratio_wall": ex_wall / sb_line["wall_s"],
    }), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
